"""Episodes: the outcome rules (pure) and the driver loop that runs agents in a SUMO session.

Outcome of an ego, checked every step in this order:
1. `collision`: SUMO reports the ego in a collision;
2. `off_track`: deviation from the reference centreline above `max_deviation_m` (2.0 m);
3. `success`: vehicle centre within `goal_radius_m` (5 m) of the track's end, with progress
   within `goal_radius_m + max_deviation_m` of the end (so a loop passing near its end early
   does not count);
4. `dropped`: SUMO no longer has the vehicle (e.g. it arrived off its route) or refused a move;
5. `timeout`: elapsed time above the budget = length at 10 km/h + 10 s.
An ego that ends is removed from SUMO; the others go on.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from enum import Enum
from typing import TYPE_CHECKING, Callable, Sequence

import numpy as np

from pml_sumo.driving.dynamics import YAW, ActuatorState, BicycleConfig, make_state
from pml_sumo.driving.dynamics import step as bicycle_step
from pml_sumo.driving.interface import Agent, Observation, TrackInfo, check_steering
from pml_sumo.driving.reference import ProgressTracker, ReferencePath
from pml_sumo.errors import ConfigError
from pml_sumo.sim.pose import VehicleBody, centre_to_rear_axle, rear_axle_to_centre
from pml_sumo.sim.records import StepRecorder
from pml_sumo.sim.session import EgoStart, SessionConfig, SumoSession

if TYPE_CHECKING:
    import pandas as pd

    from pml_sumo.sim.session import SessionConfig, SumoSession

MaskRenderer = Callable[[np.ndarray, np.ndarray], np.ndarray]
"""`render(centre_xyz_m (K, 3), yaw_rad (K,)) -> (K, H, W)` uint8 ego-view road masks."""

DEFAULT_SPEED_M_S = 30.0 / 3.6


class Outcome(str, Enum):
    ONGOING = ""
    SUCCESS = "success"
    COLLISION = "collision"
    OFF_TRACK = "off_track"
    DROPPED = "dropped"
    TIMEOUT = "timeout"


@dataclass(frozen=True)
class OutcomeRules:
    """Thresholds of the outcome rules; the time budget is length / budget_speed + margin."""

    goal_radius_m: float = 5.0
    max_deviation_m: float = 2.0
    budget_speed_m_s: float = 10.0 / 3.6
    budget_margin_s: float = 10.0

    def __post_init__(self) -> None:
        for name in ("goal_radius_m", "max_deviation_m", "budget_speed_m_s"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0.0):
                raise ConfigError(f"{name} must be positive and finite, got {v!r}")
        if not (math.isfinite(self.budget_margin_s) and self.budget_margin_s >= 0.0):
            raise ConfigError(f"budget_margin_s must be >= 0, got {self.budget_margin_s!r}")

    def time_budget_s(self, length_m: np.ndarray | float) -> np.ndarray:
        return np.asarray(length_m, dtype=float) / self.budget_speed_m_s + self.budget_margin_s


def judge_outcomes(*, dist_to_end_m: np.ndarray, progress_m: np.ndarray, length_m: np.ndarray,
                   deviation_m: np.ndarray, collided: np.ndarray, dropped: np.ndarray,
                   elapsed_s: np.ndarray, rules: OutcomeRules) -> np.ndarray:
    """Outcome of each ego `(B,)` (object array of `Outcome`; ONGOING where none applies)."""
    out = _outcome_array(np.shape(progress_m))
    at_goal = ((np.asarray(dist_to_end_m) <= rules.goal_radius_m)
               & (np.asarray(progress_m) >= np.asarray(length_m) - rules.goal_radius_m
                  - rules.max_deviation_m))
    conditions = [
        (np.asarray(elapsed_s) > rules.time_budget_s(length_m), Outcome.TIMEOUT),
        (np.asarray(dropped, dtype=bool), Outcome.DROPPED),
        (at_goal, Outcome.SUCCESS),
        (np.asarray(deviation_m) > rules.max_deviation_m, Outcome.OFF_TRACK),
        (np.asarray(collided, dtype=bool), Outcome.COLLISION),
    ]
    for cond, outcome in conditions:  # lowest precedence first; later ones overwrite
        out[cond] = outcome
    return out


@dataclass(frozen=True, eq=False)
class EgoTask:
    """One episode for one ego: its reference path, route, start lane and speed.

    The vehicle centre starts at the path's first point, heading along it (or `start_yaw_rad`).
    """

    ego_id: str
    path: ReferencePath
    route_edges: tuple[str, ...]
    start_lane_id: str
    speed_m_s: float = DEFAULT_SPEED_M_S
    track_id: str = ""
    variant_index: int = 0
    route_command: str | None = None
    lane_ids: tuple[str, ...] = ()
    start_yaw_rad: float | None = None

    def __post_init__(self) -> None:
        if not (math.isfinite(self.speed_m_s) and 0.0 < self.speed_m_s <= 70.0):
            raise ConfigError(f"ego {self.ego_id!r}: speed_m_s must be in (0, 70], "
                              f"got {self.speed_m_s!r}")


@dataclass(frozen=True)
class EpisodeResult:
    """How one ego's episode ended; deviations are over all its recorded steps."""

    ego_id: str
    track_id: str
    variant_index: int
    outcome: str
    reason: str
    duration_s: float
    n_steps: int
    progress_m: float
    length_m: float
    mean_deviation_m: float
    max_deviation_m: float
    speed_m_s: float

    @property
    def success(self) -> bool:
        return self.outcome == Outcome.SUCCESS.value


