"""95 % confidence intervals: Wilson score intervals for success rates, seeded percentile
bootstrap intervals for mean deviations (and for means of group means, resampling within groups)."""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np

Z_95 = 1.959963984540054
BOOTSTRAP_SAMPLES = 2000
BOOTSTRAP_SEED = 20240917


def wilson_interval(successes: int, n: int, z: float = Z_95) -> tuple[float, float]:
    """Wilson score interval `(lo, hi)` of a proportion, in [0, 1]; `(nan, nan)` for n = 0."""
    if n <= 0:
        return math.nan, math.nan
    if not 0 <= successes <= n:
        raise ValueError(f"successes={successes} must be in 0..n={n}")
    p = successes / n
    z2 = z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def bootstrap_mean_interval(values: Sequence[float], *, samples: int = BOOTSTRAP_SAMPLES,
                            seed: int = BOOTSTRAP_SEED, level: float = 0.95) -> tuple[float, float]:
    """Percentile bootstrap interval of the mean of `values` (NaNs dropped); `(nan, nan)` if empty."""
    return bootstrap_group_mean_interval([values], samples=samples, seed=seed, level=level)


def bootstrap_group_mean_interval(groups: Sequence[Sequence[float]], *, samples: int = BOOTSTRAP_SAMPLES,
                                  seed: int = BOOTSTRAP_SEED, level: float = 0.95) -> tuple[float, float]:
    """Interval of the mean over groups of each group's mean, resampling within each group
    (a stratified bootstrap; one group is the plain bootstrap of the mean)."""
    arrays = [np.asarray(g, dtype=float) for g in groups]
    arrays = [a[np.isfinite(a)] for a in arrays]
    arrays = [a for a in arrays if len(a)]
    if not arrays:
        return math.nan, math.nan
    rng = np.random.default_rng(seed)
    stats = np.zeros(samples)
    for a in arrays:
        idx = rng.integers(0, len(a), size=(samples, len(a)))
        stats += a[idx].mean(axis=1)
    stats /= len(arrays)
    alpha = (1.0 - level) / 2.0
    lo, hi = np.quantile(stats, [alpha, 1.0 - alpha])
    return float(lo), float(hi)
