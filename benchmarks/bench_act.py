"""A shipped agent's whole decision (`act()`) for many egos at once, CPU time per ego-step.

`--egos` egos (default 64, one evaluation worker's session) spread along highway track A, lane
0, small pose errors; one torch thread and kept freed memory, as evaluation workers run. Prints
the median CPU time of `--repeats` decisions per ego, and the planner's own split (preferences,
imagining, scoring; wall time). CPU time is steadier than wall time on a shared machine; run it
beside another commit with `compare_with_commit.py`.

    python benchmarks/bench_act.py [--agent pml-map] [--egos 64] [--repeats 30]
"""
from __future__ import annotations

import argparse
import time

import cv2
import numpy as np
import torch

from pml_sumo.agents.base import Observation, TrackInfo, make_agent
from pml_sumo.driving.dynamics import BicycleConfig
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.towns.town import load_town
from pml_sumo.utils.allocator import keep_freed_memory


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--agent", default="pml-map", help="a map-reading agent (built with the town); default pml-map")
    ap.add_argument("--egos", type=int, default=64)
    ap.add_argument("--repeats", type=int, default=30)
    args = ap.parse_args()
    torch.set_num_threads(1)
    cv2.setNumThreads(1)
    keep_freed_memory()
    n = args.egos
    town = load_town("highway")
    agent = make_agent(args.agent, town="highway")
    variant = town.variant("A", 0)
    path = ReferencePath.from_polyline(variant.centreline_xyz)
    s = np.linspace(50.0, path.length_m - 100.0, n)
    i = (s / path.spacing_m).astype(int)
    rng = np.random.default_rng(0)
    state = np.stack([path.xyz_m[i, 0] + rng.normal(0, 0.3, n), path.xyz_m[i, 1] + rng.normal(0, 0.3, n),
                      path.heading_rad[i] + rng.normal(0, 0.02, n), np.full(n, 25.0)], 1)
    obs = Observation(0.0, 0.1, state, np.zeros(n), s, np.zeros(n), np.ones(n, bool),
                      tuple(TrackInfo(path, "A", 0, None, variant.lane_ids) for _ in range(n)), BicycleConfig(),
                      masks=agent.ego_view.render(state))
    agent.reset(n)
    for _ in range(3):
        agent.act(obs)
    timings = getattr(agent, "timings", None)
    before = dict(timings) if timings is not None else {}
    cpu = []
    for _ in range(args.repeats):
        t = time.process_time()
        agent.act(obs)
        cpu.append(time.process_time() - t)
    print(f"{args.agent}, {n} egos, one thread: {np.median(cpu) * 1e3 / n:.3f} ms CPU per ego-step "
          f"(quartiles {np.percentile(cpu, 25) * 1e3 / n:.3f} - {np.percentile(cpu, 75) * 1e3 / n:.3f})")
    if timings is not None:
        split = {k: (v - before.get(k, 0.0)) * 1e3 / (args.repeats * n) for k, v in timings.items()}
        print("   " + ", ".join(f"{k.removesuffix('_s')} {v:.3f}" for k, v in split.items()) + " ms wall per ego-step")


if __name__ == "__main__":
    main()
