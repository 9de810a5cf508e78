"""Batched SSIM matching scikit-image's `structural_similarity` defaults (7x7 uniform window,
K1 = 0.01, K2 = 0.03, sample covariance), for float images with data range 1.

With the default uniform window scikit-image averages the SSIM map over the pixels whose window
lies inside the image, which is exactly a 'valid' 7x7 mean filter, so the batched version below
reproduces it to float precision (checked against scikit-image in the tests). The window means
come from running sums (two cumsums), several times faster than a 7x7 average pool on the CPU,
and the statistics of a broadcast image (one preference for K candidates) are computed once.

`ssim_to_references` is the planner's version for K candidates against one reference per ego:
a numba kernel (`_ssim_kernel`) slides the window over each candidate and averages the formula
over the valid pixels in one pass; the reference side (OpenCV's box filter: a 'valid' mean is the
centred mean at least 3 pixels from every edge) is computed once by `references`, for a planner
that scores several rounds of candidates against the same preferences. Several times faster
than `ssim_batch` on the CPU (`benchmarks/bench_ssim.py`).
"""
from __future__ import annotations

from typing import NamedTuple

import cv2
import numpy as np
import torch
import torch.nn.functional as F

WIN = 7
K1, K2 = 0.01, 0.03
COV_NORM = WIN * WIN / (WIN * WIN - 1.0)   # sample covariance over a window


def _stabilisers(data_range: float) -> tuple[float, float]:
    """SSIM's c1 and c2 for images of this data range."""
    return (K1 * data_range) ** 2, (K2 * data_range) ** 2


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
    vx = COV_NORM * (uxx - ux * ux)
    vy = COV_NORM * (uyy - uy * uy)
    vxy = COV_NORM * (uxy - ux * uy)
    c1, c2 = _stabilisers(data_range)
    s = ((2 * ux * uy + c1) * (2 * vxy + c2)) / ((ux * ux + uy * uy + c1) * (vx + vy + c2))
    return s.mean(dim=(-1, -2)).expand(lead).contiguous()


def _box_means(images: np.ndarray) -> np.ndarray:
    """Centred WIN x WIN means of every image `(..., H, W)` float32; valid at least WIN // 2
    pixels from each edge (the images are stacked, so rows near an edge mix neighbours)."""
    w = images.shape[-1]
    flat = np.ascontiguousarray(images).reshape(-1, w)
    return cv2.blur(flat, (WIN, WIN), borderType=cv2.BORDER_REFLECT).reshape(images.shape)


class References(NamedTuple):
    """The reference side of `ssim_to_references`, computed once for any number of candidate sets:
    images `(B, H, W)` float32 and, over the valid pixels (whose window lies inside the image),
    their window means and SSIM's two reference terms `(B, H - 6, W - 6)`."""

    images: np.ndarray
    means: np.ndarray
    luminance_den: np.ndarray   # uy^2 + c1
    contrast_den: np.ndarray    # var y + c2


def references(y: np.ndarray, data_range: float = 1.0) -> References:
    """Reference terms `(B, H, W)` for `ssim_to_references` (a planner scores several rounds of
    candidates against the same preferences)."""
    if y.ndim != 3:
        raise ValueError(f"need references (B, H, W), got {y.shape}")
    h, w = y.shape[-2:]
    if min(h, w) < WIN:
        raise ValueError(f"SSIM needs images of at least {WIN} x {WIN} pixels, got {(h, w)}")
    y = np.ascontiguousarray(y, dtype=np.float32)
    c1, c2 = _stabilisers(data_range)
    r = WIN // 2
    valid = (slice(None), slice(r, h - r), slice(r, w - r))
    uy, uyy = _box_means(y)[valid], _box_means(y * y)[valid]
    return References(y, np.ascontiguousarray(uy), uy * uy + c1, COV_NORM * (uyy - uy * uy) + c2)


def ssim_to_references(x: np.ndarray, y: np.ndarray | References, data_range: float = 1.0) -> np.ndarray:
    """Mean SSIM of candidates x `(B, K, H, W)` against references y `(B, H, W)` (or their
    `references(y)`) -> `(B, K)`, float32 inputs; equal to `ssim_batch(x, y[:, None])` up to float
    rounding (a numba kernel, `_ssim_kernel`)."""
    from pml_sumo.utils._ssim_kernel import ssim_means

    ref = y if isinstance(y, References) else references(np.asarray(y), data_range)
    if x.ndim != 4 or x.shape[0] != ref.images.shape[0] or x.shape[-2:] != ref.images.shape[-2:]:
        raise ValueError(f"need candidates (B, K, H, W) and references (B, H, W) of one size, "
                         f"got {x.shape} and {ref.images.shape}")
    out = np.empty(x.shape[:2], np.float64)
    c1, c2 = _stabilisers(data_range)
    ssim_means(np.ascontiguousarray(x, dtype=np.float32), ref.images, ref.means, ref.luminance_den,
               ref.contrast_den, WIN, c1, c2, out)
    return out.astype(np.float32)
