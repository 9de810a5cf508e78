"""No tracked doc or source line narrates numbered sessions or rounds of the development: docs and
docstrings state today's behaviour with today's names, older figures name the commit they measured,
and the history lives in CHANGELOG.md alone."""
from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SUFFIXES = (".md", ".py", ".yaml", ".txt")
EXEMPT = {"CHANGELOG.md", Path(__file__).resolve().relative_to(REPO).as_posix()}
# "session 7", "sessions 6-7", "Session 9's end", "session-8 means", "round 2", "round-2 variants";
# "this round", "last round", "previous round", "earlier rounds'". Not an option such as `--rounds 3`
# (no hyphen or letter may stand before the word), nor rounding (`round(x, 2)`), nor a benchmark's
# "interleaved rounds" or "the first round of candidates", nor "SUMO session" without a number.
NARRATION = re.compile(r"(?<![-\w])(session|round)s?[- ]\d+\b|\b(this|last|previous|earlier) rounds?\b",
                       re.IGNORECASE)


def _tracked_files() -> list[Path]:
    try:
        names = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("git is unavailable or this folder is not a git checkout")
    return [REPO / name for name in names.decode().split("\0")
            if name.endswith(SUFFIXES) and name not in EXEMPT and (REPO / name).is_file()]


def test_no_tracked_line_narrates_numbered_sessions_or_rounds():
    files = _tracked_files()
    assert files, "git ls-files listed no .md, .py, .yaml or .txt file"
    found = []
    for path in files:
        for number, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            if NARRATION.search(line):
                found.append(f"{path.relative_to(REPO).as_posix()}:{number}: {line.strip()[:120]}")
    assert not found, (f"{len(found)} lines narrate the development history (state today's fact, name the "
                       "commit a figure measured, and move the history to CHANGELOG.md):\n" + "\n".join(found[:30]))


@pytest.mark.parametrize("line", [
    "the default `pml` of session 6", "Before session 8", "since session 9, OpenCV box means before",
    "on the test networks of sessions 6-7", "Session 8's code printed", "after every session-8 choice",
    "# round 2 (session 7): the default rule", "studies: round-2 variants", "Machine for this round's",
    "AMX machine of earlier rounds", "as in the last round", "unlike the previous round"])
def test_the_pattern_sees_narration(line):
    assert NARRATION.search(line)


@pytest.mark.parametrize("line", [
    "python benchmarks/bench_gym.py --rounds 3", "measured `--rounds` times, interleaved", "interleaved rounds (3)",
    "the best round is printed", "lane_width_m=df['lane_width_m'].round(2)", "steps = round(delay_s / 0.1)",
    "[round(float(v), 2) for v in p]", "decoded with each chunk's first round of candidates",
    "(three small rounds of decoding instead of one)", "2 workers x 64 egos per SUMO session",
    "raise SimulationError('this session is already started')", "description: round two corners and over a bridge",
    "--out runs/gen_s10 --workers 2", "measured at commit 4d0a032 with the forward model of then"])
def test_the_pattern_leaves_legitimate_text(line):
    assert not NARRATION.search(line)
