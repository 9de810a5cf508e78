"""`pml-sumo demo`: the main job on the shipped default: draw the towns and drive their tracks."""
from __future__ import annotations

import argparse
from pathlib import Path

NAME = "demo"
HELP = "Run the main job on the shipped default: draw every town and drive its tracks (outputs in --out)."


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, default=Path("out"), help="output folder (default: out/)")
    parser.add_argument("--towns", nargs="*", default=None, help="towns (default: all built-in towns)")


def run(args: argparse.Namespace) -> int:
    from pml_sumo.town_plot import save_town_png
    from pml_sumo.towns.town import BUILTIN_TOWNS, load_town

    args.out.mkdir(parents=True, exist_ok=True)
    for name in args.towns or BUILTIN_TOWNS:
        town = load_town(name)
        path = save_town_png(town, args.out / f"{name}.png")
        kinds = ", ".join(f"{t.id}: {t.kind} x{len(t.variants)}" for t in town.tracks.values())
        print(f"{name}: {kinds} -> {path}")
    return 0
