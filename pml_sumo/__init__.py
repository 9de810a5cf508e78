"""pml_sumo: Perceptual Motor Learning lane keeping co-simulated with SUMO.

The top-level names are loaded lazily so that ``import pml_sumo`` has no side effects and stays cheap.
"""
from __future__ import annotations

from importlib import import_module
from pathlib import Path as _Path
from typing import Any

# In a source checkout the subpackages pml_sumo.renderers, pml_sumo.eval and pml_sumo.networks
# live in the sibling folders renderers/, eval/ and networks/ (pyproject.toml maps them when
# installing); make them importable from the checkout too, e.g. when it is the working directory.
_ROOT = _Path(__file__).resolve().parent.parent
if (_ROOT / "pyproject.toml").is_file() and (_ROOT / "renderers" / "__init__.py").is_file():
    __path__.append(str(_ROOT))  # noqa: F821  (package __path__)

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
