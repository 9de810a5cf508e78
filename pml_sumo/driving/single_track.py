"""Dynamic single-track model with linear tyres and load transfer: pure, batched.

The equations are those of the CommonRoad single-track model (`vehicle_dynamics_st` of the package
`commonroad-vehicle-models`, 2020 revision, reference point the centre of mass), written again over
arrays and tested equal to it: lateral tyre forces proportional to slip angle and to the axle load,
the load shifting between the axles with longitudinal acceleration, and the kinematic single-track
model below `KINEMATIC_BELOW_M_S` (the dynamic equations divide by the speed). The steering and
acceleration inputs pass through the reference's constraints (wheel-angle limits, steering-rate
limits, the acceleration limit falling off above the switching speed).

State rows `(B, 7)`, as in CommonRoad: `(x_m, y_m, steer_rad, speed_m_s, yaw_rad, yaw_rate_rad_s,
slip_rad)`: centre-of-mass position in the world frame, road-wheel angle (counter-clockwise positive),
speed of the centre of mass, heading (counter-clockwise from +x, not wrapped), yaw rate, and the slip
angle between heading and velocity.

Inputs held over a step: a road-wheel angle target and a longitudinal acceleration. The wheels follow
the target through a first-order actuator, steering rate `(target - steer) / steer_time_constant_s`
(then the reference's rate and angle limits). The step integrates with classic Runge-Kutta on
sub-steps short against the tyre dynamics (their time constant shrinks as 1 / speed).

Our steering command `a` in [-1, 1] maps to the wheel-angle target exactly as in the kinematic
model: `BicycleConfig.steering_to_angle_rad` (`-a * max_steer_rad`), see `steering_target_rad`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from pml_sumo.errors import ConfigError

X, Y, STEER, SPEED, YAW, YAW_RATE, SLIP = range(7)
STATE_DIM = 7
GRAVITY_M_S2 = 9.81
KINEMATIC_BELOW_M_S = 0.1
MAX_SUBSTEPS = 4000
_STIFFNESS_STEP = 0.1    # sub-step x fastest tyre rate; RK4 error per sub-step ~ 0.1**5 / 120


def _positive(obj: object, *names: str) -> None:
    for name in names:
        v = getattr(obj, name)
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0.0):
            raise ConfigError(f"{type(obj).__name__} {getattr(obj, 'name', '')!r}: {name} must be "
                              f"positive and finite, got {v!r}")


@dataclass(frozen=True)
class VehicleParams:
    """The single-track parameters of one vehicle (SI units; CommonRoad names in brackets).

    cornering_stiffness_*_1_rad [C_S]: lateral force per slip angle per vertical load (1/rad);
    friction_coefficient [mu]; cog_height_m [h_s]: sprung-mass centre of gravity above ground.
    Steering limits [steering.min/max, v_min/v_max]; acceleration [longitudinal.a_max, v_switch,
    v_min, v_max]. length_m / width_m: body size.
    """

    name: str
    mass_kg: float
    yaw_inertia_kg_m2: float
    cog_to_front_axle_m: float
    cog_to_rear_axle_m: float
    cog_height_m: float
    friction_coefficient: float
    cornering_stiffness_front_1_rad: float
    cornering_stiffness_rear_1_rad: float
    max_steer_rad: float
    max_steer_rate_rad_s: float
    max_accel_m_s2: float
    switch_speed_m_s: float
    min_speed_m_s: float
    max_speed_m_s: float
    length_m: float
    width_m: float

    def __post_init__(self) -> None:
        _positive(self, "mass_kg", "yaw_inertia_kg_m2", "cog_to_front_axle_m", "cog_to_rear_axle_m",
                  "cog_height_m", "friction_coefficient", "cornering_stiffness_front_1_rad",
                  "cornering_stiffness_rear_1_rad", "max_steer_rad", "max_steer_rate_rad_s",
                  "max_accel_m_s2", "switch_speed_m_s", "max_speed_m_s", "length_m", "width_m")
        if self.max_steer_rad >= math.pi / 2:
            raise ConfigError(f"vehicle {self.name!r}: max_steer_rad must be below pi/2, "
                              f"got {self.max_steer_rad!r}")
        if not (math.isfinite(self.min_speed_m_s) and self.min_speed_m_s < self.max_speed_m_s):
            raise ConfigError(f"vehicle {self.name!r}: min_speed_m_s must be finite and below "
                              f"max_speed_m_s={self.max_speed_m_s}, got {self.min_speed_m_s!r}")

    @property
    def wheelbase_m(self) -> float:
        return self.cog_to_front_axle_m + self.cog_to_rear_axle_m


# CommonRoad vehicles 1..3 (parameters_vehicle1..3 with the shared tyre file: p_dy1 = 1.0489,
# p_ky1 = -21.92, hence mu = 1.0489 and C_S = 21.92 / 1.0489 on both axles).
_MU = 1.0489
_C_S = 21.92 / 1.0489
VEHICLES: dict[str, VehicleParams] = {v.name: v for v in (
    VehicleParams("ford-escort", mass_kg=1225.8878467253344, yaw_inertia_kg_m2=1538.8533713561394,
                  cog_to_front_axle_m=0.88392, cog_to_rear_axle_m=1.50876, cog_height_m=0.59436,
                  friction_coefficient=_MU, cornering_stiffness_front_1_rad=_C_S,
                  cornering_stiffness_rear_1_rad=_C_S, max_steer_rad=0.91, max_steer_rate_rad_s=0.4,
                  max_accel_m_s2=11.5, switch_speed_m_s=4.755, min_speed_m_s=-13.9,
                  max_speed_m_s=45.8, length_m=4.298, width_m=1.674),
    VehicleParams("bmw-320i", mass_kg=1093.2952334674046, yaw_inertia_kg_m2=1791.5995300122856,
                  cog_to_front_axle_m=1.1561957064, cog_to_rear_axle_m=1.4227170936,
                  cog_height_m=0.61373004, friction_coefficient=_MU,
                  cornering_stiffness_front_1_rad=_C_S, cornering_stiffness_rear_1_rad=_C_S,
                  max_steer_rad=1.066, max_steer_rate_rad_s=0.4, max_accel_m_s2=11.5,
                  switch_speed_m_s=7.319, min_speed_m_s=-13.9, max_speed_m_s=50.8, length_m=4.508,
                  width_m=1.61),
    VehicleParams("vw-vanagon", mass_kg=1478.8979637767998, yaw_inertia_kg_m2=2473.1176915564442,
                  cog_to_front_axle_m=1.1507916024, cog_to_rear_axle_m=1.3211363976000001,
                  cog_height_m=0.804490644, friction_coefficient=_MU,
                  cornering_stiffness_front_1_rad=_C_S, cornering_stiffness_rear_1_rad=_C_S,
                  max_steer_rad=1.023, max_steer_rate_rad_s=0.4, max_accel_m_s2=11.5,
                  switch_speed_m_s=7.824, min_speed_m_s=-11.2, max_speed_m_s=41.7, length_m=4.569,
                  width_m=1.844),
)}
DEFAULT_VEHICLE = "bmw-320i"


def vehicle(name: str) -> VehicleParams:
    """A parameter set by name (ConfigError naming the valid ones)."""
    if name not in VEHICLES:
        raise ConfigError(f"unknown vehicle {name!r}; valid: {', '.join(VEHICLES)}")
    return VEHICLES[name]


@dataclass(frozen=True)
class SingleTrackConfig:
    """A vehicle with its steering actuator and the integration's longest sub-step."""

    vehicle: VehicleParams = VEHICLES[DEFAULT_VEHICLE]
    steer_time_constant_s: float = 0.1
    max_substep_s: float = 0.01

    def __post_init__(self) -> None:
        if not isinstance(self.vehicle, VehicleParams):
            raise ConfigError(f"vehicle must be a VehicleParams, got {self.vehicle!r}")
        _positive(self, "steer_time_constant_s", "max_substep_s")
        if self.steer_time_constant_s > 5.0 or self.max_substep_s > 0.1:
            raise ConfigError(f"steer_time_constant_s must be <= 5 s and max_substep_s <= 0.1 s, "
                              f"got {self.steer_time_constant_s} and {self.max_substep_s}")

    def packed(self) -> np.ndarray:
        """The parameters as the kernel's float array."""
        v = self.vehicle
        return np.array([v.cog_to_front_axle_m, v.cog_to_rear_axle_m, v.cog_height_m, v.mass_kg,
                         v.yaw_inertia_kg_m2, v.friction_coefficient,
                         v.cornering_stiffness_front_1_rad, v.cornering_stiffness_rear_1_rad,
                         v.max_steer_rad, v.max_steer_rate_rad_s, v.max_accel_m_s2,
                         v.switch_speed_m_s, v.min_speed_m_s, v.max_speed_m_s,
                         self.steer_time_constant_s], dtype=np.float64)


