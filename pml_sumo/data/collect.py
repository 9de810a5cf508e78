"""Task-agnostic zigzag exploration in a town: pairs (o_t, a, o_{t+H}) with a held steering value.

Each ego drives a random lane route. It alternates *exploration* (a steering value drawn uniformly
from [-1, 1] and held for exactly H control steps; the masks before and after form a pair) with
*recovery* (pure pursuit back towards the lane centre, with steering noise so recoveries zigzag),
and respawns elsewhere when its route ends or it strays more than `respawn_deviation_m`.
The ego is simulated with the same kinematic bicycle model and renderer the agents use; no
background traffic takes part, so SUMO is not needed in this loop and a recorded pair re-simulates
exactly. Shard k draws everything from `seed` and k alone, so a resumed run yields the same data.
"""
from __future__ import annotations

import math
import os
import sys
import time
from contextlib import ExitStack
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Protocol, runtime_checkable

import numpy as np
import pandas as pd
from tqdm import tqdm

from pml_sumo.data.shards import (
    check_workers,
    read_meta,
    shard_stem,
    shards_to_collect,
    write_meta,
    write_shard,
)
from pml_sumo.driving.dynamics import BicycleConfig, make_state
from pml_sumo.driving.interface import Agent, TrackInfo
from pml_sumo.driving.reference import ProgressTracker, ReferencePath
from pml_sumo.driving.stepper import EgoBatch
from pml_sumo.errors import ConfigError, ResumeError
from pml_sumo.towns.lane_graph import LaneGraph, LaneRoute
from pml_sumo.towns.pieces import section_label
from pml_sumo.towns.town import load_town
from pml_sumo.utils.provenance import code_revision
from pml_sumo.utils.run_lock import RunLock
from pml_sumo.utils.worker_processes import check_importable, run_tasks
from pml_sumo.views.ego_view import EgoView

if TYPE_CHECKING:
    from pml_sumo.views.ego_view import EgoView

# Projection window (m) of the collector's tracker (that of the `mp` expert's default); it is shared with an expert
# that can take it (`SharesTracker`), so both project with the same window.
EXPERT_WINDOW_M = 6.0
ExpertFactory = Callable[[], Agent]


@runtime_checkable
class SharesTracker(Protocol):
    """A policy that can use the collector's progress tracker instead of building its own."""

    def share_tracker(self, tracker: ProgressTracker) -> None: ...


def _share(expert: Agent, tracker: ProgressTracker) -> None:
    if isinstance(expert, SharesTracker):
        expert.share_tracker(tracker)


@dataclass(frozen=True)
class CollectConfig:
    """How exploration data is collected; `preset` names the size it was derived from."""

    town: str = "highway"
    pairs: int = 24_000
    horizon_steps: int = 4
    control_period_s: float = 0.1
    speed_kmh: float = 30.0
    image_size_px: int = 64
    egos: int = 128
    shard_size: int = 2_000
    seed: int = 0
    recovery_steps: tuple[int, int] = (2, 8)
    recovery_noise: float = 0.15
    explore_max_deviation_m: float = 1.2
    respawn_deviation_m: float = 3.0
    route_length_m: float = 600.0
    preset: str = "cpu"
    steering_sampler: str = "stratified"   # or "uniform" (i.i.d. draws; the shipped model's data)
    markings: bool = False                  # lane markings in the masks (road 160, markings 255)
    road_share: float = 0.0                 # share of spawns on a uniformly drawn road (else by length)

    def __post_init__(self) -> None:
        if self.pairs < 1:
            raise ConfigError(f"pairs={self.pairs} must be at least 1")
        if not 1 <= self.horizon_steps <= 50:
            raise ConfigError(f"horizon_steps={self.horizon_steps} must be in 1..50")
        if not 0.01 <= self.control_period_s <= 1.0:
            raise ConfigError(f"control_period_s={self.control_period_s} must be in 0.01..1 s")
        if not 5.0 <= self.speed_kmh <= 130.0:
            raise ConfigError(f"speed_kmh={self.speed_kmh} must be in 5..130 km/h")
        if self.egos < 1 or self.shard_size < 1:
            raise ConfigError(f"egos ({self.egos}) and shard_size ({self.shard_size}) must be positive")
        if self.steering_sampler not in ("stratified", "uniform"):
            raise ConfigError(f"steering_sampler={self.steering_sampler!r} is not one of ['stratified', 'uniform']")
        if not 0.0 <= self.road_share <= 1.0:
            raise ConfigError(f"road_share={self.road_share} must lie in [0, 1]")
        lo, hi = self.recovery_steps
        if not 0 <= lo <= hi:
            raise ConfigError(f"recovery_steps={self.recovery_steps} must be (min, max) with 0 <= min <= max")

    @property
    def n_shards(self) -> int:
        return int(math.ceil(self.pairs / self.shard_size))

    def shard_pairs(self, index: int) -> int:
        return min(self.shard_size, self.pairs - index * self.shard_size)


