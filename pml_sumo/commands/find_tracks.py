"""`pml-sumo find-tracks`: find straight, one-turn, two-turn and junction tracks in a SUMO network."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pml_sumo.commands import arg_types
from pml_sumo.errors import ConfigError
from pml_sumo.towns.track_finder import FinderConfig, find_tracks, read_net, tracks_yaml, write_tracks_file
from pml_sumo.utils.output_paths import check_output_file

NAME = "find-tracks"
HELP = ("Find A (straight), B (one turn), C (two turns) and junction tracks in any .net.xml and write "
        "them as a tracks file (to stdout without -o).")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("net", type=Path, help="SUMO network file (.net.xml)")
    parser.add_argument("-o", "--output", type=Path, default=None, metavar="TRACKS_YAML",
                        help="tracks file to write (default: print it)")
    parser.add_argument("--force", action="store_true", help="overwrite an existing output file")
    parser.add_argument("--max-variants", type=int, default=4, help="lane variants per track (4)")
    parser.add_argument("--seed", type=arg_types.seed, default=0, help="order of the start lanes on large networks (0)")


def run(args: argparse.Namespace) -> int:
    if args.output is not None:
        check_output_file(args.output, (".yaml", ".yml"), "tracks file")
    if args.output is not None and args.output.exists() and not args.force:
        raise ConfigError(f"{args.output} exists; pass --force to overwrite it")
    net = read_net(args.net)
    search = find_tracks(net, FinderConfig(max_variants=args.max_variants, seed=args.seed))
    name = args.net.name[:-len(".net.xml")] if args.net.name.endswith(".net.xml") else args.net.stem
    header = [f"Tracks of {args.net.name}, found by `pml-sumo find-tracks`."]
    if args.output is None:
        sys.stdout.write(tracks_yaml(search, name, header))
        print("\n".join(search.summary_lines()), file=sys.stderr)
    else:
        write_tracks_file(net, search, args.output, name, header)
        print(f"{args.output}: {len(search.tracks)} tracks")
        print("\n".join(f"  {line}" for line in search.summary_lines()))
    return 0 if search.tracks else 1
