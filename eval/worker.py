"""What a worker process does: drive one batch of episodes in one SUMO session.

A batch shares a town, an agent, a suite (outcome rules), an actuation delay and (with traffic)
a session seed; its egos differ in track, lane, start offset, speed, seed and noise. Egos of one
session never see each other: collisions between two egos are not reported (`EvalSession`), mask
and steering noise are drawn per ego, so each episode's result is independent of its batch mates.
Scenarios with background traffic run alone (the traffic would couple them).

Towns and agents are built once per process and reused across batches.
"""
from __future__ import annotations

import gzip
import io
import math
import os
import socket
import time
from dataclasses import dataclass, field, replace
from typing import Any, Callable

import cv2
import torch
from pml_sumo.eval.agents import build_agent, camera_moved_renderer, import_agent_modules
from pml_sumo.eval.metrics import trace_metrics
from pml_sumo.eval.scenario import CORL_GOAL_RADIUS_M, Scenario

from pml_sumo.driving.dynamics import BicycleConfig
from pml_sumo.driving.episode import OutcomeRules, run_egos, tasks_from_variants, with_speed_profile
from pml_sumo.driving.motion import DynamicsConfig
from pml_sumo.driving.speed_profile import SpeedProfileConfig
from pml_sumo.errors import ConfigError, TrackFileError
from pml_sumo.scenario.perturb import PerturbedAgent
from pml_sumo.scenario.town_cache import get_town, lane_width_of, use_tracks_files
from pml_sumo.scenario.traffic import traffic_flows
from pml_sumo.sim.session import SessionConfig, SumoSession
from pml_sumo.towns.town import Town
from pml_sumo.towns.tracks import trim_start
from pml_sumo.utils.allocator import keep_freed_memory

TRACE_FLOAT_FORMAT = "%.7g"


@dataclass(frozen=True)
class Batch:
    """Episodes for one SUMO session; `attempts[i]` is the attempt number of `scenarios[i]`."""

    batch_id: str
    scenarios: tuple[Scenario, ...]
    attempts: tuple[int, ...]
    agent_modules: tuple[str, ...] = ()
    tracks_files: tuple[tuple[str, str], ...] = ()   # the matrix's (town, tracks file) pairs

    def __post_init__(self) -> None:
        if not self.scenarios or len(self.scenarios) != len(self.attempts):
            raise ConfigError(f"batch {self.batch_id}: needs scenarios with one attempt number each")
        if len(session_keys := {session_key(s) for s in self.scenarios}) != 1:
            raise ConfigError(f"batch {self.batch_id}: scenarios need one session, got {session_keys}")


@dataclass
class EpisodeOutput:
    """A finished episode: its results row (without the trace path) and its gzipped trace CSV."""

    row: dict[str, Any]
    trace_csv_gz: bytes = field(repr=False)
    profile: dict[str, float] | None = None   # where the batch's time went (on its first episode only)


@dataclass
class Completion:
    """A finished batch: `outputs` (one per scenario) or `error` (text), and who ran it."""

    batch: Batch
    outputs: list[EpisodeOutput] | None = None
    error: str | None = None
    worker: str = ""
    worker_died: bool = False
    timed_out: bool = False


def session_key(sc: Scenario) -> tuple[Any, ...]:
    """Scenarios with equal keys may share a SUMO session."""
    p = sc.perturbation
    traffic_seed = sc.seed if p.traffic_veh_h > 0 else 0
    return (sc.town_key, sc.agent, sc.agent_options, sc.suite, sc.step_length_s, p.delay_s,
            p.traffic_veh_h, traffic_seed, sc.dynamics, p.camera_height_delta_m, p.camera_pitch_delta_deg)


def rules_for(suite: str) -> Any:
    return OutcomeRules(goal_radius_m=CORL_GOAL_RADIUS_M) if suite == "corl2017" else OutcomeRules()


