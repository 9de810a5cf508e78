"""Run the `pml-sumo` command line in-process or as a real process, and snapshot folders to prove
that a refused command changed nothing."""
from __future__ import annotations

import hashlib
import io
import os
import subprocess
import sys
from contextlib import redirect_stderr, redirect_stdout
from dataclasses import dataclass
from pathlib import Path

from pml_sumo.cli import main

# `pml-sumo collect` options of the reliability tests' dataset: 160 pairs in two shards of 32 px masks
TINY_COLLECT = ("--preset", "tiny", "--pairs", "160", "--shard-size", "80", "--image-size", "32",
                "--egos", "16", "--workers", "1", "--seed", "5")


@dataclass
class CliResult:
    code: int
    stdout: str
    stderr: str

    @property
    def error_lines(self) -> list[str]:
        return [ln for ln in self.stderr.replace("\r", "\n").splitlines() if ln.strip()]


def run_cli(*argv: str) -> CliResult:
    """`pml-sumo ARGV` in this process: exit code and captured output (a traceback would raise here)."""
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            code = main([str(a) for a in argv])
        except SystemExit as exc:  # argparse usage errors
            code = int(exc.code or 0)
    return CliResult(code, out.getvalue(), err.getvalue())


def run_cli_process(*argv: str, timeout_s: float = 300.0, cwd: Path | None = None) -> CliResult:
    """`pml-sumo ARGV` as a real process of this interpreter."""
    proc = subprocess.run([sys.executable, "-m", "pml_sumo.cli", *map(str, argv)], capture_output=True,
                          text=True, timeout=timeout_s, cwd=cwd, env={**os.environ, "PYTHONUNBUFFERED": "1"})
    return CliResult(proc.returncode, proc.stdout, proc.stderr)


def snapshot(*roots: Path) -> dict[str, str]:
    """sha256 of every file under `roots` (a missing root maps to 'absent')."""
    out: dict[str, str] = {}
    for root in roots:
        root = Path(root)
        if not root.exists():
            out[str(root)] = "absent"
            continue
        files = [root] if root.is_file() else sorted(p for p in root.rglob("*") if p.is_file())
        for p in files:
            out[str(p)] = hashlib.sha256(p.read_bytes()).hexdigest()
    return out


def assert_one_line_error(result: CliResult, command: str, *needles: str) -> None:
    """Exit code 2, exactly one stderr line `pml-sumo COMMAND: error: ...` naming every needle, no traceback."""
    assert "Traceback" not in result.stderr + result.stdout, result.stderr
    assert result.code == 2, (result.code, result.stderr)
    lines = result.error_lines
    assert len(lines) == 1, lines
    assert lines[0].startswith(f"pml-sumo {command}: error: ") or lines[0].startswith("pml-sumo: error: "), lines[0]
    for needle in needles:
        assert needle in lines[0], (needle, lines[0])
