"""Races on a results folder's lock: processes taking over a dead pid's lock at the same instant,
and a `.lock` that is a dangling symlink or a directory (issue 32, races)."""
from __future__ import annotations

import json
import multiprocessing as mp
import os
import socket
import subprocess

import pytest
from support.cli_checks import assert_one_line_error, run_cli

from pml_sumo.errors import PmlSumoError
from pml_sumo.utils.run_lock import LOCK_FILE, RunLock

TRIALS = 150
RACERS = 3


def _dead_pid() -> int:
    proc = subprocess.Popen(["true"])
    proc.wait()
    return proc.pid


def _racer(root: str, start: object, tried: object, results: object) -> None:
    """For each trial: wait for all racers, try the folder's lock, hold it until every racer has
    tried, then release; report how many trials this process held."""
    held = []
    for k in range(TRIALS):
        start.wait()
        lock = RunLock(os.path.join(root, f"t{k}"))
        try:
            lock.acquire()
        except PmlSumoError:
            lock = None
        tried.wait()
        if lock is not None:
            held.append(k)
            lock.release()
    results.put(held)


def test_racing_takeovers_of_a_stale_lock_never_give_two_holders(tmp_path):
    dead = _dead_pid()
    for k in range(TRIALS):
        folder = tmp_path / f"t{k}"
        folder.mkdir()
        (folder / "results.csv").write_text("x\n")   # a folder with work in it: never removed on release
        (folder / LOCK_FILE).write_text(json.dumps({"pid": dead, "host": socket.gethostname(), "started": "then"}))
    ctx = mp.get_context("fork")
    start, tried, results = ctx.Barrier(RACERS), ctx.Barrier(RACERS), ctx.Queue()
    procs = [ctx.Process(target=_racer, args=(str(tmp_path), start, tried, results)) for _ in range(RACERS)]
    for p in procs:
        p.start()
    held = [results.get(timeout=120) for _ in procs]
    for p in procs:
        p.join(timeout=30)
    counts = [sum(k in h for h in held) for k in range(TRIALS)]
    assert max(counts) == 1, f"{sum(c > 1 for c in counts)} of {TRIALS} trials had two or more holders"
    assert min(counts) == 1, "a trial where no racer took the stale lock"
    assert not any((tmp_path / f"t{k}" / LOCK_FILE).exists() for k in range(TRIALS))


def test_lock_released_meanwhile_is_taken_whole(tmp_path):
    """A holder that releases between a contender's open and flock leaves it an unlinked file: the
    contender must take the lock at the path, not the dead file."""
    first = RunLock(tmp_path / "f").acquire()
    second = RunLock(tmp_path / "f")
    fd = second._open()          # opened while `first` holds it
    first.release()
    assert not second._same_file(fd)
    os.close(fd)
    second.acquire()
    assert json.loads((tmp_path / "f" / LOCK_FILE).read_text())["pid"] == os.getpid()
    second.release()


@pytest.mark.parametrize("kind", ["dangling symlink", "directory"])
def test_lock_path_not_a_file_is_one_line_naming_it(tmp_path, kind):
    out = tmp_path / "results"
    out.mkdir()
    lock = out / LOCK_FILE
    if kind == "directory":
        lock.mkdir()
    else:
        lock.symlink_to(tmp_path / "nowhere")
    result = run_cli("evaluate", "--out", out, "--town", "village", "--track", "A", "--lane", "0",
                     "--agent", "mp", "--workers", "1", "--no-progress")
    assert_one_line_error(result, "evaluate", str(lock), kind.split()[-1])
    assert not (tmp_path / "nowhere").exists()
    assert sorted(p.name for p in out.iterdir()) == [LOCK_FILE]
