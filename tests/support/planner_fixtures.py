"""Small planner inputs shared by the planner tests: a function imaginer and a straight-road observation."""
from __future__ import annotations

import numpy as np

from pml_sumo.agents.base import Observation, TrackInfo
from pml_sumo.driving.dynamics import BicycleConfig, make_state
from pml_sumo.driving.reference import ReferencePath


class FunctionImaginer:
    """An imaginer from a plain function `(obs, candidates) -> (B, K, H, W)` (no single-mask futures)."""

    exact = True  # keeps preferences as given

    def __init__(self, fn):
        self.fn = fn

    def __call__(self, obs, candidates):
        return self.fn(obs, candidates)

    def future(self, masks, states, steering, bicycle):
        raise NotImplementedError


def straight_obs(n: int, shape=(16, 16)) -> Observation:
    """`n` egos at rest-ish (8 m/s) at the start of a 100 m straight, blank masks of `shape`."""
    path = ReferencePath.from_polyline(np.array([[0.0, 0.0], [100.0, 0.0]]))
    return Observation(0.0, 0.1, make_state(np.zeros(n), np.zeros(n), np.zeros(n), 8.0), np.zeros(n),
                       np.zeros(n), np.zeros(n), np.ones(n, bool),
                       tuple(TrackInfo(path, "A", 0, None, ("e_0",)) for _ in range(n)), BicycleConfig(),
                       masks=np.zeros((n,) + shape, np.uint8))
