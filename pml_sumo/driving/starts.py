"""Imperfect starts: a seeded lateral offset and heading error per episode.

An episode starts `lateral_offset_m ~ U(-lateral_max_m, +lateral_max_m)` to the left of its
track's first point (negative: right) and turned by `heading_error ~ U(-heading_max_deg,
+heading_max_deg)` counter-clockwise. The draw depends only on the seed and a key naming the
episode's start (town, track, lane, ...), not on the agent: every agent gets the same start.
For one seed and key the uniform draws are fixed, so a larger spread scales the same start.
`ideal` is the paper's start: on the centreline, heading along it.
"""
from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass

import numpy as np

from pml_sumo.errors import ConfigError

START_MODES = ("random", "ideal")
DEFAULT_LATERAL_MAX_M = 0.5
DEFAULT_HEADING_MAX_DEG = 3.0


@dataclass(frozen=True)
class StartSpread:
    """Half-widths of the uniform start distributions."""

    lateral_max_m: float = DEFAULT_LATERAL_MAX_M
    heading_max_deg: float = DEFAULT_HEADING_MAX_DEG

    def __post_init__(self) -> None:
        if not (math.isfinite(self.lateral_max_m) and 0.0 <= self.lateral_max_m <= 3.0):
            raise ConfigError(f"start lateral_max_m must be in [0, 3] m, got {self.lateral_max_m!r}")
        if not (math.isfinite(self.heading_max_deg) and 0.0 <= self.heading_max_deg <= 25.0):
            raise ConfigError(f"start heading_max_deg must be in [0, 25] deg, "
                              f"got {self.heading_max_deg!r}")


def start_errors(seed: int, key: str, spread: StartSpread, mode: str = "random") -> tuple[float, float]:
    """`(lateral_offset_m, heading_error_rad)` of one episode (zeros for `ideal`)."""
    if mode not in START_MODES:
        raise ConfigError(f"start {mode!r} is not one of {START_MODES}")
    if mode == "ideal":
        return 0.0, 0.0
    tag = int.from_bytes(hashlib.sha1(key.encode()).digest()[:8], "little")
    u = np.random.default_rng(np.random.SeedSequence([int(seed), tag, 0x57A27])).uniform(-1.0, 1.0, 2)
    return float(u[0] * spread.lateral_max_m), float(math.radians(u[1] * spread.heading_max_deg))
