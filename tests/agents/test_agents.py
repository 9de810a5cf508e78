"""Agent interface: a contract test over every registered agent, the registry, and mp itself."""
from __future__ import annotations

import math

import numpy as np
import pytest

from pml_sumo.agents.base import (
    Agent,
    Observation,
    TrackInfo,
    agent_entry,
    check_steering,
    known_agents,
    make_agent,
    register_agent,
)
from pml_sumo.driving.dynamics import BicycleConfig, make_state, step
from pml_sumo.driving.interface import agent_inputs, restricted
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.errors import ConfigError
from pml_sumo.sim.pose import VehicleBody, centre_to_rear_axle, rear_axle_to_centre

BODY = VehicleBody()


def _arc_path(radius_m: float, turn_rad: float, lead_m: float = 20.0) -> ReferencePath:
    """Straight lead along +x from the origin, then an arc (left if turn_rad > 0)."""
    straight = np.stack([np.linspace(0.0, lead_m, 41), np.zeros(41)], axis=1)
    phi = np.linspace(0.0, abs(turn_rad), 200)
    side = math.copysign(1.0, turn_rad)
    arc = np.stack([lead_m + radius_m * np.sin(phi), side * radius_m * (1 - np.cos(phi))], axis=1)
    return ReferencePath.from_polyline(np.concatenate([straight, arc[1:]]))


def _observation(states, paths, masks_shape=None, active=None, progress=None) -> Observation:
    n = len(states)
    masks = None
    if masks_shape is not None:
        masks = np.random.default_rng(0).integers(0, 256, (n,) + masks_shape, dtype=np.uint8)
    return Observation(
        time_s=0.0, dt_s=0.1, states=states, z_m=np.zeros(n),
        progress_m=np.zeros(n) if progress is None else progress, deviation_m=np.zeros(n),
        active=np.ones(n, dtype=bool) if active is None else active,
        tracks=tuple(TrackInfo(p, "T", 0) for p in paths), bicycle=BicycleConfig(), masks=masks)


@pytest.fixture(params=known_agents())
def agent_name(request):
    return request.param


def _build(name: str) -> Agent:
    entry = agent_entry(name)
    return make_agent(name, **(entry.contract_kwargs() if entry.contract_kwargs else {}))


def test_contract_every_registered_agent(agent_name):
    """Every agent declares valid inputs, steers the batch from what the driver hands it (the
    observation restricted to its inputs) and forgets its memory on reset."""
    agent = _build(agent_name)
    assert isinstance(agent, Agent)
    assert isinstance(agent.needs_masks, bool)
    inputs = agent_inputs(agent)
    assert agent.needs_masks == ("mask" in inputs)
    paths = [_arc_path(40.0, 1.0), _arc_path(25.0, -1.2), _arc_path(60.0, 0.5)]
    states = make_state([0.0, 1.0, 2.0], [0.3, -0.2, 0.0], [0.0, 0.05, -0.05], [8.3, 8.3, 5.0])
    view = getattr(agent, "ego_view", None)
    mask_shape = (tuple(view.shape) if view is not None else (160, 160)) if agent.needs_masks else None
    for n in (3, 1):
        agent.reset(n)
        obs = restricted(_observation(states[:n], paths[:n], mask_shape), inputs)
        out = check_steering(agent.act(obs), n, agent_name)
        assert out.shape == (n,)
        agent.reset(n)
        again = check_steering(agent.act(obs), n, agent_name)
        np.testing.assert_allclose(again, out, atol=1e-6)  # reset restores behaviour
    # inactive rows: the output still covers the whole batch
    agent.reset(3)
    obs = restricted(_observation(states, paths, mask_shape, active=np.array([True, False, True])), inputs)
    assert check_steering(agent.act(obs), 3, agent_name).shape == (3,)


def test_unknown_agent_lists_known_names():
    with pytest.raises(ConfigError, match=r"unknown agent 'nope'.*mp"):
        make_agent("nope")


def test_registry_rejects_duplicates_and_bad_options():
    assert "mp" in known_agents()
    with pytest.raises(ConfigError, match="already registered"):
        register_agent("mp", lambda: None)
    with pytest.raises(ConfigError, match="lookahead_secs"):
        make_agent("mp", lookahead_secs=1.0)
    with pytest.raises(ConfigError, match="min_lookahead_m"):
        make_agent("mp", min_lookahead_m=-1.0)


def test_check_steering_rejects_bad_output():
    with pytest.raises(ConfigError, match="shape"):
        check_steering(np.zeros(2), 3)
    with pytest.raises(ConfigError, match="outside"):
        check_steering(np.array([0.0, 1.5]), 2)


def test_mp_steers_back_towards_the_line():
    agent = make_agent("mp")
    path = _arc_path(1e6, 1e-6, lead_m=100.0)  # effectively straight along +x
    states = make_state([10.0, 10.0, 10.0], [1.0, -1.0, 0.0], [0.0, 0.0, 0.0], [8.3] * 3)
    agent.reset(3)
    a = agent.act(_observation(states, [path] * 3, progress=np.full(3, 11.4)))
    assert a[0] > 0.05  # left of the line: steer right
    assert a[1] < -0.05  # right of the line: steer left
    assert abs(a[2]) < 1e-9
    assert a[0] == pytest.approx(-a[1])  # mirrored situation, mirrored command


def _closed_loop(path: ReferencePath, speed: float, steps: int) -> np.ndarray:
    """mp driving the bicycle model alone; deviations of the vehicle centre (T,)."""
    from pml_sumo.driving.reference import ProgressTracker

    agent = make_agent("mp")
    agent.reset(1)
    cfg = BicycleConfig()
    rear0 = centre_to_rear_axle(np.array([[0.0, 0.0]]), np.array([0.0]), BODY)  # centre at start
    state = make_state(rear0[0, 0], rear0[0, 1], 0.0, speed)
    tracker = ProgressTracker([path])
    s = np.zeros(1)
    devs, memory = [], None
    for _ in range(steps):
        centre = rear_axle_to_centre(state[:, :2], state[:, 2], BODY)
        proj = tracker.project(centre, s)
        s = proj.s_m
        if s[0] > path.length_m - 5.0:
            break
        devs.append(proj.deviation_m[0])
        obs = _observation(state, [path], progress=s)
        state, memory = step(state, agent.act(obs), cfg, 0.1, memory)
    return np.array(devs)


@pytest.mark.parametrize("radius_m,turn_rad", [(30.0, math.pi / 2), (12.0, -math.pi / 2),
                                               (150.0, 0.8)])
def test_mp_tracks_curves_closely(radius_m, turn_rad):
    path = _arc_path(radius_m, turn_rad)
    devs = _closed_loop(path, 30.0 / 3.6, 2000)
    assert len(devs) > (path.length_m - 10.0) / (30.0 / 3.6 * 0.1)  # got (nearly) to the end
    assert devs.mean() < 0.15
    assert devs.max() < 0.6


def test_an_old_agent_name_warns_once_and_builds_the_renamed_agent():
    import warnings

    from pml_sumo.agents import base

    base._warned_renames.discard("pml-route")
    with pytest.warns(FutureWarning, match="'pml-route' is now called 'pml-map'"):
        entry = base.agent_entry("pml-route")
    assert entry is base.agent_entry("pml-map")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert base.agent_entry("pml-route") is entry     # once per process
    assert "pml-route" not in base.known_agents()
