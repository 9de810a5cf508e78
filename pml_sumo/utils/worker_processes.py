"""Spawned worker processes that never re-run the caller's script, and a task pool that survives a
dead worker.

`main_module_hidden()`: while worker processes start, `__main__` is replaced by an empty module, so
multiprocessing's spawn start method does not re-import the caller's script in each worker (an
unguarded script, without `if __name__ == "__main__":`, would otherwise run again in every worker).
Workers therefore only use importable code: task functions and objects from real modules.

`run_tasks(...)`: each task runs in one of `workers` processes; a worker that dies (killed, crashed)
or raises gets its task re-run once on a fresh worker; a second failure raises `WorkerError` naming
the task. The parent never blocks on a child without a timeout. A worker's fatal-signal traceback
(faulthandler) is kept and reported.
"""
from __future__ import annotations

import faulthandler
import multiprocessing as mp
import os
import shutil
import signal
import sys
import tempfile
import traceback
import types
from collections import deque
from contextlib import contextmanager
from dataclasses import dataclass
from multiprocessing.connection import wait as wait_ready
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence

from pml_sumo.errors import ConfigError, WorkerError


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


def _task_worker(conn: Any, fn: Callable[[Any], Any], fault_log: str | None) -> None:
    """Loop of a pool worker: receive a task, run `fn(task)`, send ("ok"|"error", payload)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)   # the parent decides when workers stop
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
    task: Any = None
    busy: bool = False


def run_tasks(fn: Callable[[Any], Any], tasks: Sequence[Any], workers: int, *,
              describe: Callable[[Any], str] = repr, on_done: Callable[[Any, Any], None] | None = None,
              on_retry: Callable[[Any, str], None] | None = None, retries: int = 1,
              poll_s: float = 1.0) -> None:
    """Run `fn(task)` for every task in `workers` spawned processes; `on_done(task, result)` in the parent.

    fn must be a module-level function of an importable module (it is pickled by reference).
    """
    ctx = mp.get_context("spawn")
    log_dir = tempfile.mkdtemp(prefix="pml_sumo_workers_")
    queue = deque(range(len(tasks)))       # positions in `tasks`
    failures: dict[int, int] = {}
    slots: list[_Slot] = []

    def spawn(k: int) -> _Slot:
        parent, child = ctx.Pipe(duplex=True)
        log = os.path.join(log_dir, f"worker{k}.log")
        proc = ctx.Process(target=_task_worker, args=(child, fn, log), daemon=True, name="pml-sumo-worker")
        with main_module_hidden():
            proc.start()
        child.close()
        return _Slot(proc, parent, log)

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
                if not s.busy or (s.conn not in ready and s.process.sentinel not in ready):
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