def steering_target_rad(steering: np.ndarray, bicycle: object) -> np.ndarray:
    """Wheel-angle targets for commands in [-1, 1]: the kinematic model's mapping
    (`BicycleConfig.steering_to_angle_rad`, negative command = left = counter-clockwise)."""
    return bicycle.steering_to_angle_rad(np.asarray(steering, dtype=float))


def substep_counts(speed_m_s: np.ndarray, dt_s: float, config: SingleTrackConfig,
                   accel_m_s2: np.ndarray | float = 0.0) -> np.ndarray:
    """Sub-steps per row `(B,)`: at most `max_substep_s` long and short against the tyre dynamics."""
    v = config.vehicle
    lf, lr, mu = v.cog_to_front_axle_m, v.cog_to_rear_axle_m, v.friction_coefficient
    csf, csr, g = v.cornering_stiffness_front_1_rad, v.cornering_stiffness_rear_1_rad, GRAVITY_M_S2
    speed = np.maximum(np.abs(np.asarray(speed_m_s, dtype=float)), KINEMATIC_BELOW_M_S)
    # the diagonal rates of the yaw-rate and slip equations (1/s), upper bound with load transfer
    accel = np.minimum(np.abs(np.asarray(accel_m_s2, dtype=float)), v.max_accel_m_s2)
    load = 1.0 + accel * v.cog_height_m / (g * min(lf, lr))
    rate = load * mu * g / speed * (v.mass_kg * lf * lr * (lf * csf + lr * csr)
                                    / (v.yaw_inertia_kg_m2 * (lf + lr)) + (csr * lf + csf * lr) / (lf + lr))
    rate = np.maximum(rate, 1.0 / config.steer_time_constant_s)
    n = np.maximum(np.ceil(dt_s / config.max_substep_s - 1e-9), np.ceil(dt_s * rate / _STIFFNESS_STEP))
    return np.minimum(n, MAX_SUBSTEPS).astype(np.int64)


