"""How long a batch of episodes may run before its worker is taken to be stuck.

An episode's default limit is `DEFAULT_FACTOR` times the simulated time its track takes at its
speed plus `DEFAULT_MARGIN_S` (a slow agent's decisions cost wall time per simulated second); a
batch (one SUMO session, its egos stepped one after another) gets the sum of its episodes'
limits, counted from the end of its setup (town, agent, SUMO start), which has `SETUP_LIMIT_S`
of its own. `--episode-timeout-s S` gives every episode S seconds instead; 0 disables the limits.
"""
from __future__ import annotations

import math
from typing import Any

from pml_sumo.errors import ConfigError

DEFAULT_FACTOR = 20.0        # wall seconds per simulated second of track, per ego
DEFAULT_MARGIN_S = 120.0     # per episode
SETUP_LIMIT_S = 900.0        # building the town and the agent, starting SUMO
MIN_SPEED_KMH = 1.0


def check_episode_timeout(value: Any) -> float | None:
    """None (the default limits), 0 (none) or a positive number of seconds."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
        raise ConfigError(f"episode timeout {value!r} must be a number of seconds >= 0 (0: no timeout)")
    return float(value)


def default_episode_limit_s(length_m: float, speed_kmh: float) -> float:
    """`DEFAULT_FACTOR` x the simulated time of `length_m` at `speed_kmh`, plus `DEFAULT_MARGIN_S`."""
    sim_s = max(length_m, 0.0) / (max(speed_kmh, MIN_SPEED_KMH) / 3.6)
    return DEFAULT_FACTOR * sim_s + DEFAULT_MARGIN_S


def batch_limit_s(scenarios: Any, episode_timeout_s: float | None, length_of: Any) -> float | None:
    """Seconds a batch of `scenarios` may run after its setup; None without a limit.
    length_of(scenario) -> its track's length in metres (used for the default limits)."""
    if episode_timeout_s == 0:
        return None
    if episode_timeout_s is not None:
        return episode_timeout_s * len(scenarios)
    return sum(default_episode_limit_s(length_of(sc), sc.perturbation.speed_kmh) for sc in scenarios)
