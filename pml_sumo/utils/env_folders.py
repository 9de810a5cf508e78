"""Folders named by environment variables (PML_SUMO_TOWNS, PML_SUMO_CACHE), checked when read."""
from __future__ import annotations

import os
from pathlib import Path

from pml_sumo.errors import ConfigError


def env_folder(var: str, default: Path) -> Path:
    """The folder `$var` names (else `default`); a path that exists but is no folder is refused."""
    text = os.environ.get(var, "")
    path = Path(text) if text else default
    if path.exists() and not path.is_dir():
        raise ConfigError(f"{var}={path} is a file, not a folder (unset {var} or point it to a folder)"
                          if text else f"{path} is a file, not a folder (set {var} to a folder)")
    return path


def cache_root() -> Path:
    """$PML_SUMO_CACHE, else ~/.cache/pml_sumo."""
    return env_folder("PML_SUMO_CACHE", Path.home() / ".cache" / "pml_sumo")