COLLECT_PRESETS: dict[str, dict[str, Any]] = {
    "cpu": dict(pairs=24_000, image_size_px=64),
    "paper": dict(pairs=36_000, image_size_px=160),   # flipped to 72,000 pairs when training
    "tiny": dict(pairs=400, image_size_px=64, shard_size=200, egos=32),
}


class StratifiedSteering:
    """Steering values covering [-1, 1] evenly: each block of 20 draws holds one uniform draw from
    every 0.1-wide bin, in random order, so every bin's share stays within 1/20 +- 1 draw per shard."""

    BINS = 20

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self.pending: list[float] = []

    def take(self, n: int) -> np.ndarray:
        while len(self.pending) < n:
            lo = -1.0 + 2.0 * self.rng.permutation(self.BINS) / self.BINS
            self.pending.extend((lo + self.rng.uniform(0.0, 2.0 / self.BINS, self.BINS)).tolist())
        out, self.pending = self.pending[:n], self.pending[n:]
        return np.asarray(out)


@dataclass
class _Exploration:
    """Per-ego exploration bookkeeping of one shard (the driving state is an `EgoBatch`)."""

    routes: list[LaneRoute]
    phase_left: np.ndarray                 # (B,) steps left in the current phase
    exploring: np.ndarray                  # (B,) bool
    held: np.ndarray                       # (B,) steering held while exploring
    start_obs: list[np.ndarray | None] = field(default_factory=list)
    start_meta: list[dict | None] = field(default_factory=list)


