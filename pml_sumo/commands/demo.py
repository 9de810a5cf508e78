"""`pml-sumo demo`: the main job on the shipped default.

Draws the four towns, then drives the shipped camera agents (mask + speed + the navigator's command): the PML
planner `pml` (the generalist forward model, which never saw `village`; preferences from what its mask shows)
and the command-conditioned `bc`, beside the privileged ones (`mp` on the route, `pml-map` with preferences
from the map along the route: the upper bound), over tracks A, B and C of the unseen town `village`, and
writes decision videos and trajectory plots.
"""
from __future__ import annotations

import argparse
from pathlib import Path

from pml_sumo.driving.episode import run_episodes
from pml_sumo.driving.interface import agent_inputs
from pml_sumo.eval.agents import build_agent, inputs_label
from pml_sumo.models.precision import numeric_support, resolve_precision
from pml_sumo.plots.decision_video import DecisionRecorder, write_decision_video
from pml_sumo.plots.town_plot import save_town_png
from pml_sumo.plots.trajectory_plot import save_trajectory_png
from pml_sumo.towns.town import BUILTIN_TOWNS, load_town

NAME = "demo"
HELP = ("Run the main job on the shipped default: draw the towns, drive the shipped camera agents (pml, bc: mask, "
        "speed and the navigator's command) beside the privileged mp and pml-map on an unseen town's tracks, write "
        "decision videos and trajectory plots (to --out).")
AGENTS = ("mp", "pml", "bc", "pml-map")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, default=Path("out"), help="output folder (default: out/)")
    parser.add_argument("--town", default="village", help="town to drive in (default: village, unseen in training)")
    parser.add_argument("--tracks", nargs="*", default=["A", "B", "C"], help="tracks to drive (default: A B C)")
    parser.add_argument("--lane", type=int, default=0, help="lane variant (default 0)")
    parser.add_argument("--precision", choices=["auto", "bf16", "fp32"], default="auto",
                        help="the learned agents' arithmetic: auto (default: bf16 where this CPU runs it, else fp32)")


def run(args: argparse.Namespace) -> int:
    args.out.mkdir(parents=True, exist_ok=True)
    for name in BUILTIN_TOWNS:
        print(f"map of {name} -> {save_town_png(load_town(name), args.out / f'town_{name}.png')}")
    town = load_town(args.town)
    print(f"numeric path: {resolve_precision(args.precision)} (CPU: {numeric_support().label()})")
    failures = 0
    for agent_name in AGENTS:
        options = {"precision": args.precision} if agent_name.startswith("pml") else {}
        agent, renderer = build_agent(agent_name, town, options)
        print(f"{agent_name}: reads {inputs_label(agent_inputs(agent))}")
        for track_id in args.tracks:
            variant = town.variant(track_id, args.lane)
            planner = agent_name.startswith("pml")
            driver = DecisionRecorder(agent) if planner else agent
            run_ = run_episodes(town, [variant], driver, renderer=renderer)
            (res,) = run_.results
            failures += not res.success
            print(f"{agent_name:9s} {town.name} {variant.name} ({town.track(track_id).kind}): {res.outcome}, "
                  f"mean deviation {res.mean_deviation_m:.3f} m, max {res.max_deviation_m:.3f} m")
            title = f"{town.name} {variant.name}, {agent_name}: {res.outcome}, mean dev {res.mean_deviation_m:.3f} m"
            save_trajectory_png(town, variant.centreline_xyz, run_.records, title,
                                args.out / f"{agent_name}_{town.name}_{variant.name}.png")
            if planner:
                video = write_decision_video(driver.frames, args.out / f"{agent_name}_{town.name}_{variant.name}.mp4")
                print(f"     decision video -> {video}")
    print(f"outputs in {args.out}/")
    return 1 if failures else 0
