"""The `pml-sumo` command line: the top layer; nothing imports it.

Each subcommand lives in `pml_sumo.commands.<module>` exposing `NAME`, `HELP`,
`add_arguments(parser)` and `run(args) -> int`, where NAME is the module name with '-' for '_'.
A command line naming a subcommand imports only that module (the layers below load with it);
the full list (`pml-sumo --help`, or an unknown command) imports them all.
"""
from __future__ import annotations

import argparse
import sys
from importlib import import_module
from typing import NoReturn

from pml_sumo.errors import PmlSumoError

COMMAND_MODULES = [
    "pml_sumo.commands.info",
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
    "pml_sumo.commands.preferences",
    "pml_sumo.commands.make_networks",
    "pml_sumo.commands.evaluate",
]


def command_name(module_name: str) -> str:
    return module_name.rsplit(".", 1)[1].replace("_", "-")


class _Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line (exit code 2, as argparse's)."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see `{self.prog} --help`)\n")


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The parser of every subcommand, or of the subcommand `only` alone."""
    parser = _Parser(prog="pml-sumo", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module_name in COMMAND_MODULES:
        if only is not None and command_name(module_name) != only:
            continue
        module = import_module(module_name)
        p = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    first = next((a for a in argv if not a.startswith("-")), None)
    known = {command_name(m) for m in COMMAND_MODULES}
    args = build_parser(first if first in known else None).parse_args(argv)
    try:
        return int(args._run(args) or 0)
    except PmlSumoError as exc:
        print(f"pml-sumo {args.command}: error: {_one_line(str(exc))}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"pml-sumo {args.command}: interrupted; rerun the same command to resume", file=sys.stderr)
        return 130


def _one_line(text: str) -> str:
    return " | ".join(line.strip() for line in text.strip().splitlines() if line.strip())


if __name__ == "__main__":
    raise SystemExit(main())