def step(state: np.ndarray, steer_target_rad: np.ndarray, config: SingleTrackConfig, dt_s: float,
         accel_m_s2: np.ndarray | float = 0.0) -> np.ndarray:
    """Advance every vehicle by `dt_s`; returns the next `(B, 7)` state (inputs not modified).

    steer_target_rad: `(B,)` wheel-angle targets (counter-clockwise positive; clipped to the
    vehicle's limit); accel_m_s2: `(B,)` or scalar longitudinal acceleration requests. Both are
    held over the step.
    """
    if not (math.isfinite(dt_s) and 0.0 < dt_s <= 1.0):
        raise ConfigError(f"dt_s must be in (0, 1] s, got {dt_s!r}")
    state = np.asarray(state, dtype=np.float64)
    if state.ndim != 2 or state.shape[1] != STATE_DIM:
        raise ConfigError(f"state must have shape (B, {STATE_DIM}), got {state.shape}")
    n = state.shape[0]
    target = np.broadcast_to(np.asarray(steer_target_rad, dtype=np.float64), (n,))
    accel = np.broadcast_to(np.asarray(accel_m_s2, dtype=np.float64), (n,))
    for name, arr in (("state", state), ("steer_target_rad", target), ("accel_m_s2", accel)):
        if not np.all(np.isfinite(arr)):
            raise ConfigError(f"{name} must be finite, got non-finite values in rows "
                              f"{np.flatnonzero(~np.isfinite(arr).reshape(n, -1).all(axis=1))[:5]}")
    lim = config.vehicle.max_steer_rad
    target = np.clip(target, -lim, lim)
    counts = substep_counts(state[:, SPEED], dt_s, config, accel)
    return _step_kernel(np.ascontiguousarray(state), np.ascontiguousarray(target),
                        np.ascontiguousarray(accel), config.packed(), float(dt_s), counts)


