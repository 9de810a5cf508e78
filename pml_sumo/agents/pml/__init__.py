"""The PML planner (moved from `pml_sumo/agents/pml.py`; split into modules next)."""
from __future__ import annotations

from pml_sumo.agents.pml.planner import *  # noqa: F401,F403
from pml_sumo.agents.pml.planner import (  # noqa: F401  (names `import *` leaves out)
    _as_float,
    _as_float_stack,
    _at_position,
    _assembled,
    _camera_planner,
    _horizon_of,
    _to_uint8,
    _town_prefs,
)
