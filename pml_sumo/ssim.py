"""Batched SSIM matching scikit-image's `structural_similarity` defaults (7x7 uniform window,
K1 = 0.01, K2 = 0.03, sample covariance), for float images with data range 1.

With the default uniform window scikit-image averages the SSIM map over the pixels whose window
lies inside the image, which is exactly a 'valid' 7x7 average pool, so the batched version below
reproduces it to float precision (checked against scikit-image in the tests).
"""
from __future__ import annotations

import torch
import torch.nn.functional as F

WIN = 7
K1, K2 = 0.01, 0.03


def ssim_batch(x: torch.Tensor, y: torch.Tensor, data_range: float = 1.0) -> torch.Tensor:
    """Mean SSIM per image pair: x, y `(..., H, W)` broadcastable -> `(...)`."""
    x, y = torch.broadcast_tensors(x, y)
    lead = x.shape[:-2]
    h, w = x.shape[-2:]
    x = x.reshape(-1, 1, h, w).float()
    y = y.reshape(-1, 1, h, w).float()
    pool = lambda t: F.avg_pool2d(t, WIN, stride=1)  # noqa: E731
    ux, uy = pool(x), pool(y)
    uxx, uyy, uxy = pool(x * x), pool(y * y), pool(x * y)
    cov_norm = WIN * WIN / (WIN * WIN - 1.0)
    vx = cov_norm * (uxx - ux * ux)
    vy = cov_norm * (uyy - uy * uy)
    vxy = cov_norm * (uxy - ux * uy)
    c1, c2 = (K1 * data_range) ** 2, (K2 * data_range) ** 2
    s = ((2 * ux * uy + c1) * (2 * vxy + c2)) / ((ux * ux + uy * uy + c1) * (vx + vy + c2))
    return s.mean(dim=(-1, -2, -3)).reshape(lead)
