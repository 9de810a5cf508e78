"""Expert demonstrations for behavioural cloning: (mask, expert steering) samples from a town.

Two kinds of shard, both driven by the `mp` pure-pursuit expert on the same kinematic bicycle
model and ego-view renderer the agents use (no SUMO, no background traffic):

- *demonstrations*: egos start on the centreline of every lane of the town in turn (a shuffled
  cycle over all lanes, so lanes are covered about evenly), follow a random lane route for
  `demo_drive_m`, and record the mask and the expert's steering every `record_every_steps`;
- *recovery*: egos start off-centre (lateral offset up to `recovery_offset_m`) and at an angle
  (heading error up to `recovery_heading_deg`) on a lane drawn from the same cycle and the expert
  steers back; the first `recovery_steps` steps are recorded, while the ego is within
  `record_max_deviation_m` of its lane (beyond, it would be nearer the neighbouring lane's centre
  and the label would contradict that lane's samples).

Shards `0 .. n_demo_shards-1` hold demonstrations, the rest recovery; shard k draws everything
from `(seed, k)` alone, so a resumed collection yields the same data.
"""
from __future__ import annotations

import json
import math
import os
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pandas as pd
from tqdm import tqdm

from pml_sumo.data.shards import (
    check_workers,
    read_manifest,
    read_meta,
    shard_stem,
    shards_to_collect,
    write_meta,
    write_shard,
)
from pml_sumo.driving.dynamics import BicycleConfig, make_state
from pml_sumo.driving.interface import Agent, TrackInfo, command_index, navigator_commands
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.driving.stepper import EgoBatch
from pml_sumo.errors import ConfigError, ResumeError
from pml_sumo.models.loading import shipped_model_dir
from pml_sumo.towns.lane_graph import LaneGraph, route_junction_commands
from pml_sumo.towns.pieces import section_label
from pml_sumo.towns.town import load_town
from pml_sumo.utils.run_lock import RunLock
from pml_sumo.utils.worker_processes import check_importable, run_tasks
from pml_sumo.views.ego_view import EgoView, ego_view_from_description

DEMO, RECOVERY = "demo", "recovery"


@dataclass(frozen=True)
class DemoConfig:
    """How demonstrations are collected; `preset` names the size they were derived from."""

    town: str = "highway"
    demos: int = 24_000
    recovery: int = 12_000
    image_size_px: int = 64
    speed_kmh: float = 30.0
    control_period_s: float = 0.1
    egos: int = 64
    shard_size: int = 2_000
    seed: int = 0
    record_every_steps: int = 2
    demo_drive_m: float = 150.0
    recovery_steps: int = 20
    recovery_offset_m: float = 1.5
    recovery_heading_deg: float = 15.0
    record_max_deviation_m: float = 1.75
    respawn_deviation_m: float = 3.0
    preset: str = "cpu"

    def __post_init__(self) -> None:
        if self.demos < 0 or self.recovery < 0 or self.demos + self.recovery < 1:
            raise ConfigError(f"demos={self.demos} and recovery={self.recovery} must be >= 0 and not both 0")
        if not 5.0 <= self.speed_kmh <= 130.0:
            raise ConfigError(f"speed_kmh={self.speed_kmh} must be in 5..130 km/h")
        if not 0.01 <= self.control_period_s <= 1.0:
            raise ConfigError(f"control_period_s={self.control_period_s} must be in 0.01..1 s")
        if self.egos < 1 or self.shard_size < 1 or self.record_every_steps < 1 or self.recovery_steps < 1:
            raise ConfigError(f"egos ({self.egos}), shard_size ({self.shard_size}), record_every_steps "
                              f"({self.record_every_steps}) and recovery_steps ({self.recovery_steps}) must be positive")
        if not 0.0 <= self.recovery_offset_m < self.record_max_deviation_m:
            raise ConfigError(f"recovery_offset_m={self.recovery_offset_m} must lie in "
                              f"[0, record_max_deviation_m={self.record_max_deviation_m})")
        if not 0.0 <= self.recovery_heading_deg <= 45.0:
            raise ConfigError(f"recovery_heading_deg={self.recovery_heading_deg} must lie in [0, 45]")
        if self.demo_drive_m < 10.0:
            raise ConfigError(f"demo_drive_m={self.demo_drive_m} must be at least 10 m")

    @property
    def n_demo_shards(self) -> int:
        return int(math.ceil(self.demos / self.shard_size))

    @property
    def n_shards(self) -> int:
        return self.n_demo_shards + int(math.ceil(self.recovery / self.shard_size))

    def shard_kind(self, index: int) -> str:
        if not 0 <= index < self.n_shards:
            raise ConfigError(f"shard {index} out of range 0..{self.n_shards - 1}")
        return DEMO if index < self.n_demo_shards else RECOVERY

    def shard_samples(self, index: int) -> int:
        if self.shard_kind(index) == DEMO:
            return min(self.shard_size, self.demos - index * self.shard_size)
        j = index - self.n_demo_shards
        return min(self.shard_size, self.recovery - j * self.shard_size)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


