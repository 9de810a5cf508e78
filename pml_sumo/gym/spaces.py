"""Observation and action spaces of the environments (from an `ObservationFormat`)."""
from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from gymnasium import spaces

from pml_sumo.agents.policy import MAX_SPEED_M_S, ObservationFormat
from pml_sumo.driving.dynamics import saturated_steering
from pml_sumo.driving.interface import COMMANDS
from pml_sumo.errors import ConfigError


def observation_space(fmt: ObservationFormat) -> spaces.Space:
    """`Box(0, 255, (H, W, 1), uint8)`, or a `Dict` of it with speed (m/s) and the route command."""
    mask = spaces.Box(0, 255, fmt.mask_shape, dtype=np.uint8)
    if fmt.kind == "mask":
        return mask
    return spaces.Dict({"mask": mask,
                        "speed": spaces.Box(0.0, MAX_SPEED_M_S, (1,), dtype=np.float32),
                        "command": spaces.Discrete(len(COMMANDS))})


def action_space() -> spaces.Box:
    """Steering `Box(-1, 1, (1,), float32)`: negative left, positive right."""
    return spaces.Box(-1.0, 1.0, (1,), dtype=np.float32)


def steering_from(action: Any, n: int) -> np.ndarray:
    """`action` as `n` steering values `(n,)` float64: real, finite numbers, one per ego (values outside
    [-1, 1] are clipped, as the action space's bounds say); anything else is a ConfigError naming it."""
    expect = f"give {n} real steering value(s) in [-1, 1], an array of shape ({n},)"
    if action is None:
        raise ConfigError(f"action is None; {expect}")
    try:
        raw = np.asarray(action)
    except (TypeError, ValueError) as exc:   # ragged lists and the like
        raise ConfigError(f"action {action!r} is not an array of numbers ({exc}); {expect}") from None
    if raw.dtype == bool or raw.dtype.kind not in "iuf":
        kind = "complex" if raw.dtype.kind == "c" else f"of dtype {raw.dtype}"
        raise ConfigError(f"action {action!r} is {kind}, not real numbers; {expect}")
    if raw.size != n:
        raise ConfigError(f"action {action!r} has shape {raw.shape} ({raw.size} values); {expect}")
    steering = raw.astype(float).reshape(n)
    if not np.isfinite(steering).all():
        raise ConfigError(f"action {action!r} is not finite (NaN or inf); {expect}")
    return saturated_steering(steering)


def check_reset_options(options: Any) -> None:
    """`reset(options=...)`: None or an empty mapping (episodes are chosen in `gymnasium.make`)."""
    if options is None or (isinstance(options, Mapping) and not options):
        return
    raise ConfigError(f"reset(options={options!r}): no reset options are supported; choose towns, tracks and "
                      "lanes with gymnasium.make(..., town=, track=, lane=) and pass options=None")
