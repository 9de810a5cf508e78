"""Keep freed memory in the process, so that per-step tensors do not page-fault afresh.

glibc hands allocations above a (dynamic) threshold to `mmap` and returns freed heap tops to the
system; a planner that allocates and frees megabytes of feature maps per decision then pays a
page fault per 4 KiB on every step. Raising the thresholds once per worker keeps that memory
(part of the planner speed-up that
`benchmarks/compare_with_commit.py 8cb3089 benchmarks/bench_eval.py --agent pml ...` measures).
"""
from __future__ import annotations

import ctypes
import ctypes.util

_M_TRIM_THRESHOLD, _M_TOP_PAD, _M_MMAP_THRESHOLD = -1, -2, -3
MMAP_THRESHOLD_BYTES = 32 << 20     # glibc's maximum on 64-bit systems
TRIM_THRESHOLD_BYTES = 1 << 30
TOP_PAD_BYTES = 64 << 20


def keep_freed_memory() -> bool:
    """Raise glibc's mmap and trim thresholds for this process; False where there is no glibc."""
    name = ctypes.util.find_library("c")
    if not name:
        return False
    try:
        libc = ctypes.CDLL(name)
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    ok = mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES)
    ok &= mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES)
    ok &= mallopt(_M_TOP_PAD, TOP_PAD_BYTES)
    return bool(ok)
