"""pml_sumo: Perceptual Motor Learning lane keeping co-simulated with SUMO.

The top-level names are loaded lazily so that ``import pml_sumo`` has no side effects and stays cheap.
"""
from __future__ import annotations

from importlib import import_module
from typing import Any

__version__ = "0.1.0"

_LAZY = {
    "load_town": "pml_sumo.towns.town",
    "Town": "pml_sumo.towns.town",
    "known_towns": "pml_sumo.towns.town",
    "Track": "pml_sumo.towns.tracks",
    "evaluate": "pml_sumo.eval.api",
}

__all__ = sorted(_LAZY) + ["__version__"]


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'pml_sumo' has no attribute {name!r}")
    return getattr(import_module(module), name)