@dataclass
class LoopTimings:
    """Wall-clock split of a run: SUMO steps, agent, renderer, and the bridge itself (the rest).

    override_s: the part of the bridge spent in moveToXY calls (mostly SUMO mapping the poses
    onto lanes; its cost grows with the lane-shape points near the egos).
    """

    total_s: float = 0.0
    sumo_step_s: float = 0.0
    override_s: float = 0.0
    agent_s: float = 0.0
    render_s: float = 0.0
    n_steps: int = 0
    n_ego_steps: int = 0

    @property
    def bridge_s(self) -> float:
        return self.total_s - self.sumo_step_s - self.agent_s - self.render_s

    @property
    def bridge_us_per_ego_step(self) -> float:
        return 1e6 * self.bridge_s / max(self.n_ego_steps, 1)


@dataclass
class RunResult:
    results: list[EpisodeResult]
    records: pd.DataFrame | None
    timings: LoopTimings = field(default_factory=LoopTimings)

    def summary(self):  # -> pandas.DataFrame
        import pandas as pd

        rows = [dict(r.__dict__, success=r.success) for r in self.results]
        return pd.DataFrame(rows)


def run_egos(net_path, tasks: Sequence[EgoTask], agent: Agent, *,
             bicycle: BicycleConfig | None = None, session_config: SessionConfig | None = None,
             rules: OutcomeRules | None = None, renderer: MaskRenderer | None = None,
             record: bool = True, max_steps: int | None = None,
             session: SumoSession | None = None,
             clock: Callable[[], float] = time.perf_counter) -> RunResult:
    """Run one episode per task, all egos at once in one SUMO session, until every one has ended.

    session: an already open session to use (its config wins); otherwise one is opened for
    `net_path` with `session_config` and closed at the end. max_steps: a hard cap (the egos still
    running are then judged `timeout`). clock: for `timings` (e.g. `time.process_time` to count
    only this process's CPU time on a shared machine).
    """
    bicycle = bicycle or BicycleConfig()
    rules = rules or OutcomeRules()
    if not tasks:
        raise ConfigError("run_egos needs at least one task")
    ids = [t.ego_id for t in tasks]
    if len(set(ids)) != len(ids):
        raise ConfigError(f"ego ids must be unique, got {ids}")
    if agent.needs_masks and renderer is None:
        raise ConfigError(f"agent {type(agent).__name__} needs masks: pass a renderer")
    own_session = session is None
    if own_session:
        session = SumoSession(net_path, session_config or SessionConfig())
        session.start()
    assert session is not None
    try:
        return _drive(session, list(tasks), agent, bicycle, rules, renderer, record, max_steps,
                      clock)
    finally:
        if own_session:
            session.close()


