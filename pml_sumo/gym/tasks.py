"""Episodes drawn for the environments: town, track, lane variant and start offset, from a generator.

Every draw comes from the `numpy.random.Generator` passed in (the environment's seeded one), so a
seeded reset repeats its episode exactly. Towns are loaded once per process.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from pml_sumo.driving.episode import tasks_from_variants
from pml_sumo.errors import ConfigError, TrackFileError
from pml_sumo.gym.config import LaneKeepingConfig
from pml_sumo.scenario.town_cache import get_town
from pml_sumo.sim.pose import VehicleBody, offset_along_heading
from pml_sumo.towns.tracks import lane_starts_m, trim_start
from pml_sumo.utils.geometry import project_to_polyline

MIN_EPISODE_M = 50.0   # a drawn start offset leaves at least this much of the track
OFFSET_STEP_M = 5.0    # start offsets are drawn on this grid (so their tasks are built once)
DRAW_TRIES = 32
MAX_START_OFF_LANE_M = 2.0  # SUMO inserts an ego only with its front bumper near its start lane


@dataclass(frozen=True)
class Episode:
    """One drawn episode: where, and the `EgoTask` that drives it."""

    town: str
    track: str
    lane: int
    start_offset_m: float
    variant: Any
    task: Any

    @property
    def name(self) -> str:
        return f"{self.town} {self.track}{self.lane}"


class TaskSampler:
    """Draws episodes of a `LaneKeepingConfig`; validates its towns, tracks and lane up front."""

    def __init__(self, config: LaneKeepingConfig) -> None:
        self.config = config
        width = config.perturbation.lane_width_m
        self.towns = {name: get_town(name, width) for name in config.towns}
        self.choices: dict[str, list[tuple[str, int]]] = {}
        for name, town in self.towns.items():
            tracks = config.tracks if config.tracks is not None else tuple(sorted(town.tracks))
            if not tracks:
                raise ConfigError(f"town {name!r} has no tracks to drive")
            pairs = []
            for tid in tracks:
                n = len(town.track(tid).variants)  # UnknownTownError lists the known tracks
                if config.lane is not None and config.lane >= n:
                    raise ConfigError(f"lane={config.lane} does not exist on track {tid!r} of {name!r} "
                                      f"(valid: 0..{n - 1})")
                pairs += [(tid, config.lane)] if config.lane is not None else [(tid, k) for k in range(n)]
            self.choices[name] = pairs
        self._count = 0
        self._tasks: dict[tuple[str, str, int, float], tuple[Any, Any]] = {}
        self._on_lane: dict[tuple[str, str, int, float], bool] = {}
        self._lane_starts: dict[tuple[str, str, int], tuple[list[str], np.ndarray]] = {}

    def draw_town(self, rng: np.random.Generator) -> str:
        names = list(self.config.towns)
        return names[int(rng.integers(len(names)))] if len(names) > 1 else names[0]

    def draw(self, rng: np.random.Generator, town: str) -> Episode:
        """An episode in `town` (one of the config's): a uniform (track, lane) and start offset.

        A start whose front bumper would not lie on its start lane (an offset ending just before
        a junction) is drawn again."""
        for _ in range(DRAW_TRIES):
            ep = self._draw(rng, town)
            key = (town, ep.track, ep.lane, ep.start_offset_m)
            if key not in self._on_lane:
                self._on_lane[key] = ep.start_offset_m == 0.0 or self._starts_on_lane(town, ep.task)
            if self._on_lane[key]:
                return ep
        raise ConfigError(f"no valid start found in {DRAW_TRIES} draws in {town!r}; "
                          f"try start_offset_max_m=0 (now {self.config.start_offset_max_m:g})")

    def _starts_on_lane(self, town: str, task: Any) -> bool:
        body = VehicleBody()
        yaw = task.start_yaw_rad if task.start_yaw_rad is not None else task.path.heading_rad[0]
        front = offset_along_heading(task.path.xyz_m[0, :2], np.array(yaw),
                                     body.rear_axle_to_front_m - body.rear_axle_to_centre_m)
        shape = np.asarray(self.towns[town].net.getLane(task.start_lane_id).getShape(), dtype=float)[:, :2]
        dist, _, _ = project_to_polyline(np.asarray(front, dtype=float).reshape(1, 2), shape)
        return bool(dist[0] <= MAX_START_OFF_LANE_M)

    def _draw(self, rng: np.random.Generator, town: str) -> Episode:
        pairs = self.choices[town]
        track, lane = pairs[int(rng.integers(len(pairs)))]
        length_m = self.towns[town].variant(track, lane).length_m
        room = min(self.config.start_offset_max_m, length_m - MIN_EPISODE_M)
        offset = float(OFFSET_STEP_M * rng.integers(int(room // OFFSET_STEP_M) + 1)) if room > 0.0 else 0.0
        variant, task = self._task(town, track, lane, offset)
        self._count += 1
        return Episode(town, track, lane, offset, variant, replace(task, ego_id=f"gym{self._count}_{track}{lane}"))

    def _task(self, town: str, track: str, lane: int, offset_m: float) -> tuple[Any, Any]:
        """The (trimmed) variant and its task, built once per start (their paths are then shared)."""
        key = (town, track, lane, offset_m)
        if key not in self._tasks:
            variant = self.towns[town].variant(track, lane)
            if offset_m > 0.0:
                net = self.towns[town].net
                if (town, track, lane) not in self._lane_starts:   # the same for every offset
                    self._lane_starts[town, track, lane] = lane_starts_m(net, variant)
                try:
                    variant = trim_start(net, variant, offset_m, self._lane_starts[town, track, lane])
                except TrackFileError as exc:
                    raise ConfigError(f"start offset {offset_m} m in {town} {track}{lane}: {exc}") from None
            (task,) = tasks_from_variants([variant], self.config.speed_m_s)
            self._tasks[key] = (variant, task)
        return self._tasks[key]
