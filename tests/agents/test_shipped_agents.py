"""The shipped models drive: BC on a short village track, the paper-style PML on a multi-lane highway lane."""
from __future__ import annotations

from dataclasses import replace

from pml_sumo.eval.agents import mask_renderer_for

from pml_sumo.agents.base import make_agent
from pml_sumo.driving.episode import run_episodes


def _drive(town, agent, track: str, lane: int):
    run = run_episodes(town, [town.variant(track, lane)], agent, renderer=mask_renderer_for(agent, town),
                       record=False)
    (result,) = run.results
    return result


def test_shipped_bc_drives_a_short_village_track(village):
    agent = make_agent("bc")
    result = _drive(village, agent, "A", 0)
    assert result.success, result.reason
    assert result.mean_deviation_m < 0.3


def test_pml_keeps_an_inner_lane_of_the_four_lane_highway(highway, shipped_forward_dir):
    """The camera agent, from its mask alone, keeps the second lane of a four-lane carriageway."""
    agent = make_agent("pml")
    result = _drive(highway, agent, "B", 1)
    assert result.success, result.reason
    assert result.mean_deviation_m < 0.35
    # the planner reports where its time went, every part measured
    assert set(agent.timings) == {"preferences_s", "encode_s", "imagine_s", "score_s"}
    assert all(t > 0 for t in agent.timings.values()), agent.timings


def test_paper_models_stay_shipped_and_drive(village):
    for name in ("pml-paper", "bc-paper"):
        agent = make_agent(name)
        result = _drive(village, agent, "A", 0)
        assert result.success, (name, result.reason)
        assert result.mean_deviation_m < 0.3, name


def test_the_shipped_models_are_the_generalist_and_the_highway_one():
    from pml_sumo.models.checkpoint import read_card
    from pml_sumo.models.loading import shipped_model_dir

    for kind in ("forward", "bc"):
        general = read_card(shipped_model_dir(kind))["data"]
        paper = read_card(shipped_model_dir(f"{kind}-highway"))["data"]
        assert {"builtin", "grid", "spider", "random"} <= set(general["families"]), kind
        assert general["networks"]["val"] and "highway" in general["networks"]["train"], kind
        assert not set(general["networks"]["val"]) & set(general["networks"]["train"]), kind
        assert paper.get("town", "highway") == "highway" and "families" not in paper, kind


def test_pml_reads_the_camera_pml_map_the_route_and_the_paper_agents_keep_the_papers_rule(village):
    from pml_sumo.agents.pml import FINE_CANDIDATES, SYMMETRIC_CANDIDATES

    pml, oracle = make_agent("pml"), make_agent("oracle-pml", town=village)
    # pml imagines a window of its candidates; its ceiling imagines them all; nothing else differs
    assert pml.config.search == "window" and pml.config.search_window == 6 and oracle.config.search == "all"
    assert replace(pml.config, search="all", search_window=4) == oracle.config
    assert pml.config.preference == "camera" and pml.config.imagined_preference
    assert pml.config.candidates == FINE_CANDIDATES and pml.config.camera_bends
    assert replace(pml.config, search="ladder", search_window=4) == make_agent("pml-fast").config   # the search
    route = make_agent("pml-map", town=village).config
    assert route.preference == "route" and route.imagined_preference and route.candidates == FINE_CANDIDATES
    road, road_oracle = make_agent("pml-road", town=village), make_agent("oracle-pml-road", town=village)
    assert road.config == road_oracle.config and road.config.preference == "lane"
    assert road.config.bend_windows_m and road.config.candidates == FINE_CANDIDATES
    for name in ("pml-paper", "pml-straight"):
        cfg = make_agent(name).config
        assert cfg.preference == "camera" and not cfg.camera_bends and cfg.candidates == SYMMETRIC_CANDIDATES


def test_shipped_ppo_drives_village_b_and_loads_without_stable_baselines3(village):
    """The shipped PPO actor is plain torch from safetensors: building it imports no
    stable-baselines3; its card records the run; it keeps village B's turn (unseen town)."""
    import subprocess
    import sys

    from pml_sumo.models.checkpoint import read_card
    from pml_sumo.models.loading import shipped_model_dir

    code = ("import sys; from pml_sumo.agents.base import make_agent; a = make_agent('ppo'); "
            "print('stable_baselines3' in sys.modules, ','.join(sorted(a.inputs)))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["False", "command,mask,speed"]
    card = read_card(shipped_model_dir("ppo"))
    assert card["model_type"] == "pml_ppo" and card["command"].startswith("pml-sumo train-ppo")
    assert card["metrics"]["timesteps"] >= 1_000_000 and len(card["curve"]) > 200
    assert "highway" in card["data"]["towns"] and "village" not in card["data"]["towns"]
    result = _drive(village, make_agent("ppo"), "B", 0)
    assert result.success, result.reason
    assert result.mean_deviation_m < 0.3
