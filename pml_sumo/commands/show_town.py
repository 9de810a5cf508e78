"""`pml-sumo show-town`: draw a town's map, river, bridges and tracks to a PNG."""
from __future__ import annotations

import argparse

from pml_sumo.plots.town_plot import save_town_png
from pml_sumo.towns.town import load_town
from pml_sumo.utils.output_paths import check_output_file

NAME = "show-town"
HELP = "Draw a town (map, river and bridges, tracks with their ids) to a PNG file."


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("town", help="town name (see `pml-sumo show-town --list`) or path to a .net.xml")
    parser.add_argument("-o", "--output", default=None, help="PNG file to write (default: TOWN.png)")
    parser.add_argument("--tracks", default=None, metavar="FILE",
                        help="tracks file (default: the one beside the net, else tracks found on the fly)")
    parser.add_argument("--track", action="append", dest="track_ids", metavar="ID",
                        help="track id to draw (repeatable; default: all)")


def run(args: argparse.Namespace) -> int:
    if args.output:
        check_output_file(args.output, (".png",), "-o/--output")
    town = load_town(args.town, tracks=args.tracks)
    out = save_town_png(town, args.output or f"{town.name}.png", args.track_ids)
    lanes = sum(len(e.getLanes()) for e in town.net.getEdges(withInternal=False))
    km = sum(e.getLength() for e in town.net.getEdges(withInternal=False)) / 1000.0
    print(f"{town.name}: {km:.2f} km of edges, {lanes} lanes, {len(town.net.getNodes())} junctions, "
          f"{len(town.tracks)} tracks -> {out}")
    return 0
