"""Route commands on J tracks: pml and oracle-pml, every J variant of every town, several ways.

- route views (default): the views along the track's route through each junction, followed in
  step with the ego's progress, looking one model horizon ahead;
- turn view: one preference per command (the view 6 m into a turn of the town's J track);
- none: lane preferences only;
- taught route: `pml-map`'s settings (`ROUTE_PLANNER`: the views along the whole route, not just
  near junctions, imagined preferences, fine candidates, median filter);
- tuned: route views near junctions, elsewhere `pml-tuned`'s settings (`TUNED_PLANNER`).

    python studies/junction_tracks.py [--towns village bridges mountain highway] [--modes ...]
                                      [--model-dir DIR]
"""
import argparse

import torch

import pml_sumo
from pml_sumo.agents.pml import ROUTE_PLANNER, TUNED_PLANNER, make_oracle, make_pml
from pml_sumo.driving.episode import run_episodes
from pml_sumo.views.ego_view import episode_renderer

MODES = {"route views": dict(command_mode="route_views"), "turn view": dict(command_mode="turn_view"),
         "none": dict(use_route_commands=False),
         "taught route": dict(ROUTE_PLANNER), "tuned": dict(TUNED_PLANNER)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--towns", nargs="+", default=["village", "bridges", "mountain", "highway"])
    ap.add_argument("--modes", nargs="+", default=list(MODES), choices=list(MODES))
    ap.add_argument("--model-dir", default=None, help="forward model for pml (default: the shipped one)")
    args = ap.parse_args()
    torch.set_num_threads(1)
    totals: dict[tuple[str, str], list[int]] = {}
    for name in args.towns:
        town = pml_sumo.load_town(name)
        for label, make in (("pml", lambda t, **kw: make_pml(t, model_dir=args.model_dir, **kw)),
                            ("oracle-pml", make_oracle)):
            for mode in args.modes:
                agent = make(town, **MODES[mode])
                for v in town.track("J").variants:
                    r = run_episodes(town, [v], agent, renderer=episode_renderer(agent.ego_view),
                                     record=False).results[0]
                    ok = r.outcome == "success"
                    totals.setdefault((label, mode), []).append(int(ok))
                    print(f"{name} {v.name} {label} [{mode}]: {r.outcome}, mean deviation "
                          f"{r.mean_deviation_m:.3f} m ({r.reason[:60]})", flush=True)
    for (label, mode), oks in totals.items():
        print(f"{label} [{mode}]: {sum(oks)} of {len(oks)} J runs succeed")


if __name__ == "__main__":
    main()
