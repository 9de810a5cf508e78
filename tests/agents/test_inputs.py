"""What each agent sees: the driver hands an agent only the inputs it declares, so an agent without
`map` steers the same whatever the route's geometry, and a camera agent, built without a town,
drives any network."""
from __future__ import annotations

import numpy as np
import pytest

from pml_sumo.agents.base import agent_entry, known_agents, make_agent
from pml_sumo.driving.dynamics import BicycleConfig
from pml_sumo.driving.interface import (
    COMMAND_ISSUE_M,
    Observation,
    TrackInfo,
    agent_inputs,
    is_privileged,
    navigator_commands,
    restricted,
)
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.errors import ConfigError, UndeclaredInputError
from pml_sumo.towns.town import load_town
from pml_sumo.views.ego_view import EgoView
from pml_sumo.views.preferences import route_poses

CAMERA_AGENTS = ("pml", "pml-fast", "pml-straight", "pml-paper", "bc", "bc-paper", "ppo")


def _build(name: str):
    entry = agent_entry(name)
    return make_agent(name, **(entry.contract_kwargs() if entry.contract_kwargs else {}))


def _shifted(path: ReferencePath, by_m: float) -> ReferencePath:
    """The same centreline moved `by_m` to its left."""
    normal = np.column_stack([-np.sin(path.heading_rad), np.cos(path.heading_rad), np.zeros(len(path.s_m))])
    return ReferencePath.from_polyline(path.xyz_m + by_m * normal)


@pytest.fixture(scope="module")
def village_scene(village):
    """Four egos on village B0 (before, in and after its turn, one off-centre), their real masks."""
    variant = village.variant("B", 0)
    path = ReferencePath.from_polyline(variant.centreline_xyz)
    s = np.array([20.0, 55.0, 75.0, 120.0])
    states = route_poses([path] * len(s), s)
    states[:, 3] = 8.3
    states[3, 1] += 0.4
    commands = tuple((float(c.s_m), c.command) for c in variant.junction_commands)
    return village, variant, path, s, states, commands


def _obs(path, s, states, commands, masks, deviation):
    n = len(s)
    return Observation(0.0, 0.1, states.copy(), np.zeros(n), s.copy(), deviation, np.ones(n, bool),
                       tuple(TrackInfo(path, "B", 0, None, (), commands) for _ in range(n)), BicycleConfig(),
                       masks=masks)


@pytest.mark.parametrize("name", [a for a in known_agents() if a in CAMERA_AGENTS or a == "policy"])
def test_an_agent_without_map_steers_the_same_when_the_route_moves(name, village_scene):
    """Shift the route's centreline 0.8 m sideways (the masks, rendered from the true pose, stay):
    every agent that does not read the map steers bit for bit as before."""
    town, _, path, s, states, commands = village_scene
    agent = _build(name)
    assert not is_privileged(agent), f"{name} should not read the map: it declares {sorted(agent_inputs(agent))}"
    view = (agent.ego_view or EgoView(None, image_size_px=agent.mask_size_px)).in_town(town)
    masks = view.render(states)
    steer = []
    for shift_m in (0.0, 0.8):
        moved = _shifted(path, shift_m) if shift_m else path
        obs = _obs(moved, s, states, commands, masks, np.full(len(s), shift_m))
        agent.reset(len(s))
        steer.append(agent.act(restricted(obs, agent_inputs(agent))))
    np.testing.assert_array_equal(steer[0], steer[1])


def test_camera_agents_declare_no_privileged_input_and_the_privileged_ones_do():
    for name in CAMERA_AGENTS:
        if name in known_agents():
            assert agent_inputs(_build(name)) <= {"mask", "speed", "command"}, name
    for name in ("mp", "pml-map", "oracle-pml", "pml-road"):
        assert is_privileged(_build(name)), name
    assert "simulator" in agent_inputs(_build("oracle-pml"))


def test_a_withheld_field_says_which_input_it_belongs_to(village_scene):
    _, _, path, s, states, commands = village_scene
    obs = restricted(_obs(path, s, states, commands, np.zeros((4, 8, 8), np.uint8), np.zeros(4)),
                     frozenset({"mask", "speed", "command"}))
    for field in ("states", "progress_m", "deviation_m", "tracks", "z_m"):
        with pytest.raises(UndeclaredInputError, match=rf"observation.{field} belongs to input 'map'"):
            getattr(obs, field)[0]
    np.testing.assert_array_equal(obs.speed_m_s, states[:, 3])
    assert obs.select(np.array([1, 3])).masks.shape == (2, 8, 8)
    blind = restricted(_obs(path, s, states, commands, np.zeros((4, 8, 8), np.uint8), np.zeros(4)), frozenset({"speed"}))
    with pytest.raises(UndeclaredInputError, match="'mask'"):
        blind.masks[0]
    with pytest.raises(UndeclaredInputError, match="'command'"):
        blind.commands[0]


def test_the_navigator_issues_each_junction_command_ahead_of_it_and_follow_elsewhere():
    path = ReferencePath.from_polyline(np.column_stack([np.linspace(0, 200, 401), np.zeros(401)]))
    info = TrackInfo(path, junction_commands=((100.0, "left"), (160.0, "straight")))
    s = np.array([10.0, 100.0 - COMMAND_ISSUE_M - 1, 100.0 - COMMAND_ISSUE_M + 1, 110.0, 150.0, 199.0])
    assert navigator_commands((info,) * len(s), s) == ("follow", "follow", "left", "left", "straight", "follow")


def test_a_camera_agent_is_built_without_a_town_and_drives_any_network(village):
    """The same `pml-straight` instance drives straight tracks of two towns; given a town it refuses."""
    from pml_sumo.eval.agents import mask_renderer_for

    from pml_sumo.driving.episode import run_episodes

    with pytest.raises(ConfigError, match="reads no map"):
        make_agent("pml", town=village)
    agent = make_agent("pml-straight")
    assert agent.ego_view.town is None
    for town in (village, load_town("bridges")):
        run = run_episodes(town, [town.variant("A", 0)], agent, renderer=mask_renderer_for(agent, town), record=False)
        (result,) = run.results
        assert result.success and result.mean_deviation_m < 0.3, (town.name, result)
