"""Speed along a reference path: constant (the paper's 30 km/h) or limited by the path's curvature.

`curvature-limited`: at each vertex the speed is at most `sqrt(max_lateral_accel_m_s2 / |kappa|)`
(kappa smoothed over `curvature_window_m`), never above the cruise speed nor below `min_speed_m_s`;
a backward pass lets the vehicle brake at most at `max_decel_m_s2` before a turn and a forward
pass accelerate at most at `max_accel_m_s2` after it. A junction turn of 5 m radius is then driven
at about 14 km/h instead of 30 km/h (14 m/s^2 of lateral acceleration, beyond dry tyres).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pml_sumo.driving.reference import ReferencePath
from pml_sumo.errors import ConfigError

SPEED_PROFILES = ("constant", "curvature-limited")


@dataclass(frozen=True)
class SpeedProfileConfig:
    kind: str = "constant"
    max_lateral_accel_m_s2: float = 3.0
    max_decel_m_s2: float = 2.0
    max_accel_m_s2: float = 1.5
    min_speed_m_s: float = 2.0
    curvature_window_m: float = 2.5

    def __post_init__(self) -> None:
        if self.kind not in SPEED_PROFILES:
            raise ConfigError(f"speed profile {self.kind!r} is not one of {SPEED_PROFILES}")
        for name in ("max_lateral_accel_m_s2", "max_decel_m_s2", "max_accel_m_s2", "min_speed_m_s",
                     "curvature_window_m"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0.0):
                raise ConfigError(f"speed profile {name} must be positive and finite, got {v!r}")


def path_curvature_1_m(path: ReferencePath, window_m: float) -> np.ndarray:
    """Curvature `(N,)` (1/m, counter-clockwise positive): heading change over +-window_m."""
    heading = np.unwrap(path.heading_rad)
    s = path.s_m
    lo = np.interp(np.clip(s - window_m, 0.0, path.length_m), s, heading)
    hi = np.interp(np.clip(s + window_m, 0.0, path.length_m), s, heading)
    span = np.clip(s + window_m, 0.0, path.length_m) - np.clip(s - window_m, 0.0, path.length_m)
    return (hi - lo) / np.maximum(span, 1e-9)


def speed_limits_m_s(path: ReferencePath, cruise_m_s: float, config: SpeedProfileConfig) -> np.ndarray:
    """Speed `(N,)` at each vertex of `path` for the profile (constant: `cruise_m_s` everywhere)."""
    if not (math.isfinite(cruise_m_s) and cruise_m_s > 0.0):
        raise ConfigError(f"cruise speed must be positive, got {cruise_m_s!r}")
    n = len(path.s_m)
    if config.kind == "constant":
        return np.full(n, float(cruise_m_s))
    kappa = np.abs(path_curvature_1_m(path, config.curvature_window_m))
    v = np.minimum(cruise_m_s, np.sqrt(config.max_lateral_accel_m_s2 / np.maximum(kappa, 1e-9)))
    v = np.maximum(v, min(config.min_speed_m_s, cruise_m_s))
    ds = np.diff(path.s_m)
    for i in range(n - 2, -1, -1):   # brake before turns
        v[i] = min(v[i], math.sqrt(v[i + 1] ** 2 + 2.0 * config.max_decel_m_s2 * ds[i]))
    for i in range(1, n):            # accelerate after them
        v[i] = min(v[i], math.sqrt(v[i - 1] ** 2 + 2.0 * config.max_accel_m_s2 * ds[i - 1]))
    return v
