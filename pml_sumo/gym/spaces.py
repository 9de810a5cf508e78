"""Observation and action spaces of the environments (from an `ObservationFormat`)."""
from __future__ import annotations

import numpy as np
from gymnasium import spaces

from pml_sumo.agents.policy import MAX_SPEED_M_S, ObservationFormat
from pml_sumo.driving.interface import COMMANDS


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
