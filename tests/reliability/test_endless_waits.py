"""Nothing can hang a command (issue 32, endless waits): a never-ending weights file, a YAML alias
bomb or a pipe as a data file, a stuck agent in `evaluate`, a stopped `collect` worker. Each runs as
a real process under a timeout (and a memory cap), so the old behaviour fails the test instead of
hanging it."""
from __future__ import annotations

import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from support.cli_checks import CliResult, assert_one_line_error

MEMORY_CAP_BYTES = 6 << 30   # address space of each command: an expanding bomb fails, not the machine


def _capped() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP_BYTES, MEMORY_CAP_BYTES))


def run_capped(*argv: object, timeout_s: float = 120.0, env: dict[str, str] | None = None) -> CliResult:
    """`pml-sumo ARGV` as a real process under `timeout_s` and `MEMORY_CAP_BYTES` (a timeout fails the test)."""
    try:
        proc = subprocess.run([sys.executable, "-m", "pml_sumo.cli", *map(str, argv)], capture_output=True,
                              text=True, timeout=timeout_s, preexec_fn=_capped,
                              env={**os.environ, "PYTHONUNBUFFERED": "1", **(env or {})})
    except subprocess.TimeoutExpired:
        pytest.fail(f"pml-sumo {' '.join(map(str, argv))} still ran after {timeout_s:.0f} s")
    return CliResult(proc.returncode, proc.stdout, proc.stderr)


# -- a checkpoint's weights that never end, or are not what the card says ------------------------------
def _weights_symlink_to_dev_zero(m: Path) -> None:
    (m / "model.safetensors").unlink()
    (m / "model.safetensors").symlink_to("/dev/zero")


def _weights_one_byte_longer(m: Path) -> None:
    with open(m / "model.safetensors", "ab") as fh:
        fh.write(b"\0")


def _old_card_huge_sparse_weights(m: Path) -> None:
    card = json.loads((m / "card.json").read_text())
    card.pop("weights_bytes", None)                 # a card written before sizes were recorded
    (m / "card.json").write_text(json.dumps(card))
    with open(m / "model.safetensors", "r+b") as fh:
        fh.truncate(64 << 30)                       # 64 GiB of holes: hashing it would take minutes


WEIGHTS_CASES = {
    "dev_zero": (_weights_symlink_to_dev_zero, ("model.safetensors", "not a regular file")),
    "size_differs": (_weights_one_byte_longer, ("model.safetensors", "bytes, the card says")),
    "old_card_huge": (_old_card_huge_sparse_weights, ("model.safetensors", str(64 << 30), "more than")),
}


@pytest.mark.parametrize("name", list(WEIGHTS_CASES))
def test_weights_file_that_never_ends_is_refused_before_hashing(name, forward_ckpt, tiny_dataset, tmp_path):
    m = tmp_path / "model"
    shutil.copytree(forward_ckpt, m)
    card = json.loads((m / "card.json").read_text())
    assert card["weights_bytes"] == (m / "model.safetensors").stat().st_size   # recorded when saved
    WEIGHTS_CASES[name][0](m)
    result = run_capped("eval-forward", "--model", m, "--data", tiny_dataset, "--no-ceiling",
                        "--grid", tmp_path / "grid.png", timeout_s=90)
    assert_one_line_error(result, "eval-forward", *WEIGHTS_CASES[name][1])


