"""A results folder belongs to one run at a time: `OUT/.lock` names its pid, host and command.

The lock file is created exclusively (`O_EXCL`). A second run on the folder is refused with the
holder named; a lock left by a process that no longer exists on this host is stale and taken over.
"""
from __future__ import annotations

import json
import os
import socket
import sys
import time
from pathlib import Path
from typing import Any

from pml_sumo.errors import LockedError

LOCK_FILE = ".lock"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # exists, owned by someone else
        return True
    return True


class RunLock:
    """Context manager holding `folder/.lock` for this process (the folder is created, and removed
    again on release if this lock created it and nothing else was written into it)."""

    def __init__(self, folder: str | os.PathLike[str]) -> None:
        self.folder = Path(folder)
        self.path = self.folder / LOCK_FILE
        self.held = False
        self.created = False

    def _record(self) -> dict[str, Any]:
        return {"pid": os.getpid(), "host": socket.gethostname(),
                "started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
                "command": " ".join(sys.argv)[:300]}

    def holder(self) -> dict[str, Any] | None:
        """The lock's record, or None if there is no lock (an unreadable lock counts as stale)."""
        try:
            data = json.loads(self.path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            return None
        except (OSError, ValueError):
            return {}
        return data if isinstance(data, dict) else {}

    def acquire(self) -> RunLock:
        self.created = not self.folder.exists()
        self.folder.mkdir(parents=True, exist_ok=True)
        for _ in range(3):
            try:
                fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
            except FileExistsError:
                held = self.holder()
                if held is None:
                    continue  # released meanwhile
                if self._is_live(held):
                    raise LockedError(f"{self.folder} is in use by pid {held.get('pid')} on host "
                                      f"{held.get('host')} since {held.get('started')} "
                                      f"({held.get('command', '')!s:.80}); wait for that run to finish or "
                                      f"choose another folder") from None
                self.path.unlink(missing_ok=True)   # stale: its process is gone
                continue
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                json.dump(self._record(), fh)
            self.held = True
            return self
        raise LockedError(f"{self.folder}: could not take {self.path} (another run keeps taking it)")

    @staticmethod
    def _is_live(held: dict[str, Any]) -> bool:
        pid = held.get("pid")
        if not isinstance(pid, int):
            return False
        if held.get("host") != socket.gethostname():
            return True    # another machine's run: it cannot be checked from here
        return pid != os.getpid() and _alive(pid)

    def release(self) -> None:
        if self.held:
            held = self.holder()
            if held and held.get("pid") == os.getpid():
                self.path.unlink(missing_ok=True)
            self.held = False
            if self.created and not any(self.folder.iterdir()):
                self.folder.rmdir()   # a run that failed before writing anything leaves no folder

    def __enter__(self) -> RunLock:
        return self.acquire()

    def __exit__(self, *exc: Any) -> None:
        self.release()