def worker_name() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def make_task(town: Town, sc: Scenario, ego_id: str) -> Any:
    """The `EgoTask` of a scenario: its variant, start offset along the track, start errors,
    speed and speed profile."""

    variant = town.variant(sc.track, sc.lane)
    if sc.start_offset_m > 0.0:
        try:
            variant = trim_start(town.net, variant, sc.start_offset_m)
        except TrackFileError as exc:
            raise ConfigError(f"start_offset_m={sc.start_offset_m} in {town.name}: {exc}") from None
    (task,) = tasks_from_variants([variant], sc.perturbation.speed_kmh / 3.6)
    lateral_m, heading_rad = sc.start_errors()
    task = replace(task, ego_id=ego_id, start_lateral_offset_m=lateral_m, start_heading_error_rad=heading_rad)
    return with_speed_profile(task, SpeedProfileConfig(sc.speed_profile))


def scenario_columns(sc: Scenario, track_kind: str, lane_width_m: float) -> dict[str, Any]:
    p = sc.perturbation
    start = sc.start_errors()
    return {
        "episode_id": sc.episode_id, "suite": sc.suite, "town": sc.town, "track": sc.track,
        "track_kind": track_kind, "lane": sc.lane, "agent": sc.agent, "seed": sc.seed,
        "perturbation": p.name, "speed_kmh": p.speed_kmh, "steer_noise_std": p.steer_noise_std,
        "delay_s": p.delay_s, "mask_flip_prob": p.mask_flip_prob,
        "mask_blur_sigma_px": p.mask_blur_sigma_px, "mask_drop_rows_prob": p.mask_drop_rows_prob,
        "traffic_veh_h": p.traffic_veh_h, "lane_width_m": lane_width_m,
        "start_offset_m": sc.start_offset_m, "step_length_s": sc.step_length_s,
        "dynamics": sc.dynamics, "speed_profile": sc.speed_profile, "start": sc.start,
        "start_lateral_offset_m": start[0], "start_heading_error_deg": math.degrees(start[1]),
        "mask_blobs": p.mask_blobs, "camera_height_delta_m": p.camera_height_delta_m,
        "camera_pitch_delta_deg": p.camera_pitch_delta_deg, "family": p.family, "severity": p.severity,
    }


def error_row(sc: Scenario, attempt: int, reason: str, worker: str = "") -> dict[str, Any]:
    """The results row of a failed attempt."""
    try:
        kind = get_town(sc.town).track(sc.track).kind
    except Exception:  # the town itself may be what failed
        kind = ""
    width = sc.perturbation.lane_width_m
    row = scenario_columns(sc, kind, float("nan") if width is None else width)
    nan = float("nan")
    row.update(outcome="error", reason=reason, success=False, mean_deviation_m=nan,
               max_deviation_m=nan, lane_departure_s=nan, steering_change_mean=nan,
               steering_change_max=nan, steps=0, duration_s=nan, progress_m=nan, length_m=nan,
               time_budget_s=nan, wall_s=nan, session_egos=0, attempt=attempt, worker=worker,
               trace="", finished_at="")
    return row


