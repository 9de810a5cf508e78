"""The dynamic single-track model against the CommonRoad reference (`commonroad-vehicle-models`)
and against physics: steady-state cornering, dissipating tyres, straight-line stability."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from vehiclemodels.parameters_vehicle1 import parameters_vehicle1
from vehiclemodels.parameters_vehicle2 import parameters_vehicle2
from vehiclemodels.parameters_vehicle3 import parameters_vehicle3
from vehiclemodels.vehicle_dynamics_st import vehicle_dynamics_st

from pml_sumo.driving import single_track as st
from pml_sumo.driving.dynamics import BicycleConfig
from pml_sumo.errors import ConfigError

REFERENCE = {"ford-escort": parameters_vehicle1, "bmw-320i": parameters_vehicle2,
             "vw-vanagon": parameters_vehicle3}
DT = 0.1


def random_states(rng: np.random.Generator, n: int, speed_lo: float = 1.0, speed_hi: float = 30.0) -> np.ndarray:
    s = np.zeros((n, 7))
    s[:, st.X] = rng.uniform(-200, 200, n)
    s[:, st.Y] = rng.uniform(-200, 200, n)
    s[:, st.STEER] = rng.uniform(-0.6, 0.6, n)
    s[:, st.SPEED] = rng.uniform(speed_lo, speed_hi, n)
    s[:, st.YAW] = rng.uniform(-4, 4, n)
    s[:, st.YAW_RATE] = rng.uniform(-0.8, 0.8, n)
    s[:, st.SLIP] = rng.uniform(-0.15, 0.15, n)
    return s


def reference_rhs(p, tau_s):
    def f(_t, x, target, accel):
        return vehicle_dynamics_st(list(x), [(target - x[2]) / tau_s, accel], p)
    return f


@pytest.mark.parametrize("name", list(REFERENCE))
def test_parameter_sets_are_the_reference_vehicles(name):
    ours, ref = st.vehicle(name), REFERENCE[name]()
    pairs = [(ours.mass_kg, ref.m), (ours.yaw_inertia_kg_m2, ref.I_z), (ours.cog_to_front_axle_m, ref.a),
             (ours.cog_to_rear_axle_m, ref.b), (ours.cog_height_m, ref.h_s),
             (ours.friction_coefficient, ref.tire.p_dy1),
             (ours.cornering_stiffness_front_1_rad, -ref.tire.p_ky1 / ref.tire.p_dy1),
             (ours.cornering_stiffness_rear_1_rad, -ref.tire.p_ky1 / ref.tire.p_dy1),
             (ours.max_steer_rad, ref.steering.max), (-ours.max_steer_rad, ref.steering.min),
             (ours.max_steer_rate_rad_s, ref.steering.v_max), (-ours.max_steer_rate_rad_s, ref.steering.v_min),
             (ours.max_accel_m_s2, ref.longitudinal.a_max), (ours.switch_speed_m_s, ref.longitudinal.v_switch),
             (ours.min_speed_m_s, ref.longitudinal.v_min), (ours.max_speed_m_s, ref.longitudinal.v_max),
             (ours.length_m, ref.l), (ours.width_m, ref.w)]
    for a, b in pairs:
        assert a == pytest.approx(b, rel=1e-12)


@pytest.mark.parametrize("name", list(REFERENCE))
def test_derivatives_equal_the_reference_on_random_states(name):
    cfg = st.SingleTrackConfig(vehicle=st.vehicle(name))
    rng = np.random.default_rng(1)
    s = random_states(rng, 200, speed_lo=-2.0, speed_hi=40.0)
    s[:20, st.SPEED] = rng.uniform(-0.099, 0.099, 20)   # the kinematic branch
    s[20:25, st.STEER] = [0.91, -0.91, 1.066, -1.066, 1.023]   # at or beyond the wheel-angle limits
    target = rng.uniform(-1.2, 1.2, 200)
    accel = rng.uniform(-15, 15, 200)                    # beyond the acceleration limits too
    ours = st.derivatives(s, target, cfg, accel)
    f = reference_rhs(REFERENCE[name](), cfg.steer_time_constant_s)
    ref = np.array([f(0.0, s[b], target[b], accel[b]) for b in range(len(s))])
    np.testing.assert_allclose(ours, ref, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("name", list(REFERENCE))
def test_step_matches_the_reference_integrated_accurately(name):
    """One 0.1 s step against the reference right-hand side integrated to 1e-12: error < 1e-6."""
    cfg = st.SingleTrackConfig(vehicle=st.vehicle(name))
    rng = np.random.default_rng(2)
    n = 24
    s = random_states(rng, n, speed_lo=2.0, speed_hi=35.0)
    target = rng.uniform(-0.6, 0.6, n)
    accel = rng.uniform(-3.0, 3.0, n)
    ours = st.step(s, target, cfg, DT, accel)
    f = reference_rhs(REFERENCE[name](), cfg.steer_time_constant_s)
    for b in range(n):
        sol = solve_ivp(f, (0.0, DT), s[b], args=(target[b], accel[b]), method="DOP853",
                        rtol=1e-12, atol=1e-12)
        assert np.abs(sol.y[:, -1] - ours[b]).max() < 1e-6, (b, sol.y[:, -1] - ours[b])


def test_step_is_pure_and_batched():
    cfg = st.SingleTrackConfig()
    rng = np.random.default_rng(3)
    s = random_states(rng, 5)
    before = s.copy()
    target = rng.uniform(-0.5, 0.5, 5)
    together = st.step(s, target, cfg, DT)
    np.testing.assert_array_equal(s, before)
    alone = np.concatenate([st.step(s[i:i + 1], target[i:i + 1], cfg, DT) for i in range(5)])
    np.testing.assert_array_equal(together, alone)


@pytest.mark.parametrize("speed_m_s", [5.0, 12.0, 25.0])
def test_steady_state_cornering(speed_m_s):
    """Equal normalised cornering stiffness front and rear: neutral steer, yaw rate v * delta / L,
    slip delta * (l_r - v^2 / (mu C_S g)) / L, lateral acceleration v * yaw rate."""
    cfg = st.SingleTrackConfig()
    v = cfg.vehicle
    delta = 0.05
    s = st.from_pose(np.zeros((1, 2)), 0.0, speed_m_s, cfg, steer_rad=delta)
    for _ in range(100):   # 10 s
        s = st.step(s, np.array([delta]), cfg, DT)
    L = v.wheelbase_m
    r = s[0, st.YAW_RATE]
    assert s[0, st.SPEED] == pytest.approx(speed_m_s, abs=1e-12)
    assert r == pytest.approx(speed_m_s * delta / L, rel=1e-6)
    slip = delta * (v.cog_to_rear_axle_m - speed_m_s ** 2 / (v.friction_coefficient * v.cornering_stiffness_rear_1_rad * st.GRAVITY_M_S2)) / L
    assert s[0, st.SLIP] == pytest.approx(slip, rel=1e-6, abs=1e-9)
    # the circle: the centre of mass keeps its distance v / r from the turning centre
    heading = s[0, st.YAW] + s[0, st.SLIP]
    centre = s[0, :2] + (speed_m_s / r) * np.array([-math.sin(heading), math.cos(heading)])
    s2 = s
    for _ in range(20):
        s2 = st.step(s2, np.array([delta]), cfg, DT)
        assert np.hypot(*(s2[0, :2] - centre)) == pytest.approx(speed_m_s / r, rel=1e-6)


def test_tyre_forces_only_dissipate():
    """Axle forces reconstructed from the derivatives never do positive work on the slip velocities."""
    cfg = st.SingleTrackConfig()
    v = cfg.vehicle
    rng = np.random.default_rng(4)
    s = random_states(rng, 500, speed_lo=1.0, speed_hi=35.0)
    accel = rng.uniform(-3.0, 3.0, 500)
    d = st.derivatives(s, s[:, st.STEER], cfg, accel)   # target = current angle: no steering motion
    speed, slip, r, delta = s[:, st.SPEED], s[:, st.SLIP], s[:, st.YAW_RATE], s[:, st.STEER]
    lateral = v.mass_kg * speed * (d[:, st.SLIP] + r)          # F_front + F_rear
    moment = v.yaw_inertia_kg_m2 * d[:, st.YAW_RATE]           # l_f F_front - l_r F_rear
    lf, lr = v.cog_to_front_axle_m, v.cog_to_rear_axle_m
    f_front = (moment + lr * lateral) / (lf + lr)
    f_rear = (lf * lateral - moment) / (lf + lr)
    power = (f_front * (speed * slip + lf * r - speed * delta) + f_rear * (speed * slip - lr * r))
    assert np.all(power <= 1e-9 * np.abs(f_front * speed + f_rear * speed + 1.0))
    assert np.any(power < -1.0)


def test_straight_line_is_stable():
    cfg = st.SingleTrackConfig()
    s = st.from_pose(np.zeros((3, 2)), 0.3, np.array([5.0, 15.0, 30.0]), cfg)
    s[:, st.YAW_RATE] = 0.4
    s[:, st.SLIP] = -0.05
    for _ in range(80):
        s = st.step(s, np.zeros(3), cfg, DT)
    assert np.all(np.abs(s[:, st.YAW_RATE]) < 1e-4) and np.all(np.abs(s[:, st.SLIP]) < 1e-4)


def test_steering_command_sign_and_actuator():
    """Our command +1 steers right (clockwise) through the kinematic model's angle mapping; the
    wheels follow the target at most at the vehicle's steering rate."""
    cfg = st.SingleTrackConfig()
    bicycle = BicycleConfig()
    target = st.steering_target_rad(np.array([1.0, -1.0, 0.0]), bicycle)
    np.testing.assert_allclose(target, [-bicycle.max_steer_rad, bicycle.max_steer_rad, 0.0])
    s = st.from_pose(np.zeros((3, 2)), 0.0, 10.0, cfg)
    s1 = st.step(s, target, cfg, DT)
    np.testing.assert_allclose(np.abs(s1[:2, st.STEER]), cfg.vehicle.max_steer_rate_rad_s * DT, rtol=1e-9)
    for _ in range(30):
        s1 = st.step(s1, target, cfg, DT)
    assert s1[0, st.YAW_RATE] < -0.1 < 0.1 < s1[1, st.YAW_RATE]
    assert s1[2, st.YAW_RATE] == 0.0
    np.testing.assert_allclose(s1[:2, st.STEER], target[:2], atol=1e-3)


