"""Episodes: drive an agent over tasks in a SUMO session until every ego has ended.

The outcome rules and task / result types live in `pml_sumo.driving.outcomes` (re-exported
here); the step-wise driving is `pml_sumo.driving.stepper.EgoFleet`, which `run_egos` closes
into a loop with an agent. An ego that ends is removed from SUMO; the others go on.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Callable, Sequence

import pandas as pd

from pml_sumo.driving.dynamics import BicycleConfig
from pml_sumo.driving.interface import Agent, agent_inputs, check_steering, restricted
from pml_sumo.driving.motion import DynamicsConfig
from pml_sumo.driving.outcomes import DEFAULT_SPEED_M_S, EgoTask, EpisodeResult, Outcome, OutcomeRules, judge_outcomes
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.driving.speed_profile import SpeedProfileConfig, speed_limits_m_s
from pml_sumo.driving.stepper import EgoFleet, LoopTimings, MaskRenderer
from pml_sumo.errors import ConfigError
from pml_sumo.sim.session import SessionConfig, SumoSession
from pml_sumo.towns.town import Town
from pml_sumo.towns.tracks import TrackVariant
from pml_sumo.views.ego_view import agent_view_in

__all__ = ["DEFAULT_SPEED_M_S", "EgoTask", "EpisodeResult", "LoopTimings", "MaskRenderer", "Outcome",
           "OutcomeRules", "RunResult", "judge_outcomes", "run_egos", "run_episodes", "tasks_from_variants",
           "with_speed_profile"]


@dataclass
class RunResult:
    results: list[EpisodeResult]
    records: pd.DataFrame | None
    timings: LoopTimings = field(default_factory=LoopTimings)

    def summary(self) -> pd.DataFrame:
        rows = [dict(r.__dict__, success=r.success) for r in self.results]
        return pd.DataFrame(rows)


def run_egos(net_path: str | Path, tasks: Sequence[EgoTask], agent: Agent, *,
             bicycle: BicycleConfig | None = None, session_config: SessionConfig | None = None,
             rules: OutcomeRules | None = None, renderer: MaskRenderer | None = None,
             record: bool = True, max_steps: int | None = None,
             session: SumoSession | None = None,
             clock: Callable[[], float] = time.perf_counter,
             dynamics: DynamicsConfig | None = None, draw_traffic: bool = False) -> RunResult:
    """Run one episode per task, all egos at once in one SUMO session, until every one has ended.

    session: an already open session to use (its config wins); otherwise one is opened for
    `net_path` with `session_config` and closed at the end. renderer: rear-axle states `(K, 4)`
    -> masks `(K, H, W)` uint8 (e.g. `EgoView.render`), needed by agents with `needs_masks`.
    max_steps: a hard cap (the egos still running are then judged `timeout`). clock: for
    `timings` (e.g. `time.process_time` to count only this process's CPU time). dynamics: the
    model moving the egos (`pml_sumo.driving.motion`; default the kinematic bicycle).
    draw_traffic: draw SUMO's other vehicles into the masks (the renderer must take them, e.g.
    `EgoView(town, vehicles=True).render`).
    """
    if not tasks:
        raise ConfigError("run_egos needs at least one task")
    if "mask" in agent_inputs(agent) and renderer is None:
        raise ConfigError(f"agent {type(agent).__name__} needs masks: pass a renderer")
    own_session = session is None
    if own_session:
        session = SumoSession(net_path, session_config or SessionConfig())
        session.start()
    assert session is not None
    try:
        return _drive(session, list(tasks), agent, bicycle, rules, renderer, record, max_steps, clock,
                      dynamics, draw_traffic)
    finally:
        if own_session:
            session.close()


def _drive(session: SumoSession, tasks: list[EgoTask], agent: Agent, bicycle: BicycleConfig | None,
           rules: OutcomeRules | None, renderer: MaskRenderer | None, record: bool,
           max_steps: int | None, clock: Callable[[], float],
           dynamics: DynamicsConfig | None, draw_traffic: bool = False) -> RunResult:
    t_start = clock()
    fleet = EgoFleet(session, tasks, bicycle=bicycle, rules=rules, renderer=renderer, record=record,
                     max_steps=max_steps, clock=clock, dynamics=dynamics, draw_traffic=draw_traffic)
    agent.reset(len(tasks))
    name = type(agent).__name__
    inputs = agent_inputs(agent)
    while True:
        fleet.sense()
        steering = None
        if fleet.any_driving:
            obs = restricted(fleet.observation(masks="mask" in inputs), inputs)   # only what it declares
            t_a = clock()
            raw = agent.act(obs)
            fleet.timings.agent_s += clock() - t_a
            steering = check_steering(raw, len(tasks), name)
        fleet.record(steering)
        fleet.finish_ended()
        if not fleet.active.any():
            break
        fleet.advance(steering)
    fleet.timings.total_s = clock() - t_start
    return RunResult(results=fleet.results(),
                     records=fleet.recorder.to_frame() if fleet.recorder is not None else None,
                     timings=fleet.timings)


def tasks_from_variants(variants: Sequence[TrackVariant], speed_m_s: float = DEFAULT_SPEED_M_S,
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
            start_yaw_rad=float(v.start_xy_yaw[2]),
            junction_commands=tuple((float(c.s_m), c.command) for c in v.junction_commands)))
    return tasks


def with_speed_profile(task: EgoTask, profile: SpeedProfileConfig) -> EgoTask:
    """The task with the profile's speed limits along its path (constant: unchanged)."""
    if profile.kind == "constant":
        return task
    return replace(task, speed_limits_m_s=speed_limits_m_s(task.path, task.speed_m_s, profile))


