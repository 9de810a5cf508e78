"""Batched SSIM matching scikit-image's `structural_similarity` defaults (7x7 uniform window,
K1 = 0.01, K2 = 0.03, sample covariance), for float images with data range 1.

With the default uniform window scikit-image averages the SSIM map over the pixels whose window
lies inside the image, which is exactly a 'valid' 7x7 mean filter, so the batched version below
reproduces it to float precision (checked against scikit-image in the tests). The window means
come from running sums (two cumsums), several times faster than a 7x7 average pool on the CPU,
and the statistics of a broadcast image (one preference for K candidates) are computed once.
"""
from __future__ import annotations

import torch
import torch.nn.functional as F

WIN = 7
K1, K2 = 0.01, 0.03


def window_means(t: torch.Tensor) -> torch.Tensor:
    """Mean over every WIN x WIN window lying inside the image: `(..., H, W)` -> `(..., H-6, W-6)`."""
    c = F.pad(t.cumsum(-1), (1, 0))
    t = c[..., WIN:] - c[..., :-WIN]
    c = F.pad(t.cumsum(-2), (0, 0, 1, 0))
    return (c[..., WIN:, :] - c[..., :-WIN, :]) / (WIN * WIN)


def ssim_batch(x: torch.Tensor, y: torch.Tensor, data_range: float = 1.0) -> torch.Tensor:
    """Mean SSIM per image pair: x, y `(..., H, W)` broadcastable -> `(...)`."""
    lead = torch.broadcast_shapes(x.shape, y.shape)[:-2]
    if min(x.shape[-2:]) < WIN or min(y.shape[-2:]) < WIN:
        raise ValueError(f"SSIM needs images of at least {WIN} x {WIN} pixels, got {tuple(x.shape[-2:])}")
    x, y = x.float(), y.float()
    ux, uy = window_means(x), window_means(y)
    uxx, uyy, uxy = window_means(x * x), window_means(y * y), window_means(x * y)
    cov_norm = WIN * WIN / (WIN * WIN - 1.0)
    vx = cov_norm * (uxx - ux * ux)
    vy = cov_norm * (uyy - uy * uy)
    vxy = cov_norm * (uxy - ux * uy)
    c1, c2 = (K1 * data_range) ** 2, (K2 * data_range) ** 2
    s = ((2 * ux * uy + c1) * (2 * vxy + c2)) / ((ux * ux + uy * uy + c1) * (vx + vy + c2))
    return s.mean(dim=(-1, -2)).expand(lead).contiguous()
