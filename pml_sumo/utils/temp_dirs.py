"""Temporary folders named by the process that made them, so that the next run can remove those a
killed process (SIGKILL, a full disk, a crash in a worker) left behind.

A folder is `$TMPDIR/pml_sumo_<kind>.<host>.<pid>.<random>`; `clean_stale_temp_dirs()` removes the
ones of this host whose pid no longer runs, and nothing else.
"""
from __future__ import annotations

import hashlib
import os
import re
import shutil
import socket
import tempfile
from pathlib import Path

_NAME_RE = re.compile(r"^pml_sumo_[a-z_]+\.([0-9a-f]{6})\.(\d+)\.")


def _host_tag() -> str:
    return hashlib.sha1(socket.gethostname().encode("utf-8")).hexdigest()[:6]


def temp_prefix(kind: str) -> str:
    """The name prefix of a temporary folder of `kind` made by this process."""
    return f"pml_sumo_{kind}.{_host_tag()}.{os.getpid()}."


def make_temp_dir(kind: str) -> str:
    """A new temporary folder (the caller removes it)."""
    return tempfile.mkdtemp(prefix=temp_prefix(kind))


def temp_directory(kind: str) -> tempfile.TemporaryDirectory[str]:
    """`tempfile.TemporaryDirectory` with this module's naming."""
    return tempfile.TemporaryDirectory(prefix=temp_prefix(kind))


def _pid_runs(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:   # another user's live process
        return True
    return True


def clean_stale_temp_dirs(root: str | os.PathLike[str] | None = None) -> list[Path]:
    """Remove the temporary folders under `root` (default: the temp dir) made on this host by
    processes that are gone; returns those removed. Errors (a folder removed meanwhile) are ignored."""
    root = Path(root if root is not None else tempfile.gettempdir())
    host, removed = _host_tag(), []
    try:
        entries = list(root.iterdir())
    except OSError:
        return removed
    for entry in entries:
        match = _NAME_RE.match(entry.name)
        if not match or match.group(1) != host or _pid_runs(int(match.group(2))):
            continue
        if entry.is_dir() and not entry.is_symlink():
            shutil.rmtree(entry, ignore_errors=True)
            removed.append(entry)
    return removed
