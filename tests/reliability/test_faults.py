"""Faults and interruptions: a killed collector worker, a worker that always fails, two runs on one
results folder, stale locks, `pml_sumo.evaluate()` from an unguarded script, resumes with other
data, and Ctrl-C."""
from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from support.cli_checks import TINY_COLLECT, assert_one_line_error, run_cli, snapshot

from pml_sumo.errors import WorkerError
from pml_sumo.utils.run_lock import LOCK_FILE, RunLock
from pml_sumo.utils.worker_processes import run_tasks

EVAL_ONE = ("--town", "village", "--track", "A", "--lane", "0", "--agent", "mp", "--no-progress")


def _children(pid: int) -> list[int]:
    try:
        return [int(p) for p in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]
    except OSError:
        return []


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""


def _default_sigint() -> None:
    """In the child before exec: SIGINT back to its default. An ignored SIGINT is inherited across
    exec, and Python then installs no KeyboardInterrupt handler; something earlier in a full test
    run (Ray's driver, for one) can leave this process ignoring it."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _spawn_cli(*argv: object, env: dict[str, str] | None = None) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "pml_sumo.cli", *map(str, argv)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env={**os.environ, **(env or {})},
                            preexec_fn=_default_sigint)


def _wait_for(predicate, timeout_s: float = 120.0, poll_s: float = 0.05):
    t_end = time.monotonic() + timeout_s
    while time.monotonic() < t_end:
        value = predicate()
        if value:
            return value
        time.sleep(poll_s)
    raise AssertionError("timed out waiting")


# -- collector pool -------------------------------------------------------------------------------------
def test_killed_collector_worker_is_rerun_without_hanging(tiny_dataset, tmp_path):
    from pml_sumo.data.shards import load_arrays

    out = tmp_path / "data"
    argv = list(TINY_COLLECT)
    argv[argv.index("--workers") + 1] = "2"
    proc = _spawn_cli("collect", "--out", out, *argv)
    try:
        workers = _wait_for(lambda: [c for c in _children(proc.pid) if "spawn_main" in _cmdline(c)])
        os.kill(workers[0], signal.SIGKILL)   # busy from its start: its shard must be re-run
        stdout, stderr = proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, stderr
    assert "killed by signal 9" in stderr and "re-running it" in stderr, stderr
    a, b = load_arrays(out, ("obs", "steering")), load_arrays(tiny_dataset, ("obs", "steering"))
    assert np.array_equal(a["obs"], b["obs"]) and np.array_equal(a["steering"], b["steering"])
    assert not (out / LOCK_FILE).exists()


def test_a_task_that_kills_its_worker_twice_fails_naming_it():
    t0 = time.monotonic()
    with pytest.raises(WorkerError, match=r"shard 3 failed 2 times; last: worker pid \d+ died \(exit code 3\)"):
        run_tasks(os._exit, [3], workers=1, describe=lambda t: f"shard {t}")
    assert time.monotonic() - t0 < 60


def test_a_task_that_raises_twice_fails_with_its_error():
    done = []
    with pytest.raises(WorkerError, match="task 'x' failed 2 times; last: ValueError: invalid literal"):
        run_tasks(int, ["7", "x"], workers=1, describe=lambda t: f"task {t!r}",
                  on_done=lambda t, r: done.append(r))
    assert done == [7]   # one worker runs the tasks in order: the good one was reported first


# -- locks ----------------------------------------------------------------------------------------------
def test_second_run_on_one_out_is_refused_naming_the_holder(results_dir, tmp_path):
    r = tmp_path / "results"
    shutil.copytree(results_dir, r)
    proc = _spawn_cli("evaluate", "--out", r, *EVAL_ONE, "--seed", "1", "--seed", "2", "--workers", "1")
    try:
        _wait_for(lambda: (r / LOCK_FILE).exists())
        second = run_cli("evaluate", "--out", r, *EVAL_ONE, "--seed", "1", "--seed", "2", "--workers", "1")
        assert_one_line_error(second, "evaluate", f"in use by pid {proc.pid}", socket.gethostname())
        proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0
    from pml_sumo.eval.results import read_results

    rows = read_results(r / "results.csv")
    assert sorted(rows["seed"].tolist()) == [0, 1, 2]       # each episode ran once
    assert not (r / LOCK_FILE).exists()


def test_stale_lock_of_a_dead_process_is_taken_over(results_dir, tmp_path):
    r = tmp_path / "results"
    shutil.copytree(results_dir, r)
    dead = subprocess.Popen(["true"])
    dead.wait()
    (r / LOCK_FILE).write_text(json.dumps({"pid": dead.pid, "host": socket.gethostname(), "started": "then"}))
    result = run_cli("evaluate", "--out", r, *EVAL_ONE, "--workers", "1")
    assert result.code == 0, result.stderr
    assert "resuming" in result.stderr and not (r / LOCK_FILE).exists()


def test_live_lock_is_respected_and_left_alone(tmp_path):
    folder = tmp_path / "held"
    with RunLock(folder):
        record = (folder / LOCK_FILE).read_text()
        from pml_sumo.errors import LockedError

        child = subprocess.run([sys.executable, "-c", "from pml_sumo.utils.run_lock import RunLock; "
                                f"RunLock({str(folder)!r}).acquire()"], capture_output=True, text=True, timeout=60)
        assert child.returncode != 0 and LockedError.__name__ in child.stderr and str(os.getpid()) in child.stderr
        assert (folder / LOCK_FILE).read_text() == record
    assert not folder.exists()    # made by the lock, nothing written into it: removed again


# -- pml_sumo.evaluate() from a script --------------------------------------------------------------------
UNGUARDED = """\
import sys
import pml_sumo

