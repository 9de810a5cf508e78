"""Run one benchmark script on an older commit and on the working tree, one after the other.

The older code runs from a temporary `git worktree` (its own towns and package, put first on
PYTHONPATH), the current code from this checkout, with the same arguments, so their figures come
from one run on one machine. Lines containing any `--grep` word are shown (default: all).

    python benchmarks/compare_with_commit.py 62378a5 benchmarks/bench_bridge.py --town highway --track C \\
        --grep "bridge cost" "loop CPU"
    # a command-line job: relative output paths land in each checkout
    python benchmarks/compare_with_commit.py 62378a5 pml_sumo/cli.py evaluate --out cmp_eval --workers 2 \\
        --grep "success,"

Each run's wall time is printed after its lines.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
# sub-packages that live outside pml_sumo/ (pyproject's package-dir); without a link in the old
# checkout the editable install would import them from this checkout
MAPPED_SUBPACKAGES = {"eval": "eval", "renderers": "renderers", "networks": "networks"}


def link_mapped_subpackages(root: Path) -> None:
    """Make `pml_sumo.<name>` of the checkout at `root` its own folder."""
    for name, folder in MAPPED_SUBPACKAGES.items():
        link, target = root / "pml_sumo" / name, root / folder
        if target.is_dir() and not link.exists():
            link.symlink_to(target, target_is_directory=True)


def check_imports(root: Path, env: dict[str, str]) -> None:
    """Fail unless every pml_sumo sub-package the checkout has is imported from it."""
    names = ["pml_sumo"] + [f"pml_sumo.{n}" for n, f in MAPPED_SUBPACKAGES.items() if (root / f).is_dir()]
    code = "import importlib, sys; print('\\n'.join(importlib.import_module(n).__path__[0] for n in sys.argv[1:]))"
    out = subprocess.run([sys.executable, "-c", code, *names], cwd=root, env=env, capture_output=True, text=True, check=True)
    stray = [p for p in out.stdout.split() if not Path(p).resolve().is_relative_to(root.resolve())]
    if stray:
        raise SystemExit(f"code of {root} would come from elsewhere: {stray}")


def run(root: Path, script: str, args: list[str], grep: list[str]) -> None:
    env = dict(os.environ, PYTHONPATH=f"{root}{os.pathsep}{os.environ.get('PYTHONPATH', '')}")
    check_imports(root, env)
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, script, *args], cwd=root, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"{script} failed in {root}:\n{proc.stderr[-2000:]}")
    for line in proc.stdout.splitlines():
        if not grep or any(g in line for g in grep):
            print("   ", line)
    print(f"    wall time {wall:.1f} s")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("commit")
    ap.add_argument("script", help="benchmark script path, relative to the repository root")
    ap.add_argument("--grep", nargs="*", default=[])
    args, rest = ap.parse_known_args()
    with tempfile.TemporaryDirectory() as tmp:
        old = Path(tmp) / "old"
        subprocess.run(["git", "-C", str(REPO), "worktree", "add", "--detach", "-q", str(old), args.commit],
                       check=True)
        link_mapped_subpackages(old)
        try:
            print(f"commit {args.commit}:")
            run(old, args.script, rest, args.grep)
            print("working tree:")
            run(REPO, args.script, rest, args.grep)
        finally:
            subprocess.run(["git", "-C", str(REPO), "worktree", "remove", "--force", str(old)], check=False)


if __name__ == "__main__":
    main()
