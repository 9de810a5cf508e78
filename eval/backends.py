"""Where batches run: a local pool of worker processes, or a Ray cluster (`eval.ray_backend`).

A backend takes batches (`submit`) while it has free slots and reports finished ones (`wait`) as
`Completion`s holding either the episode outputs or the error that ended the batch. A worker that
dies (killed, or SUMO crashed the process) fails only the batch it was running; the local pool
starts a replacement and goes on.
"""
from __future__ import annotations

import multiprocessing as mp
import os
import shutil
import signal
import socket
import time
import traceback
from dataclasses import dataclass, field
from multiprocessing.connection import wait as wait_ready
from typing import Any, Protocol

from pml_sumo.eval.ray_backend import RayBackend
from pml_sumo.eval.timeouts import SETUP_LIMIT_S
from pml_sumo.eval.worker import Batch, Completion, run_batch, worker_name

from pml_sumo.errors import ConfigError
from pml_sumo.utils.deferred_signals import signals_deferred
from pml_sumo.utils.temp_dirs import clean_stale_temp_dirs, make_temp_dir
from pml_sumo.utils.worker_processes import die_with_parent, enable_fault_log, fault_log_tail, main_module_hidden

BACKENDS = ("local", "ray")


class Backend(Protocol):
    slots: int

    @property
    def in_flight(self) -> int: ...

    def submit(self, batch: Batch, limit_s: float | None = None) -> None: ...

    def wait(self, timeout_s: float) -> list[Completion]: ...

    def close(self) -> None: ...


def check_backend_args(name: str, workers: int | None = None, address: str | None = None) -> None:
    """Refuse a backend name, worker count or address that `make_backend` would refuse (no side effects)."""
    if name not in BACKENDS:
        raise ConfigError(f"unknown backend {name!r}; valid: {', '.join(BACKENDS)}")
    if name == "local" and address:
        raise ConfigError("--address applies to the ray backend only")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or not 1 <= workers <= 512):
        raise ConfigError(f"workers must be an int in 1..512, got {workers!r}")


def make_backend(name: str, workers: int | None = None, address: str | None = None) -> Backend:
    """`local` (a process per core by default) or `ray` (on `address`, or a local instance)."""
    check_backend_args(name, workers, address)
    if name == "local":
        return LocalBackend(workers)
    return RayBackend(address=address, workers=workers)


def default_workers() -> int:
    """Every core this process may use."""
    try:
        return max(len(os.sched_getaffinity(0)), 1)
    except AttributeError:  # not on Linux
        return max(os.cpu_count() or 1, 1)