DEMO_PRESETS: dict[str, dict[str, Any]] = {
    "cpu": dict(demos=24_000, recovery=12_000, image_size_px=64),
    "paper": dict(demos=61_000, recovery=32_000, image_size_px=160),
    "tiny": dict(demos=300, recovery=200, image_size_px=64, shard_size=150, egos=16),
}


class DemoCollector:
    """Runs the expert over a town's lanes and writes demonstration / recovery shards."""

    def __init__(self, config: DemoConfig, expert: Callable[[], Agent],
                 camera: dict[str, Any] | None = None) -> None:
        """expert: builds the demonstrating policy (e.g. `pml_sumo.agents.mp.PurePursuitAgent`)."""
        self.config = config
        self.expert_factory = expert
        self.town = load_town(config.town)
        self.graph = LaneGraph(self.town.net)
        if not self.graph.lanes:
            raise ConfigError(f"town {config.town!r} has no lane a passenger car may use")
        self.bicycle = BicycleConfig()
        if camera is not None:
            self.ego_view = ego_view_from_description(self.town, camera)
            if self.ego_view.shape != (config.image_size_px, config.image_size_px):
                raise ConfigError(f"the camera renders {self.ego_view.shape} masks but image_size_px="
                                  f"{config.image_size_px}; use the camera's size")
        else:
            self.ego_view = EgoView(self.town, image_size_px=config.image_size_px)
        self.speed_m_s = config.speed_kmh / 3.6

    # -- spawning -----------------------------------------------------------------------------
    def _spawn(self, lane_id: str, rng: np.random.Generator, kind: str) -> tuple[Any, Any, np.ndarray, float]:
        """Route from `lane_id`, reference path, start state `(4,)` and start arc length."""
        cfg = self.config
        lane_len = self.graph.net.getLane(lane_id).getLength()
        s0 = float(rng.uniform(0.0, max(lane_len - 2.0, 0.0)))
        drive = cfg.demo_drive_m if kind == DEMO else cfg.recovery_steps * self.speed_m_s * cfg.control_period_s
        route = self.graph.random_route(rng, s0 + drive + 40.0, start_lane=lane_id)
        path = ReferencePath.from_polyline(route.centreline_xyz)
        s0 = min(s0, max(path.length_m - 30.0, 0.0))
        i = min(int(round(s0 / path.spacing_m)), len(path.s_m) - 1)
        x, y = path.xyz_m[i, :2]
        yaw = float(path.heading_rad[i])
        if kind == RECOVERY:
            off = float(rng.uniform(-cfg.recovery_offset_m, cfg.recovery_offset_m))
            x, y = x - off * math.sin(yaw), y + off * math.cos(yaw)
            yaw += math.radians(float(rng.uniform(-cfg.recovery_heading_deg, cfg.recovery_heading_deg)))
        return route, path, make_state(x, y, yaw, self.speed_m_s)[0], s0

    def collect_shard(self, index: int) -> tuple[dict[str, np.ndarray], pd.DataFrame]:
        """Collect shard `index`: `(arrays, manifest)` with exactly `shard_samples(index)` samples."""
        cfg = self.config
        kind = cfg.shard_kind(index)
        rng = np.random.default_rng([cfg.seed, index])
        n_target = cfg.shard_samples(index)
        lane_ids = [lane.getID() for lane in self.graph.lanes]
        order: list[str] = []

        def next_lane() -> str:
            if not order:
                order.extend(lane_ids[i] for i in rng.permutation(len(lane_ids)))
            return order.pop()

        per_ego = max(cfg.demo_drive_m / (self.speed_m_s * cfg.control_period_s * cfg.record_every_steps), 1.0) \
            if kind == DEMO else cfg.recovery_steps / cfg.record_every_steps
        B = int(max(1, min(cfg.egos, math.ceil(n_target / per_ego))))
        spawned = [self._spawn(next_lane(), rng, kind) for _ in range(B)]
        routes = [s[0] for s in spawned]
        infos = [self._info(s[0], s[1]) for s in spawned]
        dt = cfg.control_period_s
        batch = EgoBatch([s[1] for s in spawned], np.stack([s[2] for s in spawned]),
                         np.array([s[3] for s in spawned]), bicycle=self.bicycle, dt_s=dt, window_m=15.0)
        start_s = batch.progress_m.copy()
        age = np.zeros(B, dtype=int)                                       # steps since spawn
        episode = np.arange(B)
        n_episodes = B
        expert = self.expert_factory()
        obs_out: list[np.ndarray] = []
        steer_out: list[float] = []
        command_out: list[int] = []
        rows: list[dict[str, Any]] = []
        step_i = 0
        while len(steer_out) < n_target:
            proj = batch.project()
            progress = batch.progress_m
            lengths = np.array([p.length_m for p in batch.paths])
            if kind == DEMO:
                done = (progress - start_s > cfg.demo_drive_m) | (progress > lengths - 25.0)
            else:
                done = (age >= cfg.recovery_steps) | (progress > lengths - 25.0)
            done |= proj.deviation_m > cfg.respawn_deviation_m
            if done.any():
                rows_done = np.flatnonzero(done)
                fresh = []
                for b in rows_done:
                    fresh.append(self._spawn(next_lane(), rng, kind))
                    routes[b] = fresh[-1][0]
                    infos[b] = self._info(fresh[-1][0], fresh[-1][1])
                    start_s[b], age[b], episode[b] = fresh[-1][3], 0, n_episodes
                    n_episodes += 1
                batch.respawn(rows_done, [f[1] for f in fresh], np.stack([f[2] for f in fresh]),
                              [f[3] for f in fresh])
                proj = batch.project()
                progress = batch.progress_m
            obs = batch.observation(step_i * dt, proj.deviation_m, tuple(infos))
            commands = navigator_commands(tuple(infos), proj.s_m)          # what a camera agent is told
            steering = np.clip(expert.act(obs), -1.0, 1.0)                 # (B,)
            record = (age % cfg.record_every_steps == 0) & (proj.deviation_m <= cfg.record_max_deviation_m)
            if record.any():
                idx = np.flatnonzero(record)[: n_target - len(steer_out)]
                masks = batch.render(self.ego_view.render, idx)            # (k, H, W)
                for j, b in enumerate(idx):
                    obs_out.append(masks[j])
                    steer_out.append(float(steering[b]))
                    command_out.append(command_index(commands[b]))
                    rows.append({**self._row(kind, routes[b], batch.paths[b], batch.states[b], proj, b, step_i,
                                             int(episode[b]), float(steering[b])), "command": commands[b]})
            batch.advance(steering)
            age += 1
            step_i += 1
        manifest = pd.DataFrame(rows)
        manifest.insert(0, "row", np.arange(len(manifest)))
        manifest.insert(0, "shard", index)
        arrays = {"obs": np.stack(obs_out).astype(np.uint8), "steering": np.asarray(steer_out, dtype=np.float32),
                  "command": np.asarray(command_out, dtype=np.int8)}
        return arrays, manifest

    def _info(self, route: Any, path: Any) -> TrackInfo:
        """The expert's track knowledge of a route, with the navigator's junction commands along it."""
        return TrackInfo(path, junction_commands=route_junction_commands(self.graph.net, route))

    def _row(self, kind: str, route: Any, path: Any, state: np.ndarray, proj: Any, b: int, step_i: int,
             episode: int, steering: float) -> dict[str, Any]:
        s = float(proj.s_m[b])
        lane_i, pos = route.lane_at(np.array([s]))
        lane_id = route.lane_ids[int(lane_i[0])]
        k = min(int(round(s / path.spacing_m)), len(path.s_m) - 1)
        heading_err = math.remainder(float(state[2]) - float(path.heading_rad[k]), math.tau)
        section = section_label(lane_id, float(pos[0]))
        return dict(kind=kind, town=self.town.name, lane=lane_id, lane_pos_m=float(pos[0]),
                    lane_width_m=float(self.town.net.getLane(lane_id).getWidth()),
                    curvature_1pm=path.curvature_1pm(s),
                    x=float(state[0]), y=float(state[1]), yaw=float(state[2]), speed=float(state[3]),
                    deviation_m=float(proj.deviation_m[b]), offset_m=float(proj.offset_m[b]),
                    heading_error_rad=heading_err, step=step_i, episode=episode, section=section,
                    steering=steering)

    def meta(self) -> dict[str, Any]:
        cfg = self.config
        return {"kind": "bc_demonstrations", "config": cfg.to_dict(), "image_size_px": cfg.image_size_px,
                "control_period_s": cfg.control_period_s, "speed_kmh": cfg.speed_kmh,
                "expert": "mp", "camera": self.ego_view.describe(), "bicycle": asdict(self.bicycle)}