def check_run_arguments(town: object, variants: object, agent: object) -> None:
    """`run_episodes`' town, variants and agent are of the kinds it drives (ConfigError naming the value)."""
    if not isinstance(town, Town):
        raise ConfigError(f"town must be a Town, got {town!r}: pass pml_sumo.towns.town.load_town({town!r})")
    if isinstance(variants, TrackVariant) or not isinstance(variants, Sequence) or not variants \
            or not all(isinstance(v, TrackVariant) for v in variants):
        raise ConfigError(f"variants must be a non-empty list of TrackVariant (e.g. [town.variant('A', 0)]), "
                          f"got {variants!r:.120}")
    if not callable(getattr(agent, "act", None)):
        raise ConfigError(f"agent must be an Agent with act(obs) (e.g. pml_sumo.agents.base.make_agent('mp')), "
                          f"got {agent!r:.80}")


def run_episodes(town: Town, variants: Sequence[TrackVariant], agent: Agent, *, speed_kmh: float = 30.0,
                 concurrent: bool = False, bicycle: BicycleConfig | None = None,
                 session_config: SessionConfig | None = None, rules: OutcomeRules | None = None,
                 renderer: MaskRenderer | None = None, record: bool = True,
                 dynamics: DynamicsConfig | None = None,
                 speed_profile: SpeedProfileConfig | None = None,
                 start_errors: Sequence[tuple[float, float]] | None = None) -> RunResult:
    """Drive `agent` over track variants of `town` (a `Town`); one result per variant.

    concurrent: all variants in one SUMO session at once (they then share the road and may
    collide); otherwise one session per variant, one after another (results in order).
    dynamics, speed_profile: see `pml_sumo.driving.motion` and `.speed_profile`. start_errors:
    `(lateral_offset_m, heading_error_rad)` per variant (`pml_sumo.driving.starts`); None: ideal.
    renderer None: an agent that reads masks gets its own camera (`ego_view`) rendered in `town`.
    """
    check_run_arguments(town, variants, agent)
    if isinstance(speed_kmh, bool) or not isinstance(speed_kmh, (int, float)) \
            or not (math.isfinite(speed_kmh) and 0.0 < speed_kmh <= 250.0):
        raise ConfigError(f"speed_kmh must be in (0, 250], got {speed_kmh!r}")
    tasks = tasks_from_variants(variants, speed_kmh / 3.6)
    if start_errors is not None:
        if len(start_errors) != len(tasks):
            raise ConfigError(f"start_errors needs one pair per variant ({len(tasks)}), got {len(start_errors)}")
        tasks = [replace(t, start_lateral_offset_m=o, start_heading_error_rad=h)
                 for t, (o, h) in zip(tasks, start_errors)]
    if speed_profile is not None:
        tasks = [with_speed_profile(t, speed_profile) for t in tasks]
    if renderer is None and "mask" in agent_inputs(agent):   # the agent's own camera in this town
        renderer = agent_view_in(agent, town).render
    kwargs = dict(bicycle=bicycle, session_config=session_config, rules=rules,
                  renderer=renderer, record=record, dynamics=dynamics)
    if concurrent:
        return run_egos(town.net_path, tasks, agent, **kwargs)
    runs = [run_egos(town.net_path, [t], agent, **kwargs) for t in tasks]
    timings = LoopTimings()
    for r in runs:
        timings.add(r.timings)
    records = None
    if record:
        records = pd.concat([r.records for r in runs], ignore_index=True)
    return RunResult(results=[x for r in runs for x in r.results], records=records,
                     timings=timings)
