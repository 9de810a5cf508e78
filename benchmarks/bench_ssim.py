"""SSIM scoring of one decision: the planner's `ssim_to_references`, running-sum window means and a 7x7 average pool.

Scores K = 21 imagined masks against one preference at 64 and 160 px, times the three
formulations side by side (lowest of three medians of 20 calls; `ssim_to_references`, the planner's, on NumPy
arrays: a numba kernel; `benchmarks/README.md` has its comparison with the OpenCV box-mean version of
commit 0f15779; `ssim_batch` and the average
pool on torch tensors), then the planner's scale (12 egos x 21 candidates at 64 px, per ego), and
prints each one's largest difference from scikit-image's `structural_similarity` on a few
random pairs.

    python benchmarks/bench_ssim.py
"""
from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F
from _timing import median_ms  # benchmarks/ is on the path when run as a script

from pml_sumo.utils.ssim import K1, K2, WIN, ssim_batch, ssim_to_references


def ssim_avg_pool(x: torch.Tensor, y: torch.Tensor) -> torch.Tensor:
    """The same SSIM with window means from `avg_pool2d` (the planner's formulation before)."""
    x, y = torch.broadcast_tensors(x, y)
    lead, (h, w) = x.shape[:-2], x.shape[-2:]
    x, y = x.reshape(-1, 1, h, w).float(), y.reshape(-1, 1, h, w).float()
    pool = lambda t: F.avg_pool2d(t, WIN, stride=1)  # noqa: E731
    ux, uy, uxx, uyy, uxy = pool(x), pool(y), pool(x * x), pool(y * y), pool(x * y)
    n = WIN * WIN / (WIN * WIN - 1.0)
    vx, vy, vxy = n * (uxx - ux * ux), n * (uyy - uy * uy), n * (uxy - ux * uy)
    c1, c2 = K1 ** 2, K2 ** 2
    s = ((2 * ux * uy + c1) * (2 * vxy + c2)) / ((ux * ux + uy * uy + c1) * (vx + vy + c2))
    return s.mean(dim=(-1, -2, -3)).reshape(lead)


def main() -> None:
    from skimage.metrics import structural_similarity

    torch.manual_seed(0)
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads, 21 candidates, one preference")
    for n in (64, 160):
        x, y = torch.rand(1, 21, n, n), (torch.rand(1, 1, n, n) > 0.5).float()
        xn, yn = x.numpy(), y[:, 0].numpy()
        t_cv = median_ms(lambda: ssim_to_references(xn, yn))
        t_new = median_ms(lambda: ssim_batch(x, y))
        t_old = median_ms(lambda: ssim_avg_pool(x, y))
        rng = np.random.default_rng(1)
        a = (rng.random((5, n, n)) > 0.5).astype(np.float32)
        b = np.clip(a + 0.4 * rng.standard_normal(a.shape), 0, 1).astype(np.float32)
        ref = np.array([structural_similarity(a[i], b[i], data_range=1.0) for i in range(5)])
        err = np.abs(ssim_batch(torch.from_numpy(a), torch.from_numpy(b)).numpy() - ref).max()
        err_cv = np.abs(ssim_to_references(a[:, None], b)[:, 0] - ref).max()
        print(f"{n:4d} px: the planner's {t_cv:.2f} ms, running sums {t_new:.2f} ms (x{t_new / t_cv:.1f}), "
              f"average pool {t_old:.2f} ms (x{t_old / t_cv:.1f}); max |difference| from scikit-image "
              f"{err_cv:.1e} (the planner's), {err:.1e} (running sums)")
    rng = np.random.default_rng(2)
    x, y = rng.random((12, 21, 64, 64), dtype=np.float32), rng.random((12, 64, 64), dtype=np.float32)
    print(f"planner scale (12 egos x 21 candidates, 64 px): {median_ms(lambda: ssim_to_references(x, y)) / 12:.3f} ms per ego")


if __name__ == "__main__":
    main()
