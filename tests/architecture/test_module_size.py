"""No module of the library is longer than 600 lines: a module that grows past it is split by job
(as `pml_sumo/agents/pml/` was). The library is what pyproject installs: pml_sumo/, eval/,
renderers/ and networks/ (tools/import_graph.py's PACKAGE_DIRS, checked against pyproject)."""
from __future__ import annotations

import sys
from pathlib import Path

from support.paths import REPO_ROOT

sys.path.insert(0, str(REPO_ROOT / "tools"))
import import_graph  # noqa: E402

MAX_LINES = 600


def oversized(folders: list[Path], max_lines: int = MAX_LINES) -> list[tuple[str, int]]:
    """(file relative to the repository, line count) of every `.py` file under `folders` longer than `max_lines`."""
    out = []
    for folder in folders:
        for path in sorted(folder.rglob("*.py")):
            n = len(path.read_text(encoding="utf-8").splitlines())
            if n > max_lines:
                out.append((path.relative_to(REPO_ROOT).as_posix() if path.is_relative_to(REPO_ROOT) else str(path), n))
    return out


def library_folders() -> list[Path]:
    return sorted(set(import_graph.PACKAGE_DIRS.values()))


def test_the_folders_are_those_pyproject_installs():
    try:
        import tomllib
    except ImportError:  # Python 3.10: the mapping is taken as import_graph states it
        return
    package_dir = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-dir"]
    assert {REPO_ROOT / d for d in package_dir.values()} == set(library_folders())


def test_no_library_module_is_over_600_lines():
    folders = library_folders()
    assert sum(1 for f in folders for _ in f.rglob("*.py")) > 100  # the whole library was read
    too_long = oversized(folders)
    assert not too_long, f"modules over {MAX_LINES} lines (split them by job): " + ", ".join(
        f"{path} ({n} lines)" for path, n in too_long)


def test_the_check_names_a_long_file_and_its_count(tmp_path):
    (tmp_path / "short.py").write_text("x = 1\n" * MAX_LINES)
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "long.py").write_text("x = 1\n" * (MAX_LINES + 1))
    assert oversized([tmp_path]) == [(str(tmp_path / "sub" / "long.py"), MAX_LINES + 1)]
