"""Run one benchmark script on an older commit and on the working tree, one after the other.

The older code runs from a temporary `git worktree` (its own towns and package, put first on
PYTHONPATH), the current code from this checkout, with the same arguments, so their figures come
from one run on one machine. Lines containing any `--grep` word are shown (default: all).

    python benchmarks/compare_with_commit.py 62378a5 benchmarks/bench_bridge.py --town highway --track C \\
        --grep "bridge cost" "loop CPU"
    # a command-line job: relative output paths land in each checkout
    python benchmarks/compare_with_commit.py 62378a5 pml_sumo/cli.py evaluate --out cmp_eval --workers 2 \\
        --grep "success,"

An argument's `{side}` becomes `old` or `new` (one output folder per side); `--new-args="..."`
adds arguments to the working tree's side only (an agent option that restores the older
behaviour, for a behaviour-unchanged check with `tools/compare_results.py --ignore-options`):

    python benchmarks/compare_with_commit.py e77b6c5 pml_sumo/cli.py evaluate --agent pml \\
        --out "$PWD/runs/cmp/{side}" --new-args="--agent-option pml:camera_lane_centre=where_seen"

`--this-script` runs this checkout's copy of the script on both sides (a benchmark written after
the commit, using only what the older package has). Each run's wall time is printed after its lines. `--warmup` first runs the script once on each
side, output discarded: a fresh worktree has no numba cache yet (`cache=True` kernels compile
in every process on their first call, seconds per worker), so without it the older side pays
compile time the working tree does not. `--runs N` then alternates old and new N times (this
VM's timings drift by about 10 % between minutes).
"""
from __future__ import annotations

import argparse
import os
import shlex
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


def run(root: Path, script: str, args: list[str], grep: list[str], quiet: bool = False) -> None:
    env = dict(os.environ, PYTHONPATH=f"{root}{os.pathsep}{os.environ.get('PYTHONPATH', '')}")
    check_imports(root, env)
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, script, *args], cwd=root, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"{script} failed in {root}:\n{proc.stderr[-2000:]}")
    if quiet:
        print(f"    warm-up run, {wall:.1f} s")
        return
    for line in proc.stdout.splitlines():
        if not grep or any(g in line for g in grep):
            print("   ", line)
    print(f"    wall time {wall:.1f} s")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("commit")
    ap.add_argument("script", help="benchmark script path, relative to the repository root")
    ap.add_argument("--grep", nargs="*", default=[])
    ap.add_argument("--warmup", action="store_true", help="run each side once first, output discarded")
    ap.add_argument("--runs", type=int, default=1, help="timed runs per side, alternating (default 1)")
    ap.add_argument("--new-args", default="", help="arguments for the working tree's side only (one string)")
    ap.add_argument("--this-script", action="store_true",
                    help="run this checkout's copy of the script on both sides (a benchmark newer than the commit; "
                         "it must use only what the older package has)")
    args, rest = ap.parse_known_args()
    if args.runs < 1:
        raise SystemExit(f"--runs {args.runs}: give at least 1")
    with tempfile.TemporaryDirectory() as tmp:
        old = Path(tmp) / "old"
        subprocess.run(["git", "-C", str(REPO), "worktree", "add", "--detach", "-q", str(old), args.commit],
                       check=True)
        link_mapped_subpackages(old)
        script = str((REPO / args.script).resolve()) if args.this_script else args.script
        try:
            old_args = [a.replace("{side}", "old") for a in rest]
            new_args = [a.replace("{side}", "new") for a in rest] + shlex.split(args.new_args)
            sides = [(f"commit {args.commit}", old, old_args), ("working tree", REPO, new_args)]
            if args.warmup:
                for name, root, side_args in sides:
                    print(f"{name}:")
                    run(root, script, side_args, args.grep, quiet=True)
            for k in range(args.runs):
                for name, root, side_args in sides:
                    print(f"{name}" + (f" (run {k + 1} of {args.runs})" if args.runs > 1 else "") + ":")
                    run(root, script, side_args, args.grep)
        finally:
            subprocess.run(["git", "-C", str(REPO), "worktree", "remove", "--force", str(old)], check=False)


if __name__ == "__main__":
    main()
