"""Batched SSIM matching scikit-image's `structural_similarity` defaults (7x7 uniform window,
K1 = 0.01, K2 = 0.03, sample covariance), for float images with data range 1.

With the default uniform window scikit-image averages the SSIM map over the pixels whose window
lies inside the image, which is exactly a 'valid' 7x7 mean filter, so the batched version below
reproduces it to float precision (checked against scikit-image in the tests). The window means
come from running sums (two cumsums), several times faster than a 7x7 average pool on the CPU,
and the statistics of a broadcast image (one preference for K candidates) are computed once.

`ssim_to_references` is the planner's NumPy version for K candidates against one reference per
ego: OpenCV's box filter gives the window means (a 'valid' mean is the centred mean at least 3
pixels from every edge), the formula runs in place on whole images, a block of egos at a time
(so that its arrays stay in cache), and only the valid pixels are averaged; several times faster than `ssim_batch` on the CPU
(`benchmarks/bench_ssim.py`).
`references` computes the reference side once, for a planner that scores several rounds of
candidates against the same preferences.
"""
from __future__ import annotations

from typing import NamedTuple

import cv2
import numpy as np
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


def _box_means(images: np.ndarray) -> np.ndarray:
    """Centred WIN x WIN means of every image `(..., H, W)` float32; valid at least WIN // 2
    pixels from each edge (the images are stacked, so rows near an edge mix neighbours)."""
    w = images.shape[-1]
    flat = np.ascontiguousarray(images).reshape(-1, w)
    return cv2.blur(flat, (WIN, WIN), borderType=cv2.BORDER_REFLECT).reshape(images.shape)


# candidate images scored together: one block's arrays stay in a core's cache (a chunk of ~250
# futures at once ran at 0.6x the speed; `benchmarks/bench_ssim.py`)
BLOCK_IMAGES = 32


class References(NamedTuple):
    """The reference side of `ssim_to_references`, computed once for any number of candidate sets:
    images `(B, H, W)` float32, their window means `(B, 1, H, W)` and SSIM's two reference terms."""

    images: np.ndarray
    means: np.ndarray
    luminance_den: np.ndarray   # uy^2 + c1
    contrast_den: np.ndarray    # var y + c2


def references(y: np.ndarray, data_range: float = 1.0) -> References:
    """Reference terms `(B, H, W)` for `ssim_to_references` (a planner scores several rounds of
    candidates against the same preferences)."""
    if y.ndim != 3:
        raise ValueError(f"need references (B, H, W), got {y.shape}")
    y = np.ascontiguousarray(y, dtype=np.float32)
    c1, c2 = (K1 * data_range) ** 2, (K2 * data_range) ** 2
    cov_norm = WIN * WIN / (WIN * WIN - 1.0)
    uy, uyy = _box_means(y)[:, None], _box_means(y * y)[:, None]
    return References(y, uy, uy * uy + c1, cov_norm * (uyy - uy * uy) + c2)


def _ssim_block(x: np.ndarray, ref: References, data_range: float) -> np.ndarray:
    """Mean SSIM `(b, K)` of one block of candidates `(b, K, H, W)` against `ref` (b egos): the
    formula in place on whole images, the valid pixels averaged."""
    h, w = x.shape[-2:]
    cov_norm = WIN * WIN / (WIN * WIN - 1.0)
    c1, c2 = (K1 * data_range) ** 2, (K2 * data_range) ** 2
    ux, uxx, uxy = _box_means(x), _box_means(x * x), _box_means(x * ref.images[:, None])
    uxuy = ux * ref.means
    uxy -= uxuy; uxy *= 2 * cov_norm; uxy += c2          # 2 cov(x, y) + c2
    uxuy *= 2; uxuy += c1                                # 2 ux uy + c1
    uxuy *= uxy
    np.multiply(ux, ux, out=ux)
    uxx -= ux; uxx *= cov_norm; uxx += ref.contrast_den  # var x + var y + c2
    ux += ref.luminance_den                              # ux^2 + uy^2 + c1
    ux *= uxx
    uxuy /= ux
    r = WIN // 2
    return uxuy[..., r:h - r, r:w - r].mean(axis=(-1, -2), dtype=np.float64).astype(np.float32)


def ssim_to_references(x: np.ndarray, y: np.ndarray | References, data_range: float = 1.0) -> np.ndarray:
    """Mean SSIM of candidates x `(B, K, H, W)` against references y `(B, H, W)` (or their
    `references(y)`) -> `(B, K)`, float32 inputs; equal to `ssim_batch(x, y[:, None])` up to float
    rounding. Scored in blocks of about `BLOCK_IMAGES` candidate images (whole egos)."""
    ref = y if isinstance(y, References) else references(np.asarray(y), data_range)
    if x.ndim != 4 or x.shape[0] != ref.images.shape[0] or x.shape[-2:] != ref.images.shape[-2:]:
        raise ValueError(f"need candidates (B, K, H, W) and references (B, H, W) of one size, "
                         f"got {x.shape} and {ref.images.shape}")
    h, w = x.shape[-2:]
    if min(h, w) < WIN:
        raise ValueError(f"SSIM needs images of at least {WIN} x {WIN} pixels, got {(h, w)}")
    B, K = x.shape[:2]
    x = np.ascontiguousarray(x, dtype=np.float32)
    out = np.empty((B, K), np.float32)
    per_block = max(1, BLOCK_IMAGES // max(K, 1))
    for lo in range(0, B, per_block):
        part = slice(lo, min(lo + per_block, B))
        out[part] = _ssim_block(x[part], References(*(a[part] for a in ref)), data_range)
    return out
