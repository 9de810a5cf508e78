"""The Ray backend: the same batches as the local pool, as Ray tasks (one CPU each).

`address=None` starts a local Ray instance (with `workers` CPUs if given) and shuts it down on
close; otherwise it joins the cluster at `address` (e.g. `auto` or `ray://head:10001`). Workers
return their outputs (rows and gzipped traces) to the driver, which alone writes the results
folder, so the cluster needs no shared file system. A task whose worker dies is not retried by
Ray; the driver records it and retries it once, like the local pool. `ray` is imported here only.
"""
from __future__ import annotations

import time
from typing import Any

from pml_sumo.eval.timeouts import SETUP_LIMIT_S
from pml_sumo.eval.worker import Batch, Completion, run_batch, worker_name

from pml_sumo.errors import ConfigError


def _run_remote(batch: Batch) -> tuple[str, list[Any]]:
    import ray

    # several nodes may share one host name: rows name the Ray node too
    name = f"node-{ray.get_runtime_context().get_node_id()[:8]}:{worker_name()}"
    return name, run_batch(batch, worker=name)

class RayBackend:
    """Batches as Ray tasks; `slots` = the cluster's CPUs (or `workers`)."""

    def __init__(self, address: str | None = None, workers: int | None = None) -> None:
        try:
            import ray  # lazy: Ray is an optional extra (pml-sumo[ray]) and slow to import
        except ImportError as exc:
            raise ConfigError("the ray backend needs Ray: pip install 'pml-sumo[ray]'") from exc
        self._ray = ray
        self._own = not ray.is_initialized()
        if self._own:
            kwargs: dict[str, Any] = dict(include_dashboard=False, log_to_driver=False,
                                          configure_logging=False)
            if address:
                kwargs["address"] = address
            elif workers:
                kwargs["num_cpus"] = workers
            try:
                ray.init(**kwargs)
            except Exception as exc:
                raise ConfigError(f"cannot start or reach Ray at {address or 'a local instance'}: "
                                  f"{exc}") from exc
        cpus = int(ray.cluster_resources().get("CPU", 1))
        self.slots = max(1, min(workers, cpus) if workers else cpus)
        self._task = ray.remote(num_cpus=1, max_retries=0)(_run_remote)
        self._refs: dict[Any, Batch] = {}
        self._deadlines: dict[Any, float] = {}

    @property
    def in_flight(self) -> int:
        return len(self._refs)

    def submit(self, batch: Batch, limit_s: float | None = None) -> None:
        """Submit `batch`; one still running `limit_s` plus `SETUP_LIMIT_S` after its submit is
        cancelled (its worker killed) and reported as timed out."""
        ref = self._task.remote(batch)
        self._refs[ref] = batch
        if limit_s is not None:
            self._deadlines[ref] = time.monotonic() + limit_s + SETUP_LIMIT_S

    def wait(self, timeout_s: float) -> list[Completion]:
        if not self._refs:
            return []
        ray = self._ray
        ready, _ = ray.wait(list(self._refs), num_returns=1, timeout=timeout_s)
        if ready:
            ready, _ = ray.wait(list(self._refs), num_returns=len(self._refs), timeout=0)
        done = self._cancel_overdue(set(ready))
        for ref in ready:
            batch = self._refs.pop(ref)
            self._deadlines.pop(ref, None)
            try:
                name, outputs = ray.get(ref)
            except ray.exceptions.RayTaskError as exc:
                done.append(Completion(batch, error=str(exc), worker="?"))
            except ray.exceptions.RayError as exc:  # worker or node died, object lost, ...
                done.append(Completion(batch, error=f"ray worker failed: {type(exc).__name__}: "
                                       f"{exc}", worker="?", worker_died=True))
            else:
                done.append(Completion(batch, outputs=outputs, worker=name))
        return done

    def _cancel_overdue(self, ready: set[Any]) -> list[Completion]:
        now, done = time.monotonic(), []
        for ref, deadline in list(self._deadlines.items()):
            if ref in ready or now <= deadline:
                continue
            batch = self._refs.pop(ref)
            del self._deadlines[ref]
            try:
                self._ray.cancel(ref, force=True)
            except Exception:  # finished meanwhile: its result is dropped, the batch re-run
                pass
            done.append(Completion(batch, error=f"timed out: {len(batch.scenarios)} episode(s) still running "
                                   f"{now - deadline:.0f} s past their limit (--episode-timeout-s plus "
                                   f"{SETUP_LIMIT_S:.0f} s of setup); the Ray task was cancelled",
                                   worker="?", worker_died=True, timed_out=True))
        return done

    def close(self) -> None:
        for ref in list(self._refs):
            try:
                self._ray.cancel(ref, force=True)
            except Exception:  # already finished or gone: nothing to cancel
                pass
        self._refs.clear()
        if self._own and self._ray.is_initialized():
            self._ray.shutdown()