def camera_from(path: str | Path | None) -> dict[str, Any] | None:
    """The camera description of a dataset folder (dataset.json) or checkpoint folder (card.json).

    None: the shipped forward model's camera if it is installed, else None (the EgoView defaults).
    """
    if path is None:
        path = shipped_model_dir("forward")
        if not (path / "card.json").exists():
            return None
    path = Path(path)
    for name, pick in (("dataset.json", lambda d: d.get("camera")),
                       ("card.json", lambda d: (d.get("data") or {}).get("camera"))):
        if (path / name).exists():
            camera = pick(json.loads((path / name).read_text()))
            if not camera:
                raise ConfigError(f"{path / name} records no camera description")
            return dict(camera)
    raise ConfigError(f"{path} holds neither dataset.json nor card.json; pass a dataset or checkpoint folder")


def _collect_worker(args: tuple[dict[str, Any], Callable[[], Agent], dict[str, Any] | None, list[int], str]
                    ) -> list[int]:
    cfg_dict, expert, camera, indices, out_dir = args
    collector = DemoCollector(DemoConfig(**cfg_dict), expert, camera)
    for i in indices:
        arrays, manifest = collector.collect_shard(i)
        write_shard(Path(out_dir), i, arrays, manifest)
    return indices


def collect_demos(config: DemoConfig, out_dir: Path, expert: Callable[[], Agent],
                  camera: dict[str, Any] | None = None, workers: int = 1,
                  progress: bool = True) -> dict[str, Any]:
    """Collect (or resume) demonstrations into `out_dir` with `workers` processes (0: every core).

    expert: a picklable factory of the demonstrating policy, e.g. the `mp` agent's class.
    `out_dir` is locked while the run owns it; a dead worker's shard is re-run once, a second
    failure names the shard.
    """
    check_workers(workers)   # before anything is written
    check_importable(expert, workers)
    with RunLock(out_dir):
        return _collect_demos_locked(config, Path(out_dir), expert, camera, workers, progress)