# -- YAML data files: an alias bomb, a pipe --------------------------------------------------------------
# a billion laughs as YAML list items: anchors a..i, each of 9 aliases of the one before (9**9 strings under *i)
BOMB_ITEMS = (["- &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
              + [f"- &{chr(98 + k)} [{', '.join([f'*{chr(97 + k)}'] * 9)}]" for k in range(8)])


def _bomb_tracks_file(village_copy: Path, tmp_path: Path) -> Path:
    """The village's tracks file with a billion laughs (9**9 strings) as track A's description."""
    text = (village_copy.parent / "village.tracks.yaml").read_text()
    head = "laughs:\n" + "".join(f"  {line}\n" for line in BOMB_ITEMS)
    lines = text.splitlines()
    at = next(i for i, ln in enumerate(lines) if ln.strip().startswith("description:"))
    lines[at] = lines[at].split("description:")[0] + "description: *i"
    bomb = tmp_path / "bomb.tracks.yaml"
    bomb.write_text(head + "\n".join(lines) + "\n")
    return bomb


def test_alias_bomb_in_a_tracks_file_is_refused(village_copy, tmp_path):
    bomb = _bomb_tracks_file(village_copy, tmp_path)
    result = run_capped("show-town", village_copy, "--tracks", bomb, "-o", tmp_path / "town.png", timeout_s=90)
    assert_one_line_error(result, "show-town", str(bomb), "aliases")
    assert not (tmp_path / "town.png").exists()


def test_alias_bomb_in_a_matrix_file_is_refused(tmp_path):
    config = tmp_path / "matrix.yaml"
    config.write_text("tracks: [A]\ntowns:\n" + "".join(f"  {line}\n" for line in BOMB_ITEMS) + "  - *i\n")
    result = run_capped("evaluate", "--config", config, "--out", tmp_path / "out", "--no-progress", timeout_s=90)
    assert_one_line_error(result, "evaluate", str(config), "aliases")
    assert not (tmp_path / "out").exists()


def test_pipe_as_the_tracks_file_beside_a_net_is_refused(village_copy, tmp_path):
    net = tmp_path / "village.net.xml"
    shutil.copy(village_copy, net)
    fifo = tmp_path / "village.tracks.yaml"
    os.mkfifo(fifo)     # opening it for reading would wait for a writer forever
    result = run_capped("show-town", net, "-o", tmp_path / "town.png", timeout_s=90)
    assert_one_line_error(result, "show-town", str(fifo), "not a regular file")


# -- a stopped worker ----------------------------------------------------------------------------------
def test_a_task_that_stops_its_worker_twice_fails_naming_the_worker():
    from pml_sumo.errors import WorkerError
    from pml_sumo.utils.worker_processes import run_tasks

    t0 = time.monotonic()
    with pytest.raises(WorkerError, match=r"shard 1 failed 2 times; last: worker pid \d+ gave no sign of life"):
        run_tasks(signal.raise_signal, [signal.SIGSTOP], workers=1, describe=lambda t: "shard 1", stall_s=2.0,
                  poll_s=0.2)
    assert time.monotonic() - t0 < 60


def _children(pid: int) -> list[int]:
    try:
        return [int(p) for p in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]
    except OSError:
        return []


def _cmdline(pid: int) -> bytes:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return b""


def _wait_for(predicate, timeout_s: float = 120.0):
    t_end = time.monotonic() + timeout_s
    while time.monotonic() < t_end:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError("timed out waiting")


def test_collect_with_a_stopped_worker_replaces_it_and_finishes(tmp_path):
    from support.cli_checks import TINY_COLLECT

    out = tmp_path / "data"
    argv = list(TINY_COLLECT)
    for option, value in (("--workers", "2"), ("--pairs", "480")):
        argv[argv.index(option) + 1] = value
    proc = subprocess.Popen([sys.executable, "-m", "pml_sumo.cli", "collect", "--out", str(out), *argv],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PML_SUMO_WORKER_STALL_S": "5"})
    stopped = None
    try:
        _wait_for(lambda: list(out.glob("shard_*.npz")))       # the workers are past their start-up
        stopped = _wait_for(lambda: [w for w in _children(proc.pid) if b"spawn_main" in _cmdline(w)])[0]
        os.kill(stopped, signal.SIGSTOP)
        try:
            _, stderr = proc.communicate(timeout=240)
        except subprocess.TimeoutExpired:
            pytest.fail("collect still waits for its stopped worker after 240 s")
    finally:
        if proc.poll() is None:
            proc.kill()
        if stopped is not None and Path(f"/proc/{stopped}").exists():
            os.kill(stopped, signal.SIGKILL)
    assert proc.returncode == 0, stderr
    assert f"worker pid {stopped} gave no sign of life" in stderr and "re-running it" in stderr, stderr
    from pml_sumo.data.shards import load_arrays

    assert len(load_arrays(out, ("steering",))["steering"]) == 480


# -- a stuck agent in `evaluate` -----------------------------------------------------------------------
STUCK_AGENT = '''\
import time

from pml_sumo.agents.base import AgentBase, make_agent, register_agent


class Stuck(AgentBase):
    """Drives like mp, but its act() never returns."""

    inputs = frozenset({"speed", "map"})

    def __init__(self) -> None:
        self.inner = make_agent("mp")

    def reset(self, n_egos: int) -> None:
        self.inner.reset(n_egos)

    def act(self, obs):
        time.sleep(10 ** 6)


register_agent("stuck", Stuck, "test agent: blocks in act()", replace=True)
'''
STUCK_EVAL = ("--town", "village", "--track", "A", "--lane", "0", "--agent", "stuck", "--agent-module",
              "stuck_agent", "--workers", "1", "--no-progress")


def _stuck_env(tmp_path: Path) -> dict[str, str]:
    (tmp_path / "stuck_agent.py").write_text(STUCK_AGENT)
    return {"PYTHONPATH": os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")])}


def _gone(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] in ("Z", "X")
    except (OSError, IndexError):
        return True


def test_stuck_agent_becomes_a_timed_out_error_row_and_the_run_goes_on(tmp_path):
    from pml_sumo.eval.results import read_results

    out = tmp_path / "out"
    t0 = time.monotonic()
    result = run_capped("evaluate", "--out", out, *STUCK_EVAL, "--episode-timeout-s", "20", timeout_s=150,
                        env=_stuck_env(tmp_path))
    elapsed = time.monotonic() - t0
    assert "Traceback" not in result.stderr, result.stderr
    rows = read_results(out / "results.csv")
    assert len(rows) == 1 and rows.iloc[0]["outcome"] == "error", rows
    assert "timed out" in rows.iloc[0]["reason"] and "--episode-timeout-s" in rows.iloc[0]["reason"]
    assert result.code == 1 and "1 errors" in result.stdout, (result.code, result.stdout, result.stderr)
    assert elapsed < 120, elapsed   # about a minute on a busy machine: start-up, 20 s, no retry of a lone episode


def test_bad_episode_timeout_is_one_line(tmp_path):
    result = run_capped("evaluate", "--out", tmp_path / "out", *STUCK_EVAL, "--episode-timeout-s", "-1",
                        timeout_s=90, env=_stuck_env(tmp_path))
    assert_one_line_error(result, "evaluate", "-1", ">= 0")
    assert not (tmp_path / "out").exists()


def test_sigterm_of_evaluate_leaves_no_orphaned_worker(tmp_path):
    proc = subprocess.Popen([sys.executable, "-m", "pml_sumo.cli", "evaluate", "--out", str(tmp_path / "out"),
                             *STUCK_EVAL, "--episode-timeout-s", "0"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env={**os.environ, **_stuck_env(tmp_path)})
    worker = None
    try:
        worker = _wait_for(lambda: [w for w in _children(proc.pid) if b"spawn_main" in _cmdline(w)])[0]
        _wait_for(lambda: (tmp_path / "out" / "matrix.yaml").exists())    # the run has begun
        time.sleep(3.0)
        proc.send_signal(signal.SIGTERM)
        proc.communicate(timeout=60)
        _wait_for(lambda: _gone(worker), timeout_s=20)
    finally:
        if proc.poll() is None:
            proc.kill()
        if worker is not None and not _gone(worker):
            os.kill(worker, signal.SIGKILL)
