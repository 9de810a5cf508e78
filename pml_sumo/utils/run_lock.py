"""A results folder belongs to one run at a time: `OUT/.lock` names its pid, host and command.

The lock is an exclusive `fcntl.flock` on `OUT/.lock`, held for the run's lifetime: it is atomic
and the kernel drops it when the holding process dies, so a lock file left by a dead process is
simply taken (no read-unlink-create race). A second run on the folder is refused with the holder
named. After taking the lock the file is checked to still be the one at the path (a holder that
released meanwhile unlinks it), else the take is retried. A record naming a live process of this
host that holds no flock (a run of an older version) or another host's run is respected too.
"""
from __future__ import annotations

import errno
import fcntl
import json
import os
import socket
import stat
import sys
import time
from pathlib import Path
from typing import Any

from pml_sumo.errors import ConfigError, LockedError

LOCK_FILE = ".lock"
_RECORD_WAIT_S = 1.0   # how long a refused run waits for a new holder to write its record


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
        self._fd: int | None = None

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

    def _open(self) -> int:
        """The lock file's descriptor (created if missing); a symlink or a non-file is refused."""
        try:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW | os.O_CLOEXEC, 0o644)
        except OSError as exc:
            if exc.errno == errno.ELOOP:
                raise ConfigError(f"{self.path} is a symlink, not a lock file; remove it "
                                  "(or choose another folder)") from None
            if exc.errno == errno.EISDIR:
                raise ConfigError(f"{self.path} is a directory, not a lock file; remove it "
                                  "(or choose another folder)") from None
            raise ConfigError(f"cannot open the lock file {self.path}: {exc.strerror}") from None
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            os.close(fd)
            raise ConfigError(f"{self.path} is not a regular file, not a lock file; remove it "
                              "(or choose another folder)")
        return fd

    def _same_file(self, fd: int) -> bool:
        try:
            st = os.stat(self.path, follow_symlinks=False)
        except FileNotFoundError:
            return False
        here = os.fstat(fd)
        return (st.st_dev, st.st_ino) == (here.st_dev, here.st_ino)

    def acquire(self) -> RunLock:
        self.created = not self.folder.exists()
        self.folder.mkdir(parents=True, exist_ok=True)
        for _ in range(50):
            fd = self._open()
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                os.close(fd)
                self._refuse(self._record_of_holder())
            if not self._same_file(fd):   # its holder released (unlinked) it meanwhile: take the new one
                os.close(fd)
                continue
            held = self.holder()
            if held and self._is_live(held):   # a live run that holds no flock (an older version)
                os.close(fd)
                self._refuse(held)
            os.ftruncate(fd, 0)
            os.pwrite(fd, json.dumps(self._record()).encode("utf-8"), 0)
            self._fd = fd
            self.held = True
            return self
        raise LockedError(f"{self.folder}: could not take {self.path} (other runs keep taking and releasing it)")

    def _record_of_holder(self) -> dict[str, Any]:
        """The flock holder's record; waits briefly for one that has not written it yet."""
        t_end = time.monotonic() + _RECORD_WAIT_S
        while True:
            held = self.holder()
            if held or time.monotonic() > t_end:
                return held or {}
            time.sleep(0.02)

    def _refuse(self, held: dict[str, Any]) -> None:
        raise LockedError(f"{self.folder} is in use by pid {held.get('pid')} on host "
                          f"{held.get('host')} since {held.get('started')} "
                          f"({held.get('command', '')!s:.80}); wait for that run to finish or "
                          f"choose another folder") from None

    @staticmethod
    def _is_live(held: dict[str, Any]) -> bool:
        pid = held.get("pid")
        if not isinstance(pid, int):
            return False
        if held.get("host") != socket.gethostname():
            return True    # another machine's run: it cannot be checked from here
        return pid != os.getpid() and _alive(pid)

    def release(self) -> None:
        if self.held and self._fd is not None:
            if self._same_file(self._fd):
                self.path.unlink(missing_ok=True)   # unlinked while still held: no one takes a dead file
            os.close(self._fd)
            self._fd = None
            self.held = False
            if self.created and not any(self.folder.iterdir()):
                self.folder.rmdir()   # a run that failed before writing anything leaves no folder

    def __enter__(self) -> RunLock:
        return self.acquire()

    def __exit__(self, *exc: Any) -> None:
        self.release()
