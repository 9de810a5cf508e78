"""Spawned worker processes that never re-run the caller's script, and a task pool that survives a
dead worker.

`main_module_hidden()`: while worker processes start, `__main__` is replaced by an empty module, so
multiprocessing's spawn start method does not re-import the caller's script in each worker (an
unguarded script, without `if __name__ == "__main__":`, would otherwise run again in every worker).
Workers therefore only use importable code: task functions and objects from real modules.

`run_tasks(...)`: each task runs in one of `workers` processes; a worker that dies (killed, crashed)
or raises gets its task re-run once on a fresh worker; a second failure raises `WorkerError` naming
the task. The parent never blocks on a child without a timeout. A worker's fatal-signal traceback
(faulthandler) is kept and reported. A worker shows it is alive by a heartbeat (a thread renewing a
shared timestamp every second); one silent for `stall_s` (default `STALL_S`, or the environment
variable `PML_SUMO_WORKER_STALL_S`), e.g. stopped by SIGSTOP or frozen holding the GIL, is killed
and its task re-run like a dead worker's. Workers die with their parent (`die_with_parent`), so a
killed parent leaves no orphan.
"""
from __future__ import annotations

import ctypes
import faulthandler
import multiprocessing as mp
import os
import shutil
import signal
import sys
import threading
import time
import traceback
import types
from collections import deque
from contextlib import contextmanager
from dataclasses import dataclass
from multiprocessing.connection import wait as wait_ready
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence

from pml_sumo.errors import ConfigError, WorkerError
from pml_sumo.utils.deferred_signals import signals_deferred
from pml_sumo.utils.temp_dirs import clean_stale_temp_dirs, make_temp_dir


@contextmanager
def main_module_hidden() -> Iterator[None]:
    """Start processes inside this block: spawned children then do not import the caller's `__main__`."""
    main = sys.modules.get("__main__")
    sys.modules["__main__"] = types.ModuleType("__main__")
    try:
        yield
    finally:
        if main is not None:
            sys.modules["__main__"] = main


def check_importable(obj: Any, workers: int) -> None:
    """Refuse, before any work, an object worker processes would have to import from the caller's script."""
    if workers != 1 and getattr(obj, "__module__", None) == "__main__":
        name = getattr(obj, "__qualname__", repr(obj))
        raise ConfigError(f"{name} is defined in the running script (__main__), which worker processes do not "
                          "import; move it into a module of its own and import it from there, or use workers=1")


def enable_fault_log(path: str | None) -> Any:
    """In a worker: dump Python tracebacks of a fatal signal (SIGSEGV, SIGABRT, ...) into `path`."""
    if not path:
        return None
    fh = open(path, "w", encoding="utf-8")  # noqa: SIM115  (kept open for the process' lifetime)
    faulthandler.enable(file=fh, all_threads=False)
    return fh


def fault_log_tail(path: str | None, limit: int = 4000) -> str:
    """What a dead worker's fault log holds (its last `limit` characters), or ''."""
    try:
        text = Path(path).read_text(encoding="utf-8", errors="replace") if path else ""
    except OSError:
        return ""
    return text[-limit:].strip()


STALL_S = 120.0          # a busy worker without a heartbeat this long is stuck
STARTUP_GRACE_S = 300.0  # before its first heartbeat (imports, building a town), at least this long
STALL_ENV = "PML_SUMO_WORKER_STALL_S"
_PR_SET_PDEATHSIG = 1


def stall_limit_s(stall_s: float | None = None) -> float:
    """`stall_s`, else `$PML_SUMO_WORKER_STALL_S`, else `STALL_S` (seconds, > 0)."""
    if stall_s is None:
        text = os.environ.get(STALL_ENV, "")
        try:
            stall_s = float(text) if text else STALL_S
        except ValueError:
            raise ConfigError(f"{STALL_ENV}={text!r} is not a number of seconds (e.g. 600)") from None
    if not (stall_s > 0 and stall_s < float("inf")):
        raise ConfigError(f"worker stall limit {stall_s!r} s must be a positive finite number of seconds")
    return float(stall_s)


def die_with_parent(parent_pid: int) -> None:
    """In a worker: be killed when the parent process dies (Linux; elsewhere a no-op), so that a
    parent killed by a signal leaves no orphan behind."""
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):
            return
    if os.getppid() != parent_pid:   # the parent died before the line above
        os._exit(1)


def new_heartbeat(ctx: Any) -> Any:
    """A shared timestamp (monotonic seconds; 0 until the worker's first beat)."""
    return ctx.RawValue("d", 0.0)


def start_heartbeat(beat: Any, period_s: float = 1.0) -> None:
    """In a worker: a daemon thread renewing `beat` every `period_s` while the process runs."""
    def renew() -> None:
        while True:
            beat.value = time.monotonic()
            time.sleep(period_s)

    beat.value = time.monotonic()
    threading.Thread(target=renew, name="heartbeat", daemon=True).start()


def silent_for_s(beat: Any, started: float, stall_s: float) -> float | None:
    """Seconds a busy worker has been silent if that exceeds its limit (`stall_s` after a first beat,
    `max(stall_s, STARTUP_GRACE_S)` before it), else None."""
    now = time.monotonic()
    last = beat.value
    if last > 0.0:
        return now - last if now - last > stall_s else None
    return now - started if now - started > max(stall_s, STARTUP_GRACE_S) else None


