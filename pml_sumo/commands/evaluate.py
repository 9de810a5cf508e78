"""`pml-sumo evaluate`: run a scenario matrix in parallel, resumable; optionally write the report."""
from __future__ import annotations

import argparse
import sys
import warnings
from pathlib import Path
from typing import Any

from pml_sumo.commands import arg_types
from pml_sumo.driving.motion import DYNAMICS
from pml_sumo.driving.speed_profile import SPEED_PROFILES
from pml_sumo.driving.starts import START_MODES
from pml_sumo.errors import ConfigError
from pml_sumo.eval.api import build_matrix
from pml_sumo.eval.generalisation import run_suite, suite_matrix
from pml_sumo.eval.report import limited_note, write_report
from pml_sumo.eval.runner import profile_lines, run_matrix
from pml_sumo.eval.scenario import (
    MATRIX_SUITES,
    PRESET_PERTURBATIONS,
    ROBUSTNESS_FAMILIES,
    Matrix,
    robustness_perturbations,
    suite_defaults,
)
from pml_sumo.eval.timeouts import check_episode_timeout
from pml_sumo.utils.output_paths import check_output_dir

NAME = "evaluate"
HELP = ("Batch lane-robustness evaluation: towns x tracks x lanes x agents x seeds x "
        "perturbations, one row per episode, resumable; --report writes tables and figures.")


def _option(text: str) -> tuple[str, str, object]:
    agent, sep, rest = text.partition(":")
    key, eq, value = rest.partition("=")
    if not sep or not eq or not agent or not key:
        raise argparse.ArgumentTypeError(f"agent options are AGENT:KEY=VALUE, got {text!r}")
    return agent, key, arg_types.option_value(value)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    m = parser.add_argument_group("matrix (overrides --config)")
    m.add_argument("--config", metavar="YAML", help="matrix config file (unknown keys are errors)")
    m.add_argument("--suite", choices=MATRIX_SUITES + ("validation", "test", "generalisation"), default=None,
                   help="a named suite: lane (the paper's table, default), corl2017, robustness "
                        f"({len(ROBUSTNESS_FAMILIES)} perturbation families x 5 severities on village and "
                        "bridges track B, 2 seeds: 16 episodes per agent and condition), validation (procedural "
                        "networks settings are chosen on; 'generalisation' is its former name) or test (the blind "
                        "set: other seeds and the bendy family; run once): mp and the agents on the tracks mp completes")
    m.add_argument("--family", action="append", dest="families", choices=tuple(ROBUSTNESS_FAMILIES),
                   metavar="NAME", help="with --suite robustness: only these families (repeatable; "
                                        f"default all: {', '.join(ROBUSTNESS_FAMILIES)})")
    m.add_argument("--dynamics", action="append", choices=DYNAMICS, default=None,
                   help="what moves the egos (repeatable: both give a side-by-side; default kinematic); "
                        "agents still imagine with the kinematic model")
    m.add_argument("--speed-profile", choices=SPEED_PROFILES, default=None,
                   help="constant speed (default) or slowed by the track's curvature (<= 3 m/s^2 lateral)")
    m.add_argument("--start", choices=START_MODES, default=None,
                   help="random (default): seeded offset within +-0.5 m and heading within +-3 deg per "
                        "episode; ideal: the paper's start on the centreline")
    m.add_argument("--town", action="append", dest="towns", metavar="NAME",
                   help="town (repeatable; default: highway mountain bridges village); also the CoRL2017 suite's towns")
    m.add_argument("--track", action="append", dest="tracks", metavar="ID",
                   help="track id (repeatable; default A B C); towns without it skip it, with a line each")
    m.add_argument("--tracks", action="append", dest="tracks_files", default=[], metavar="[TOWN=]FILE",
                   help="tracks file of a town (repeatable; FILE alone: of the only --town); towns without "
                        "a tracks file get tracks found on the fly")
    m.add_argument("--lane", action="append", dest="lanes", type=int, metavar="N",
                   help="lane variant (repeatable; default: all)")
    m.add_argument("--agent", action="append", dest="agents", metavar="NAME",
                   help="agent (repeatable; default mp pml oracle-pml pml-road oracle-pml-road bc, skipping unavailable)")
    m.add_argument("--agent-option", action="append", type=_option, default=[],
                   metavar="AGENT:KEY=VALUE",
                   help="keyword argument for one agent (repeatable; added to a --config file's agent_options)")
    m.add_argument("--agent-module", action="append", dest="agent_modules", metavar="MODULE",
                   help="import this module in every worker (it registers extra agents)")
    m.add_argument("--seed", action="append", dest="seeds", type=arg_types.seed, metavar="N",
                   help="seed (repeatable; default 0)")
    m.add_argument("--perturbation", action="append", dest="perturbations", metavar="SPEC",
                   help=f"preset ({', '.join(PRESET_PERTURBATIONS)}) or NAME:key=value,... "
                        "(repeatable; default none)")
    m.add_argument("--robustness", action="store_true",
                   help="add every preset perturbation to the matrix")
    m.add_argument("--corl", action="store_true",
                   help="add the CoRL2017-style suite (25 straight + 25 one-turn per small town)")
    m.add_argument("--no-lane-suite", action="store_true",
                   help="skip the lane suite (e.g. with --corl alone)")
    m.add_argument("--max-episodes", type=int, default=None, metavar="N",
                   help="run only the first N episodes of the matrix or suite, in its stable order (town, track, "
                        "lane, agent, seed, perturbation, dynamics): a cut-down run for smoke tests and "
                        "`tools/reproduce.py --quick`; recorded as max_episodes in OUT/matrix.yaml and named in "
                        "the report, so it is never taken for the full run (default: every episode)")
    m.add_argument("--max-egos", type=int, default=None, metavar="N",
                   help="most egos per SUMO session (default 16)")
    r = parser.add_argument_group("running")
    r.add_argument("--out", required=True, metavar="DIR", help="results folder (reruns resume)")
    r.add_argument("--backend", choices=("local", "ray"), default="local",
                   help="local process pool (default) or a Ray cluster")
    r.add_argument("--workers", type=int, default=None,
                   help="worker processes / Ray CPUs (default: every core)")
    r.add_argument("--address", default=None, help="Ray cluster address (default: start one)")
    r.add_argument("--episode-timeout-s", type=float, default=None, metavar="S",
                   help="seconds an episode may run before its worker is killed and replaced and the "
                        "episode recorded as an error row that says it timed out (default: 20 x the time "
                        "its track takes at its speed + 120 s; 0: no timeout)")
    r.add_argument("--report", default=None, metavar="DIR", help="write the report here")
    r.add_argument("--report-only", action="store_true",
                   help="only (re)write the report from the results in --out")
    r.add_argument("--no-plots", action="store_true", help="report tables without figures")
    r.add_argument("--no-progress", action="store_true", help="no progress bars")
    r.add_argument("--device", default="cpu", metavar="DEVICE",
                   help="where the learned planners imagine: cpu (default) or cuda / cuda:N where torch sees a "
                        "GPU (passed as the device option to every agent that takes one)")
    r.add_argument("--profile", action="store_true",
                   help="print where the run's time went (setup, SUMO, rendering, agent and its parts, bridge; "
                        "also kept in OUT/profile.json)")