class ExplorationCollector:
    """Runs the exploration policy for one town and writes shards."""

    def __init__(self, config: CollectConfig, expert: ExpertFactory,
                 ego_view: EgoView | None = None) -> None:
        """expert: builds the recovery policy (e.g. `pml_sumo.agents.mp.PurePursuitAgent`)."""
        self.config = config
        self.expert_factory = expert
        self.town = load_town(config.town)
        self.graph = LaneGraph(self.town.net)
        if not self.graph.lanes:
            raise ConfigError(f"town {self.town.name!r} ({self.town.net_path}) has no lane a passenger car may use: "
                              "nothing to explore (give a network with car roads; see `pml-sumo show-town`)")
        self.bicycle = BicycleConfig()
        self.ego_view = ego_view or EgoView(self.town, image_size_px=config.image_size_px,
                                            markings=config.markings)
        self.speed_m_s = config.speed_kmh / 3.6

    # -- spawning -----------------------------------------------------------------------------
    def _spawn(self, rng: np.random.Generator) -> tuple[LaneRoute, ReferencePath, np.ndarray, float]:
        cfg = self.config
        for _ in range(50):
            route = self.graph.random_route(rng, cfg.route_length_m, road_share=cfg.road_share)
            path = ReferencePath.from_polyline(route.centreline_xyz)
            if path.length_m >= 60.0:
                break
        s0 = float(rng.uniform(0.0, max(path.length_m - 50.0, 1.0)))
        i = int(round(s0 / path.spacing_m))
        x, y = path.xyz_m[i, :2]
        yaw = path.heading_rad[i] + rng.normal(0.0, math.radians(3.0))
        off = rng.normal(0.0, 0.3)
        x, y = x - off * math.sin(yaw), y + off * math.cos(yaw)
        return route, path, make_state(x, y, yaw, self.speed_m_s)[0], s0

    def collect_shard(self, index: int) -> tuple[dict[str, np.ndarray], pd.DataFrame]:
        """Collect shard `index`: `(arrays, manifest)` with exactly `shard_pairs(index)` pairs."""
        cfg = self.config
        rng = np.random.default_rng([cfg.seed, index])
        n_target = cfg.shard_pairs(index)
        B = min(cfg.egos, n_target)
        spawned = [self._spawn(rng) for _ in range(B)]
        dt, H = cfg.control_period_s, cfg.horizon_steps
        batch = EgoBatch([s[1] for s in spawned], np.stack([s[2] for s in spawned]),
                         np.array([s[3] for s in spawned]), bicycle=self.bicycle, dt_s=dt,
                         window_m=EXPERT_WINDOW_M)
        egos = _Exploration(routes=[s[0] for s in spawned],
                     phase_left=rng.integers(cfg.recovery_steps[0], cfg.recovery_steps[1] + 1, size=B),
                     exploring=np.zeros(B, bool), held=np.zeros(B))
        egos.start_obs = [None] * B
        egos.start_meta = [None] * B
        expert = self.expert_factory()
        _share(expert, batch.tracker)
        infos = tuple(TrackInfo(p) for p in batch.paths)  # rebuilt only when an ego respawns
        steering_draws = StratifiedSteering(rng)
        obs_out, fut_out, steer_out, rows = [], [], [], []
        step_i = 0
        while len(steer_out) < n_target:
            proj = batch.project()
            # respawn egos at the end of their route or far off it (not mid-exploration)
            done = (~egos.exploring) & ((proj.s_m > np.array([p.length_m for p in batch.paths]) - 25.0)
                                        | (proj.deviation_m > cfg.respawn_deviation_m))
            if done.any():
                rows_done = np.flatnonzero(done)
                fresh = [self._spawn(rng) for _ in rows_done]
                for b, (route, _, _, _) in zip(rows_done, fresh):
                    egos.routes[b] = route
                    egos.phase_left[b] = cfg.recovery_steps[1]
                batch.respawn(rows_done, [f[1] for f in fresh], np.stack([f[2] for f in fresh]),
                              [f[3] for f in fresh])
                _share(expert, batch.tracker)
                infos = tuple(TrackInfo(p) for p in batch.paths)
                proj = batch.project()
            # egos whose recovery ended and that are close enough to the lane start exploring
            start = (~egos.exploring) & (egos.phase_left <= 0) & (proj.deviation_m < cfg.explore_max_deviation_m)
            if start.any():
                idx = np.flatnonzero(start)
                masks = batch.render(self.ego_view.render, idx)
                state = batch.states
                for j, b in enumerate(idx):
                    egos.start_obs[b] = masks[j]
                    lane_i, pos = egos.routes[b].lane_at(np.array([proj.s_m[b]]))
                    lane_id = egos.routes[b].lane_ids[int(lane_i[0])]
                    path = batch.paths[b]
                    heading_err = math.remainder(state[b, 2] - path.heading_rad[
                        min(int(proj.s_m[b] / path.spacing_m), len(path.s_m) - 1)], math.tau)
                    egos.start_meta[b] = dict(
                        town=self.town.name, lane=lane_id,
                        lane_width_m=float(self.town.net.getLane(lane_id).getWidth()),
                        curvature_1pm=path.curvature_1pm(float(proj.s_m[b])), lane_pos_m=float(pos[0]), x=state[b, 0],
                        y=state[b, 1], yaw=state[b, 2], speed=state[b, 3],
                        deviation_m=float(proj.deviation_m[b]), offset_m=float(proj.offset_m[b]),
                        heading_error_rad=heading_err, step=step_i,
                        section=section_label(lane_id, float(pos[0])))
                egos.exploring[idx] = True
                egos.held[idx] = (steering_draws.take(len(idx)) if cfg.steering_sampler == "stratified"
                                  else rng.uniform(-1.0, 1.0, size=len(idx)))
                egos.phase_left[idx] = H
            # steering: held value while exploring, noisy pure pursuit while recovering
            obs = batch.observation(step_i * dt, proj.deviation_m, infos)
            recover = np.clip(expert.act(obs) + rng.normal(0.0, cfg.recovery_noise, size=B), -1.0, 1.0)
            steering = np.where(egos.exploring, egos.held, recover)
            batch.advance(steering)
            egos.phase_left -= 1
            step_i += 1
            # egos that held their steering for H steps close a pair
            end = egos.exploring & (egos.phase_left <= 0)
            if end.any():
                idx = np.flatnonzero(end)
                masks = batch.render(self.ego_view.render, idx)
                for j, b in enumerate(idx):
                    if len(steer_out) < n_target:
                        obs_out.append(egos.start_obs[b])
                        fut_out.append(masks[j])
                        steer_out.append(egos.held[b])
                        rows.append({**egos.start_meta[b], "steering": float(egos.held[b])})
                    egos.start_obs[b] = None
                egos.exploring[idx] = False
                egos.phase_left[idx] = rng.integers(cfg.recovery_steps[0], cfg.recovery_steps[1] + 1, size=len(idx))
        manifest = pd.DataFrame(rows)
        manifest.insert(0, "row", np.arange(len(manifest)))
        manifest.insert(0, "shard", index)
        arrays = {"obs": np.stack(obs_out).astype(np.uint8), "future": np.stack(fut_out).astype(np.uint8),
                  "steering": np.asarray(steer_out, dtype=np.float32)}
        return arrays, manifest

    def meta(self) -> dict[str, Any]:
        cfg = self.config
        return {"kind": "exploration_pairs", "config": {k: list(v) if isinstance(v, tuple) else v
                                                         for k, v in asdict(cfg).items()},
                "image_size_px": cfg.image_size_px, "horizon_steps": cfg.horizon_steps,
                "control_period_s": cfg.control_period_s, "speed_kmh": cfg.speed_kmh,
                "camera": self.ego_view.describe(), "bicycle": asdict(self.bicycle),
                "code_revision": _code_revision()}


