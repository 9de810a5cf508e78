"""`pml-sumo build-networks`: rebuild the built-in towns from their plain-XML sources."""
from __future__ import annotations

import argparse
from pathlib import Path

from pml_sumo.errors import UnknownTownError
from pml_sumo.towns.build import build_from_sources
from pml_sumo.towns.town import BUILTIN_TOWNS, builtin_networks_dir

NAME = "build-networks"
HELP = "Rebuild the built-in towns' .net.xml files from their plain-XML sources with netconvert."


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("towns", nargs="*", help="towns to build (default: all built-in towns)")
    parser.add_argument("--sources", type=Path, default=None,
                        help="folder holding one sub-folder of sources per town (default: the package's networks/)")
    parser.add_argument("--out", type=Path, default=None,
                        help="write the built nets here (TOWN/TOWN.net.xml) instead of beside the sources")


def run(args: argparse.Namespace) -> int:
    names = args.towns or list(BUILTIN_TOWNS)
    for name in names:
        if name not in BUILTIN_TOWNS:
            raise UnknownTownError(f"unknown built-in town {name!r}; built-in towns: {', '.join(BUILTIN_TOWNS)}")
    root = args.sources or builtin_networks_dir()
    for name in names:
        out_dir = (args.out / name) if args.out else None
        path = build_from_sources(root / name, name, out_dir)
        print(f"built {name}: {path}")
    return 0
