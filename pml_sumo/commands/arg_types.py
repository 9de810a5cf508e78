"""argparse types that refuse bad numbers in one line, naming the value and the valid range."""
from __future__ import annotations

import argparse
from collections.abc import Callable
from typing import TypeVar

from pml_sumo.errors import ConfigError
from pml_sumo.utils.numbers import check_lr, check_seed, check_threads

T = TypeVar("T")


def _checked(parse: Callable[[str], object], check: Callable[[object, str], T], what: str) -> Callable[[str], T]:
    def convert(text: str) -> T:
        try:
            value = parse(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        try:
            return check(value, what)
        except ConfigError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
    convert.__name__ = what   # argparse names the type in its messages
    return convert


seed = _checked(int, check_seed, "seed")
threads = _checked(int, check_threads, "threads")
learning_rate = _checked(float, check_lr, "lr")


def option_value(text: str) -> object:
    """An option's VALUE as given on the command line: an int or float where it reads as one, a
    bool where it is `true` or `false` (any case; a non-empty string would count as true), else the text."""
    if text.lower() in ("true", "false"):
        return text.lower() == "true"
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return text


def agent_option(text: str) -> tuple[str, object]:
    """KEY=VALUE for `--agent-option` (the value read by `option_value`)."""
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"agent options are KEY=VALUE, got {text!r}")
    return key, option_value(value)


def command_line(args: argparse.Namespace, name: str) -> str:
    """`pml-sumo NAME` as a user would type it, every option spelled out (for a model card)."""
    parts = [f"pml-sumo {name}"]
    for key, value in vars(args).items():
        if key.startswith("_") or key == "command" or value is None or value is False:
            continue
        flag = "--" + key.replace("_", "-")
        if isinstance(value, list):
            parts += [f"{flag} {v}" for v in value]
        else:
            parts.append(flag if value is True else f"{flag} {value}")
    return " ".join(parts)