def _drive(session: SumoSession, tasks: list[EgoTask], agent: Agent, bicycle: BicycleConfig,
           rules: OutcomeRules, renderer: MaskRenderer | None, record: bool,
           max_steps: int | None, clock: Callable[[], float]) -> RunResult:
    t_start = clock()
    timings = LoopTimings()
    body: VehicleBody = session.config.body
    body.check_wheelbase(bicycle.wheelbase_m)
    dt = session.step_length_s
    n = len(tasks)
    ids = [t.ego_id for t in tasks]
    paths = [t.path for t in tasks]
    tracker = ProgressTracker(paths)
    lengths = tracker.lengths_m
    infos = tuple(TrackInfo(t.path, t.track_id, t.variant_index, t.route_command, t.lane_ids)
                  for t in tasks)
    end_xy = np.stack([p.end_xy_m for p in paths])  # (B, 2)

    yaw0 = np.array([p.heading_rad[0] if t.start_yaw_rad is None else t.start_yaw_rad
                     for t, p in zip(tasks, paths)])
    centre0 = np.stack([p.xyz_m[0, :2] for p in paths])
    rear0 = centre_to_rear_axle(centre0, yaw0, body)
    states = make_state(rear0[:, 0], rear0[:, 1], yaw0, [t.speed_m_s for t in tasks])  # (B, 4)
    memory = ActuatorState.initial(n, bicycle, dt)

    t_sumo = clock()
    session.add_egos([EgoStart(t.ego_id, t.route_edges, t.start_lane_id, float(c[0]), float(c[1]),
                               float(y), t.speed_m_s) for t, c, y in zip(tasks, centre0, yaw0)])
    timings.sumo_step_s += clock() - t_sumo
    agent.reset(n)

    active = np.ones(n, dtype=bool)
    outcome = _outcome_array((n,))
    reasons = [""] * n
    end_step = np.zeros(n, dtype=np.int64)
    progress = np.zeros(n)
    dev_sum, dev_max, steps_done = np.zeros(n), np.zeros(n), np.zeros(n, dtype=np.int64)
    collided = np.zeros(n, dtype=bool)
    dropped = np.zeros(n, dtype=bool)
    recorder = StepRecorder(ids) if record else None
    readback = session.read_egos(ids)
    z = np.where(readback.present, readback.xyz_m[:, 2], np.nan)
    lanes, lane_off = list(readback.lane_ids), readback.lane_offset_m.copy()
    ids_arr = np.asarray(ids, dtype=object)
    step_i = 0
    while True:
        rows = np.flatnonzero(active)
        centre = rear_axle_to_centre(states[rows, :2], states[rows, YAW], body)
        proj = tracker.project(centre, progress[rows], rows=rows)
        progress[rows] = proj.s_m
        dev_sum[rows] += proj.deviation_m
        dev_max[rows] = np.maximum(dev_max[rows], proj.deviation_m)
        steps_done[rows] += 1
        elapsed = step_i * dt
        judged = judge_outcomes(
            dist_to_end_m=np.hypot(*(centre - end_xy[rows]).T), progress_m=proj.s_m,
            length_m=lengths[rows], deviation_m=proj.deviation_m, collided=collided[rows],
            dropped=dropped[rows], elapsed_s=np.full(len(rows), elapsed), rules=rules)
        ending = np.fromiter((o is not Outcome.ONGOING for o in judged), bool, len(judged))
        capped = max_steps is not None and step_i >= max_steps
        if capped:
            judged[~ending] = Outcome.TIMEOUT
            ending[:] = True  # (K,)
        steering_rows = np.full(len(rows), np.nan)
        if not np.all(ending):
            cont = rows[~ending]
            obs = Observation(
                time_s=elapsed, dt_s=dt, states=states.copy(), z_m=z.copy(),
                progress_m=progress.copy(),
                deviation_m=_scatter(n, rows, proj.deviation_m), active=_mask(n, cont),
                tracks=infos, bicycle=bicycle, masks=None)
            if agent.needs_masks:
                t_r = clock()
                obs = _with_masks(obs, renderer, cont, body)
                timings.render_s += clock() - t_r
            t_a = clock()
            steering = agent.act(obs)
            timings.agent_s += clock() - t_a
            steering = check_steering(steering, n, type(agent).__name__)
            steering_rows[~ending] = steering[cont]
        if recorder is not None:
            recorder.append(step_i, rows, time_s=elapsed, x_m=centre[:, 0], y_m=centre[:, 1],
                            z_m=z[rows], yaw_rad=states[rows, YAW], steering=steering_rows,
                            speed_m_s=states[rows, 3], lane_id=[lanes[i] for i in rows],
                            lane_offset_m=lane_off[rows], deviation_m=proj.deviation_m,
                            progress_m=proj.s_m)
        for k in np.flatnonzero(ending):
            i = rows[k]
            outcome[i] = judged[k]
            reasons[i] = (f"step cap max_steps={max_steps} reached at t={elapsed:.1f} s"
                          if capped and judged[k] is Outcome.TIMEOUT and
                          elapsed <= rules.time_budget_s(lengths[i])
                          else _reason(judged[k], proj.deviation_m[k], elapsed, lengths[i], rules))
            end_step[i] = step_i
            active[i] = False
            session.remove_ego(ids[i])
        if not active.any():
            break
        cont = np.flatnonzero(active)
        new_states, new_memory = bicycle_step(states[cont], steering[cont], bicycle, dt,
                                              memory.select(cont))
        states[cont] = new_states
        memory = ActuatorState(memory.angle_rad.copy(), memory.pending.copy())
        memory.angle_rad[cont] = new_memory.angle_rad
        memory.pending[cont] = new_memory.pending
        cont_ids = ids_arr[cont].tolist()
        t_o = clock()
        moved = session.move_egos(cont_ids, states[cont, :2], states[cont, YAW])
        t_s = clock()
        timings.override_s += t_s - t_o
        session.step()
        timings.sumo_step_s += clock() - t_s
        rb = session.read_egos(cont_ids)
        z[cont] = rb.xyz_m[:, 2]
        lane_off[cont] = rb.lane_offset_m
        for k, i in enumerate(cont):
            lanes[i] = rb.lane_ids[k]
        collided[cont] = rb.collided
        dropped[cont] = ~rb.present | ~moved
        timings.n_ego_steps += len(cont)
        timings.n_steps += 1
        step_i += 1

    timings.total_s = clock() - t_start
    results = [EpisodeResult(
        ego_id=ids[i], track_id=tasks[i].track_id, variant_index=tasks[i].variant_index,
        outcome=outcome[i].value, reason=reasons[i], duration_s=float(end_step[i] * dt),
        n_steps=int(steps_done[i]), progress_m=float(progress[i]), length_m=float(lengths[i]),
        mean_deviation_m=float(dev_sum[i] / max(steps_done[i], 1)),
        max_deviation_m=float(dev_max[i]), speed_m_s=tasks[i].speed_m_s) for i in range(n)]
    return RunResult(results=results, records=recorder.to_frame() if recorder else None,
                     timings=timings)


