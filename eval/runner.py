"""Run a scenario matrix into a results folder: skip finished episodes, batch the rest, dispatch
them to a backend, append one row per episode as it finishes, retry failures once.

A batch that fails (its worker died, SUMO crashed, or the batch raised) costs only its own
episodes: each gets an `error` row (full text under `errors/`) and is retried once, alone in its
own session. Whatever finished before stays recorded, so an interrupted run resumes where it
stopped.
"""
from __future__ import annotations

import json
import os
import sys
import time
import warnings
from collections import deque
from pathlib import Path
from typing import Any, Callable

import yaml
from pml_sumo.eval.agents import available_agents, import_agent_modules
from pml_sumo.eval.backends import check_backend_args, make_backend
from pml_sumo.eval.plan import plan_batches
from pml_sumo.eval.results import ResultsStore, check_results_folder, final_rows, read_known_perturbations
from pml_sumo.eval.scenario import DEFAULT_AGENTS, Matrix, Scenario
from pml_sumo.eval.timeouts import batch_limit_s, check_episode_timeout
from pml_sumo.eval.track_record import check_resume, fingerprints, write_record
from pml_sumo.eval.worker import Batch, error_row
from tqdm.auto import tqdm

from pml_sumo.errors import ConfigError
from pml_sumo.scenario.town_cache import get_town, use_tracks_files
from pml_sumo.utils.deferred_signals import signals_deferred
from pml_sumo.utils.run_lock import RunLock

RowHook = Callable[[dict[str, Any]], None]


def resolve_agents(matrix: Matrix) -> list[str]:
    """The matrix's agents; the default set drops (with a warning) those not available yet."""
    import_agent_modules(matrix.agent_modules)
    use_tracks_files(dict(matrix.tracks_files))
    explicit = bool(matrix.agents)
    requested = matrix.agents or DEFAULT_AGENTS
    town = get_town((matrix.towns if matrix.lane_suite else matrix.corl_towns)[0])
    stray = [a for a, _ in matrix.agent_options if a not in requested]
    if stray:
        raise ConfigError(f"agent option(s) for {stray}, which the matrix does not run "
                          f"(agents: {', '.join(requested)}); add the agent or drop the option")
    agents = available_agents(requested, town, explicit,
                              {a: dict(o) for a, o in matrix.agent_options})
    if not agents:
        raise ConfigError(f"none of the agents {list(requested)} can run")
    return agents


def run_matrix(matrix: Matrix, out_dir: str | os.PathLike[str], *, backend: str = "local",
               workers: int | None = None, address: str | None = None, progress: bool = True,
               on_row: RowHook | None = None, agents: list[str] | None = None,
               scenarios: list[Scenario] | None = None, balance: bool = True,
               episode_timeout_s: float | None = None):
    """Run every unfinished episode of `matrix` into `out_dir`; returns the final rows
    (one per episode of the matrix, a `pandas.DataFrame`).

    on_row: called with each row right after it is written (progress hooks, tests).
    agents: the resolved agent list (default: `resolve_agents(matrix)`).
    scenarios: run these instead of the matrix's own (the matrix still gives the batch size and
    agent modules). balance: shrink batches to give every worker at least two; False keeps
    `matrix.max_egos_per_session` egos per session wherever the scenarios allow.
    episode_timeout_s: seconds each episode may run before its worker is killed and the episode
    recorded as timed out (None: scaled by track length and speed, see `eval.timeouts`; 0: never).
    A timed-out batch of one episode is not retried; a larger one's episodes are, one by one.
    """

    check_backend_args(backend, workers, address)   # before anything is written into out_dir
    episode_timeout_s = check_episode_timeout(episode_timeout_s)
    if scenarios is None:
        agents = agents if agents is not None else resolve_agents(matrix)
        scenarios = matrix.scenarios(agents)
    else:
        agents = sorted({s.agent for s in scenarios})
    if not scenarios:
        raise ConfigError("the matrix has no episode to run (every town, track and lane was skipped: "
                          "see the lines above); choose towns and tracks that exist")
    out = Path(out_dir)
    check_results_folder(out)          # a foreign or damaged folder is refused before the lock is taken
    lock = RunLock(out).acquire()      # one run per results folder
    try:
        store = ResultsStore(out).open()
    except BaseException:
        lock.release()
        raise
    try:
        finished = store.finished_ids()     # reads (and checks) results.csv before anything is written
        attempts = store.attempts()
        record = check_resume(out, fingerprints(scenarios, _variant), store.load())
        write_record(out, record)
        _write_matrix(out, matrix, agents)
        todo = [(sc, attempts.get(sc.episode_id, 0) + 1) for sc in scenarios
                if sc.episode_id not in finished]
        retry_from = {sc.episode_id: a for sc, a in todo}   # first attempt of this run
        n_done = len(scenarios) - len(todo)
        if n_done:   # said even without progress bars
            print(f"resuming {out}: {n_done} of {len(scenarios)} episodes already finished", file=sys.stderr)
        bar = tqdm(total=len(scenarios), initial=len(scenarios) - len(todo), unit="ep",
                   desc="evaluate", disable=not progress, dynamic_ncols=True)
        n_ok = n_err = 0
        if not todo:
            bar.close()
            return _final(final_rows, store, scenarios)
        be = make_backend(backend, workers, address)
        # said even without progress bars: what the run chose from the machine
        print(f"running {len(todo)} episodes on {be.slots} {backend} worker{'s' if be.slots != 1 else ''} "
              f"({'as asked' if workers else 'every core this process may use' if backend == 'local' else 'the cluster'}"
              f"), up to {matrix.max_egos_per_session} egos per SUMO session", file=sys.stderr)
        profile: dict[str, float] = {}
        t_run = time.perf_counter()
        try:
            queue = deque(plan_batches(todo, matrix.max_egos_per_session, be.slots if balance else None,
                                       matrix.agent_modules, tracks_files=matrix.tracks_files))
            n_retry = 0
            while queue or be.in_flight:
                while queue and be.in_flight < be.slots:
                    batch = queue.popleft()
                    be.submit(batch, batch_limit_s(batch.scenarios, episode_timeout_s, _track_length_m))
                for done in be.wait(timeout_s=1.0):
                    if done.error is None:
                        assert done.outputs is not None
                        for output in done.outputs:
                            if output.profile:
                                for key, value in output.profile.items():
                                    profile[key] = profile.get(key, 0.0) + value
                            row = dict(output.row)
                            row["worker"] = f"{backend}:{row['worker']}"
                            row["trace"] = store.write_trace(row["episode_id"], output.trace_csv_gz)
                            store.append(row)
                            n_ok += 1
                            bar.update(1)
                            if on_row:
                                on_row(row)
                        continue
                    summary = (done.error.splitlines()[0] if done.worker_died
                               else _summary(done.error))
                    size = len(done.batch.scenarios)
                    for sc, attempt in zip(done.batch.scenarios, done.batch.attempts):
                        reason = summary if size == 1 else f"{summary} (session of {size} egos)"
                        store.write_error(sc.episode_id, attempt, done.error)
                        row = error_row(sc, attempt, reason, f"{backend}:{done.worker}")
                        store.append(row)
                        if on_row:
                            on_row(row)
                        if attempt == retry_from[sc.episode_id] and not (done.timed_out and size == 1):
                            n_retry += 1
                            queue.append(Batch(f"retry{n_retry}", (sc,), (attempt + 1,),
                                               tuple(matrix.agent_modules), matrix.tracks_files))
                        else:
                            n_err += 1
                            bar.update(1)
                bar.set_postfix(ok=n_ok, errors=n_err, running=be.in_flight, refresh=False)
        finally:
            with signals_deferred():   # a Ctrl-C or SIGTERM now waits until the workers are stopped
                be.close()
                bar.close()
                if profile:
                    write_profile(out, profile, time.perf_counter() - t_run, be.slots, backend)
        if n_err:
            warnings.warn(f"{n_err} episode(s) failed twice; see {out / 'errors'}", stacklevel=2)
        return _final(final_rows, store, scenarios)
    finally:
        with signals_deferred():
            store.close()
            lock.release()


