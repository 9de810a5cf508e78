"""What pml and oracle-pml imagine at a junction turn: one J episode driven by pml, both planners
deciding on the same observations; prints their choices and scores in a time window and writes a
PNG (per row: current mask, preference, pml's futures for 7 of the 21 candidates, a gap, the
oracle's futures for the same candidates).

    python studies/junction_snapshot.py --town highway --variant 0 --from-s 43.4 --to-s 44.3 \\
        --out junction_snapshot.png

(Written to diagnose pml leaving highway J at its right-angle turn; the cause turned out to be a
backward spike in the track's centreline where the off-ramp starts inside the junction, since
removed by `pml_sumo.utils.geometry.remove_spikes`.)
"""
import argparse

import cv2
import numpy as np
import torch

import pml_sumo
from pml_sumo.agents.pml import make_oracle, make_pml
from pml_sumo.driving.episode import run_episodes
from pml_sumo.views.ego_view import episode_renderer

SHOWN = [0, 5, 10, 13, 15, 18, 20]  # candidate indices: -1.0, -0.5, 0, 0.3, 0.5, 0.8, 1.0


def _strip(tiles: list, shape: tuple[int, int], line_px: int = 2) -> np.ndarray:
    """Tiles side by side with grey lines between them (None: a grey gap) and one below."""
    grey = 96
    parts = []
    for t in tiles:
        parts += [np.full(shape, grey, np.uint8) if t is None else t, np.full((shape[0], line_px), grey, np.uint8)]
    row = np.hstack(parts)
    return np.vstack([row, np.full((line_px, row.shape[1]), grey, np.uint8)])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--town", default="highway")
    ap.add_argument("--variant", type=int, default=0)
    ap.add_argument("--from-s", type=float, default=43.4, help="window start (simulated seconds)")
    ap.add_argument("--to-s", type=float, default=44.3)
    ap.add_argument("--out", default="junction_snapshot.png")
    args = ap.parse_args()
    torch.set_num_threads(1)
    town = pml_sumo.load_town(args.town)
    pml, oracle = make_pml(town), make_oracle(town)
    rows = []

    class Both:
        needs_masks = True
        ego_view = pml.ego_view

        def reset(self, n: int) -> None:
            pml.reset(n)
            oracle.reset(n)

        def act(self, obs):
            a, b = pml.act(obs), oracle.act(obs)
            if args.from_s <= obs.time_s <= args.to_s:
                p, o = pml.last, oracle.last
                fmt = lambda v: " ".join(f"{x:.3f}" for x in v)  # noqa: E731
                print(f"t {obs.time_s:.1f} s: pml {a[0]:+.1f}, oracle {b[0]:+.1f}; 1 - SSIM at "
                      f"{' '.join(f'{p.candidates[k]:+.1f}' for k in SHOWN)}: pml {fmt(p.scores[0, SHOWN])}, "
                      f"oracle {fmt(o.scores[0, SHOWN])}")
                tiles = [obs.masks[0], p.preferences[0], *p.imagined[0, SHOWN], None, *o.imagined[0, SHOWN]]
                rows.append(_strip(tiles, obs.masks.shape[1:]))
            return a

    variant = town.track("J").variants[args.variant]
    res = run_episodes(town, [variant], Both(), renderer=episode_renderer(pml.ego_view), record=False).results[0]
    print(f"{args.town} {variant.name} driven by pml: {res.outcome} ({res.reason})")
    if rows:
        cv2.imwrite(args.out, cv2.resize(np.vstack(rows), None, fx=2, fy=2, interpolation=cv2.INTER_NEAREST))
        print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
