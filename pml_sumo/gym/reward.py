"""The lane-keeping reward (pure, batched); its terms and weights are `RewardConfig`'s."""
from __future__ import annotations

import numpy as np

from pml_sumo.driving.outcomes import Outcome
from pml_sumo.errors import ConfigError
from pml_sumo.gym.config import RewardConfig

FAILURES = (Outcome.OFF_TRACK, Outcome.COLLISION, Outcome.DROPPED)
_NO_ROWS = np.zeros(0, dtype=bool)


def step_reward(progress_m: np.ndarray, deviation_m: np.ndarray, steering_change: np.ndarray,
                outcome: np.ndarray, *, speed_m_s: float, dt_s: float, max_deviation_m: float,
                config: RewardConfig) -> np.ndarray:
    """Reward `(B,)` float64 of one step.

    progress_m: arc length gained along the track this step; deviation_m: distance of the vehicle
    centre from the centreline after the step (NaN counts as the limit); steering_change:
    |a_t - a_{t-1}|; outcome: `(B,)` object array of `Outcome` (ONGOING while driving).
    """
    shape = np.shape(progress_m)
    progress = np.ascontiguousarray(progress_m, dtype=float).reshape(-1)
    dev = np.ascontiguousarray(deviation_m, dtype=float).reshape(-1)
    change = np.ascontiguousarray(steering_change, dtype=float).reshape(-1)
    if not (dev.shape == change.shape == progress.shape):
        raise ConfigError(f"progress_m, deviation_m and steering_change must have one shape, got {shape}, "
                          f"{np.shape(deviation_m)} and {np.shape(steering_change)}")
    out = np.asarray(outcome, dtype=object).ravel()
    has_outcomes = any(out)   # some row not ongoing (ONGOING is "")
    if has_outcomes:
        success = np.fromiter((o == Outcome.SUCCESS for o in out), bool, out.size)
        failed = np.fromiter((o in FAILURES for o in out), bool, out.size)
    else:
        success = failed = _NO_ROWS
    from pml_sumo.gym._reward_kernel import rewards

    return rewards(progress, dev, change, success, failed, has_outcomes, float(config.progress_weight),
                   float(config.centring_weight), float(config.steering_change_weight), float(config.success_reward),
                   float(config.failure_penalty), float(speed_m_s * dt_s), float(max_deviation_m)).reshape(shape)
