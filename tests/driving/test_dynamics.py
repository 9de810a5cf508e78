"""Physics of the kinematic bicycle model and the pose conventions."""
from __future__ import annotations

import math

import numpy as np
import pytest

from pml_sumo.driving.dynamics import ActuatorState, BicycleConfig, make_state, step
from pml_sumo.errors import ConfigError
from pml_sumo.sim.pose import (
    VehicleBody,
    centre_to_rear_axle,
    front_bumper_to_rear_axle,
    rear_axle_to_centre,
    rear_axle_to_front_bumper,
    sumo_angle_deg_to_yaw,
    yaw_to_sumo_angle_deg,
)

DT = 0.1


def rollout(state, steering_seq, config, dt=DT):
    memory = None
    traj = [state]
    for a in steering_seq:
        state, memory = step(state, np.broadcast_to(a, (state.shape[0],)), config, dt, memory)
        traj.append(state)
    return np.stack(traj)  # (T + 1, B, 4)


def test_straight_line_covers_v_times_t():
    cfg = BicycleConfig()
    yaw = np.array([0.0, 0.7, -2.0])
    speed = np.array([8.0, 1.5, 30.0])
    s0 = make_state([1.0, -3.0, 100.0], [2.0, 5.0, -7.0], yaw, speed)
    traj = rollout(s0, np.zeros(50), cfg)
    t = 50 * DT
    np.testing.assert_allclose(traj[-1, :, 0], s0[:, 0] + speed * t * np.cos(yaw), atol=1e-9)
    np.testing.assert_allclose(traj[-1, :, 1], s0[:, 1] + speed * t * np.sin(yaw), atol=1e-9)
    np.testing.assert_allclose(traj[-1, :, 2], yaw, atol=1e-12)
    np.testing.assert_allclose(traj[-1, :, 3], speed)


@pytest.mark.parametrize("a", [-1.0, -0.3, 0.05, 0.6, 1.0])
def test_constant_steering_traces_circle_of_radius_L_over_tan_delta(a):
    cfg = BicycleConfig(wheelbase_m=2.7, max_steer_rad=math.radians(30))
    delta = -a * cfg.max_steer_rad  # counter-clockwise positive
    radius = cfg.wheelbase_m / math.tan(abs(delta))
    s0 = make_state(10.0, 20.0, 0.4, 8.0)
    traj = rollout(s0, np.full(400, a), cfg)[:, 0]  # (T + 1, 4)
    # centre of the circle lies perpendicular to the initial heading, left for delta > 0
    side = np.sign(delta)
    centre = np.array([10.0 - side * radius * math.sin(0.4), 20.0 + side * radius * math.cos(0.4)])
    r = np.hypot(traj[:, 0] - centre[0], traj[:, 1] - centre[1])
    np.testing.assert_allclose(r, radius, rtol=1e-9)
    # turning direction: positive steering (right) turns clockwise
    dyaw = np.diff(np.unwrap(traj[:, 2]))
    assert np.all(np.sign(dyaw) == side)
    # yaw rate v / R
    np.testing.assert_allclose(dyaw, 8.0 * DT / radius * side, rtol=1e-9)


def test_mirrored_steering_gives_mirrored_path():
    cfg = BicycleConfig(max_steer_rate_rad_s=1.0, delay_s=0.2)
    rng = np.random.default_rng(3)
    seq = np.clip(np.cumsum(rng.normal(0, 0.2, 120)), -1, 1)
    s0 = make_state(0.0, 0.0, 0.0, 9.0)
    left = rollout(s0, seq, cfg)[:, 0]
    right = rollout(s0, -seq, cfg)[:, 0]
    np.testing.assert_allclose(right[:, 0], left[:, 0], atol=1e-9)
    np.testing.assert_allclose(right[:, 1], -left[:, 1], atol=1e-9)
    np.testing.assert_allclose(right[:, 2], -left[:, 2], atol=1e-9)
    assert np.abs(left[:, 1]).max() > 1.0  # the sequence actually turned


def test_batch_rows_are_independent_and_inputs_untouched():
    cfg = BicycleConfig(max_steer_rate_rad_s=0.5)
    s = make_state([0.0, 5.0], [0.0, 1.0], [0.0, 1.0], [5.0, 12.0])
    a = np.array([0.4, -0.8])
    s_copy, a_copy = s.copy(), a.copy()
    mem = ActuatorState.initial(2, cfg, DT)
    mem_copy = mem.angle_rad.copy()
    both, _ = step(s, a, cfg, DT, mem)
    one, _ = step(s[1:], a[1:], cfg, DT, mem.select(np.array([1])))
    np.testing.assert_allclose(both[1:], one)
    np.testing.assert_array_equal(s, s_copy)
    np.testing.assert_array_equal(a, a_copy)
    np.testing.assert_array_equal(mem.angle_rad, mem_copy)


