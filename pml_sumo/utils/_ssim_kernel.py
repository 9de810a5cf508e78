"""numba kernel of the planner's SSIM (imported on first use: numba is slow to load).

For each candidate image it slides the 7x7 window down the rows (column sums of x, x^2 and x*y
updated by one row in and one row out) and across the columns, and averages the SSIM formula
over the valid pixels in the same pass: no full-size temporary arrays, so one ego's 21 candidates
cost a fraction of the NumPy / OpenCV formulation (`benchmarks/bench_ssim.py`). Sums in float64.
"""
from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True, nogil=True, fastmath={"reassoc", "contract"}, error_model="numpy")
def ssim_means(x, y, uy, luminance_den, contrast_den, win, c1, c2, out):  # pragma: no cover
    """out[b, k] = mean SSIM of x[b, k] `(H, W)` against y[b], given y's valid window means uy[b]
    and reference terms `(Hv, Wv)` (uy^2 + c1 and var y + c2), window `win`."""
    n_b, n_k, h, w = x.shape
    hv, wv = h - win + 1, w - win + 1
    inv_n = 1.0 / (win * win)
    cov_norm = win * win / (win * win - 1.0)
    col_x = np.empty(w)      # sums over the window's rows, per column
    col_xx = np.empty(w)
    col_xy = np.empty(w)
    run_x = np.empty(w + 1)  # running sums of those along the row
    run_xx = np.empty(w + 1)
    run_xy = np.empty(w + 1)
    for b in range(n_b):
        ref = y[b]
        for k in range(n_k):
            img = x[b, k]
            col_x[:] = 0.0
            col_xx[:] = 0.0
            col_xy[:] = 0.0
            for i in range(win):
                for j in range(w):
                    v = np.float64(img[i, j])
                    col_x[j] += v
                    col_xx[j] += v * v
                    col_xy[j] += v * ref[i, j]
            total = 0.0
            for i in range(hv):
                if i > 0:  # the window moves down a row
                    for j in range(w):
                        old = np.float64(img[i - 1, j])
                        new = np.float64(img[i + win - 1, j])
                        col_x[j] += new - old
                        col_xx[j] += new * new - old * old
                        col_xy[j] += new * ref[i + win - 1, j] - old * ref[i - 1, j]
                run_x[0] = 0.0
                run_xx[0] = 0.0
                run_xy[0] = 0.0
                for j in range(w):
                    run_x[j + 1] = run_x[j] + col_x[j]
                    run_xx[j + 1] = run_xx[j] + col_xx[j]
                    run_xy[j + 1] = run_xy[j] + col_xy[j]
                for j in range(wv):
                    ux = (run_x[j + win] - run_x[j]) * inv_n
                    m = uy[b, i, j]
                    vx = cov_norm * ((run_xx[j + win] - run_xx[j]) * inv_n - ux * ux)
                    vxy = cov_norm * ((run_xy[j + win] - run_xy[j]) * inv_n - ux * m)
                    total += ((2.0 * ux * m + c1) * (2.0 * vxy + c2)) / (
                        (ux * ux + luminance_den[b, i, j]) * (vx + contrast_den[b, i, j]))
            out[b, k] = total / (hv * wv)