def tasks_from_variants(variants: Sequence, speed_m_s: float = DEFAULT_SPEED_M_S,
                        id_prefix: str = "ego") -> list[EgoTask]:
    """One `EgoTask` per track variant (`pml_sumo.towns.tracks.TrackVariant`), ids unique."""
    tasks = []
    for k, v in enumerate(variants):
        if not v.lane_ids or not v.edges:
            raise ConfigError(f"track variant {v.track_id}{v.index} has no lanes or edges")
        tasks.append(EgoTask(
            ego_id=f"{id_prefix}{k}_{v.track_id}{v.index}",
            path=ReferencePath.from_polyline(v.centreline_xyz), route_edges=tuple(v.edges),
            start_lane_id=v.lane_ids[0], speed_m_s=speed_m_s, track_id=v.track_id,
            variant_index=v.index, route_command=v.route_command, lane_ids=tuple(v.lane_ids),
            start_yaw_rad=float(v.start_xy_yaw[2])))
    return tasks


def run_episodes(town, variants: Sequence, agent: Agent, *, speed_kmh: float = 30.0,
                 concurrent: bool = False, bicycle: BicycleConfig | None = None,
                 session_config: SessionConfig | None = None, rules: OutcomeRules | None = None,
                 renderer: MaskRenderer | None = None, record: bool = True) -> RunResult:
    """Drive `agent` over track variants of `town` (a `Town`); one result per variant.

    concurrent: all variants in one SUMO session at once (they then share the road and may
    collide); otherwise one session per variant, one after another (results in order).
    """
    if not (math.isfinite(speed_kmh) and 0.0 < speed_kmh <= 250.0):
        raise ConfigError(f"speed_kmh must be in (0, 250], got {speed_kmh!r}")
    tasks = tasks_from_variants(variants, speed_kmh / 3.6)
    kwargs = dict(bicycle=bicycle, session_config=session_config, rules=rules,
                  renderer=renderer, record=record)
    if concurrent:
        return run_egos(town.net_path, tasks, agent, **kwargs)
    runs = [run_egos(town.net_path, [t], agent, **kwargs) for t in tasks]
    timings = LoopTimings()
    for r in runs:
        for name in ("total_s", "sumo_step_s", "override_s", "agent_s", "render_s", "n_steps",
                     "n_ego_steps"):
            setattr(timings, name, getattr(timings, name) + getattr(r.timings, name))
    records = None
    if record:
        import pandas as pd

        records = pd.concat([r.records for r in runs], ignore_index=True)
    return RunResult(results=[x for r in runs for x in r.results], records=records,
                     timings=timings)