with open(sys.argv[2], "a") as fh:      # runs once per execution of this file
    fh.write("ran\\n")
df = pml_sumo.evaluate(towns=["village"], tracks=["A"], lanes=[0], agents=[sys.argv[3]], seeds=[0, 1],
                       agent_modules=sys.argv[4:], out_dir=sys.argv[1], workers=2, progress=False)
print("outcomes", sorted(df["outcome"]))
"""

CRASHY = """\
import numpy as np
from pml_sumo.agents.base import register_agent
from pml_sumo.driving.interface import AgentBase


class Crashy(AgentBase):
    def act(self, obs):
        if obs.time_s > 0.3:
            raise RuntimeError("crashy agent gives up")
        return np.zeros(obs.n_egos)


register_agent("crashy", Crashy, "test agent that raises", replace=True)
"""


def _run_script(tmp_path: Path, agent: str, *modules: str) -> subprocess.CompletedProcess:
    (tmp_path / "script.py").write_text(UNGUARDED)
    (tmp_path / "crashy_agent.py").write_text(CRASHY)
    tmpdir = tmp_path / "tmp"
    tmpdir.mkdir()
    env = {**os.environ, "TMPDIR": str(tmpdir), "PYTHONPATH": os.pathsep.join(
        [str(tmp_path), os.environ.get("PYTHONPATH", "")])}
    return subprocess.run([sys.executable, str(tmp_path / "script.py"), str(tmp_path / "out"),
                           str(tmp_path / "ran.txt"), agent, *modules], capture_output=True, text=True,
                          timeout=300, env=env, cwd=tmp_path)


def test_evaluate_from_an_unguarded_script_runs_the_script_once(tmp_path):
    proc = _run_script(tmp_path, "mp")
    assert proc.returncode == 0, proc.stderr
    assert "outcomes ['success', 'success']" in proc.stdout
    assert (tmp_path / "ran.txt").read_text() == "ran\n"          # workers did not re-run the script
    assert not list((tmp_path / "out" / "errors").iterdir())
    assert not list((tmp_path / "tmp").iterdir())                  # no temporary folder left behind


def test_evaluate_whose_episodes_all_fail_exits_non_zero_with_worker_tracebacks(tmp_path):
    proc = _run_script(tmp_path, "crashy", "crashy_agent")
    assert proc.returncode != 0
    assert "EvaluationError: all 2 episodes failed" in proc.stderr and "crashy agent gives up" in proc.stderr
    errors = sorted((tmp_path / "out" / "errors").iterdir())
    assert len(errors) == 4                                         # two attempts per episode
    text = errors[0].read_text()
    assert "Traceback" in text and "crashy agent gives up" in text and "crashy_agent.py" in text
    assert (tmp_path / "ran.txt").read_text() == "ran\n"
    assert not list((tmp_path / "tmp").iterdir())


# -- resume safety --------------------------------------------------------------------------------------
TRAIN = ("--image-size", "32", "--width", "0.1", "--batch-size", "64", "--threads", "1")


def test_resume_with_other_data_or_without_optimizer_is_refused(tiny_dataset, tmp_path):
    run = tmp_path / "run"
    first = run_cli("train-forward", "--data", tiny_dataset, "--out", run, *TRAIN, "--epochs", "1")
    assert first.code == 0, first.stderr
    other = tmp_path / "other"
    shutil.copytree(tiny_dataset, other)
    csv = other / "shard_00000.csv"
    lines = csv.read_text().splitlines()
    header = lines[0].split(",")
    cells = lines[1].split(",")
    cells[header.index("deviation_m")] = "0.123"
    lines[1] = ",".join(cells)
    csv.write_text("\n".join(lines) + "\n")

    before = snapshot(run)
    refused = run_cli("train-forward", "--data", other, "--out", run, *TRAIN, "--epochs", "2")
    assert_one_line_error(refused, "train-forward", "other inputs", "data_fingerprint", "--force-resume")
    options = run_cli("train-forward", "--data", tiny_dataset, "--out", run, *TRAIN, "--epochs", "2", "--lr", "0.001")
    assert_one_line_error(options, "train-forward", "other inputs", "'lr'")
    assert snapshot(run) == before

    forced = run_cli("train-forward", "--data", other, "--out", run, *TRAIN, "--epochs", "2", "--force-resume")
    assert forced.code == 0, forced.stderr
    assert f"resuming {run} after epoch 1 of 2" in forced.stdout
    card = json.loads((run / "last" / "card.json").read_text())
    assert [h["epoch"] for h in card["history"]] == [1, 2] and card["data"]["dir"] == str(other)
    assert card["resumed_with"][0]["at_epoch"] == 1
    assert card["resumed_with"][0]["previous_data"]["dir"] == str(tiny_dataset)

    (run / "last" / "optimizer.safetensors").unlink()
    before = snapshot(run)
    no_opt = run_cli("train-forward", "--data", other, "--out", run, *TRAIN, "--epochs", "3")
    assert_one_line_error(no_opt, "train-forward", "optimizer.safetensors", "--force-resume")
    assert snapshot(run) == before


def test_collect_resume_says_so_and_refuses_other_options(tiny_dataset, tmp_path):
    out = tmp_path / "data"
    shutil.copytree(tiny_dataset, out)
    (out / "shard_00001.npz").unlink()
    resumed = run_cli("collect", "--out", out, *TINY_COLLECT)
    assert resumed.code == 0 and f"resuming {out}: 1 of 2 shards already collected" in resumed.stderr
    npz = out / "shard_00000.npz"
    npz.write_bytes(npz.read_bytes()[:3000])           # a shard cut short: collected again, not skipped
    again = run_cli("collect", "--out", out, *TINY_COLLECT)
    assert again.code == 0 and "collecting shard_00000 again" in again.stderr, again.stderr
    from pml_sumo.data.shards import load_arrays

    assert np.array_equal(load_arrays(out, ("obs",))["obs"], load_arrays(tiny_dataset, ("obs",))["obs"])
    before = snapshot(out)
    other = run_cli("collect", "--out", out, *TINY_COLLECT[:-2], "--seed", "6")
    assert_one_line_error(other, "collect", "other options", "'seed': (5, 6)")
    assert snapshot(out) == before


# -- Ctrl-C ---------------------------------------------------------------------------------------------
def test_ctrl_c_prints_one_line_and_exits_130_then_resumes(tmp_path):
    out = tmp_path / "results"
    # one episode per SUMO session, so that the run lasts several seconds and the interrupt lands in it
    argv = ("evaluate", "--out", out, *EVAL_ONE, *[x for s in range(12) for x in ("--seed", str(s))], "--workers", "1",
            "--max-egos", "1")
    proc = _spawn_cli(*argv)
    def rows_written() -> int:
        try:
            return max(len((out / "results.csv").read_text().splitlines()) - 1, 0)
        except OSError:
            return 0

    try:   # interrupt once the first episode is written: eleven sessions are still to run
        _wait_for(rows_written, poll_s=0.01)
        proc.send_signal(signal.SIGINT)
        _, stderr = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, stderr
    lines = [ln for ln in stderr.splitlines() if ln.strip()]
    assert lines[-1] == "pml-sumo evaluate: interrupted; rerun the same command to resume"
    assert "Traceback" not in stderr and not (out / LOCK_FILE).exists()
    again = run_cli(*argv)
    assert again.code == 0, again.stderr
    from pml_sumo.eval.results import final_rows, read_results

    assert len(final_rows(read_results(out / "results.csv"))) == 12
