"""Every table the README, docs/*.md and benchmarks/README.md show names how to regenerate it, and
every command of `tools/reproduce.py`'s registry is one that exists.

The rule for a Markdown table (outside code blocks; the generated reports under docs/report*/ are
written by the targets and not checked here):
- a result table (numbers from a run) has a line `Reproduce: \\`python tools/reproduce.py TARGET ...\\``
  as the nearest non-blank line below or above it, naming targets of the registry;
- a table that holds no figure from a run (options, inputs, conventions, definitions) carries
  `<!-- not a result: WHAT -->` as the nearest non-blank line above it.
"""
from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))

from reproduce import argv_of, pml_sumo_command, targets_named  # noqa: E402
from reproduce_targets import TARGETS  # noqa: E402

from pml_sumo.cli import build_parser  # noqa: E402

DOCS = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md")), REPO / "benchmarks" / "README.md"]
REPRODUCE = re.compile(r"^Reproduce: `python tools/reproduce\.py ([a-z0-9 -]+)`")
NOT_A_RESULT = re.compile(r"^<!-- not a result: .+ -->$")
SEPARATOR = re.compile(r"^\|\s*:?-")
NAMES = {t.name for t in TARGETS}


def tables(path: Path) -> list[tuple[int, str | None, str | None]]:
    """Per table of `path`: its first line number and the nearest non-blank lines above and below it."""
    lines = path.read_text(encoding="utf-8").split("\n")
    out, fenced, i = [], False, 0
    while i < len(lines):
        if lines[i].startswith("```"):
            fenced = not fenced
        if not fenced and lines[i].startswith("|") and i + 1 < len(lines) and SEPARATOR.match(lines[i + 1]):
            j = i
            while j < len(lines) and lines[j].startswith("|"):
                j += 1
            above = next((ln for ln in reversed(lines[:i]) if ln.strip()), None)
            below = next((ln for ln in lines[j:] if ln.strip()), None)
            out.append((i + 1, above, below))
            i = j
            continue
        i += 1
    return out


def _targets_of(line: str | None) -> list[str] | None:
    match = REPRODUCE.match(line or "")
    return match.group(1).split() if match else None


def test_every_docs_table_names_its_target_or_says_it_is_no_result():
    problems, seen = [], 0
    for path in DOCS:
        for line_no, above, below in tables(path):
            seen += 1
            where = f"{path.relative_to(REPO)}:{line_no}"
            names = _targets_of(below) or _targets_of(above)
            if names is None:
                if not NOT_A_RESULT.match(above or ""):
                    problems.append(f"{where}: no `Reproduce: ...` line beside it and no `<!-- not a result: ... -->` above")
                continue
            unknown = sorted(set(names) - NAMES)
            if unknown:
                problems.append(f"{where}: unknown target(s) {unknown}")
    assert seen > 20, f"found only {seen} tables: is the parser broken?"
    assert not problems, "\n".join(problems)


def _slug(heading: str) -> str:
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower().replace("`", ""))
    return text.replace(" ", "-")


def test_what_each_target_produces_exists():
    for target in TARGETS:
        assert target.produces and target.commands, target.name
        for item in target.produces:
            file, _, anchor = item.partition("#")
            path = REPO / file
            assert path.is_file(), f"{target.name}: {file} does not exist"
            if anchor:
                slugs = {_slug(ln.lstrip("#")) for ln in path.read_text(encoding="utf-8").splitlines()
                         if ln.startswith("#")}
                assert anchor in slugs, f"{target.name}: {file} has no section #{anchor}"


def _check_command(command: str, parser) -> None:
    _, argv = argv_of(command.replace("{towns:", "{nets:"), "OUT")   # no networks needed to check
    argv = [w for w in argv if not w.startswith("{nets:")]
    entry = pml_sumo_command()
    if argv[:len(entry)] == entry:
        try:
            parser.parse_args(argv[len(entry):])
        except SystemExit as exc:
            raise AssertionError(f"`pml-sumo` refuses {command!r}") from exc
    elif argv[0] == sys.executable:
        if argv[1] != "-c":
            assert (REPO / argv[1]).is_file(), f"{command!r}: no script {argv[1]}"
    else:
        assert (REPO / argv[0]).is_file(), f"{command!r}: no script {argv[0]}"


def test_every_command_is_a_real_subcommand_or_script():
    parser = build_parser()
    for target in TARGETS:
        for c in target.commands:
            _check_command(c.full, parser)
            if c.quick is not None:
                _check_command(c.quick, parser)
                assert "{out}" in c.quick or not any(w in shlex.split(c.quick) for w in ("--out", "-o", "--report")), \
                    f"{target.name}: quick command writes outside its folder: {c.quick}"


def test_list_prints_every_target():
    res = subprocess.run([sys.executable, str(REPO / "tools" / "reproduce.py"), "--list"],
                         capture_output=True, text=True, cwd=REPO)
    assert res.returncode == 0, res.stderr
    for target in TARGETS:
        assert f"{target.name}: " in res.stdout
        for c in target.commands:
            assert c.full in res.stdout


def test_unknown_target_names_it_and_the_valid_ones():
    res = subprocess.run([sys.executable, str(REPO / "tools" / "reproduce.py"), "no-such-table"],
                         capture_output=True, text=True, cwd=REPO)
    assert res.returncode == 2
    assert "no-such-table" in res.stderr and "default-matrix" in res.stderr
    with pytest.raises(Exception, match="no-such-table"):
        targets_named(["no-such-table"])