def derivatives(state: np.ndarray, steer_target_rad: np.ndarray, config: SingleTrackConfig,
                accel_m_s2: np.ndarray | float = 0.0) -> np.ndarray:
    """The right-hand side `(B, 7)` with the actuator and the input constraints (for tests)."""
    state = np.ascontiguousarray(state, dtype=np.float64)
    n = state.shape[0]
    target = np.ascontiguousarray(np.broadcast_to(np.asarray(steer_target_rad, float), (n,)))
    accel = np.ascontiguousarray(np.broadcast_to(np.asarray(accel_m_s2, float), (n,)))
    out = np.empty_like(state)
    p = config.packed()
    for b in range(n):
        _rhs(state[b], target[b], accel[b], p, out[b])
    return out


def from_pose(rear_xy_m: np.ndarray, yaw_rad: np.ndarray, speed_m_s: np.ndarray,
              config: SingleTrackConfig, steer_rad: np.ndarray | float = 0.0) -> np.ndarray:
    """States `(B, 7)` at rest in the lateral sense (no yaw rate, no slip) from rear-axle poses."""
    rear_xy_m = np.asarray(rear_xy_m, dtype=float).reshape(-1, 2)
    n = rear_xy_m.shape[0]
    yaw = np.broadcast_to(np.asarray(yaw_rad, dtype=float), (n,))
    out = np.zeros((n, STATE_DIM))
    b = config.vehicle.cog_to_rear_axle_m
    out[:, X] = rear_xy_m[:, 0] + b * np.cos(yaw)
    out[:, Y] = rear_xy_m[:, 1] + b * np.sin(yaw)
    out[:, STEER] = steer_rad
    out[:, SPEED] = speed_m_s
    out[:, YAW] = yaw
    return out


def to_pose(state: np.ndarray, config: SingleTrackConfig) -> np.ndarray:
    """Rear-axle poses `(B, 4)` `(x_m, y_m, yaw_rad wrapped to [-pi, pi), speed_m_s)`, the
    kinematic model's state layout (`pml_sumo.driving.dynamics`)."""
    state = np.asarray(state, dtype=float)
    b = config.vehicle.cog_to_rear_axle_m
    yaw = state[:, YAW]
    return np.stack([state[:, X] - b * np.cos(yaw), state[:, Y] - b * np.sin(yaw),
                     (yaw + np.pi) % (2.0 * np.pi) - np.pi, state[:, SPEED]], axis=1)


