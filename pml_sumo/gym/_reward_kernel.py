"""numba kernel of `pml_sumo.gym.reward.step_reward` (imported on first use: numba is slow to load).

The same operations in the same order as the numpy formulation, one loop over the rows instead of
a dozen array operations (most of the reward's cost for the few rows of an environment step).
"""
from __future__ import annotations

import math

import numba
import numpy as np

_MAX = float(np.finfo(np.float64).max)


@numba.njit(cache=True, nogil=True)
def _nan_to_num(x, nan):  # pragma: no cover
    if math.isnan(x):
        return nan
    if math.isinf(x):
        return _MAX if x > 0 else -_MAX
    return x


@numba.njit(cache=True, nogil=True)
def rewards(progress, dev, change, success, failed, has_outcomes, progress_weight, centring_weight,
            steering_change_weight, success_reward, failure_penalty, step_m, max_deviation_m):  # pragma: no cover
    n = progress.shape[0]
    out = np.empty(n)
    for b in range(n):
        p, d = progress[b], dev[b]
        if not math.isfinite(p + d):   # as np.nan_to_num: NaN progress 0, NaN deviation at the limit
            p = _nan_to_num(p, 0.0)
            d = _nan_to_num(d, max_deviation_m)
        ratio = min(d / max_deviation_m, 1.0)
        r = (progress_weight * p / step_m - centring_weight * (ratio * ratio)
             - steering_change_weight * abs(change[b]))
        if has_outcomes:
            r = r + success_reward * (1.0 if success[b] else 0.0) - failure_penalty * (1.0 if failed[b] else 0.0)
        else:
            r = r + 0.0
        out[b] = r
    return out
