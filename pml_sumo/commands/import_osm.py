"""`pml-sumo import-osm`: build a drivable town from an OpenStreetMap file."""
from __future__ import annotations

import argparse
from pathlib import Path

NAME = "import-osm"
HELP = ("Build a town from an OpenStreetMap (.osm) file with netconvert, find its tracks, and store it "
        "where every command finds it by name.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("osm", type=Path, help="OpenStreetMap XML file (.osm, or gzipped)")
    parser.add_argument("--name", required=True, help="town name to store it under")
    parser.add_argument("--lefthand", action="store_true", help="left-hand traffic")
    parser.add_argument("--force", action="store_true", help="replace an imported town of that name")
    parser.add_argument("--type-files", type=Path, nargs="+", default=None, metavar="TYP_XML",
                        help="netconvert type maps replacing SUMO's default OSM typemap")
    parser.add_argument("--max-variants", type=int, default=4, help="lane variants per track (4)")


def run(args: argparse.Namespace) -> int:
    from pml_sumo.towns.osm_import import import_osm
    from pml_sumo.towns.track_finder import FinderConfig

    result = import_osm(args.osm, args.name, lefthand=args.lefthand, force=args.force,
                        type_files=args.type_files,
                        finder_config=FinderConfig(max_variants=args.max_variants))
    print("\n".join(result.report_lines()))
    return 0