def _code_revision() -> str:
    return code_revision()


_WORKER_COLLECTOR: dict[str, Any] = {}


def _collect_worker(args: tuple[dict[str, Any], ExpertFactory, list[int], str]) -> list[int]:
    cfg_dict, expert, indices, out_dir = args
    cfg = CollectConfig(**{k: tuple(v) if isinstance(v, list) else v for k, v in cfg_dict.items()})
    if _WORKER_COLLECTOR.get("config") != cfg:  # build the town's raster once per worker process
        _WORKER_COLLECTOR.update(config=cfg, collector=ExplorationCollector(cfg, expert))
    collector = _WORKER_COLLECTOR["collector"]
    for i in indices:
        arrays, manifest = collector.collect_shard(i)
        write_shard(Path(out_dir), i, arrays, manifest)
    return indices


def collect(config: CollectConfig, out_dir: Path, expert: ExpertFactory, workers: int = 0,
            progress: bool = True) -> dict[str, Any]:
    """Collect (or resume) a dataset into `out_dir` using `workers` processes (0: every core).

    expert: a picklable factory of the recovery policy (an `Agent`), e.g. the `mp` agent's class.
    `out_dir` is locked while the run owns it; a dead worker's shard is re-run once (see
    `pml_sumo.utils.worker_processes.run_tasks`), a second failure names the shard.
    """
    return collect_many([(config, Path(out_dir))], expert, workers, progress, desc=f"collect {config.town}")


