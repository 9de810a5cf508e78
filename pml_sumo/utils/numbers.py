"""Checks of numbers users give (seeds, thread counts, learning rates): ConfigError naming the value."""
from __future__ import annotations

import math

from pml_sumo.errors import ConfigError

MAX_SEED = 2**32 - 1   # numpy and SUMO take seeds 0 .. 2**32 - 1
MAX_LR = 1.0


def check_seed(value: object, what: str = "seed") -> int:
    """`value` as a seed: an integer 0 .. 2**32 - 1."""
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= MAX_SEED:
        raise ConfigError(f"{what} {value!r} is out of range; give an integer 0..{MAX_SEED}")
    return value


def check_threads(value: object, what: str = "threads") -> int:
    """`value` as a thread count: 0 (torch's choice) or a positive integer."""
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise ConfigError(f"{what}={value!r}: give 0 (torch's choice) or a positive number of threads")
    return value


def check_lr(value: object, what: str = "lr") -> float:
    """`value` as a learning rate: a finite number in (0, 1]."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not (math.isfinite(value) and 0.0 < value <= MAX_LR):
        raise ConfigError(f"{what}={value!r} is out of range; give a learning rate in (0, {MAX_LR:g}], e.g. 1e-4")
    return float(value)