# -- local pool ------------------------------------------------------------------------------------
def _worker_main(conn: Any, fault_log: str | None = None, parent_pid: int | None = None) -> None:
    """Loop of a local worker: receive a batch, send ("started", batch_id, name, None) once its
    setup is done, run it, send ("ok"|"error", batch_id, name, payload)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)   # the driver decides when workers stop
    if parent_pid is not None:
        die_with_parent(parent_pid)
    enable_fault_log(fault_log)
    while True:
        try:
            batch = conn.recv()
        except (EOFError, OSError):
            return
        if batch is None:
            return
        try:
            outputs = run_batch(batch, on_started=lambda: conn.send(("started", batch.batch_id, worker_name(), None)))
        except BaseException:  # report every failure of the batch to the driver
            conn.send(("error", batch.batch_id, worker_name(), traceback.format_exc()))
        else:
            conn.send(("ok", batch.batch_id, worker_name(), outputs))


@dataclass
class _Worker:
    process: Any
    conn: Any
    batch: Batch | None = None
    name: str = field(default="")
    log: str = ""
    limit_s: float | None = None      # the batch's time after its setup (None: no limit)
    since: float = 0.0                # monotonic time of the submit, then of the setup's end
    started: bool = False             # the batch's setup is done


class LocalBackend:
    """A pool of `workers` spawned processes (default: every core), one libsumo each."""

    def __init__(self, workers: int | None = None) -> None:
        n = default_workers() if workers is None else workers
        if not (isinstance(n, int) and 1 <= n <= 512):
            raise ConfigError(f"workers must be an int in 1..512, got {workers!r}")
        self.slots = n
        self._ctx = mp.get_context("spawn")
        self._log_dir = make_temp_dir("eval_workers")
        self._n_spawned = 0
        self._workers = [self._spawn() for _ in range(n)]
        self.replaced = 0

    def _spawn(self) -> _Worker:
        parent, child = self._ctx.Pipe(duplex=True)
        log = os.path.join(self._log_dir, f"worker{self._n_spawned}.log")
        self._n_spawned += 1
        proc = self._ctx.Process(target=_worker_main, args=(child, log, os.getpid()), daemon=True,
                                 name="pml-sumo-eval-worker")
        with main_module_hidden():   # workers never re-run the caller's script
            proc.start()
        child.close()
        return _Worker(proc, parent, name=f"{socket.gethostname()}:{proc.pid}", log=log)

    @property
    def in_flight(self) -> int:
        return sum(w.batch is not None for w in self._workers)

    @property
    def worker_pids(self) -> list[int]:
        return [w.process.pid for w in self._workers]

    def busy_pids(self) -> dict[int, Batch]:
        """Pid of each busy worker and the batch it runs."""
        return {w.process.pid: w.batch for w in self._workers if w.batch is not None}

    def submit(self, batch: Batch, limit_s: float | None = None) -> None:
        """Run `batch` on a free worker; one still busy `limit_s` after its setup (or
        `SETUP_LIMIT_S` into it) is killed and replaced, the batch reported as timed out."""
        for w in self._workers:
            if w.batch is None:
                w.conn.send(batch)
                w.batch, w.limit_s, w.since, w.started = batch, limit_s, time.monotonic(), False
                return
        raise RuntimeError("LocalBackend.submit: no free worker (check in_flight < slots)")

    def wait(self, timeout_s: float) -> list[Completion]:
        busy = [w for w in self._workers if w.batch is not None]
        if not busy:
            return []
        ready = set(wait_ready([w.conn for w in busy] + [w.process.sentinel for w in busy],
                               timeout=timeout_s))
        done: list[Completion] = []
        for w in busy:
            batch = w.batch
            assert batch is not None
            if w.conn not in ready and w.process.sentinel not in ready:
                late = self._overdue(w)
                if late:
                    done.append(Completion(batch, error=late, worker=w.name, worker_died=True, timed_out=True))
                    self._replace(w, kill=True)
                continue
            msg = None
            if w.conn in ready:
                try:
                    msg = w.conn.recv()
                except (EOFError, OSError):
                    msg = None
            if msg is not None and msg[0] == "started":
                w.started, w.since = True, time.monotonic()
                continue
            if msg is not None:
                status, _bid, name, payload = msg
                w.batch = None
                done.append(Completion(batch, outputs=payload, worker=name) if status == "ok"
                            else Completion(batch, error=payload, worker=name))
                continue
            # no message: the process is gone (killed, or SUMO crashed it)
            w.process.join(timeout=5.0)
            code = w.process.exitcode
            how = (f"killed by signal {-code}" if code is not None and code < 0
                   else f"exit code {code}")
            tail = fault_log_tail(w.log)
            text = (f"worker {w.name} died ({how}) while running {len(batch.scenarios)} episode(s)"
                    + (f"\nthe worker's traceback (faulthandler):\n{tail}" if tail else ""))
            done.append(Completion(batch, error=text, worker=w.name, worker_died=True))
            self._replace(w)
        return done

    def _overdue(self, w: _Worker) -> str:
        """Why a busy worker's batch has run too long ('' if it has not)."""
        if w.limit_s is None:
            return ""
        ran = time.monotonic() - w.since
        n = len(w.batch.scenarios) if w.batch else 0
        if w.started and ran > w.limit_s:
            return (f"timed out: {n} episode(s) still running after {ran:.0f} s (limit {w.limit_s:.0f} s; "
                    f"--episode-timeout-s); worker {w.name} killed and replaced")
        if not w.started and ran > SETUP_LIMIT_S:
            return (f"timed out: the setup of {n} episode(s) (town, agent, SUMO) still running after {ran:.0f} s; "
                    f"worker {w.name} killed and replaced")
        return ""

    def _replace(self, w: _Worker, kill: bool = False) -> None:
        if kill:
            w.process.kill()
            w.process.join(timeout=5.0)
        w.conn.close()
        self._workers[self._workers.index(w)] = self._spawn()
        self.replaced += 1

    def close(self) -> None:
        """Stop the workers and remove their folder (a Ctrl-C or SIGTERM meanwhile waits until it is done)."""
        with signals_deferred():
            for w in self._workers:
                try:
                    if w.batch is None:
                        w.conn.send(None)
                    else:
                        w.process.terminate()
                except (OSError, BrokenPipeError):
                    pass
            for w in self._workers:
                w.process.join(timeout=5.0)
                if w.process.is_alive():
                    w.process.kill()
                    w.process.join(timeout=5.0)
                w.conn.close()
            self._workers = []
            shutil.rmtree(self._log_dir, ignore_errors=True)
            clean_stale_temp_dirs()   # what the workers killed here left behind
