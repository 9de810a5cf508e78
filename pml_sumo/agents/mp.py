"""`mp`: the modular-pipeline comparison, pure pursuit on the privileged reference centreline.

The rear axle is steered onto an arc through the centreline point one lookahead ahead of its own
projection; the lookahead grows with speed. Also the expert for data collection.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from pml_sumo.agents.base import AgentBase, Observation, config_from_kwargs, register_agent
from pml_sumo.driving.dynamics import SPEED, YAW
from pml_sumo.driving.reference import ProgressTracker
from pml_sumo.errors import ConfigError


@dataclass(frozen=True)
class PurePursuitConfig:
    """Lookahead distance = clip(lookahead_time_s * speed, min_lookahead_m, max_lookahead_m)."""

    lookahead_time_s: float = 0.45
    min_lookahead_m: float = 2.5
    max_lookahead_m: float = 20.0
    search_window_m: float = 6.0

    def __post_init__(self) -> None:
        for name in ("lookahead_time_s", "min_lookahead_m", "max_lookahead_m", "search_window_m"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ConfigError(f"{name} must be positive and finite, got {value!r}")
        if self.max_lookahead_m < self.min_lookahead_m:
            raise ConfigError(f"max_lookahead_m={self.max_lookahead_m} is below "
                              f"min_lookahead_m={self.min_lookahead_m}")


class PurePursuitAgent(AgentBase):
    """Pure pursuit over a batch of egos; no masks needed."""

    inputs = frozenset({"speed", "map"})   # privileged: pure pursuit on the route centreline

    def __init__(self, config: PurePursuitConfig | None = None) -> None:
        self.config = config or PurePursuitConfig()
        self._tracker: ProgressTracker | None = None
        self._tracks_key: tuple[int, ...] = ()
        self._end_dir = np.zeros((0, 2))  # (B, 2) unit direction at each track's end

    def reset(self, n_egos: int) -> None:
        self._tracker = None
        self._tracks_key = ()

    def share_tracker(self, tracker: ProgressTracker) -> None:
        """Use a caller's tracker over the same paths as the coming observations (saves a rebuild)."""
        self._tracker = tracker
        self._tracks_key = tuple(id(p) for p in tracker.paths)
        end_heading = np.array([p.heading_rad[-1] for p in tracker.paths])
        self._end_dir = np.stack([np.cos(end_heading), np.sin(end_heading)], axis=1)

    def _tracker_for(self, observation: Observation) -> ProgressTracker:
        key = tuple(id(t.path) for t in observation.tracks)
        if self._tracker is None or key != self._tracks_key:
            self._tracker = ProgressTracker([t.path for t in observation.tracks],
                                            window_m=self.config.search_window_m)
            self._tracks_key = key
            end_heading = np.array([t.path.heading_rad[-1] for t in observation.tracks])
            self._end_dir = np.stack([np.cos(end_heading), np.sin(end_heading)], axis=1)
        return self._tracker

    def act(self, observation: Observation) -> np.ndarray:
        cfg = self.config
        states = observation.states  # (B, 4)
        tracker = self._tracker_for(observation)
        rear_xy, yaw, speed = states[:, :2], states[:, YAW], states[:, SPEED]
        proj = tracker.project(rear_xy, observation.progress_m)
        lookahead = np.clip(cfg.lookahead_time_s * np.abs(speed), cfg.min_lookahead_m,
                            cfg.max_lookahead_m)
        s_target = proj.s_m + lookahead
        target = tracker.point_at(s_target)  # (B, 2)
        # beyond the end, continue straight along the final heading
        beyond = np.maximum(s_target - tracker.lengths_m, 0.0)
        target = target + beyond[:, None] * self._end_dir
        vec = target - rear_xy
        dist = np.maximum(np.hypot(vec[:, 0], vec[:, 1]), 1e-6)
        alpha = np.arctan2(vec[:, 1], vec[:, 0]) - yaw
        curvature = 2.0 * np.sin(alpha) / dist  # (B,) 1/m, counter-clockwise positive
        angle = np.arctan(observation.bicycle.wheelbase_m * curvature)
        return observation.bicycle.angle_to_steering(angle)


def make_mp(**kwargs: Any) -> PurePursuitAgent:
    """Factory: keyword arguments are `PurePursuitConfig` fields."""
    return PurePursuitAgent(config_from_kwargs(PurePursuitConfig, kwargs))


register_agent("mp", make_mp, "pure pursuit on the privileged reference centreline")
