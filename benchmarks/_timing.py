"""Timing helper shared by the benchmark scripts (run as `python benchmarks/X.py`)."""
from __future__ import annotations

import time
from typing import Callable

import numpy as np


def median_ms(fn: Callable[[], object], repeats: int = 20, blocks: int = 3) -> float:
    """Wall time of `fn()` in milliseconds: the median of `repeats` calls, after one warm-up call,
    in each of `blocks` blocks, the lowest of those medians (bursts of load from other machines on
    this VM's host lift whole blocks; the lowest block median is the steadiest figure)."""
    fn()
    medians = []
    for _ in range(blocks):
        times = []
        for _ in range(repeats):
            t = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t)
        medians.append(np.median(times))
    return float(min(medians) * 1000)
