"""Output paths checked before any work starts: the format (by suffix) and a writable place."""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

from pml_sumo.errors import ConfigError


def _writable_ancestor(path: Path, what: str) -> None:
    """The nearest existing ancestor of `path` must be a writable folder (missing folders get made)."""
    parent = path.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise ConfigError(f"{what} {path}: {parent} is a file, not a folder")
    if not os.access(parent, os.W_OK):
        raise ConfigError(f"{what} {path}: folder {parent} is not writable")
    _probe_write(parent, path, what)


def _probe_write(folder: Path, path: Path, what: str) -> None:
    """Create and remove a file in `folder`: os.access says yes to root on a read-only file system."""
    try:
        fd, probe = tempfile.mkstemp(prefix=".pml_sumo_probe.", dir=folder)
    except OSError as exc:
        raise ConfigError(f"{what} {path}: cannot write in folder {folder} ({exc.strerror})") from None
    os.close(fd)
    os.unlink(probe)


def check_output_file(path: str | os.PathLike[str], suffixes: tuple[str, ...], what: str) -> Path:
    """`path` as a Path if it names a file of one of `suffixes` (e.g. ('.png',)) that can be written."""
    p = Path(path)
    if p.is_dir():
        raise ConfigError(f"{what} {p} is a folder; give a file name ending in {' or '.join(suffixes)}")
    if p.suffix.lower() not in suffixes:
        raise ConfigError(f"{what} {p} must end in {' or '.join(suffixes)} (got {p.suffix or 'no suffix'!r})")
    _writable_ancestor(p, what)
    return p


def check_output_dir(path: str | os.PathLike[str], what: str) -> Path:
    """`path` as a Path if it is a folder, or can be made one."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise ConfigError(f"{what} {p} is a file, not a folder")
    if p.is_dir():
        _probe_write(p, p, what)
    else:
        _writable_ancestor(p, what)
    return p
