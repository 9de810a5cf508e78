"""The lane-keeping reward (pure, batched); its terms and weights are `RewardConfig`'s."""
from __future__ import annotations

import numpy as np

from pml_sumo.driving.outcomes import Outcome
from pml_sumo.gym.config import RewardConfig

FAILURES = (Outcome.OFF_TRACK, Outcome.COLLISION, Outcome.DROPPED)


def step_reward(progress_m: np.ndarray, deviation_m: np.ndarray, steering_change: np.ndarray,
                outcome: np.ndarray, *, speed_m_s: float, dt_s: float, max_deviation_m: float,
                config: RewardConfig) -> np.ndarray:
    """Reward `(B,)` float64 of one step.

    progress_m: arc length gained along the track this step; deviation_m: distance of the vehicle
    centre from the centreline after the step (NaN counts as the limit); steering_change:
    |a_t - a_{t-1}|; outcome: `(B,)` object array of `Outcome` (ONGOING while driving).
    """
    progress = np.asarray(progress_m, dtype=float)
    dev = np.asarray(deviation_m, dtype=float)
    if not np.isfinite(progress + dev).all():   # nan_to_num only where needed: it is slow on small arrays
        progress = np.nan_to_num(progress)
        dev = np.nan_to_num(dev, nan=max_deviation_m)
    ratio = np.minimum(dev / max_deviation_m, 1.0)
    r = (config.progress_weight * progress / (speed_m_s * dt_s)
         - config.centring_weight * ratio ** 2
         - config.steering_change_weight * np.abs(np.asarray(steering_change, dtype=float)))
    out = np.asarray(outcome, dtype=object).ravel()
    if not any(out):   # every row ongoing (ONGOING is ""): the terms below add + 0.0 - 0.0
        return r + 0.0
    success = np.fromiter((o == Outcome.SUCCESS for o in out), bool, out.size).reshape(np.shape(outcome))
    failed = np.fromiter((o in FAILURES for o in out), bool, out.size).reshape(np.shape(outcome))
    return r + config.success_reward * success - config.failure_penalty * failed
