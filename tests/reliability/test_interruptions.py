"""Interrupted runs (issue 32): SIGTERM is handled as Ctrl-C (one line, exit 143, the results folder's
lock released, no temporary folder left), and the temporary folders of processes killed outright
(SIGKILL, a full disk) are removed when the next run starts: only those whose process is gone."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from support.cli_checks import run_cli_process


def _dead_pid() -> int:
    proc = subprocess.Popen([sys.executable, "-c", "pass"])
    proc.wait()
    return proc.pid


def test_stale_temp_folders_are_removed_at_start_up(tmp_path, monkeypatch):
    from pml_sumo.utils.temp_dirs import temp_prefix

    monkeypatch.setenv("TMPDIR", str(tmp_path))
    ours = temp_prefix("session")                      # pml_sumo_session.<host>.<pid>.
    host = ours.split(".")[1]
    dead = tmp_path / f"pml_sumo_session.{host}.{_dead_pid()}.abc"
    live = tmp_path / f"{ours}def"                      # this test's own pid: alive
    other_host = tmp_path / f"pml_sumo_session.{'0' if host[0] != '0' else '1'}{host[1:]}.{_dead_pid()}.ghi"
    unnamed = tmp_path / "pml_sumo_oldstyle_x1"
    for folder in (dead, live, other_host, unnamed):
        folder.mkdir()
        (folder / "session.rou.xml").write_text("<routes/>")
    same_name_file = tmp_path / f"pml_sumo_workers.{host}.{_dead_pid()}.jkl"
    same_name_file.write_text("not a folder")
    result = run_cli_process("info", timeout_s=120)
    assert result.code == 0, result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        p.name for p in (live, other_host, unnamed, same_name_file))


def _wait_for_rows(csv: Path, rows: int, proc: subprocess.Popen, timeout_s: float) -> None:
    t_end = time.monotonic() + timeout_s
    while time.monotonic() < t_end and proc.poll() is None:
        if csv.is_file() and len(csv.read_text().splitlines()) > rows:
            return
        time.sleep(0.2)
    raise AssertionError(f"no {rows} rows in {csv} within {timeout_s} s (exit {proc.poll()})")


def test_sigterm_mid_run_is_an_interrupt(tmp_path):
    from pml_sumo.utils.run_lock import RunLock

    out, tmpdir = tmp_path / "ev", tmp_path / "tmp"
    tmpdir.mkdir()
    proc = subprocess.Popen([sys.executable, "-m", "pml_sumo.cli", "evaluate", "--town", "village", "--agent", "mp",
                             "--workers", "1", "--out", str(out), "--no-progress"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env={**os.environ, "TMPDIR": str(tmpdir)})
    try:
        _wait_for_rows(out / "results.csv", 1, proc, timeout_s=120)
        proc.send_signal(signal.SIGTERM)
        _, stderr = proc.communicate(timeout=60)
    finally:
        proc.kill()
    lines = [ln for ln in stderr.splitlines() if ln.strip()]
    assert proc.returncode == 143, stderr
    assert "Traceback" not in stderr and lines[-1] == ("pml-sumo evaluate: terminated (SIGTERM); rerun the same "
                                                       "command to resume"), stderr
    assert list(tmpdir.iterdir()) == []                # the worker's SUMO folder and the logs are gone
    lock = RunLock(out).acquire()                      # released: a new run takes it at once
    lock.release()


def test_a_signal_during_clean_up_waits_until_it_is_done():
    """Ctrl-C (or SIGTERM) inside `signals_deferred` lets the block finish, then reaches its handler once;
    without the block it cuts the clean-up short (what left a worker folder behind)."""
    import pytest

    from pml_sumo.utils.deferred_signals import signals_deferred

    steps: list[str] = []
    seen: list[int] = []
    previous_int = signal.signal(signal.SIGINT, signal.default_int_handler)   # Python's Ctrl-C, whatever ran before
    previous_term = signal.signal(signal.SIGTERM, lambda signum, frame: seen.append(signum))
    try:
        with pytest.raises(KeyboardInterrupt):
            with signals_deferred():
                signal.raise_signal(signal.SIGINT)
                signal.raise_signal(signal.SIGINT)      # twice: delivered once
                steps.append("removed")
        assert steps == ["removed"]
        with pytest.raises(KeyboardInterrupt):
            signal.raise_signal(signal.SIGINT)
            steps.append("not reached")
        assert steps == ["removed"]

        with signals_deferred():
            signal.raise_signal(signal.SIGTERM)
            assert seen == []                         # held inside the block
        assert seen == [signal.SIGTERM]
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler   # handlers restored
    finally:
        signal.signal(signal.SIGINT, previous_int)
        signal.signal(signal.SIGTERM, previous_term)
