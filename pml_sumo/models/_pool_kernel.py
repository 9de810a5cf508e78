"""numba kernel of the encoder's 3x3, stride-2, padding-1 max pooling on bfloat16 channels-last
maps (imported on first use: numba is slow to load).

torch's CPU max pooling also computes the argmax indices; this loop keeps only the maxima. A
bfloat16 arrives as its 16-bit pattern: with the low 15 bits of negative values flipped
(`v ^ ((v >> 15) & 0x7FFF)`, its own inverse) the patterns order as the numbers do, so the
maxima are integer comparisons, which vectorise over the channels (a NaN is not propagated as
torch would; the model's maps hold none).
"""
from __future__ import annotations

import numba
import numpy as np

_SHIFT, _LOW_BITS, _LOWEST = np.int16(15), np.int16(0x7FFF), np.int16(-32768)


@numba.njit(cache=True, nogil=True)
def max_pool_3x3_s2(src, out):  # pragma: no cover
    """out[n, i, j, c] = max of src[n, r, q, c] over rows 2i-1..2i+1 and columns 2j-1..2j+1 inside
    the map, for src `(N, H, W, C)` and out `(N, (H+1)//2, (W+1)//2, C)` int16 (bfloat16 bits)."""
    n_img, h, w, ch = src.shape
    ho, wo = out.shape[1], out.shape[2]
    acc = np.empty((wo, ch), np.int16)
    for n in range(n_img):
        for i in range(ho):
            for j in range(wo):
                for c in range(ch):
                    acc[j, c] = _LOWEST
            for r in range(max(2 * i - 1, 0), min(2 * i + 2, h)):
                line = src[n, r]
                for j in range(wo):
                    for q in range(max(2 * j - 1, 0), min(2 * j + 2, w)):
                        for c in range(ch):
                            u = line[q, c]
                            k = u ^ ((u >> _SHIFT) & _LOW_BITS)
                            a = acc[j, c]
                            acc[j, c] = k if k > a else a
            row = out[n, i]
            for j in range(wo):
                for c in range(ch):
                    k = acc[j, c]
                    row[j, c] = k ^ ((k >> _SHIFT) & _LOW_BITS)
