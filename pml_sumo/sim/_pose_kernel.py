"""numba kernel of `pml_sumo.sim.pose.offset_along_heading` for `(B, 2)` points and `(B,)` headings
(imported on first use: numba is slow to load). The same operations, in the same order, as the
numpy formulation, one loop per vehicle instead of a handful of array operations (the
environments move few egos, where array overhead is most of the cost)."""
from __future__ import annotations

import math

import numba
import numpy as np


@numba.njit(cache=True, nogil=True)
def offset(xy, yaw, distance_m):  # pragma: no cover
    n = xy.shape[0]
    out = np.empty((n, 2))
    for b in range(n):
        out[b, 0] = xy[b, 0] + distance_m * math.cos(yaw[b])
        out[b, 1] = xy[b, 1] + distance_m * math.sin(yaw[b])
    return out
