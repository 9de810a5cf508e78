"""YAML data files (tracks files, matrix configs) read with bounds: a regular file of at most
`MAX_YAML_BYTES`, plain YAML without aliases (`*name`), so that no file can make a reader run
forever or expand a few lines into billions of values (a "billion laughs" alias bomb)."""
from __future__ import annotations

import os
import stat
from pathlib import Path
from typing import Any

import yaml

MAX_YAML_BYTES = 8 << 20   # far above any tracks file or matrix config this project writes


class _AliasRefused(yaml.YAMLError):
    def __init__(self, mark: Any) -> None:
        super().__init__(f"line {mark.line + 1}: YAML aliases (*name) are not accepted in a data file; "
                         "write the value out in full")


class _NoAliasLoader(yaml.SafeLoader):
    """The safe loader with aliases refused while composing (before anything is expanded)."""

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            raise _AliasRefused(self.peek_event().start_mark)
        return super().compose_node(parent, index)

    def construct_mapping(self, node: Any, deep: bool = False) -> Any:
        """A mapping whose keys are unique: a repeated key is an error, not "the last one wins"."""
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            if isinstance(key, (str, int, float, bool)) or key is None:
                if key in seen:
                    raise yaml.YAMLError(f"line {line}: key {key!r} is given twice (first on line {seen[key]}); "
                                         "keep one")
                seen[key] = line
        return super().construct_mapping(node, deep)


def read_yaml_text(path: Path, error: type[Exception], what: str, max_bytes: int = MAX_YAML_BYTES) -> str:
    """The text of `path` if it is a regular file of at most `max_bytes` UTF-8 bytes, else `error`."""
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise error(f"{what} {path} not found") from None
    except OSError as exc:
        raise error(f"cannot read {what} {path}: {exc.strerror}") from None
    if not stat.S_ISREG(st.st_mode):
        kind = "a directory" if stat.S_ISDIR(st.st_mode) else "not a regular file (a device or pipe)"
        raise error(f"{what} {path} is {kind}; give a YAML file")
    with open(path, "rb") as fh:
        raw = fh.read(max_bytes + 1)
    if len(raw) > max_bytes:
        raise error(f"{what} {path} is larger than {max_bytes} bytes; a {what} is a small YAML file")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise error(f"{what} {path} is not valid YAML: not UTF-8 text ({exc.reason} at byte {exc.start})") from None


def load_yaml_data(path: str | os.PathLike[str], error: type[Exception], what: str,
                   max_bytes: int = MAX_YAML_BYTES) -> Any:
    """Parse a YAML data file within the bounds above; every failure is `error` naming `what` and the path."""
    path = Path(path)
    text = read_yaml_text(path, error, what, max_bytes)
    try:
        return yaml.load(text, Loader=_NoAliasLoader)  # noqa: S506  (a SafeLoader subclass)
    except yaml.YAMLError as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise error(f"{what} {path} is not valid YAML: {first}") from None