def _collect_demos_locked(config: DemoConfig, out_dir: Path, expert: Callable[[], Agent],
                          camera: dict[str, Any] | None, workers: int, progress: bool) -> dict[str, Any]:
    collector = DemoCollector(config, expert, camera)
    meta = collector.meta()
    if (out_dir / "dataset.json").exists():
        old = read_meta(out_dir)
        for key in ("config", "camera"):
            if old.get(key) != meta[key]:
                diff = {k: (old.get(key, {}).get(k), v) for k, v in meta[key].items() if old.get(key, {}).get(k) != v}
                raise ResumeError(f"{out_dir} holds demonstrations collected with another {key} {diff}; "
                                  "resume with the same options or choose another --out")
    write_meta(out_dir, meta)
    todo = shards_to_collect(out_dir, meta, config.n_shards, progress)
    total = config.demos + config.recovery
    workers = workers or (os.cpu_count() or 1)
    t0 = time.time()
    bar = tqdm(total=total, initial=total - sum(config.shard_samples(i) for i in todo), unit="sample",
               desc=f"demos {config.town}", disable=not progress)
    if workers <= 1 or len(todo) <= 1:
        for i in todo:
            arrays, manifest = collector.collect_shard(i)
            write_shard(out_dir, i, arrays, manifest)
            bar.update(config.shard_samples(i))
    else:
        jobs = [(config.to_dict(), expert, camera, [i], str(out_dir)) for i in todo]
        run_tasks(_collect_worker, jobs, workers,
                  describe=lambda job: f"{shard_stem(job[3][0])} of {out_dir}",
                  on_done=lambda job, finished: bar.update(sum(config.shard_samples(i) for i in finished)),
                  on_retry=lambda job, reason: print(f"{reason} while collecting {shard_stem(job[3][0])}; "
                                                     "re-running it", file=sys.stderr))
    bar.close()
    elapsed = time.time() - t0
    n_new = sum(config.shard_samples(i) for i in todo)
    return {"samples": total, "demos": config.demos, "recovery": config.recovery, "new_samples": n_new,
            "seconds": elapsed, "samples_per_s": n_new / elapsed if elapsed > 0 else float("nan"),
            "shards": config.n_shards}


