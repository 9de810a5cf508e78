"""Exploration-data collection speed: pairs/s of `collect` on the training town, all cores.

    python benchmarks/bench_collect.py [--pairs 12000] [--workers 0]

Collects into a temporary folder (deleted afterwards) and prints pairs/s including worker start-up
(numba kernels are cached on disk after their first compilation).
"""
from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

from pml_sumo.agents.mp import PurePursuitAgent
from pml_sumo.data.collect import CollectConfig, collect


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pairs", type=int, default=24_000)
    ap.add_argument("--workers", type=int, default=0, help="processes (default: every core)")
    ap.add_argument("--image-size", type=int, default=64)
    args = ap.parse_args()
    cfg = CollectConfig(pairs=args.pairs, image_size_px=args.image_size, shard_size=2_000)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        result = collect(cfg, Path(tmp) / "data", PurePursuitAgent, workers=args.workers, progress=False)
        wall = time.perf_counter() - t0
    workers = args.workers or os.cpu_count()
    print(f"{result['pairs']} pairs at {args.image_size} px with {workers} workers in {wall:.1f} s: "
          f"{result['pairs'] / wall:.0f} pairs/s")


if __name__ == "__main__":
    main()
