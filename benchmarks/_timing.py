"""Timing helper shared by the benchmark scripts (run as `python benchmarks/X.py`)."""
from __future__ import annotations

import time
from typing import Callable

import numpy as np

MIN_BLOCK_S = 0.25   # a block of calls lasts at least this long (more calls for fast functions)


def median_ms(fn: Callable[[], object], repeats: int = 20, blocks: int = 3) -> float:
    """Wall time of `fn()` in milliseconds: the median of `repeats` calls (more for a fast fn, so
    that a block lasts `MIN_BLOCK_S`), after one warm-up call, in each of `blocks` blocks, the
    lowest of those medians (bursts of load from other machines on this VM's host lift whole
    blocks; the lowest block median is the steadiest figure)."""
    fn()
    t = time.perf_counter()
    fn()
    repeats = max(repeats, int(MIN_BLOCK_S / max(time.perf_counter() - t, 1e-6)))
    medians = []
    for _ in range(blocks):
        times = []
        for _ in range(repeats):
            t = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t)
        medians.append(np.median(times))
    return float(min(medians) * 1000)
