"""Collecting over many towns: a corpus (`pml_sumo.data.corpus`) with one dataset per town.

`town_set_members(folder)` lists the networks `pml-sumo make-networks` wrote into a folder (one
subfolder per network, with its `spec.json` naming family, lanes and lane width);
`town_member(town)` describes a single town (a built-in one, an imported one, a net path).
`collect_corpus` / `collect_demo_corpus` spread a pair (or demonstration) budget over the members
by weight and collect each member's dataset in turn with the ordinary, resumable collectors.
"""
from __future__ import annotations

import json
import math
import sys
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any, Callable

from pml_sumo.data.collect import CollectConfig, collect_many
from pml_sumo.data.corpus import CORPUS_FILE, CorpusMember, read_corpus, write_corpus
from pml_sumo.data.demos import DemoConfig, collect_demos
from pml_sumo.driving.interface import Agent
from pml_sumo.errors import ConfigError, ResumeError
from pml_sumo.towns.town import BUILTIN_TOWNS, load_town


def town_set_members(folder: str | Path, role: str = "train") -> list[CorpusMember]:
    """The networks in `folder` (each `NAME/NAME.net.xml`, as `make-networks` writes them), sorted by name."""
    folder = Path(folder)
    if not folder.is_dir():
        raise ConfigError(f"town set {folder} is not a folder (make one with `pml-sumo make-networks --out {folder}`)")
    out = []
    for sub in sorted(p for p in folder.iterdir() if p.is_dir()):
        net = sub / f"{sub.name}.net.xml"
        if not net.is_file():
            continue
        spec_path = sub / f"{sub.name}.spec.json"
        spec = json.loads(spec_path.read_text()) if spec_path.is_file() else {}
        out.append(CorpusMember(name=sub.name, town=str(net.resolve()), family=str(spec.get("family", "town")),
                                role=role, lanes=spec.get("lanes"), lane_width_m=spec.get("lane_width_m")))
    if not out:
        raise ConfigError(f"town set {folder} holds no networks (expected subfolders NAME/NAME.net.xml, as "
                          "`pml-sumo make-networks` writes them)")
    return out


def town_member(town: str, role: str = "train") -> CorpusMember:
    """A single town as a corpus member; built-in towns form the family `builtin`."""
    loaded = load_town(town)
    ref = town if town in BUILTIN_TOWNS or not Path(town).exists() else str(Path(town).resolve())
    return CorpusMember(name=loaded.name, town=ref, family="builtin" if town in BUILTIN_TOWNS else "town",
                        role=role)


def parse_weights(items: list[str] | None) -> dict[str, float]:
    """`NAME=WEIGHT` strings (a member's share of the budget relative to weight 1) -> mapping."""
    out: dict[str, float] = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        try:
            weight = float(value)
        except ValueError:
            weight = float("nan")
        if not sep or not name or not (weight > 0 and math.isfinite(weight)):
            raise ConfigError(f"town weight {item!r} must be NAME=WEIGHT with a positive number, e.g. highway=4")
        out[name] = weight
    return out


def split_budget(total: int, members: list[CorpusMember], weights: dict[str, float]) -> list[int]:
    """`total` rows over the members in proportion to their weight (default 1), summing to `total`."""
    unknown = sorted(set(weights) - {m.name for m in members})
    if unknown:
        raise ConfigError(f"town weight(s) for {unknown}, which are not in the corpus "
                          f"(towns: {', '.join(m.name for m in members)})")
    w = [weights.get(m.name, 1.0) for m in members]
    raw = [total * x / sum(w) for x in w]
    counts = [int(math.floor(r)) for r in raw]
    for i in sorted(range(len(raw)), key=lambda i: raw[i] - counts[i], reverse=True)[:total - sum(counts)]:
        counts[i] += 1
    return counts


def _start_corpus(out_dir: Path, kind: str, members: list[CorpusMember], command: str) -> None:
    if (out_dir / CORPUS_FILE).is_file():
        old_kind, old = read_corpus(out_dir)
        if old_kind != kind or [asdict(m) for m in old] != [asdict(m) for m in members]:
            raise ResumeError(f"{out_dir} holds a corpus of other towns or roles; resume with the same towns and "
                              "weights or choose another --out")
    write_corpus(out_dir, kind, members, command)


def collect_corpus(base: CollectConfig, members: list[CorpusMember], out_dir: Path, expert: Callable[[], Agent],
                   weights: dict[str, float] | None = None, workers: int = 0, progress: bool = True,
                   command: str = "") -> dict[str, Any]:
    """Collect `base.pairs` exploration pairs spread over `members`, one resumable dataset each."""
    out_dir = Path(out_dir)
    counts = split_budget(base.pairs, members, weights or {})
    _start_corpus(out_dir, "exploration_pairs", members, command)
    jobs = []
    for m, n in zip(members, counts):
        if n == 0:
            continue
        # two shards at least, so both workers of a two-core machine have one (independent of --workers)
        cfg = replace(base, town=m.town, pairs=n, shard_size=min(base.shard_size, max(1, math.ceil(n / 2))),
                      egos=min(base.egos, max(1, math.ceil(n / 2))))
        jobs.append((cfg, out_dir / m.name))
    if progress:
        print(f"{len(jobs)} towns: " + ", ".join(f"{m.name} ({m.role}, {n} pairs)"
                                                 for m, n in zip(members, counts) if n),
              file=sys.stderr, flush=True)
    r = collect_many(jobs, expert, workers=workers, progress=progress, desc=f"collect {len(jobs)} towns")
    return {"pairs": sum(counts), "new_pairs": r["new_pairs"], "seconds": r["seconds"], "towns": len(members),
            "pairs_per_s": r["pairs_per_s"]}


def collect_demo_corpus(base: DemoConfig, members: list[CorpusMember], out_dir: Path, expert: Callable[[], Agent],
                        camera: dict[str, Any] | None = None, weights: dict[str, float] | None = None,
                        workers: int = 1, progress: bool = True, command: str = "") -> dict[str, Any]:
    """Collect `base.demos` demonstrations and `base.recovery` recovery samples spread over `members`."""
    out_dir = Path(out_dir)
    demos = split_budget(base.demos, members, weights or {})
    recovery = split_budget(base.recovery, members, weights or {})
    _start_corpus(out_dir, "bc_demonstrations", members, command)
    total_new, seconds = 0, 0.0
    for m, nd, nr in zip(members, demos, recovery):
        if nd + nr == 0:
            continue
        size = min(base.shard_size, max(1, math.ceil(max(nd, nr) / 2)))
        cfg = replace(base, town=m.town, demos=nd, recovery=nr, shard_size=size, egos=min(base.egos, size))
        if progress:
            print(f"[{m.role}] {m.name} ({m.family}): {nd} demonstrations + {nr} recovery",
                  file=sys.stderr, flush=True)
        r = collect_demos(cfg, out_dir / m.name, expert, camera=camera, workers=workers, progress=progress)
        total_new += r["new_samples"]
        seconds += r["seconds"]
    return {"samples": sum(demos) + sum(recovery), "new_samples": total_new, "seconds": seconds,
            "towns": len(members), "samples_per_s": total_new / seconds if seconds > 0 else float("nan")}
