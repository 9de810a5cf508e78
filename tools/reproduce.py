"""Regenerate the tables and figures the README, docs/*.md and benchmarks/README.md quote.

    python tools/reproduce.py --list                   # every target with its commands
    python tools/reproduce.py default-matrix corl2017  # run those targets' full commands
    python tools/reproduce.py --quick [TARGET ...]     # every (or these) target's commands on a tiny budget
    python tools/reproduce.py --quick --out DIR        # ... with their outputs under DIR

Each table in those files names its target on a line beside it (`Reproduce: ...`); the targets
and their commands are in `tools/reproduce_targets.py`. Full commands run from the repository root
and write where the docs say (`runs/...`, `docs/report*/`); quick ones write only under `--out`
(default: a new temporary folder) with `PML_SUMO_CACHE` pointed there too, and `.ci/run` runs
`--quick` so that a documented command that stops working fails CI. A full run stops at the first
failing command, naming it; `--quick` runs every quick command, prints one summary line per command
(ok / failed, seconds) and exits 1 if any failed.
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
sys.path.insert(0, str(Path(__file__).resolve().parent))

from reproduce_targets import TARGETS, Target  # noqa: E402


class ReproduceError(Exception):
    """A target or command that cannot run; the message names it."""


def targets_named(names: list[str]) -> list[Target]:
    """The targets of `names` in the order given (all of them for none); an unknown name is an error."""
    by_name = {t.name: t for t in TARGETS}
    unknown = [n for n in names if n not in by_name]
    if unknown:
        raise ReproduceError(f"unknown target(s) {', '.join(unknown)}; valid targets: {', '.join(by_name)}")
    return [by_name[n] for n in names] if names else list(TARGETS)


def _towns(folder: str) -> list[str]:
    """`--town DIR/NAME/NAME.net.xml` for every network folder in `folder` (make-networks' layout)."""
    root = Path(folder) if Path(folder).is_absolute() else REPO / folder
    nets = sorted(p / f"{p.name}.net.xml" for p in root.iterdir() if (p / f"{p.name}.net.xml").is_file()) \
        if root.is_dir() else []
    if not nets:
        raise ReproduceError(f"{folder} holds no networks (run the target's make-networks commands first)")
    return [w for net in nets for w in ("--town", os.path.relpath(net, REPO))]


def argv_of(command: str, out: str | None = None) -> tuple[dict[str, str], list[str]]:
    """A command line as (environment additions, argv): `{out}` filled in, `{towns:DIR}` expanded,
    `pml-sumo` and `python` run with this interpreter, leading `VAR=value` words as environment."""
    if out is not None:
        command = command.replace("{out}", out)
    words = shlex.split(command)
    env: dict[str, str] = {}
    while words and "=" in words[0] and not words[0].startswith(("-", "./")) and words[0].split("=")[0].isidentifier():
        key, _, value = words.pop(0).partition("=")
        env[key] = value
    argv: list[str] = []
    for w in words:
        if w.startswith("{towns:") and w.endswith("}"):
            argv += _towns(w[len("{towns:"):-1])
        else:
            argv.append(w)
    if not argv:
        raise ReproduceError(f"empty command {command!r}")
    if argv[0] == "pml-sumo":
        argv = [*pml_sumo_command(), *argv[1:]]
    elif argv[0] == "python":
        argv = [sys.executable, *argv[1:]]
    return env, argv


def pml_sumo_command() -> list[str]:
    """The `pml-sumo` entry point beside this interpreter; else the module, without the working
    folder on sys.path (`-P`), so that the installed package is run, not the source folder."""
    script = Path(sys.executable).with_name("pml-sumo")
    return [str(script)] if script.is_file() else [sys.executable, "-P", "-m", "pml_sumo.cli"]


def _pythonpath(value: str, shim: Path) -> str:
    """`PYTHONPATH=.` of the docs' commands (for `--agent-module studies.NAME`): the repository's
    `studies/` and `benchmarks/` through `shim`, not the root itself, whose `pml_sumo/` source folder
    would shadow the installed package (its `eval/` and `renderers/` map in only when installed)."""
    parts = []
    for p in value.split(os.pathsep):
        if Path(p) in (Path("."), REPO):
            shim.mkdir(parents=True, exist_ok=True)
            for name in ("studies", "benchmarks"):
                if not (shim / name).exists():
                    (shim / name).symlink_to(REPO / name, target_is_directory=True)
            parts.append(str(shim))
        else:
            parts.append(str(REPO / p))
    return os.pathsep.join(parts)


def _run(command: str, env_extra: dict[str, str], out: str | None = None) -> float:
    env_add, argv = argv_of(command, out)
    env = {**os.environ, **env_extra, **env_add}
    if "PYTHONPATH" in env_add:   # relative to the repository root, as the docs' commands mean it
        with tempfile.TemporaryDirectory(prefix="reproduce_path_") as shim:
            env["PYTHONPATH"] = _pythonpath(env_add["PYTHONPATH"], Path(shim))
            return _timed_call(command, argv, env)
    return _timed_call(command, argv, env)


def _timed_call(command: str, argv: list[str], env: dict[str, str]) -> float:
    t0 = time.perf_counter()
    rc = subprocess.call(argv, cwd=REPO, env=env)
    if rc != 0:
        raise ReproduceError(f"command failed with exit code {rc}: {command}")
    return time.perf_counter() - t0


def list_targets(targets: list[Target]) -> None:
    for t in targets:
        print(f"{t.name}: {t.description}")
        print(f"  produces: {', '.join(t.produces)}")
        for c in t.commands:
            print(f"  $ {c.full}")
            print(f"    quick: {c.quick}" if c.quick else f"    quick: none ({c.why_no_quick})")


def run_full(targets: list[Target]) -> None:
    for t in targets:
        print(f"== {t.name}: {t.description}", flush=True)
        for c in t.commands:
            print(f"$ {c.full}", flush=True)
            _run(c.full, {})


def run_quick(targets: list[Target], out: Path) -> int:
    """Every quick command of `targets` (each distinct one once, in order); returns the failures."""
    env = {"PML_SUMO_CACHE": str(out / "cache")}
    seen: set[str] = set()
    lines, failed, t_all = [], 0, time.perf_counter()
    for t in targets:
        for c in t.commands:
            if c.quick is None or c.quick in seen:
                continue
            seen.add(c.quick)
            print(f"== {t.name} $ {c.quick.replace('{out}', str(out))}", flush=True)
            t0 = time.perf_counter()
            try:
                _run(c.quick, env, str(out))
                status = "ok"
            except ReproduceError as exc:
                failed += 1
                status = "FAILED"
                print(f"reproduce: {exc}", file=sys.stderr, flush=True)
            lines.append(f"{status:6s} {time.perf_counter() - t0:7.1f} s  {t.name}: {c.quick}")
            print(f"== {lines[-1]}", flush=True)
    print(f"\nquick run of {len(targets)} target(s), outputs in {out}:")
    print("\n".join(lines))
    print(f"{len(lines) - failed} ok, {failed} failed, {time.perf_counter() - t_all:.0f} s")
    return failed


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("targets", nargs="*", metavar="TARGET", help="targets to run (see --list)")
    ap.add_argument("--list", action="store_true", help="print every target (or the named ones) with its commands")
    ap.add_argument("--quick", action="store_true",
                    help="run the quick variants (tiny budgets; outputs under --out) of every target or the named ones")
    ap.add_argument("--out", type=Path, default=None, help="folder of a --quick run's outputs (default: a temporary one)")
    args = ap.parse_args(argv)
    try:
        targets = targets_named(args.targets)
        if args.list:
            list_targets(targets)
            return 0
        if args.quick:
            if args.out is None:
                with tempfile.TemporaryDirectory(prefix="reproduce_quick_") as tmp:
                    return 1 if run_quick(targets, Path(tmp)) else 0
            args.out.mkdir(parents=True, exist_ok=True)
            return 1 if run_quick(targets, args.out.resolve()) else 0
        if args.out is not None:
            raise ReproduceError("--out is for --quick runs; full commands write where the docs say")
        if not args.targets:
            raise ReproduceError("name the targets to run (--list shows them), or --quick for all on a tiny budget")
        run_full(targets)
        return 0
    except ReproduceError as exc:
        print(f"reproduce: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
