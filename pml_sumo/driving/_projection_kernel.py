"""numba kernel of `ProgressTracker.project` (imported on first use: numba is slow to load).

The same windowed nearest-segment search as the numpy formulation, one loop per point instead of
a `(B, W)` array per operation: about 30x less time for 64 egos (`benchmarks/bench_bridge.py`).
Ties go to the first segment of the window, as `numpy.argmin` does.
"""
from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True, nogil=True)
def project_window(x, y, centre, first, last, half, ax, ay, abx, aby, inv_len2, s, seg_len):  # pragma: no cover
    n = x.shape[0]
    dev = np.empty(n)
    s_out = np.empty(n)
    offset = np.empty(n)
    for b in range(n):
        best = np.inf
        best_k = 0
        best_t = 0.0
        best_cross = 0.0
        for o in range(-half, half + 1):
            k = min(max(centre[b] + o, first[b]), last[b])
            apx = x[b] - ax[k]
            apy = y[b] - ay[k]
            t = (apx * abx[k] + apy * aby[k]) * inv_len2[k]
            t = min(max(t, 0.0), 1.0)
            dx = apx - t * abx[k]
            dy = apy - t * aby[k]
            d2 = dx * dx + dy * dy
            if d2 < best:
                best = d2
                best_k = k
                best_t = t
                best_cross = abx[k] * apy - aby[k] * apx
        d = np.sqrt(best)
        dev[b] = d
        s_out[b] = s[best_k] + best_t * seg_len[best_k]
        offset[b] = d if best_cross >= 0.0 else -d
    return dev, s_out, offset


@numba.njit(cache=True, nogil=True)
def project_near_hint(xy, hint, row_block, block_gap, s_global, first, last, half, ax, ay, abx, aby, inv_len2, s,
                      seg_len):  # pragma: no cover
    """`project_window` around the segment holding each point's hint arc length (found as
    `ProgressTracker._segment_at` finds it), for points `xy (B, 2)`."""
    n = xy.shape[0]
    centre = np.empty(n, np.int64)
    for b in range(n):
        k = np.searchsorted(s_global, hint[b] + row_block[b] * block_gap, side="right") - 1
        centre[b] = min(max(k, first[b]), last[b])
    return project_window(xy[:, 0], xy[:, 1], centre, first, last, half, ax, ay, abx, aby, inv_len2, s, seg_len)
