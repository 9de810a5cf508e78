"""No tracked file holds an absolute path of the machine it was made on: net headers, model cards
and docs must read the same on every clone."""
from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
# prefixes of paths that only exist on one machine; tests may name made-up paths of their own
MACHINE_PREFIXES = (r"/work/", r"/root/", r"/tmp/", r"/home/[A-Za-z0-9_.-]+/", r"/Users/[A-Za-z0-9_.-]+/",
                    r"[A-Za-z]:\\\\Users\\\\")


def _tracked_text_files() -> list[Path]:
    try:
        names = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    files = []
    for name in names.decode().split("\0"):
        path = REPO / name
        if name and path.is_file() and not name.startswith("tests/"):
            head = path.open("rb").read(4096)
            if b"\0" not in head:                              # text, not a weight file or PNG
                files.append(path)
    return files


def test_no_tracked_file_names_a_path_of_this_machine():
    pattern = re.compile("|".join(MACHINE_PREFIXES + (re.escape(str(REPO)) + "/", re.escape(os.path.expanduser("~")) + "/")))
    found = []
    for path in _tracked_text_files():
        for number, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            if pattern.search(line):
                found.append(f"{path.relative_to(REPO)}:{number}: {line.strip()[:120]}")
    assert not found, f"{len(found)} lines with absolute machine paths:\n" + "\n".join(found[:20])


def test_the_check_sees_a_net_header_path(tmp_path):
    """The pattern catches the header netconvert wrote before it ran in the output's folder."""
    line = '<node-files value="/work/main/networks/village/village.nod.xml"/>'
    pattern = re.compile("|".join(MACHINE_PREFIXES))
    assert pattern.search(line) and not pattern.search('<node-files value="village.nod.xml"/>')
