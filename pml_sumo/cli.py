"""The `pml-sumo` command line: the top layer; nothing imports it.

Each subcommand lives in `pml_sumo.commands.<module>` exposing `NAME`, `HELP`,
`add_arguments(parser)` and `run(args) -> int`; modules are imported only when listed here.
"""
from __future__ import annotations

import argparse
import sys
from importlib import import_module

COMMAND_MODULES = [
    "pml_sumo.commands.build_networks",
    "pml_sumo.commands.show_town",
    "pml_sumo.commands.drive",
    "pml_sumo.commands.demo",
    "pml_sumo.commands.collect",
    "pml_sumo.commands.dataset_stats",
    "pml_sumo.commands.train_forward",
    "pml_sumo.commands.collect_demos",
    "pml_sumo.commands.train_bc",
    "pml_sumo.commands.eval_forward",
    "pml_sumo.commands.render",
    "pml_sumo.commands.import_osm",
    "pml_sumo.commands.find_tracks",
    "pml_sumo.commands.evaluate",
]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="pml-sumo", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module_name in COMMAND_MODULES:
        module = import_module(module_name)
        p = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    from pml_sumo.errors import PmlSumoError

    args = build_parser().parse_args(argv)
    try:
        return int(args._run(args) or 0)
    except PmlSumoError as exc:
        print(f"pml-sumo {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