def test_delay_shifts_the_command_by_whole_steps():
    delayed = BicycleConfig(delay_s=0.3)
    instant = BicycleConfig()
    seq = np.concatenate([np.full(10, 0.5), np.full(20, -0.2)])
    s0 = make_state(0.0, 0.0, 0.0, 8.0)
    d = rollout(s0, seq, delayed)[:, 0]
    # the delayed vehicle drives straight for 3 steps, then repeats the instant path (shifted)
    np.testing.assert_allclose(d[:4, 1], 0.0, atol=1e-12)
    shifted = rollout(make_state(*d[3]), seq[:-3], instant)[:, 0]
    np.testing.assert_allclose(d[3:], shifted, atol=1e-9)
    assert delayed.delay_steps(DT) == 3


def test_delay_must_be_whole_steps():
    with pytest.raises(ConfigError, match="whole number of steps"):
        BicycleConfig(delay_s=0.25).delay_steps(0.1)


def test_rate_limit_bounds_wheel_angle_change():
    cfg = BicycleConfig(max_steer_rate_rad_s=math.radians(20))
    s = make_state(0.0, 0.0, 0.0, 8.0)
    mem = None
    angles = []
    for _ in range(40):
        s, mem = step(s, np.array([1.0]), cfg, DT, mem)
        angles.append(mem.angle_rad[0])
    changes = np.abs(np.diff(np.concatenate([[0.0], angles])))
    assert changes.max() <= math.radians(20) * DT + 1e-12
    np.testing.assert_allclose(changes[:5], math.radians(2.0))  # ramps at the limit
    assert angles[-1] == pytest.approx(-cfg.max_steer_rad)  # right = clockwise = negative angle
    # without a limit the wheel jumps to the target at once
    _, m2 = step(make_state(0.0, 0.0, 0.0, 8.0), np.array([1.0]), BicycleConfig(), DT)
    assert m2.angle_rad[0] == pytest.approx(-BicycleConfig().max_steer_rad)


def test_steering_saturates_and_rejects_nan():
    cfg = BicycleConfig()
    s = make_state(0.0, 0.0, 0.0, 8.0)
    over, _ = step(s, np.array([3.0]), cfg, DT)
    full, _ = step(s, np.array([1.0]), cfg, DT)
    np.testing.assert_allclose(over, full)
    with pytest.raises(ConfigError, match="finite"):
        step(s, np.array([np.nan]), cfg, DT)
    with pytest.raises(ConfigError, match="shape"):
        step(s, np.zeros(2), cfg, DT)


@pytest.mark.parametrize("kwargs", [dict(wheelbase_m=0.0), dict(max_steer_rad=2.0),
                                    dict(max_steer_rate_rad_s=-1.0), dict(delay_s=-0.1),
                                    dict(wheelbase_m=float("nan"))])
def test_config_validation_names_bad_value(kwargs):
    with pytest.raises(ConfigError, match=list(kwargs)[0]):
        BicycleConfig(**kwargs)


def test_sumo_angle_conversion():
    yaw = np.array([0.0, math.pi / 2, math.pi, -math.pi / 2, 0.3])
    angle = yaw_to_sumo_angle_deg(yaw)
    np.testing.assert_allclose(angle[:4], [90.0, 0.0, 270.0, 180.0], atol=1e-9)
    np.testing.assert_allclose(np.cos(sumo_angle_deg_to_yaw(angle) - yaw), 1.0, atol=1e-12)


def test_reference_points_lie_on_the_axis():
    body = VehicleBody(length_m=4.6, rear_overhang_m=0.9)
    rear = np.array([[10.0, 5.0]])
    yaw = np.array([math.pi / 2])  # facing north
    np.testing.assert_allclose(rear_axle_to_front_bumper(rear, yaw, body), [[10.0, 8.7]])
    np.testing.assert_allclose(rear_axle_to_centre(rear, yaw, body), [[10.0, 6.4]])
    np.testing.assert_allclose(front_bumper_to_rear_axle([[10.0, 8.7]], yaw, body), rear)
    np.testing.assert_allclose(centre_to_rear_axle([[10.0, 6.4]], yaw, body), rear)
    with pytest.raises(ConfigError, match="wheelbase_m"):
        body.check_wheelbase(3.8)


def test_integrate_kernel_is_the_numpy_formula_bit_for_bit():
    from pml_sumo.driving.dynamics import _integrate, _integrate_numpy

    rng = np.random.default_rng(7)
    n = 4000
    state = np.column_stack([rng.uniform(-3e3, 3e3, n), rng.uniform(-3e3, 3e3, n), rng.uniform(-math.pi, math.pi, n),
                             rng.choice([0.0, 0.5, 8.3, 30.0], n)])
    angle = np.concatenate([rng.uniform(-0.6, 0.6, n - 4), [0.0, -0.0, 1e-12, -0.61]])
    state[-8:, 2] = [math.pi - 1e-9, -math.pi, math.pi, 0.0, -0.0, 3.0, -3.1, 1.0]   # yaw wrap-around
    for dt in (0.1, 0.05):
        np.testing.assert_array_equal(_integrate(state, angle, 2.8, dt), _integrate_numpy(state, angle, 2.8, dt))