def _task_worker(conn: Any, fn: Callable[[Any], Any], fault_log: str | None, beat: Any = None,
                 parent_pid: int | None = None) -> None:
    """Loop of a pool worker: receive a task, run `fn(task)`, send ("ok"|"error", payload)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)   # the parent decides when workers stop
    if parent_pid is not None:
        die_with_parent(parent_pid)
    if beat is not None:
        start_heartbeat(beat)
    enable_fault_log(fault_log)
    while True:
        try:
            task = conn.recv()
        except (EOFError, OSError):
            return
        except Exception:  # a task that cannot be unpickled here (e.g. an object of the caller's script)
            conn.send(("error", traceback.format_exc()))
            continue
        if task is None:
            return
        try:
            result = fn(task)
        except BaseException:  # report every failure of the task to the parent
            conn.send(("error", traceback.format_exc()))
        else:
            conn.send(("ok", result))


@dataclass
class _Slot:
    process: Any
    conn: Any
    log: str
    beat: Any = None
    started: float = 0.0
    task: Any = None
    busy: bool = False


def run_tasks(fn: Callable[[Any], Any], tasks: Sequence[Any], workers: int, *,
              describe: Callable[[Any], str] = repr, on_done: Callable[[Any, Any], None] | None = None,
              on_retry: Callable[[Any, str], None] | None = None, retries: int = 1,
              poll_s: float = 1.0, stall_s: float | None = None) -> None:
    """Run `fn(task)` for every task in `workers` spawned processes; `on_done(task, result)` in the parent.

    fn must be a module-level function of an importable module (it is pickled by reference).
    stall_s: a busy worker without a heartbeat this long is killed (default `stall_limit_s()`).
    """
    stall_s = stall_limit_s(stall_s)
    ctx = mp.get_context("spawn")
    log_dir = make_temp_dir("workers")
    queue = deque(range(len(tasks)))       # positions in `tasks`
    failures: dict[int, int] = {}
    slots: list[_Slot] = []

    def spawn(k: int) -> _Slot:
        parent, child = ctx.Pipe(duplex=True)
        log = os.path.join(log_dir, f"worker{k}.log")
        beat = new_heartbeat(ctx)
        proc = ctx.Process(target=_task_worker, args=(child, fn, log, beat, os.getpid()), daemon=True,
                           name="pml-sumo-worker")
        with main_module_hidden():
            proc.start()
        child.close()
        return _Slot(proc, parent, log, beat, time.monotonic())

    def failed(slot: _Slot, reason: str) -> None:
        i = slot.task
        slot.task, slot.busy = None, False
        n = failures[i] = failures.get(i, 0) + 1
        if n > retries:
            raise WorkerError(f"{describe(tasks[i])} failed {n} times; last: {reason}")
        if on_retry:
            on_retry(tasks[i], reason)
        queue.appendleft(i)

    try:
        slots = [spawn(k) for k in range(max(1, min(workers, len(queue))))]
        n_spawned = len(slots)
        while queue or any(s.busy for s in slots):
            for s in slots:
                if not s.busy and queue:
                    s.task, s.busy = queue.popleft(), True
                    try:
                        s.conn.send(tasks[s.task])
                    except (BrokenPipeError, OSError):
                        pass  # the worker died before taking it: its sentinel reports the death below
            busy = [s for s in slots if s.busy]
            ready = set(wait_ready([s.conn for s in busy] + [s.process.sentinel for s in busy], timeout=poll_s))
            for k, s in enumerate(slots):
                if s.busy and s.conn not in ready and s.process.sentinel not in ready:
                    silent = silent_for_s(s.beat, s.started, stall_s)
                    if silent is None:
                        continue
                    s.process.kill()      # a stopped process dies of SIGKILL too
                    s.process.join(timeout=5.0)
                    reason = (f"worker pid {s.process.pid} gave no sign of life for {silent:.0f} s "
                              "(stopped or frozen; killed)")
                    s.conn.close()
                    slots[k] = spawn(n_spawned)
                    n_spawned += 1
                    slots[k].task, slots[k].busy = s.task, True
                    failed(slots[k], reason)
                    continue
                if not s.busy:
                    continue
                msg = None
                if s.conn in ready:
                    try:
                        msg = s.conn.recv()
                    except (EOFError, OSError):
                        msg = None
                if msg is not None:
                    status, payload = msg
                    if status == "ok":
                        i = s.task
                        s.task, s.busy = None, False
                        if on_done:
                            on_done(tasks[i], payload)
                    else:
                        lines = [ln for ln in str(payload).strip().splitlines() if ln.strip()]
                        failed(s, lines[-1].strip() if lines else "error")
                    continue
                s.process.join(timeout=5.0)
                code = s.process.exitcode
                how = f"killed by signal {-code}" if code is not None and code < 0 else f"exit code {code}"
                tail = fault_log_tail(s.log)
                reason = f"worker pid {s.process.pid} died ({how})" + (f"; {tail.splitlines()[-1]}" if tail else "")
                s.conn.close()
                slots[k] = spawn(n_spawned)
                n_spawned += 1
                slots[k].task, slots[k].busy = s.task, True  # hand the task to `failed` through the new slot
                failed(slots[k], reason)
    finally:
        with signals_deferred():   # a Ctrl-C now waits until the workers and their folder are gone
            for s in slots:
                try:
                    if s.busy:
                        s.process.terminate()
                    else:
                        s.conn.send(None)
                except (OSError, BrokenPipeError):
                    pass
            for s in slots:
                s.process.join(timeout=5.0)
                if s.process.is_alive():
                    s.process.kill()
                    s.process.join(timeout=5.0)
                s.conn.close()
            shutil.rmtree(log_dir, ignore_errors=True)
            clean_stale_temp_dirs()   # what the workers killed here left behind
