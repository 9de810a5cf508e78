"""`pml-sumo make-networks`: procedural SUMO networks (netgenerate, or OSM extracts we write) with found tracks."""
from __future__ import annotations

import argparse
from pathlib import Path

from pml_sumo.commands import arg_types
from pml_sumo.towns.procedural import FAMILIES, make_networks

NAME = "make-networks"
HELP = ("Write procedural networks (SUMO netgenerate grid, spider or random, or ramps: an interchange with "
        "ramps, a lane drop and a roundabout written as an OSM extract; 1-4 lanes, 2.75-4.0 m lanes), "
        "each in its own folder with found tracks; deterministic in --seed.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--family", required=True, choices=FAMILIES, help="network family")
    parser.add_argument("--count", type=int, default=1, help="networks to write (1)")
    parser.add_argument("--seed", type=arg_types.seed, default=0, help="seed of the draw (0)")
    parser.add_argument("--out", required=True, type=Path, help="folder to write the networks into")


def run(args: argparse.Namespace) -> int:
    for spec, net, search in make_networks(args.family, args.count, args.seed, args.out):
        tracks = ", ".join(f"{t} {len(v.variants)}" for t, v in search.tracks.items()) if search else "built before"
        print(f"{net}: {spec.lanes} lanes of {spec.lane_width_m:.2f} m; tracks: {tracks or 'none'}")
    return 0