def run_batch(batch: Batch, worker: str | None = None,
              on_started: Callable[[], None] | None = None) -> list[EpisodeOutput]:
    """Drive every episode of `batch` in one SUMO session; one output per scenario, in order.
    worker: the name the rows give their worker (default `worker_name()`).
    on_started: called once the setup (town, agent, SUMO) is done, as the episodes begin."""
    _prepare_worker_process()
    import_agent_modules(batch.agent_modules)
    use_tracks_files(dict(batch.tracks_files))
    t0 = time.perf_counter()
    first = batch.scenarios[0]
    pert = first.perturbation
    town = get_town(first.town, pert.lane_width_m)
    agent, renderer = build_agent(first.agent, town, dict(first.agent_options))
    draw_traffic = renderer is not None and pert.traffic_veh_h > 0   # traffic shows in the masks
    if renderer is not None and (pert.moves_camera or draw_traffic):
        renderer = camera_moved_renderer(agent, town, pert.camera_height_delta_m, pert.camera_pitch_delta_deg,
                                         vehicles=draw_traffic)
    ids = [f"ego{k}" for k in range(len(batch.scenarios))]
    tasks = [make_task(town, sc, ego) for sc, ego in zip(batch.scenarios, ids)]
    wrapped = PerturbedAgent(agent, [s.perturbation for s in batch.scenarios],
                             [s.seed for s in batch.scenarios],
                             [s.noise_key for s in batch.scenarios])
    rules = rules_for(first.suite)
    flows = ()
    if pert.traffic_veh_h > 0:
        if len(batch.scenarios) != 1:
            raise ConfigError(f"batch {batch.batch_id}: scenarios with traffic run one per session")
        flows = traffic_flows(town.variant(first.track, first.lane), pert.traffic_veh_h)
    config = SessionConfig(step_length_s=first.step_length_s,
                           seed=first.seed if flows else 0, flows=flows, ego_collisions=False)
    session = SumoSession(town.net_path, config)
    session.start()
    agent_before = dict(getattr(agent, "timings", None) or {})
    t_setup = time.perf_counter() - t0
    try:
        if on_started is not None:
            on_started()
        run = run_egos(town.net_path, tasks, agent if wrapped.is_identity else wrapped,
                       bicycle=BicycleConfig(delay_s=pert.delay_s), rules=rules,
                       renderer=renderer, record=True, session=session,
                       dynamics=DynamicsConfig(first.dynamics), draw_traffic=draw_traffic)
    finally:
        session.close()
    wall_s = time.perf_counter() - t0
    total_steps = max(sum(r.n_steps for r in run.results), 1)
    records = run.records
    by_ego = {e: g for e, g in records.groupby("ego_id", sort=False)}
    width_body_m = config.body.width_m
    me = worker or worker_name()
    outputs = []
    for k, (sc, res) in enumerate(zip(batch.scenarios, run.results)):
        variant = town.variant(sc.track, sc.lane)
        trace = by_ego[ids[k]].drop(columns=["ego_id"]).reset_index(drop=True)
        width = lane_width_of(town, variant)
        row = scenario_columns(sc, town.track(sc.track).kind, width)
        row.update(outcome=res.outcome, reason=res.reason, success=res.success,
                   mean_deviation_m=res.mean_deviation_m, max_deviation_m=res.max_deviation_m,
                   **trace_metrics(trace, width, width_body_m, first.step_length_s),
                   steps=res.n_steps, duration_s=res.duration_s, progress_m=res.progress_m,
                   length_m=res.length_m,
                   time_budget_s=float(rules.time_budget_s(res.length_m)),
                   wall_s=wall_s * res.n_steps / total_steps, session_egos=len(batch.scenarios),
                   attempt=batch.attempts[k], worker=me, trace="", finished_at="")
        outputs.append(EpisodeOutput(row, _gz_csv(trace)))
    outputs[0].profile = batch_profile(run.timings, t_setup, wall_s, agent_before,
                                       dict(getattr(agent, "timings", None) or {}))
    return outputs


def batch_profile(timings: Any, setup_s: float, wall_s: float, agent_before: dict[str, float],
                  agent_after: dict[str, float]) -> dict[str, float]:
    """Seconds of one batch by part: setup (town, agent, SUMO start), SUMO steps, rendering, the agent
    (and the parts it reports in its `timings`), the bridge, and the rest (traces, metrics)."""
    loop = timings.sumo_step_s + timings.render_s + timings.agent_s + timings.bridge_s
    out = {"setup_s": setup_s, "sumo_s": timings.sumo_step_s, "render_s": timings.render_s,
           "agent_s": timings.agent_s, "bridge_s": timings.bridge_s,
           "other_s": max(wall_s - setup_s - loop, 0.0), "ego_steps": float(timings.n_ego_steps)}
    out.update({f"agent.{k}": v - agent_before.get(k, 0.0) for k, v in agent_after.items()
                if isinstance(v, (int, float))})
    return out


def _gz_csv(frame: Any) -> bytes:
    buf = io.StringIO()
    frame.to_csv(buf, index=False, float_format=TRACE_FLOAT_FORMAT)
    return gzip.compress(buf.getvalue().encode("utf-8"), compresslevel=5)


_worker_prepared = False


def _prepare_worker_process() -> None:
    """One intra-op thread per worker process unless the user asked for more (OMP_NUM_THREADS);
    freed memory kept in the process (`keep_freed_memory`)."""
    global _worker_prepared
    if _worker_prepared:
        return
    _worker_prepared = True
    keep_freed_memory()
    n = int(os.environ.get("PML_SUMO_WORKER_THREADS", os.environ.get("OMP_NUM_THREADS", "1")))
    try:
        torch.set_num_threads(max(n, 1))
    except ImportError:
        pass
    cv2.setNumThreads(max(n, 1))

