"""Per-episode metrics computed from one episode's per-step trace.

lane_departure_s: time with the vehicle body over a lane edge, i.e. deviation from the
lane centre above (lane width - vehicle width) / 2. steering_change_mean / _max: mean and largest
absolute change of the steering command between consecutive steps (0 = perfectly smooth).
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np


def lane_departure_s(deviation_m: np.ndarray, lane_width_m: float, vehicle_width_m: float,
                     dt_s: float) -> float:
    """Seconds during which a side of the vehicle is outside its lane."""
    if not math.isfinite(lane_width_m):
        return float("nan")
    margin_m = max((lane_width_m - vehicle_width_m) / 2.0, 0.0)
    dev = np.asarray(deviation_m, dtype=float)
    return float(np.count_nonzero(dev > margin_m) * dt_s)


def steering_changes(steering: np.ndarray) -> tuple[float, float]:
    """(mean, max) absolute step-to-step change of the applied steering commands."""
    a = np.asarray(steering, dtype=float)
    a = a[np.isfinite(a)]
    if len(a) < 2:
        return 0.0, 0.0
    d = np.abs(np.diff(a))
    return float(d.mean()), float(d.max())


def trace_metrics(trace: Any, lane_width_m: float, vehicle_width_m: float,
                  dt_s: float) -> dict[str, float]:
    """The trace-derived columns of a results row."""
    mean_change, max_change = steering_changes(trace["steering"].to_numpy())
    return {
        "lane_departure_s": lane_departure_s(trace["deviation_m"].to_numpy(), lane_width_m,
                                             vehicle_width_m, dt_s),
        "steering_change_mean": mean_change,
        "steering_change_max": max_change,
    }