def _with_device(matrix: Matrix, options: dict[str, dict[str, object]], device: str) -> dict[str, dict[str, object]]:
    """Agent options with `device` for every agent of the matrix whose factory takes one (the
    learned planners); an error when none does, or the device is not usable here."""
    from pml_sumo.agents.pml import planner_device
    from pml_sumo.eval.agents import agent_takes, import_agent_modules

    planner_device(device)
    import_agent_modules(matrix.agent_modules)
    takers = [a for a in matrix.agents if agent_takes(a, "device")]
    if not takers:
        raise ConfigError(f"--device {device}: none of the agents {list(matrix.agents)} imagines with a model")
    out = {a: dict(o) for a, o in options.items()}
    for agent in takers:
        out.setdefault(agent, {}).setdefault("device", device)
    return out


def _tracks_files(specs: list[str], towns: list[str]) -> dict[str, str]:
    """`--tracks` values as {town: file}; a bare FILE belongs to the only --town."""
    out: dict[str, str] = {}
    for spec in specs:
        town, eq, path = spec.partition("=")
        if not eq:
            if len(towns) != 1:
                raise ConfigError(f"--tracks {spec}: name the town (--tracks TOWN=FILE) when there is not "
                                  f"exactly one --town (got {towns or 'none'})")
            town, path = towns[0], spec
        if towns and town not in towns:
            raise ConfigError(f"--tracks {spec}: town {town!r} is not one of the --town values {towns}")
        out[town] = path
    return out


def _print_warning(message, category, filename, lineno, file=None, line=None) -> None:
    print(f"pml-sumo evaluate: warning: {message}", file=sys.stderr)


def run(args: argparse.Namespace) -> int:
    with warnings.catch_warnings():
        warnings.showwarning = _print_warning
        return _run(args)


