"""numba kernels that put sub-pixel phases in place (imported on first use: numba is slow to load).

torch's strided copies run these gathers at a fraction of memory speed (runs of 16-64 values
between jumps); these loops write each output row once, in order. bfloat16 arrives as its 16-bit
pattern (`tensor.view(torch.int16).numpy()`): a float32 is that pattern shifted up 16 bits.
"""
from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True, nogil=True)
def quad_phases_to_image(src, out):  # pragma: no cover
    """out[n, 2i + a, 2j + b, c] = src[n, i + a, j + b, (2a + b) C + c] for src `(N, h + 1, w + 1, 4C)`
    and out `(N, 2h, 2w, C)` (16-bit values, copied as they are)."""
    n_img, h2, w2, ch = out.shape
    for n in range(n_img):
        for r in range(h2):
            i, a = r >> 1, r & 1
            for q in range(w2):
                j, b = q >> 1, q & 1
                base = (2 * a + b) * ch
                for c in range(ch):
                    out[n, r, q, c] = src[n, i + a, j + b, base + c]


@numba.njit(cache=True, nogil=True)
def head_phases_to_image(src, out):  # pragma: no cover
    """out[n, 2i + a, 2j + b] = float32 of the bfloat16 src[n, i, j, 2a + b] for src `(N, h, w, 4)`
    int16 (bfloat16 bit patterns) and out `(N, 2h, 2w)` float32."""
    n_img, h2, w2 = out.shape
    bits = out.view(np.uint32)
    for n in range(n_img):
        for r in range(h2):
            i, a = r >> 1, r & 1
            for q in range(w2):
                bits[n, r, q] = np.uint32(np.uint16(src[n, i, q >> 1, 2 * a + (q & 1)])) << 16
