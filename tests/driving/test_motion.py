"""Ego motion models (kinematic / single-track), speed profiles and seeded imperfect starts."""
from __future__ import annotations

import math

import numpy as np
import pytest

from pml_sumo.agents.base import make_agent
from pml_sumo.driving.dynamics import BicycleConfig, make_state
from pml_sumo.driving.episode import run_episodes
from pml_sumo.driving.motion import DynamicsConfig
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.driving.speed_profile import SpeedProfileConfig, path_curvature_1_m, speed_limits_m_s
from pml_sumo.driving.starts import StartSpread, start_errors
from pml_sumo.driving.stepper import EgoBatch
from pml_sumo.errors import ConfigError

DT = 0.1


def _batch(poses, dynamics=None):
    paths = [ReferencePath.from_polyline(np.array([[0.0, 0.0], [100.0, 0.0]]))] * len(poses)
    return EgoBatch(paths, poses, bicycle=BicycleConfig(), dt_s=DT, actuator=True, dynamics=dynamics)


def test_single_track_goes_straight_like_the_kinematic_model():
    poses = make_state([0.0, 5.0], [0.0, -3.0], [0.3, -2.0], [8.0, 12.0])
    kin, dyn = _batch(poses), _batch(poses, DynamicsConfig("single-track"))
    for _ in range(30):
        for m in (kin, dyn):
            m.advance(np.zeros(2), np.arange(2), np.array([8.0, 12.0]))
    np.testing.assert_allclose(dyn.states, kin.states, atol=1e-9)


def test_single_track_lags_and_follows_the_speed_request():
    poses = make_state([0.0, 0.0], [0.0, 0.0], [0.0, 0.0], [8.0, 8.0])
    kin, dyn = _batch(poses), _batch(poses, DynamicsConfig("single-track", vehicle="ford-escort"))
    for _ in range(5):
        kin.advance(np.array([-0.3, 0.3]))
        dyn.advance(np.array([-0.3, 0.3]))
    # both turn left for a negative command, right for a positive one; the tyres and the
    # actuator make the dynamic model turn less in the first half second
    turn_kin, turn_dyn = kin.states[:, 2], dyn.states[:, 2]
    assert turn_kin[0] > turn_dyn[0] > 0.0 > turn_dyn[1] > turn_kin[1]
    for _ in range(60):
        dyn.advance(np.zeros(1), np.array([0]), np.array([4.0]))
    assert dyn.states[0, 3] == pytest.approx(4.0, abs=0.01) and dyn.states[1, 3] == pytest.approx(8.0)
    dyn.place(np.array([0]), make_state(1.0, 2.0, 0.5, 6.0))
    np.testing.assert_allclose(dyn.model_states[0, [2, 5, 6]], 0.0)
    with pytest.raises(ConfigError, match="dynamics 'tyres'"):
        DynamicsConfig("tyres")


def _turn_path(radius_m: float) -> ReferencePath:
    straight = np.stack([np.linspace(-60, 0, 121), np.zeros(121)], axis=1)
    a = np.linspace(0, math.pi / 2, 80)[1:]
    arc = np.stack([radius_m * np.sin(a), radius_m * (1 - np.cos(a))], axis=1)
    out = np.stack([np.full(120, radius_m), radius_m + np.linspace(0.5, 60, 120)], axis=1)
    return ReferencePath.from_polyline(np.concatenate([straight, arc, out]))


def test_curvature_limited_profile_slows_for_a_junction_turn():
    path = _turn_path(5.0)
    cfg = SpeedProfileConfig("curvature-limited")
    kappa = path_curvature_1_m(path, cfg.curvature_window_m)
    assert kappa.max() == pytest.approx(1 / 5.0, rel=0.1)
    cruise = 30 / 3.6
    v = speed_limits_m_s(path, cruise, cfg)
    assert v.max() == pytest.approx(cruise) and v[0] == pytest.approx(cruise)
    in_turn = (path.s_m > 62) & (path.s_m < 66)
    assert np.all(v[in_turn] <= math.sqrt(cfg.max_lateral_accel_m_s2 * 5.0) * 1.1)
    dv2 = np.diff(v ** 2) / np.diff(path.s_m)
    assert dv2.min() >= -2 * cfg.max_decel_m_s2 - 1e-6 and dv2.max() <= 2 * cfg.max_accel_m_s2 + 1e-6
    np.testing.assert_array_equal(speed_limits_m_s(path, cruise, SpeedProfileConfig()), cruise)
    with pytest.raises(ConfigError, match="speed profile 'fast'"):
        SpeedProfileConfig("fast")


def test_start_errors_are_seeded_bounded_and_scale():
    spread = StartSpread()
    a = start_errors(3, "village/B/0", spread)
    assert a == start_errors(3, "village/B/0", spread)
    assert a != start_errors(4, "village/B/0", spread) and a != start_errors(3, "village/B/1", spread)
    assert start_errors(3, "village/B/0", spread, "ideal") == (0.0, 0.0)
    draws = np.array([start_errors(s, "k", spread) for s in range(400)])
    assert np.abs(draws[:, 0]).max() <= 0.5 and np.abs(draws[:, 1]).max() <= math.radians(3.0)
    assert np.abs(draws[:, 0]).max() > 0.45 and draws[:, 0].min() < 0 < draws[:, 0].max()
    wide = start_errors(3, "village/B/0", StartSpread(1.0, 6.0))
    np.testing.assert_allclose(wide, 2 * np.array(a))
    with pytest.raises(ConfigError, match="start 'perfect'"):
        start_errors(0, "k", spread, "perfect")


def test_offset_start_and_single_track_episode(village):
    variant = village.variant("A", 0)
    run = run_episodes(village, [variant, variant], make_agent("mp"), start_errors=[(0.4, 0.03), (0.0, 0.0)])
    off, ideal = run.results
    assert off.success and ideal.success
    first = run.records.groupby("ego_id").deviation_m.first()
    assert first[off.ego_id] == pytest.approx(0.4, abs=0.02) and first[ideal.ego_id] < 0.02
    assert off.mean_deviation_m > ideal.mean_deviation_m
    run = run_episodes(village, [variant], make_agent("mp"), start_errors=[(0.0, 0.03)],
                       dynamics=DynamicsConfig("single-track"), speed_profile=SpeedProfileConfig("curvature-limited"))
    (res,) = run.results
    assert res.success and 0.001 < res.mean_deviation_m < 0.05