def demo_stats(data_dir: Path, n_bins: int = 21) -> dict[str, Any]:
    """Counts by kind, lanes covered, steering histogram over `n_bins` bins (see `steering_bins`)."""
    manifest = read_manifest(data_dir)
    if manifest.empty:
        raise ConfigError(f"dataset {data_dir} has no finished shards yet")
    a = manifest["steering"].to_numpy()
    counts = np.bincount(steering_bins(a, n_bins), minlength=n_bins)
    per_lane = manifest.loc[manifest["kind"] == DEMO, "lane"]
    per_lane = per_lane[~per_lane.astype(str).str.startswith(":")].value_counts()
    return {"samples": int(len(manifest)), "by_kind": manifest["kind"].value_counts().to_dict(),
            "lanes": int(manifest["lane"].nunique()), "sections": int(manifest["section"].nunique()),
            "demo_samples_per_normal_lane": {"min": int(per_lane.min()) if len(per_lane) else 0,
                                             "max": int(per_lane.max()) if len(per_lane) else 0,
                                             "lanes": int(len(per_lane))},
            "bin_centres": bin_centres(n_bins).round(3).tolist(), "bin_counts": counts.tolist(),
            "deviation_m_p90": float(np.percentile(manifest["deviation_m"], 90))}


# -- balancing ----------------------------------------------------------------------------------
def steering_bins(steering: np.ndarray, n_bins: int) -> np.ndarray:
    """Bin index `(N,)` of each steering value: `n_bins` equal bins centred on `linspace(-1, 1, n_bins)`.

    With the default 21 bins the centres are -1.0, -0.9, ..., 1.0 (width 0.1, the covert-action
    grid); values beyond [-1, 1] fall into the end bins.
    """
    if n_bins < 2:
        raise ConfigError(f"n_bins={n_bins} must be at least 2")
    width = 2.0 / (n_bins - 1)
    a = np.asarray(steering, dtype=float)
    return np.clip(np.rint((a + 1.0) / width), 0, n_bins - 1).astype(int)


def bin_centres(n_bins: int) -> np.ndarray:
    """Centres `(n_bins,)` of the steering bins of `steering_bins`."""
    return np.linspace(-1.0, 1.0, n_bins)


def balance_indices(steering: np.ndarray, n_bins: int, rng: np.random.Generator,
                    per_bin: int | None = None) -> np.ndarray:
    """Indices that give every non-empty steering bin the same number of samples (sorted).

    per_bin=None: the smallest non-empty bin's count, every other bin drawn down to it without
    replacement (the paper's normalisation). An explicit `per_bin`: bins above it are drawn down,
    bins below it are filled up by drawing with replacement. Empty bins stay empty.
    """
    bins = steering_bins(steering, n_bins)
    counts = np.bincount(bins, minlength=n_bins)
    if not counts.any():
        raise ConfigError("cannot balance an empty steering set")
    target = int(counts[counts > 0].min()) if per_bin is None else int(per_bin)
    if target < 1:
        raise ConfigError(f"per_bin={per_bin} must be at least 1")
    out = []
    for k in np.flatnonzero(counts):
        members = np.flatnonzero(bins == k)
        out.append(rng.choice(members, size=target, replace=len(members) < target))
    return np.sort(np.concatenate(out))
