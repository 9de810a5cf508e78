"""Benchmark of the evaluation engine: many egos at once across workers, local pool vs Ray.

Builds `--egos` episodes (default 256) in one town by starting every track variant at offsets
along its first lane, so that `--egos / --workers` egos share each SUMO session and all run
concurrently; runs them through `run_matrix` (results written as usual) with each backend and
prints episodes/hour and ego-decisions/s (one decision = one agent step of one ego), wall time
including worker start-up.

    python benchmarks/bench_eval.py                   # 256 egos, mp, bridges, local and ray
    python benchmarks/bench_eval.py --egos 16 --backend local   # a quick smoke run
"""
from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np


def bench_scenarios(town_name: str, n_egos: int, n_sessions: int, agent: str,
                    offset_step_m: float = 8.0, device: str = "cpu",
                    agent_options: tuple[tuple[str, object], ...] = ()) -> list:
    """`n_egos` scenarios: `n_sessions` copies (seeds) of `n_egos / n_sessions` distinct starts."""
    from pml_sumo.eval.plan import MIN_START_GAP_M
    from pml_sumo.eval.scenario import Scenario

    from pml_sumo.scenario.town_cache import get_town

    town = get_town(town_name)
    per_session = n_egos // n_sessions
    starts: list[tuple[str, int, float]] = []
    points: list[np.ndarray] = []
    for track_id, track in town.tracks.items():
        for v in track.variants:
            for off in np.arange(0.0, 2000.0, offset_step_m):
                i0 = int(np.searchsorted(v.s_m, off))
                if i0 >= len(v.s_m) - 10:
                    break
                xy = v.centreline_xyz[i0, :2]
                if all(np.hypot(*(xy - p)) >= MIN_START_GAP_M for p in points):
                    points.append(xy)
                    starts.append((track_id, v.index, float(off)))
    if len(starts) < per_session:
        raise SystemExit(f"{town_name} offers only {len(starts)} distinct starts; need "
                         f"{per_session} per session (use more workers or another town)")
    options = ((("device", device),) if device != "cpu" else ()) + tuple(agent_options)
    return [Scenario(town_name, t, lane, agent, seed=s, start_offset_m=off, agent_options=options)
            for s in range(n_sessions) for t, lane, off in starts[:per_session]]


def numeric_header(options: dict) -> str:
    """The numeric path a learned agent takes with these options, and what the CPU can do."""
    import torch

    from pml_sumo.models.precision import numeric_support, resolve_precision

    asked = str(options.get("precision", "auto"))
    return (f"numeric path of learned agents: {resolve_precision(asked)} (asked {asked}); CPU "
            f"{numeric_support().label()}; torch {torch.__version__}; options "
            + (", ".join(f"{k}={v}" for k, v in options.items()) or "none"))


def run_once(backend: str, scenarios: list, workers: int, show_profile: bool = False) -> dict:
    from pml_sumo.eval.runner import profile_lines, run_matrix
    from pml_sumo.eval.scenario import Matrix

    per_session = len(scenarios) // workers
    matrix = Matrix(towns=(scenarios[0].town,), agents=(scenarios[0].agent,),
                    max_egos_per_session=per_session)
    with tempfile.TemporaryDirectory(prefix="bench_eval_") as tmp:
        t0 = time.perf_counter()
        df = run_matrix(matrix, Path(tmp), backend=backend, workers=workers, progress=False,
                        scenarios=scenarios, balance=False)
        wall = time.perf_counter() - t0
        profile = profile_lines(Path(tmp)) if show_profile else []
    steps = int(df["steps"].sum())
    return {"backend": backend, "episodes": len(df), "errors": int((df["outcome"] == "error").sum()),
            "egos_per_session": int(df["session_egos"].max()), "wall_s": wall,
            "episodes_per_hour": 3600.0 * len(df) / wall, "ego_decisions_per_s": steps / wall,
            "ego_steps": steps, "success": int(df["success"].sum()), "profile": profile}


def main() -> None:
    from pml_sumo.eval.backends import default_workers

    from pml_sumo.commands.arg_types import agent_option

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--town", default="bridges")
    p.add_argument("--agent", default="mp")
    p.add_argument("--egos", type=int, default=256)
    p.add_argument("--workers", type=int, default=default_workers())
    p.add_argument("--backend", choices=("local", "ray", "both"), default="both")
    p.add_argument("--profile", action="store_true", help="print where the workers' time went")
    p.add_argument("--device", default="cpu", help="where a learned planner imagines (cuda where torch sees a GPU)")
    p.add_argument("--agent-option", action="append", type=agent_option, default=[], metavar="KEY=VALUE",
                   help="keyword argument for the agent (repeatable), e.g. precision=fp32")
    args = p.parse_args()
    scenarios = bench_scenarios(args.town, args.egos, args.workers, args.agent, device=args.device,
                                agent_options=tuple(args.agent_option))
    print(f"{len(scenarios)} egos ({args.agent}) in {args.town}: {args.workers} workers x "
          f"{len(scenarios) // args.workers} egos per SUMO session, all concurrent")
    print(numeric_header(dict(args.agent_option)))
    backends = ("local", "ray") if args.backend == "both" else (args.backend,)
    for backend in backends:
        r = run_once(backend, scenarios, args.workers, args.profile)
        print(f"{backend:>5}: {r['episodes']} episodes ({r['errors']} errors, {r['success']} "
              f"success), {r['egos_per_session']} egos/session, {r['ego_steps']} ego-steps in "
              f"{r['wall_s']:.1f} s -> {r['episodes_per_hour']:.0f} episodes/h, "
              f"{r['ego_decisions_per_s']:.0f} ego-decisions/s")
        for line in r["profile"]:
            print("   ", line)


if __name__ == "__main__":
    main()