PROFILE_FILE = "profile.json"


def write_profile(out: Path, profile: dict[str, float], wall_s: float, slots: int, backend: str) -> None:
    """`OUT/profile.json`: this run's seconds by part summed over its batches, its wall time and slots."""
    body = {"backend": backend, "slots": slots, "wall_s": wall_s, "parts_s": profile}
    tmp = out / (PROFILE_FILE + ".tmp")
    tmp.write_text(json.dumps(body, indent=2) + "\n")
    os.replace(tmp, out / PROFILE_FILE)


def profile_lines(out: Path) -> list[str]:
    """Where the last run's time went: each part's share of the workers' time and per ego-step."""
    path = Path(out) / PROFILE_FILE
    if not path.is_file():
        return [f"no profile in {out} (written by runs that finished at least one batch)"]
    body = json.loads(path.read_text())
    parts = dict(body["parts_s"])
    steps = max(parts.pop("ego_steps", 0.0), 1.0)
    busy = sum(v for k, v in parts.items() if not k.startswith("agent."))
    lines = [f"profile of the last run ({body['backend']}, {body['slots']} workers, {body['wall_s']:.1f} s wall, "
             f"{int(steps)} ego-steps: {steps / max(body['wall_s'], 1e-9):.0f} ego-decisions/s)"]
    for key, value in parts.items():
        name = f"  {key.removesuffix('_s')}" if key.startswith("agent.") else key.removesuffix("_s")
        lines.append(f"  {name:24s} {value:9.2f} s  {100 * value / max(busy, 1e-9):5.1f} %  "
                     f"{1e3 * value / steps:8.3f} ms per ego-step")
    return lines


def _final(final_rows: Callable, store: Any, scenarios: list[Scenario]):
    df = final_rows(store.load())
    ids = {s.episode_id for s in scenarios}
    return df[df["episode_id"].isin(ids)].reset_index(drop=True)


def _variant(sc: Scenario) -> Any:
    """The track variant an episode drives (of its town as given; a lane-width copy is derived from it)."""
    return get_town(sc.town).variant(sc.track, sc.lane)


def _track_length_m(sc: Scenario) -> float:
    """The length an episode drives (its track variant after its start offset), for its time limit."""
    return _variant(sc).length_m - sc.start_offset_m


def _summary(error: str) -> str:
    lines = [ln.strip() for ln in error.strip().splitlines() if ln.strip()]
    return lines[-1][:300] if lines else "unknown error"


def _write_matrix(out: Path, matrix: Matrix, agents: list[str]) -> None:
    data = matrix.to_dict()
    data["agents"] = list(agents)
    tmp = out / "matrix.yaml.tmp"
    tmp.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    os.replace(tmp, out / "matrix.yaml")
    # every perturbation ever run into this folder, by name (the report's legend)
    known_path = out / "perturbations.yaml"
    known = read_known_perturbations(out)
    for p in data["perturbations"]:
        known[p["name"]] = {k: v for k, v in p.items() if k != "name"}
    tmp = out / "perturbations.yaml.tmp"
    tmp.write_text(yaml.safe_dump(known, sort_keys=True), encoding="utf-8")
    os.replace(tmp, known_path)
