"""Which steering does each planner choose at a known lateral offset? A probe of model bias.

Places one ego per offset (−0.6 … +0.6 m, positive = left of the lane centre, heading along the
lane) at arc length `--s-m` of every lane variant of a track, renders its mask, and prints the
steering that `oracle-pml`, `pml` and `pml` with imagined preferences choose (paper-style lane
preferences, `--candidates` set). A planner without bias steers 0 at offset 0 and back towards
the centre either side (negative = left).

    python studies/offset_probe.py [--town highway] [--track A] [--s-m 300] [--candidates fine]
"""
import argparse

import numpy as np
import torch

import pml_sumo
from pml_sumo.agents.base import Observation, TrackInfo
from pml_sumo.agents.pml import make_oracle, make_pml
from pml_sumo.driving.dynamics import BicycleConfig
from pml_sumo.driving.reference import ReferencePath

OFFSETS_M = np.array([-0.6, -0.4, -0.2, 0.0, 0.2, 0.4, 0.6])


def probe_observation(path: ReferencePath, s_m: float, view, info: TrackInfo) -> Observation:
    i = int(s_m / path.spacing_m)
    x, y, h = path.xyz_m[i, 0], path.xyz_m[i, 1], path.heading_rad[i]
    states = np.array([[x - e * np.sin(h), y + e * np.cos(h), h, 30 / 3.6] for e in OFFSETS_M])
    n = len(OFFSETS_M)
    return Observation(0.0, 0.1, states, np.zeros(n), np.full(n, s_m), np.abs(OFFSETS_M), np.ones(n, bool),
                       tuple(info for _ in range(n)), BicycleConfig(), masks=view.render(states))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--town", default="highway")
    ap.add_argument("--track", default="A")
    ap.add_argument("--s-m", type=float, default=300.0, help="arc length along each variant (m)")
    ap.add_argument("--candidates", default="fine", help="candidate set name (fine, paper)")
    ap.add_argument("--model-dir", default=None)
    args = ap.parse_args()
    torch.set_num_threads(1)
    town = pml_sumo.load_town(args.town)
    planners = {"oracle-pml": make_oracle(town, candidates=args.candidates),
                "pml": make_pml(town, model_dir=args.model_dir, candidates=args.candidates),
                "pml, imagined preference": make_pml(town, model_dir=args.model_dir, candidates=args.candidates,
                                                     imagined_preference=True)}
    for v in town.track(args.track).variants:
        path = ReferencePath.from_polyline(v.centreline_xyz)
        obs = probe_observation(path, args.s_m, planners["pml"].ego_view,
                                TrackInfo(path, v.track_id, v.index, None, v.lane_ids))
        print(f"{args.town} {v.name} at {args.s_m:g} m, offsets {OFFSETS_M.tolist()} m (+ left):")
        for name, planner in planners.items():
            print(f"  {name:26s} " + " ".join(f"{a:+.2f}" for a in planner.act(obs)))


if __name__ == "__main__":
    main()
