"""`pml-sumo import-osm`: build a drivable town from an OpenStreetMap file."""
from __future__ import annotations

import argparse
from pathlib import Path

from pml_sumo.errors import ConfigError
from pml_sumo.towns.osm_import import EXTRA_CAR_ROAD_TYPES, example_osm_path, import_osm
from pml_sumo.towns.track_finder import FinderConfig

NAME = "import-osm"
HELP = ("Build a town from an OpenStreetMap (.osm) file with netconvert, find its tracks, and store it "
        "where every command finds it by name.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("osm", type=Path, nargs="?", default=None,
                        help="OpenStreetMap XML file (.osm, or gzipped)")
    parser.add_argument("--example", action="store_true",
                        help="import the made-up example town shipped with pml_sumo instead of a file")
    parser.add_argument("--name", required=True, help="town name to store it under")
    parser.add_argument("--lefthand", action="store_true", help="left-hand traffic")
    parser.add_argument("--force", action="store_true", help="replace an imported town of that name")
    parser.add_argument("--type-files", type=Path, nargs="+", default=None, metavar="TYP_XML",
                        help="netconvert type maps replacing SUMO's default OSM typemap")
    parser.add_argument("--road-types", default=",".join(EXTRA_CAR_ROAD_TYPES), metavar="T1,T2|none",
                        help="way types SUMO's type map closes to cars that cars drive, opened to cars when "
                             f"connected (default {','.join(EXTRA_CAR_ROAD_TYPES)}; also: track; 'none' keeps "
                             "SUMO's map as it is)")
    parser.add_argument("--max-variants", type=int, default=4, help="lane variants per track (4)")


def run(args: argparse.Namespace) -> int:
    if args.osm is not None and args.example:
        raise ConfigError(f"give an OSM file or --example, not both (got {args.osm} and --example)")
    if args.osm is None and not args.example:
        raise ConfigError("give an OSM file to import, or --example for the shipped example town")
    osm = example_osm_path() if args.example else args.osm
    result = import_osm(osm, args.name, lefthand=args.lefthand, force=args.force,
                        type_files=args.type_files,
                        road_types=() if args.road_types.strip() in ("", "none")
                        else tuple(t.strip() for t in args.road_types.split(",") if t.strip()),
                        finder_config=FinderConfig(max_variants=args.max_variants))
    print("\n".join(result.report_lines()))
    return 0
