"""Drive an agent (default `mp`) over every track variant of every town; print per-town results.

Run: python benchmarks/mp_tracks.py [--agent mp] [--speed-kmh 30] [--towns ...]
     [--per-variant]
Target for mp: every variant succeeds, mean deviation <= 0.15 m.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from pml_sumo.agents.base import make_agent
from pml_sumo.driving.episode import run_episodes
from pml_sumo.towns.town import known_towns, load_town


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agent", default="mp")
    parser.add_argument("--speed-kmh", type=float, default=30.0)
    parser.add_argument("--towns", nargs="*", default=None, help="default: all known towns")
    parser.add_argument("--per-variant", action="store_true", help="one line per variant too")
    args = parser.parse_args()

    print(f"agent {args.agent} at {args.speed_kmh:g} km/h")
    print(f"{'town':10s} {'variants':>8s} {'success':>8s} {'mean dev [m]':>13s} "
          f"{'worst mean [m]':>15s} {'max dev [m]':>12s} {'wall [s]':>9s}")
    all_results = []
    for name in args.towns or known_towns():
        town = load_town(name)
        variants = [v for track in town.tracks.values() for v in track.variants]
        agent = make_agent(args.agent)
        t0 = time.perf_counter()
        results = run_episodes(town, variants, agent, speed_kmh=args.speed_kmh,
                               record=False).results
        wall = time.perf_counter() - t0
        all_results += results
        devs = np.array([r.mean_deviation_m for r in results])
        print(f"{name:10s} {len(results):8d} {sum(r.success for r in results):8d} "
              f"{devs.mean():13.4f} {devs.max():15.4f} "
              f"{max(r.max_deviation_m for r in results):12.3f} {wall:9.1f}")
        if args.per_variant:
            for r in results:
                print(f"    {r.track_id}{r.variant_index} {r.length_m:7.1f} m {r.outcome:10s} "
                      f"mean {r.mean_deviation_m:.4f} m, max {r.max_deviation_m:.3f} m")
    devs = np.array([r.mean_deviation_m for r in all_results])
    print(f"{'all':10s} {len(all_results):8d} {sum(r.success for r in all_results):8d} "
          f"{devs.mean():13.4f} {devs.max():15.4f}")


if __name__ == "__main__":
    main()