@numba.njit(cache=True, nogil=True)
def _rhs(x, target, accel_req, p, out):  # pragma: no cover - compiled
    lf, lr, h, m, inertia, mu, csf, csr = p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]
    steer_max, rate_max, a_max, v_switch, v_min, v_max, tau = p[8], p[9], p[10], p[11], p[12], p[13], p[14]
    g = 9.81
    delta, v, slip = x[2], x[3], x[6]
    # first-order actuator, then the reference's steering constraints
    u0 = (target - delta) / tau
    if (delta <= -steer_max and u0 <= 0.0) or (delta >= steer_max and u0 >= 0.0):
        u0 = 0.0
    elif u0 <= -rate_max:
        u0 = -rate_max
    elif u0 >= rate_max:
        u0 = rate_max
    # acceleration constraints
    pos_limit = a_max * v_switch / v if v > v_switch else a_max
    u1 = accel_req
    if (v <= v_min and u1 <= 0.0) or (v >= v_max and u1 >= 0.0):
        u1 = 0.0
    elif u1 <= -a_max:
        u1 = -a_max
    elif u1 >= pos_limit:
        u1 = pos_limit
    lwb = lf + lr
    if abs(v) < 0.1:
        tan_d = math.tan(delta)
        beta = math.atan(tan_d * lr / lwb)
        out[0] = v * math.cos(beta + x[4])
        out[1] = v * math.sin(beta + x[4])
        out[2] = u0
        out[3] = u1
        out[4] = v * math.cos(beta) * tan_d / lwb
        cos_d = math.cos(delta)
        d_beta = (lr * u0) / (lwb * cos_d ** 2 * (1.0 + (tan_d ** 2 * lr / lwb) ** 2))
        out[5] = 1.0 / lwb * (u1 * math.cos(slip) * tan_d - v * math.sin(slip) * d_beta * tan_d
                              + v * math.cos(slip) * u0 / cos_d ** 2)
        out[6] = d_beta
        return
    load_f = g * lr - u1 * h      # front and rear axle loads per mass (load transfer)
    load_r = g * lf + u1 * h
    out[0] = v * math.cos(slip + x[4])
    out[1] = v * math.sin(slip + x[4])
    out[2] = u0
    out[3] = u1
    out[4] = x[5]
    out[5] = (-mu * m / (v * inertia * lwb) * (lf ** 2 * csf * load_f + lr ** 2 * csr * load_r) * x[5]
              + mu * m / (inertia * lwb) * (lr * csr * load_r - lf * csf * load_f) * slip
              + mu * m / (inertia * lwb) * lf * csf * load_f * delta)
    out[6] = ((mu / (v ** 2 * lwb) * (csr * load_r * lr - csf * load_f * lf) - 1.0) * x[5]
              - mu / (v * lwb) * (csr * load_r + csf * load_f) * slip
              + mu / (v * lwb) * (csf * load_f) * delta)


@numba.njit(cache=True, nogil=True)
def _step_kernel(state, target, accel, p, dt, counts):  # pragma: no cover - compiled
    n = state.shape[0]
    out = state.copy()
    k1 = np.empty(7)
    k2 = np.empty(7)
    k3 = np.empty(7)
    k4 = np.empty(7)
    tmp = np.empty(7)
    rate, tau = p[9], p[14]
    for b in range(n):
        x = out[b]
        # the actuator's rate limit lets go when |target - steer| falls to rate * tau: put a
        # sub-step boundary there (RK4 across a kink in the steering rate is only first order)
        t_kink = (abs(target[b] - x[2]) - rate * tau) / rate
        if 0.0 < t_kink < dt:
            n1 = max(1, int(math.ceil(counts[b] * t_kink / dt)))
            n2 = max(1, int(math.ceil(counts[b] * (dt - t_kink) / dt)))
            _rk4(x, target[b], accel[b], p, t_kink, n1, k1, k2, k3, k4, tmp)
            _rk4(x, target[b], accel[b], p, dt - t_kink, n2, k1, k2, k3, k4, tmp)
        else:
            _rk4(x, target[b], accel[b], p, dt, counts[b], k1, k2, k3, k4, tmp)
    return out


@numba.njit(cache=True, nogil=True)
def _rk4(x, target, accel, p, duration, count, k1, k2, k3, k4, tmp):  # pragma: no cover - compiled
    h = duration / count
    for _ in range(count):
        _rhs(x, target, accel, p, k1)
        for i in range(7):
            tmp[i] = x[i] + 0.5 * h * k1[i]
        _rhs(tmp, target, accel, p, k2)
        for i in range(7):
            tmp[i] = x[i] + 0.5 * h * k2[i]
        _rhs(tmp, target, accel, p, k3)
        for i in range(7):
            tmp[i] = x[i] + h * k3[i]
        _rhs(tmp, target, accel, p, k4)
        for i in range(7):
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
