"""The `pml-sumo` command line: the top layer; nothing imports it.

Each subcommand lives in `pml_sumo.commands.<module>` exposing `NAME`, `HELP`,
`add_arguments(parser)` and `run(args) -> int`, where NAME is the module name with '-' for '_'.
A command line naming a subcommand imports only that module (the layers below load with it);
the full list (`pml-sumo --help`, or an unknown command) imports them all.
"""
from __future__ import annotations

import argparse
import errno
import os
import signal
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from importlib import import_module
from types import FrameType
from typing import NoReturn

from pml_sumo.errors import PmlSumoError
from pml_sumo.utils.temp_dirs import clean_stale_temp_dirs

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
    "pml_sumo.commands.train_ppo",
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


# file-system errors a user fixes (not bugs): one line naming the path, exit 2
FILE_SYSTEM_HINTS = {
    errno.ENOSPC: "the disk is full: free some space or choose a folder on another disk",
    errno.EDQUOT: "the disk quota is used up: free some space or choose another folder",
    errno.EROFS: "a read-only file system: choose a writable folder",
    errno.EACCES: "no permission: choose a folder you may write to",
    errno.EPERM: "not permitted here: choose a folder you may write to",
}


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised in the main thread as Ctrl-C is, so that locks and temporary folders are released."""


def _on_sigterm(signum: int, frame: FrameType | None) -> None:
    signal.signal(signal.SIGTERM, signal.SIG_DFL)   # a second SIGTERM ends the process at once
    raise Terminated()


@contextmanager
def _sigterm_as_interrupt() -> Iterator[None]:
    """While the command runs (main thread only), SIGTERM raises `Terminated`."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    first = next((a for a in argv if not a.startswith("-")), None)
    known = {command_name(m) for m in COMMAND_MODULES}
    args = build_parser(first if first in known else None).parse_args(argv)
    clean_stale_temp_dirs()   # what killed runs left in the temp folder
    try:
        with _sigterm_as_interrupt():
            return int(args._run(args) or 0)
    except PmlSumoError as exc:
        print(f"pml-sumo {args.command}: error: {_one_line(str(exc))}", file=sys.stderr)
        return 2
    except Terminated:
        print(f"pml-sumo {args.command}: terminated (SIGTERM); rerun the same command to resume", file=sys.stderr)
        return 128 + signal.SIGTERM
    except KeyboardInterrupt:
        print(f"pml-sumo {args.command}: interrupted; rerun the same command to resume", file=sys.stderr)
        return 130
    except BrokenPipeError:   # the reader of stdout went away (`| head`): nothing more to say
        _silence_stdout()
        return 128 + signal.SIGPIPE
    except OSError as exc:
        if exc.errno not in FILE_SYSTEM_HINTS:
            raise
        where = f"cannot write {exc.filename}: " if exc.filename is not None else ""
        print(f"pml-sumo {args.command}: error: {where}{exc.strerror} ({FILE_SYSTEM_HINTS[exc.errno]})",
              file=sys.stderr)
        return 2


def _silence_stdout() -> None:
    """Point stdout at /dev/null so that the interpreter's final flush raises no second BrokenPipeError."""
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError):   # stdout replaced by an object without a descriptor (tests)
        pass


def _one_line(text: str) -> str:
    return " | ".join(line.strip() for line in text.strip().splitlines() if line.strip())


if __name__ == "__main__":
    raise SystemExit(main())
