"""Where does PML's deviation in curves come from? Mountain two-turn track, four lanes, five planners.

Runs `pml` and `oracle-pml` on the four lane variants of a track (default mountain C, all egos in
one session) with:
- default: one straight-road preference per lane position, 21 candidates, whole image;
- crop 0.45: SSIM on the bottom 55 % of the image only (the horizon lies near row 25 of 64);
- refine: the steering at the vertex of the parabola through the best three scores;
- curve views: each candidate scored against the straight preference and against the lane-centre
  views at the sharpest point of every curve of the town's one-turn track `B` in the same lane
  position (the best of them counts);
- fine candidates: 21 steering values dense near zero instead of the 0.1 grid;
- imagined preference: the preference as the imaginer itself predicts it;
- route preference: the view from the route's centreline one look-ahead ahead;
- pml-route: the three together (`ROUTE_PLANNER`: the `pml-map` / `oracle-pml-map` agents).
Prints each variant's mean deviation (metres).

    python studies/curve_bias.py [--town mountain] [--track C]
    # a forward model trained on masks with lane markings (pml only):
    pml-sumo collect --preset cpu --markings --out runs/data_highway_64_markings
    pml-sumo train-forward --data runs/data_highway_64_markings --out runs/fwd_markings --epochs 6 --lr 1e-3
    python studies/curve_bias.py --model-dir runs/fwd_markings/best --agents pml --settings default "crop 0.45"
"""
import argparse

import numpy as np
import torch

import pml_sumo
from pml_sumo.agents.pml import ROUTE_PLANNER, make_oracle, make_pml
from pml_sumo.driving.episode import run_episodes
from pml_sumo.utils.ssim import ssim_batch
from pml_sumo.views.ego_view import episode_renderer
from pml_sumo.views.preferences import lane_index_of


def curve_views(town, view, track_id: str = "B") -> dict[int, list[np.ndarray]]:
    """Lane-centre views at the sharpest point of each variant of a curved track, per lane index."""
    out: dict[int, list[np.ndarray]] = {}
    for v in town.track(track_id).variants:
        curvature = np.abs(np.gradient(np.unwrap(v.heading_rad)))
        i = int(np.argmax(np.convolve(curvature, np.ones(41) / 41, mode="same")))
        state = np.array([[v.centreline_xyz[i, 0], v.centreline_xyz[i, 1], v.heading_rad[i], 0.0]])
        out.setdefault(lane_index_of(v.lane_ids[0]), []).append(view.render(state)[0].astype(np.float32) / 255)
    return out


def with_curve_views(agent, views: dict[int, list[np.ndarray]]):
    """Replace the agent's decision rule by the best score over the straight and curve views."""
    def act(obs):
        imagined = agent.imaginer(obs, agent.candidates)
        prefs = agent.preference_for(obs)
        scores = 1 - ssim_batch(torch.as_tensor(imagined), torch.as_tensor(prefs[:, None])).numpy()
        for b, info in enumerate(obs.tracks):
            for p in views.get(lane_index_of(info.lane_ids[0]), []):
                other = 1 - ssim_batch(torch.as_tensor(imagined[b]), torch.as_tensor(p[None])).numpy()
                scores[b] = np.minimum(scores[b], other)
        return agent.candidates[scores.argmin(axis=1)].astype(float)
    agent.act = act
    return agent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--town", default="mountain")
    ap.add_argument("--track", default="C")
    ap.add_argument("--model-dir", default=None, help="forward model for pml (default: the shipped one)")
    ap.add_argument("--agents", nargs="+", default=["pml", "oracle-pml"], choices=["pml", "oracle-pml"])
    ap.add_argument("--settings", nargs="+", default=None,
                    help="subset of: default, 'crop 0.45', refine, 'curve views', 'fine candidates', "
                         "'imagined preference', 'route preference', pml-route")
    args = ap.parse_args()
    torch.set_num_threads(1)
    town = pml_sumo.load_town(args.town)
    variants = list(town.track(args.track).variants)
    settings = {"default": {}, "crop 0.45": {"crop_top_frac": 0.45}, "refine": {"refine": True},
                "curve views": {}, "fine candidates": {"candidates": "fine"},
                "imagined preference": {"imagined_preference": True}, "route preference": {"preference": "route"},
                "pml-route": dict(ROUTE_PLANNER)}
    makers = {"pml": lambda t, **kw: make_pml(t, model_dir=args.model_dir, **kw), "oracle-pml": make_oracle}
    chosen = {k: v for k, v in settings.items() if args.settings is None or k in args.settings}
    for label in args.agents:
        make = makers[label]
        for name, kwargs in chosen.items():
            agent = make(town, **kwargs)
            if name == "curve views":
                agent = with_curve_views(agent, curve_views(town, agent.ego_view))
            run = run_episodes(town, variants, agent, concurrent=True, renderer=episode_renderer(agent.ego_view),
                               record=False)
            devs = [r.mean_deviation_m for r in run.results]
            ok = sum(r.success for r in run.results)
            print(f"{args.town} {args.track} {label:10s} {name:20s}: lanes "
                  + " ".join(f"{d:.3f}" for d in devs) + f" m, mean {np.mean(devs):.3f} m, {ok}/{len(devs)} succeed",
                  flush=True)


if __name__ == "__main__":
    main()
