"""The stepping core: egos driven together, one step at a time.

`EgoBatch` holds the per-ego state of `B` egos in one structure (bicycle states, reference paths,
progress along them, actuator memory) and the operations every driver shares: project onto the
references, build the agents' `Observation`, render ego views, advance the dynamics, respawn rows.
Episodes (`EgoFleet`, with SUMO in the loop), exploration (`pml_sumo.data.collect`) and
demonstrations (`pml_sumo.data.demos`) all drive egos through it.

`EgoFleet` adds what an episode needs on top: the SUMO session (insert, `moveToXY`, step, read
back, remove), the outcome rules, per-ego tallies and optional step records. It is step-wise
(`sense`, `observation`, `advance`, `restart`) so that closed loops (`run_egos`) and environments
that hand control to a learner drive the same code.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from typing import Callable, Sequence

import numpy as np

from pml_sumo.driving import motion
from pml_sumo.driving.dynamics import YAW, ActuatorState, BicycleConfig, make_state
from pml_sumo.driving.dynamics import step as bicycle_step
from pml_sumo.driving.interface import Observation, TrackInfo
from pml_sumo.driving.motion import DynamicsConfig
from pml_sumo.driving.outcomes import (
    OUTCOME_BY_CODE,
    EgoTask,
    EpisodeResult,
    Outcome,
    OutcomeRules,
    outcome_array,
    outcome_reason,
)
from pml_sumo.driving.reference import ProgressTracker, Projection, ReferencePath
from pml_sumo.errors import ConfigError
from pml_sumo.sim.pose import VehicleBody, centre_to_rear_axle, rear_axle_to_centre
from pml_sumo.sim.records import StepRecorder
from pml_sumo.sim.session import EgoStart, SumoSession


def _step_kernels():
    """The numba kernels of the step (compiled on first use, cached on disk)."""
    from pml_sumo.driving import _step_kernels as kernels

    return kernels


MaskRenderer = Callable[[np.ndarray], np.ndarray]
"""`render(states (K, 4) rear-axle bicycle states) -> (K, H, W)` uint8 ego-view road masks
(`pml_sumo.views.ego_view.EgoView.render`)."""


class EgoBatch:
    """Per-ego state of `B` egos and the step that moves them (no SUMO, no outcome rules).

    paths: one reference path per ego; states `(B, 4)` rear-axle bicycle states; progress_m `(B,)`
    arc length along each path. body: project the vehicle centre (episodes); None projects the
    rear axle (data collection). actuator: keep actuator memory (rate limit, delay) across steps;
    without it every step starts from straight wheels at rest, as exploration pairs assume.
    dynamics: what moves the egos (`pml_sumo.driving.motion`; default the kinematic bicycle); the
    single-track model keeps its own state `model_states (B, 7)` beside the poses. tracker: a previous
    batch's `ProgressTracker` (as many rows, same window) to re-point at `paths` instead of a new one.
    """

    def __init__(self, paths: Sequence[ReferencePath], states: np.ndarray,
                 progress_m: np.ndarray | None = None, *, bicycle: BicycleConfig, dt_s: float,
                 window_m: float | None = None, body: VehicleBody | None = None,
                 actuator: bool = False, dynamics: DynamicsConfig | None = None,
                 tracker: ProgressTracker | None = None) -> None:
        self.paths = list(paths)
        self.states = np.array(states, dtype=float)  # (B, 4)
        if self.states.shape != (len(self.paths), 4):
            raise ConfigError(f"states must have shape ({len(self.paths)}, 4), got {self.states.shape}")
        self.progress_m = (np.zeros(len(self.paths)) if progress_m is None
                           else np.array(progress_m, dtype=float))  # (B,)
        self.bicycle = bicycle
        self.dt_s = float(dt_s)
        self.window_m = window_m
        self.body = body
        self.memory = ActuatorState.initial(len(self.paths), bicycle, dt_s) if actuator else None
        self.dynamics = dynamics or DynamicsConfig()
        self.model_states = self.dynamics.initial(self.states)
        self.tracker = self._new_tracker(tracker)

    @property
    def n_egos(self) -> int:
        return len(self.paths)

    def _new_tracker(self, old: ProgressTracker | None = None) -> ProgressTracker:
        """A tracker of the paths; `old` (a previous batch's, same rows and window) re-pointed if given,
        so that the paths it has packed already cost nothing."""
        if old is not None and len(old.paths) == len(self.paths) and \
                old.window_m == (ProgressTracker.DEFAULT_WINDOW_M if self.window_m is None else self.window_m):
            return old.reassigned(range(len(self.paths)), self.paths)
        if self.window_m is None:
            return ProgressTracker(self.paths)
        return ProgressTracker(self.paths, window_m=self.window_m)

    def reference_xy_m(self, rows: np.ndarray | None = None) -> np.ndarray:
        """The point projected onto the references `(K, 2)`: vehicle centre, or rear axle."""
        states = self.states if rows is None else self.states[rows]
        if self.body is None:
            return states[:, :2]
        return rear_axle_to_centre(states[:, :2], states[:, YAW], self.body)

    def project(self, rows: np.ndarray | None = None, xy_m: np.ndarray | None = None) -> Projection:
        """Project the rows' reference points (`xy_m (K, 2)`, if the caller has them already) near
        their progress; progress_m is updated."""
        if rows is None:
            proj = self.tracker.project(self.reference_xy_m() if xy_m is None else xy_m, self.progress_m)
            self.progress_m = proj.s_m
        else:
            proj = self.tracker.project(self.reference_xy_m(rows) if xy_m is None else xy_m, self.progress_m[rows],
                                        rows=rows)
            self.progress_m[rows] = proj.s_m
        return proj

    def respawn(self, rows: Sequence[int], paths: Sequence[ReferencePath], states: np.ndarray,
                progress_m: Sequence[float]) -> None:
        """Give `rows` new paths, states `(K, 4)` and progress; the tracker follows them."""
        for k, b in enumerate(rows):
            self.paths[b] = paths[k]
            self.progress_m[b] = progress_m[k]
        self.place(np.asarray(rows, dtype=np.int64), states)
        self.tracker = self.tracker.reassigned(rows, paths)

    def place(self, rows: np.ndarray, states: np.ndarray) -> None:
        """Put `rows` at rear-axle states `(K, 4)`, wheels straight and actuator at rest."""
        self.states[rows] = states
        if self.model_states is not None:
            self.model_states[rows] = self.dynamics.initial(np.asarray(states, dtype=float).reshape(-1, 4))
        if self.memory is not None:
            fresh = ActuatorState.initial(len(rows), self.bicycle, self.dt_s)
            self.memory.angle_rad[rows] = fresh.angle_rad
            self.memory.pending[rows] = fresh.pending

    def observation(self, time_s: float, deviation_m: np.ndarray, tracks: tuple[TrackInfo, ...],
                    *, z_m: np.ndarray | None = None, active: np.ndarray | None = None,
                    snapshot: bool = False) -> Observation:
        """The agents' view of the batch. snapshot: copy states and progress (the driver goes on
        changing them while an agent may keep the observation)."""
        n = self.n_egos
        return Observation(
            time_s=time_s, dt_s=self.dt_s,
            states=self.states.copy() if snapshot else self.states,
            z_m=np.zeros(n) if z_m is None else z_m,
            progress_m=self.progress_m.copy() if snapshot else self.progress_m,
            deviation_m=deviation_m, active=np.ones(n, bool) if active is None else active,
            tracks=tracks, bicycle=self.bicycle)

    def render(self, renderer: MaskRenderer, rows: np.ndarray, vehicles: np.ndarray | None = None) -> np.ndarray:
        """Ego-view masks `(K, H, W)` uint8 of `rows`, checked; vehicles: `(V, 5)` boxes drawn in
        every view (the renderer must take them: `EgoView(vehicles=True).render`)."""
        states = self.states[rows]
        masks = np.asarray(renderer(states) if vehicles is None else renderer(states, vehicles))
        if masks.ndim != 3 or masks.shape[0] != len(rows) or masks.dtype != np.uint8:
            raise ConfigError(f"the renderer returned {masks.dtype} {masks.shape}; "
                              f"expected uint8 ({len(rows)}, H, W)")
        return masks

    def advance(self, steering: np.ndarray, rows: np.ndarray | None = None,
                speed_m_s: np.ndarray | None = None) -> None:
        """One dynamics step of `rows` (default all) with steering `(K,)` (or `(B,)` for all);
        speed_m_s: requested speeds `(K,)` (None: as they are)."""
        if not self.dynamics.is_kinematic or speed_m_s is not None:
            rows = np.arange(self.n_egos) if rows is None else np.asarray(rows)
            mem = None if self.memory is None else self.memory.select(rows)
            poses, model, new_memory = motion.advance(
                self.dynamics, self.states[rows], None if self.model_states is None else self.model_states[rows],
                steering, speed_m_s, self.bicycle, self.dt_s, mem)
            self.states[rows] = poses
            if model is not None:
                self.model_states[rows] = model
            if self.memory is not None:
                self.memory = ActuatorState(self.memory.angle_rad.copy(), self.memory.pending.copy())
                self.memory.angle_rad[rows] = new_memory.angle_rad
                self.memory.pending[rows] = new_memory.pending
            return
        if rows is None:
            self.states, memory = bicycle_step(self.states, steering, self.bicycle, self.dt_s, self.memory)
            if self.memory is not None:
                self.memory = memory
            return
        new_states, new_memory = bicycle_step(self.states[rows], steering, self.bicycle, self.dt_s,
                                              None if self.memory is None else self.memory.select(rows))
        self.states[rows] = new_states
        if self.memory is not None:
            self.memory = ActuatorState(self.memory.angle_rad.copy(), self.memory.pending.copy())
            self.memory.angle_rad[rows] = new_memory.angle_rad
            self.memory.pending[rows] = new_memory.pending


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

    def add(self, other: LoopTimings) -> None:
        for name in ("total_s", "sumo_step_s", "override_s", "agent_s", "render_s", "n_steps",
                     "n_ego_steps"):
            setattr(self, name, getattr(self, name) + getattr(other, name))


@dataclass
class EgoTally:
    """Per-ego episode bookkeeping of a fleet: outcome, SUMO read-back and deviation sums."""

    outcome: np.ndarray                    # (B,) object array of Outcome
    reason: list[str]
    end_step: np.ndarray                   # (B,) int step at which the episode ended
    start_step: np.ndarray                 # (B,) int step at which it began (restarts)
    steps_done: np.ndarray                 # (B,) int recorded steps
    deviation_sum_m: np.ndarray            # (B,)
    deviation_max_m: np.ndarray            # (B,)
    collided: np.ndarray                   # (B,) bool
    dropped: np.ndarray                    # (B,) bool
    z_m: np.ndarray                        # (B,) elevation read back from SUMO
    lane_ids: list[str] = field(default_factory=list)
    lane_offset_m: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @classmethod
    def empty(cls, n: int) -> EgoTally:
        return cls(outcome=outcome_array((n,)), reason=[""] * n, end_step=np.zeros(n, dtype=np.int64),
                   start_step=np.zeros(n, dtype=np.int64), steps_done=np.zeros(n, dtype=np.int64),
                   deviation_sum_m=np.zeros(n), deviation_max_m=np.zeros(n),
                   collided=np.zeros(n, dtype=bool), dropped=np.zeros(n, dtype=bool),
                   z_m=np.full(n, np.nan), lane_ids=[""] * n, lane_offset_m=np.full(n, np.nan))

    def clear(self, b: int) -> None:
        """Row `b` starts a new episode."""
        self.outcome[b] = Outcome.ONGOING
        self.reason[b] = ""
        self.steps_done[b] = 0
        self.deviation_sum_m[b] = self.deviation_max_m[b] = 0.0
        self.collided[b] = self.dropped[b] = False


class EgoFleet:
    """Episodes of `B` egos in one open SUMO session, driven step by step.

    Per step: `sense()` projects the active egos, judges their outcomes and ends the finished ones
    (removed from SUMO); `observation()` is what the agents see; `advance(steering)` moves the
    rest (dynamics, `moveToXY`, one SUMO step, read back). `restart(row, task)` starts a new
    episode in a finished row. `results()` lists one `EpisodeResult` per row's last episode.
    tracker: a previous fleet's `batch.tracker` to reuse (`EgoBatch`).
    """

    #: Insert new egos with a SUMO step of their own and read them back at once. False: SUMO
    #: inserts them at the next `advance` (no step of their own, so the other egos and the traffic
    #: are not stepped for it); until then their SUMO read-back (z, lane) is NaN / "".
    INSERT_AT_ONCE = True

    def __init__(self, session: SumoSession, tasks: Sequence[EgoTask], *,
                 bicycle: BicycleConfig | None = None, rules: OutcomeRules | None = None,
                 renderer: MaskRenderer | None = None, record: bool = False,
                 max_steps: int | None = None, clock: Callable[[], float] = time.perf_counter,
                 dynamics: DynamicsConfig | None = None, draw_traffic: bool = False,
                 tracker: ProgressTracker | None = None) -> None:
        if not tasks:
            raise ConfigError("an ego fleet needs at least one task")
        self.draw_traffic = draw_traffic   # draw SUMO's other vehicles into the masks
        ids = [t.ego_id for t in tasks]
        if len(set(ids)) != len(ids):
            raise ConfigError(f"ego ids must be unique, got {ids}")
        self.session = session
        self.tasks = list(tasks)
        self.bicycle = bicycle or BicycleConfig()
        self.rules = rules or OutcomeRules()
        self.renderer = renderer
        self.max_steps = max_steps
        self.clock = clock
        self.timings = LoopTimings()
        self.body: VehicleBody = session.config.body
        self.body.check_wheelbase(self.bicycle.wheelbase_m)
        if dynamics is not None:
            self.body.check_wheelbase(dynamics.wheelbase_m(self.bicycle))
        self.ids = ids
        self.recorder = StepRecorder(ids) if record else None
        n = len(tasks)
        paths = [t.path for t in tasks]
        self.batch = EgoBatch(paths, np.zeros((n, 4)), bicycle=self.bicycle, dt_s=session.step_length_s,
                              body=self.body, actuator=True, dynamics=dynamics, tracker=tracker)
        self.tracks = tuple(_track_info(t) for t in tasks)
        self._speed_profiles: bool | None = None   # any task with a speed profile (None: not known yet)
        self.lengths_m = self.batch.tracker.lengths_m
        self.end_xy_m = np.stack([p.end_xy_m for p in paths])  # (B, 2)
        self.tally = EgoTally.empty(n)
        self.active = np.ones(n, dtype=bool)
        self.step_index = 0
        self._deviation_m = np.full(n, np.nan)
        self._place(np.arange(n))

    # -- starting ----------------------------------------------------------------------------
    def _place(self, rows: np.ndarray) -> None:
        """Put the rows' egos at their tasks' starts (state, SUMO insertion, first read-back)."""
        tasks = [self.tasks[b] for b in rows]
        starts = [t.start_pose() for t in tasks]   # with the tasks' start offsets and heading errors
        yaw0 = np.array([y for _, y in starts])
        centre0 = np.stack([c for c, _ in starts])
        rear0 = centre_to_rear_axle(centre0, yaw0, self.body)
        speed0 = [t.speed_at(0.0) for t in tasks]
        self.batch.place(rows, make_state(rear0[:, 0], rear0[:, 1], yaw0, speed0))
        t_sumo = self.clock()
        self.session.add_egos([EgoStart(t.ego_id, t.route_edges, t.start_lane_id, float(c[0]), float(c[1]),
                                        float(y), v) for t, c, y, v in zip(tasks, centre0, yaw0, speed0)],
                              insert_now=self.INSERT_AT_ONCE)
        self.timings.sumo_step_s += self.clock() - t_sumo
        if self.INSERT_AT_ONCE:
            self._read_back(rows, at_start=True)
        else:
            t = self.tally
            t.z_m[rows] = np.nan
            t.lane_offset_m[rows] = np.nan
            for i in np.asarray(rows).tolist():
                t.lane_ids[i] = ""
        self.tally.collided[rows] = False
        self.tally.dropped[rows] = False

    def _assign_task(self, row: int, task: EgoTask) -> None:
        """Put `task` in `row`; the next step tests again whether any task has a speed profile."""
        self.tasks[row] = task
        self._speed_profiles = None

    def restart(self, row: int, task: EgoTask) -> None:
        """Start a new episode for `task` in the finished row `row` (a new ego id, same session)."""
        if self.active[row]:
            raise ConfigError(f"row {row} (ego {self.ids[row]!r}) is still driving; only a finished row restarts")
        if task.ego_id in self.session.ego_ids or task.ego_id == self.ids[row]:
            raise ConfigError(f"ego id {task.ego_id!r} is in use; give the new episode a fresh id")
        self._assign_task(row, task)
        self.ids[row] = task.ego_id
        self.batch.respawn([row], [task.path], np.zeros((1, 4)), [0.0])
        self.lengths_m = self.batch.tracker.lengths_m
        self.end_xy_m[row] = task.path.end_xy_m
        self.tracks = self.tracks[:row] + (_track_info(task),) + self.tracks[row + 1:]
        self.tally.clear(row)
        self.tally.start_step[row] = self.step_index
        self.active[row] = True
        self._place(np.array([row]))

    # -- one step ----------------------------------------------------------------------------
    @property
    def elapsed_s(self) -> np.ndarray:
        """Time since each row's episode began `(B,)`."""
        return (self.step_index - self.tally.start_step) * self.batch.dt_s

    def sense(self) -> np.ndarray:
        """Project the active egos, judge them and end the finished ones; returns the rows that
        ended at this step. The deviations of the rows still driving feed `observation()`."""
        rows = self.active.nonzero()[0]
        if len(rows) == 0:
            self._sensed = (rows, np.zeros((0, 2)), None, np.zeros(0, dtype=bool))
            return rows
        t, b = self.tally, self.batch
        every = len(rows) == b.n_egos   # every row: no row selections (the same values)
        centre = b.reference_xy_m(None if every else rows)
        proj = b.project(None if every else rows, centre)
        dev = proj.deviation_m
        r = self.rules   # tally sums and outcome_codes' rules, as one kernel over the rows
        codes, elapsed = _step_kernels().judge_rows(
            rows, centre, proj.s_m, dev, self.end_xy_m, self.lengths_m, t.collided, t.dropped, t.start_step,
            self.step_index, b.dt_s, t.deviation_sum_m, t.deviation_max_m, t.steps_done, float(r.goal_radius_m),
            float(r.max_deviation_m), float(r.budget_speed_m_s), float(r.budget_margin_s))
        ending = codes != 0
        capped = self.max_steps is not None and self.step_index >= self.max_steps
        if capped:
            codes[~ending] = OUTCOME_BY_CODE.index(Outcome.TIMEOUT)
            ending[:] = True  # (K,)
        if every:
            self._deviation_m = dev.copy()
        else:
            self._deviation_m = np.full(b.n_egos, np.nan)
            self._deviation_m[rows] = dev
        self._sensed = (rows, centre, proj, ending)
        for k in np.flatnonzero(ending).tolist():
            i = rows[k]
            judged = OUTCOME_BY_CODE[codes[k]]
            t.outcome[i] = judged
            t.reason[i] = (f"step cap max_steps={self.max_steps} reached at t={elapsed[k]:.1f} s"
                           if capped and judged is Outcome.TIMEOUT
                           and elapsed[k] <= self.rules.time_budget_s(self.lengths_m[i])
                           else outcome_reason(judged, dev[k], float(elapsed[k]),
                                               self.lengths_m[i], self.rules))
            t.end_step[i] = self.step_index
        return rows[ending]

    @property
    def any_driving(self) -> bool:
        """Whether an ego sensed at this step goes on driving (needs steering)."""
        return bool(np.any(~self._sensed[3]))

    def observation(self, masks: bool = False) -> Observation:
        """What the agents see now: every row, `active` set for the egos still driving."""
        rows = self._sensed[0][~self._sensed[3]]
        active = np.zeros(self.batch.n_egos, dtype=bool)
        active[rows] = True
        obs = self.batch.observation(float(self.step_index * self.batch.dt_s), self._deviation_m.copy(),
                                     self.tracks, z_m=self.tally.z_m.copy(), active=active, snapshot=True)
        if masks:
            rendered = self.masks_of(rows)
            full = np.zeros((self.batch.n_egos,) + rendered.shape[1:], dtype=np.uint8)
            full[rows] = rendered
            obs = replace(obs, masks=full)
        return obs

    @property
    def sensed(self) -> tuple[np.ndarray, np.ndarray]:
        """The rows sensed at this step `(K,)` and which of them ended `(K,)` bool (`sense()`)."""
        rows, _, _, ending = self._sensed
        return rows, ending

    @property
    def deviation_m(self) -> np.ndarray:
        """Deviation of the rows sensed at this step `(B,)` (NaN for the others); do not modify."""
        return self._deviation_m

    def masks_of(self, rows: np.ndarray) -> np.ndarray:
        """Ego-view masks `(K, H, W)` uint8 of `rows` now (with SUMO's traffic if the fleet draws it)."""
        if self.renderer is None:
            raise ConfigError("masks were asked for but the fleet has no renderer")
        t_r = self.clock()
        rendered = self.batch.render(self.renderer, rows, self.session.traffic_boxes() if self.draw_traffic else None)
        self.timings.render_s += self.clock() - t_r
        return rendered

    def record(self, steering: np.ndarray | None) -> None:
        """Append this step's rows (those sensed) to the records; steering `(B,)` or None."""
        if self.recorder is None:
            return
        rows, centre, proj, ending = self._sensed
        t, b = self.tally, self.batch
        steer_rows = np.full(len(rows), np.nan)
        if steering is not None:
            steer_rows[~ending] = np.asarray(steering)[rows[~ending]]
        self.recorder.append(self.step_index, rows, time_s=self.step_index * b.dt_s, x_m=centre[:, 0],
                             y_m=centre[:, 1], z_m=t.z_m[rows], yaw_rad=b.states[rows, YAW],
                             steering=steer_rows, speed_m_s=b.states[rows, 3],
                             lane_id=[t.lane_ids[i] for i in rows], lane_offset_m=t.lane_offset_m[rows],
                             deviation_m=proj.deviation_m, progress_m=proj.s_m)

    def finish_ended(self) -> None:
        """Remove the egos that ended at this step from SUMO."""
        rows, _, _, ending = self._sensed
        for i in rows[ending]:
            self.active[i] = False
            self.session.remove_ego(self.ids[i])

    def advance(self, steering: np.ndarray) -> None:
        """Move the egos still driving with steering `(B,)`: dynamics, moveToXY, SUMO step, read back."""
        cont = self.active.nonzero()[0]
        if len(cont) == 0:
            return
        b = self.batch
        if self._speed_profiles is None:   # whether any row's task has a speed profile (tasks changed)
            self._speed_profiles = any(t.speed_limits_m_s is not None for t in self.tasks)
        speeds = None
        if (self._speed_profiles and any(self.tasks[i].speed_limits_m_s is not None for i in cont)) \
                or not b.dynamics.is_kinematic:
            speeds = np.array([self.tasks[i].speed_at(b.progress_m[i]) for i in cont])
        every = len(cont) == b.n_egos
        if every:   # every row drives: no row selection (the same values)
            b.advance(np.asarray(steering, dtype=float).reshape(-1), None, speeds)
            cont_ids = self.ids
        else:
            b.advance(np.asarray(steering)[cont], cont, speeds)
            cont_ids = [self.ids[i] for i in cont]
        t_o = self.clock()
        moved = self.session.move_egos(cont_ids, b.states[:, :2] if every else b.states[cont, :2],
                                       b.states[:, YAW] if every else b.states[cont, YAW])
        t_s = self.clock()
        self.timings.override_s += t_s - t_o
        self.session.step()
        self.timings.sumo_step_s += self.clock() - t_s
        present = self._read_back(cont, ids=cont_ids)
        self.tally.dropped[cont] = ~present | ~moved
        self.timings.n_ego_steps += len(cont)
        self.timings.n_steps += 1
        self.step_index += 1

    def _read_back(self, rows: np.ndarray, at_start: bool = False, ids: list[str] | None = None) -> np.ndarray:
        """SUMO's read-back of `rows` (ids: theirs, if the caller has them) into the tally; returns present."""
        t = self.tally
        rb = self.session.read_egos([self.ids[i] for i in rows] if ids is None else ids)
        t.z_m[rows] = np.where(rb.present, rb.xyz_m[:, 2], np.nan) if at_start else rb.xyz_m[:, 2]
        t.lane_offset_m[rows] = rb.lane_offset_m
        if ids is self.ids:   # every row, in order
            t.lane_ids[:] = rb.lane_ids
        else:
            for k, i in enumerate(np.asarray(rows).tolist()):
                t.lane_ids[i] = rb.lane_ids[k]
        t.collided[rows] = rb.collided
        return rb.present

    # -- results -----------------------------------------------------------------------------
    def results(self) -> list[EpisodeResult]:
        t, dt = self.tally, self.batch.dt_s
        return [EpisodeResult(
            ego_id=self.ids[i], track_id=self.tasks[i].track_id, variant_index=self.tasks[i].variant_index,
            outcome=t.outcome[i].value, reason=t.reason[i],
            duration_s=float((t.end_step[i] - t.start_step[i]) * dt), n_steps=int(t.steps_done[i]),
            progress_m=float(self.batch.progress_m[i]), length_m=float(self.lengths_m[i]),
            mean_deviation_m=float(t.deviation_sum_m[i] / max(t.steps_done[i], 1)),
            max_deviation_m=float(t.deviation_max_m[i]), speed_m_s=self.tasks[i].speed_m_s)
            for i in range(self.batch.n_egos)]


def _track_info(task: EgoTask) -> TrackInfo:
    return TrackInfo(task.path, task.track_id, task.variant_index, task.route_command, task.lane_ids,
                     task.junction_commands)
