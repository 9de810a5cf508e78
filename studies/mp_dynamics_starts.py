"""The privileged `mp` from imperfect starts under both dynamics (docs/evaluation.md's table):
village A lane 0, per start (offset, heading) the outcome and mean / max deviation.

    python studies/mp_dynamics_starts.py [--town village] [--track A]
"""
from __future__ import annotations

import argparse

import pml_sumo
from pml_sumo.agents.base import make_agent
from pml_sumo.driving.episode import run_episodes
from pml_sumo.driving.motion import DynamicsConfig

STARTS = ((0.4, 0.03), (0.4, 0.0), (0.0, 0.03))   # (lateral offset m, heading error rad)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--town", default="village")
    ap.add_argument("--track", default="A")
    args = ap.parse_args()
    town = pml_sumo.load_town(args.town)
    variant = town.variant(args.track, 0)
    print("| start (offset, heading) | kinematic | single-track (bmw-320i) |")
    print("|:---|:---|:---|")
    for offset, heading in STARTS:
        cells = []
        for kind in ("kinematic", "single-track"):
            r = run_episodes(town, [variant], make_agent("mp"), start_errors=[(offset, heading)],
                             dynamics=DynamicsConfig(kind=kind), record=False).results[0]
            cells.append(f"{r.outcome}, mean {r.mean_deviation_m:.3f} m, max {r.max_deviation_m:.2f} m")
        print(f"| {offset:+.1f} m, {heading:+.2f} rad | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
