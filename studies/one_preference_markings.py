"""Can lane markings let one preference serve every lane? Oracle planner on highway A and B, 4 lanes.

    python studies/one_preference_markings.py [town]
"""
import sys

import torch

import pml_sumo
from pml_sumo.agents.pml import make_oracle
from pml_sumo.driving.episode import run_episodes
from pml_sumo.views.ego_view import episode_renderer

torch.set_num_threads(1)

town = pml_sumo.load_town(sys.argv[1] if len(sys.argv) > 1 else "highway")
for markings in (False, True):
    for pref_lane in (-1, 0):
        agent = make_oracle(town, image_size_px=64, markings=markings, preference_lane=pref_lane)
        for tid in ("A", "B"):
            run = run_episodes(town, list(town.track(tid).variants), agent, concurrent=True,
                               renderer=episode_renderer(agent.ego_view), record=False)
            res = run.results
            print(f"markings={markings} preference={'per lane' if pref_lane < 0 else 'lane 0 for all'} track {tid}: "
                  f"success {sum(r.success for r in res)}/{len(res)}, mean dev per lane "
                  f"{[round(r.mean_deviation_m, 3) for r in res]}", flush=True)