def _outcome_array(shape: tuple[int, ...]) -> np.ndarray:
    out = np.empty(shape, dtype=object)
    out.fill(Outcome.ONGOING)  # np.full would split the str-enum into characters
    return out


def _scatter(n: int, rows: np.ndarray, values: np.ndarray) -> np.ndarray:
    out = np.full(n, np.nan)
    out[rows] = values
    return out


def _mask(n: int, rows: np.ndarray) -> np.ndarray:
    m = np.zeros(n, dtype=bool)
    m[rows] = True
    return m


def _with_masks(obs: Observation, renderer: MaskRenderer | None, rows: np.ndarray,
                body: VehicleBody) -> Observation:
    from dataclasses import replace

    assert renderer is not None
    centre = rear_axle_to_centre(obs.states[rows, :2], obs.states[rows, YAW], body)
    xyz = np.concatenate([centre, np.nan_to_num(obs.z_m[rows])[:, None]], axis=1)
    masks_rows = np.asarray(renderer(xyz, obs.states[rows, YAW]))
    if masks_rows.ndim != 3 or masks_rows.shape[0] != len(rows) or masks_rows.dtype != np.uint8:
        raise ConfigError(f"the renderer returned {masks_rows.dtype} {masks_rows.shape}; "
                          f"expected uint8 ({len(rows)}, H, W)")
    masks = np.zeros((obs.n_egos,) + masks_rows.shape[1:], dtype=np.uint8)
    masks[rows] = masks_rows
    return replace(obs, masks=masks)


def _reason(outcome: Outcome, deviation_m: float, elapsed_s: float, length_m: float,
            rules: OutcomeRules) -> str:
    if outcome is Outcome.SUCCESS:
        return f"reached the end of the track at t={elapsed_s:.1f} s"
    if outcome is Outcome.OFF_TRACK:
        return (f"deviation {deviation_m:.2f} m exceeded {rules.max_deviation_m} m "
                f"at t={elapsed_s:.1f} s")
    if outcome is Outcome.COLLISION:
        return f"collision reported by SUMO at t={elapsed_s:.1f} s"
    if outcome is Outcome.DROPPED:
        return f"SUMO dropped the vehicle (or refused to move it) at t={elapsed_s:.1f} s"
    return f"time budget {float(rules.time_budget_s(length_m)):.1f} s used up at t={elapsed_s:.1f} s"