def _run(args: argparse.Namespace) -> int:
    progress = not args.no_progress
    check_output_dir(args.out, "--out")
    check_episode_timeout(args.episode_timeout_s)
    if args.report:
        check_output_dir(args.report, "--report")
    if args.report_only:
        if not args.report:
            raise ConfigError("--report-only needs --report DIR")
        index = write_report(args.out, args.report, plots=not args.no_plots, progress=progress)
        print(f"report -> {index}")
        return 0
    tracks_files = ({t: str(Path(f).resolve()) for t, f in _tracks_files(args.tracks_files, args.towns or []).items()}
                    if args.tracks_files else None)
    perts = list(args.perturbations or [])
    if args.robustness:
        perts = list(dict.fromkeys(["none", *perts, *PRESET_PERTURBATIONS]))
    options: dict[str, dict[str, object]] = {}
    for agent, key, value in args.agent_option:
        options.setdefault(agent, {})[key] = value
    if args.suite in ("validation", "test", "generalisation"):  # own networks and tracks; agent and episode options apply
        extra = dict(agent_options=options or None, agent_modules=args.agent_modules,
                     perturbations=perts or None, dynamics=args.dynamics, speed_profile=args.speed_profile,
                     start=args.start, max_episodes=args.max_episodes, tracks_files=tracks_files)
        return _run_network_suite(args, extra, options)
    given = dict(towns=args.towns, tracks=args.tracks, lanes=args.lanes,
                 agents=args.agents, seeds=args.seeds, perturbations=perts or None,
                 corl2017=True if args.corl else None,
                 lane_suite=False if args.no_lane_suite else None,
                 agent_options=options or None, agent_modules=args.agent_modules,
                 max_egos_per_session=args.max_egos, dynamics=args.dynamics,
                 speed_profile=args.speed_profile, start=args.start, max_episodes=args.max_episodes,
                 tracks_files=tracks_files)
    if args.families and args.suite != "robustness":
        raise ConfigError("--family needs --suite robustness")
    defaults = suite_defaults(args.suite) if args.suite else {}
    if args.families:
        defaults["perturbations"] = list(robustness_perturbations(args.families))
    for key, value in defaults.items():
        if given.get(key) is None:
            given[key] = value
    matrix = build_matrix(args.config, **given)
    if args.device != "cpu":
        matrix = build_matrix(args.config, **{**given, "agent_options": _with_device(matrix, options, args.device)})
    df = run_matrix(matrix, args.out, backend=args.backend, workers=args.workers,
                    address=args.address, progress=progress, episode_timeout_s=args.episode_timeout_s)
    if args.profile:
        print("\n".join(profile_lines(Path(args.out))))
    n_err = int((df["outcome"] == "error").sum())
    ok = df[df["outcome"] != "error"]
    print(f"{len(df)} episodes in {args.out}/results.csv: {int(ok['success'].sum())} success, "
          f"{len(ok) - int(ok['success'].sum())} failed, {n_err} errors; mean deviation "
          f"{ok['mean_deviation_m'].mean():.3f} m")
    if matrix.max_episodes is not None:
        print(limited_note(matrix.max_episodes))
    for agent, g in ok.groupby("agent", sort=True):
        print(f"  {agent:>12}: {100 * g['success'].mean():5.1f} % success, mean deviation "
              f"{g['mean_deviation_m'].mean():.3f} m over {len(g)} episodes")
    if args.report:
        index = write_report(args.out, args.report, plots=not args.no_plots, progress=progress)
        print(f"report -> {index}")
    return 0 if n_err == 0 else 1


def _run_network_suite(args: argparse.Namespace, matrix_options: dict[str, Any], options: dict[str, dict[str, object]]) -> int:
    """`--suite validation|test`: the suite's matrix with the command's options, run, reported."""
    if args.towns:
        raise ConfigError(f"--suite {args.suite} brings its own networks; drop --town")
    matrix = suite_matrix(args.suite, agents=args.agents, config=args.config, tracks=args.tracks, lanes=args.lanes,
                          seeds=args.seeds, max_egos_per_session=args.max_egos, **matrix_options)
    if args.device != "cpu":
        matrix = build_matrix(matrix, agent_options=_with_device(matrix, options, args.device))
    df, lines, report = run_suite(matrix, args.suite, args.out, backend=args.backend, workers=args.workers,
                                  address=args.address, progress=not args.no_progress,
                                  episode_timeout_s=getattr(args, "episode_timeout_s", None))
    print("\n".join(lines))
    print(f"report -> {report}")
    return 0 if int((df["outcome"] == "error").sum()) == 0 else 1