def test_pose_round_trip():
    cfg = st.SingleTrackConfig(vehicle=st.vehicle("vw-vanagon"))
    xy = np.array([[1.0, 2.0], [-5.0, 3.0]])
    yaw = np.array([0.4, -3.0])
    pose = st.to_pose(st.from_pose(xy, yaw, 8.0, cfg), cfg)
    np.testing.assert_allclose(pose[:, :2], xy, atol=1e-12)
    np.testing.assert_allclose(pose[:, 2], yaw, atol=1e-12)


def test_bad_values_raise_config_errors():
    with pytest.raises(ConfigError, match="unknown vehicle 'tesla'.*bmw-320i"):
        st.vehicle("tesla")
    with pytest.raises(ConfigError, match="steer_time_constant_s"):
        st.SingleTrackConfig(steer_time_constant_s=0.0)
    with pytest.raises(ConfigError, match=r"shape \(B, 7\)"):
        st.step(np.zeros((2, 4)), np.zeros(2), st.SingleTrackConfig(), DT)
    s = st.from_pose(np.zeros((1, 2)), 0.0, 5.0, st.SingleTrackConfig())
    with pytest.raises(ConfigError, match="steer_target_rad must be finite"):
        st.step(s, np.array([np.nan]), st.SingleTrackConfig(), DT)
