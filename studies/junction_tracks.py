"""Route commands on J tracks: pml and oracle-pml with and without them, every J variant of every town.

    python studies/junction_tracks.py
"""
import torch; torch.set_num_threads(1)
import pml_sumo
from pml_sumo.agents.pml import make_pml, make_oracle
from pml_sumo.ego_view import episode_renderer
from pml_sumo.episode import run_episodes
for name in ("village", "bridges", "mountain", "highway"):
    town = pml_sumo.load_town(name)
    for label, make in (("pml", make_pml), ("oracle-pml", make_oracle)):
        for cmds in (True, False):
            agent = make(town, use_route_commands=cmds)
            for v in town.track("J").variants:
                r = run_episodes(town, [v], agent, renderer=episode_renderer(agent.ego_view), record=False).results[0]
                print(f"{name} {v.name} {label} route_commands={cmds}: {r.outcome} mean dev {r.mean_deviation_m:.3f} m"
                      f" ({r.reason[:60]})", flush=True)
