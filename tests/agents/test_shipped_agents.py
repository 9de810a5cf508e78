"""The shipped models drive: BC on a short village track, the paper-style PML on a multi-lane highway lane."""
from __future__ import annotations

from pml_sumo.agents.base import make_agent
from pml_sumo.driving.episode import run_episodes
from pml_sumo.views.ego_view import episode_renderer


def _drive(town, agent, track: str, lane: int):
    run = run_episodes(town, [town.variant(track, lane)], agent, renderer=episode_renderer(agent.ego_view),
                       record=False)
    (result,) = run.results
    return result


def test_shipped_bc_drives_a_short_village_track(village):
    agent = make_agent("bc", town=village)
    result = _drive(village, agent, "A", 0)
    assert result.success, result.reason
    assert result.mean_deviation_m < 0.3


def test_pml_keeps_an_inner_lane_of_the_four_lane_highway(highway, shipped_forward_dir):
    agent = make_agent("pml", town=highway)
    assert len(agent.lane_prefs) >= 3          # one preference per lane of the carriageway
    result = _drive(highway, agent, "B", 1)
    assert result.success, result.reason
    assert result.mean_deviation_m < 0.35