def collect_many(jobs: list[tuple[CollectConfig, Path]], expert: ExpertFactory, workers: int = 0,
                 progress: bool = True, desc: str = "collect") -> dict[str, Any]:
    """Collect (or resume) several datasets `(config, out_dir)` with one pool of `workers` processes
    (a corpus: one dataset per town, all towns' shards in the same pool). Each folder is locked."""
    check_workers(workers)   # before anything is written
    check_importable(expert, workers)
    with ExitStack() as locks:
        for _, out_dir in jobs:
            locks.enter_context(RunLock(out_dir))
        return _collect_locked(jobs, expert, workers, progress, desc)


def _prepare(config: CollectConfig, out_dir: Path, expert: ExpertFactory, progress: bool) -> list[int]:
    """Write (or check, on a resume) `out_dir`'s dataset.json; the shards still to collect."""
    collector = ExplorationCollector(config, expert)
    meta = collector.meta()
    if (out_dir / "dataset.json").exists():
        old = read_meta(out_dir)
        # datasets from before an option was added carry its behaviour then
        old_cfg = {"steering_sampler": "uniform", "markings": False, "road_share": 0.0, **old.get("config", {})}
        if old_cfg != meta["config"]:
            diff = {k: (old_cfg.get(k), v) for k, v in meta["config"].items() if old_cfg.get(k) != v}
            raise ResumeError(f"{out_dir} holds a dataset collected with other options {diff}; "
                              "resume with the same options or choose another --out")
    write_meta(out_dir, meta)
    return shards_to_collect(out_dir, meta, config.n_shards, progress)


def _collect_locked(jobs: list[tuple[CollectConfig, Path]], expert: ExpertFactory, workers: int,
                    progress: bool, desc: str) -> dict[str, Any]:
    t0 = time.time()     # preparing (every town's raster, dataset.json) counts too
    todo = [(config, Path(out_dir), i) for config, out_dir in jobs
            for i in _prepare(config, Path(out_dir), expert, progress)]
    workers = workers or (os.cpu_count() or 1)
    total = sum(config.pairs for config, _ in jobs)
    n_new = sum(config.shard_pairs(i) for config, _, i in todo)
    bar = tqdm(total=total, initial=total - n_new, unit="pair", desc=desc, disable=not progress)
    if workers <= 1 or len(todo) <= 1:
        collector: ExplorationCollector | None = None
        for config, out_dir, i in todo:
            if collector is None or collector.config != config:   # one town's raster at a time
                collector = ExplorationCollector(config, expert)
            arrays, manifest = collector.collect_shard(i)
            write_shard(out_dir, i, arrays, manifest)
            bar.update(config.shard_pairs(i))
    else:
        tasks = [({k: list(v) if isinstance(v, tuple) else v for k, v in asdict(config).items()}, expert, [i],
                  str(out_dir)) for config, out_dir, i in todo]
        pairs = {id(task): config.shard_pairs(i) for task, (config, _, i) in zip(tasks, todo)}
        run_tasks(_collect_worker, tasks, workers,
                  describe=lambda task: f"{shard_stem(task[2][0])} of {task[3]}",
                  on_done=lambda task, indices: bar.update(pairs[id(task)]),
                  on_retry=lambda task, reason: print(f"{reason} while collecting {shard_stem(task[2][0])} of "
                                                      f"{task[3]}; re-running it", file=sys.stderr))
    bar.close()
    elapsed = time.time() - t0
    n_shards = sum(config.n_shards for config, _ in jobs)
    return {"pairs": total, "new_pairs": n_new, "seconds": elapsed,
            "pairs_per_s": n_new / elapsed if elapsed > 0 else float("nan"), "shards": n_shards}
