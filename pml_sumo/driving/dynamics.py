"""Kinematic bicycle model: pure, batched, constant speed.

State rows are `(x_m, y_m, yaw_rad, speed_m_s)` of the *centre of the rear axle* in the world frame
(x east, y north, yaw counter-clockwise from +x). Steering commands `a` lie in [-1, 1]; negative
steers left (counter-clockwise), positive right. The road-wheel angle is `delta = -a * max_steer_rad`
(counter-clockwise positive), and with it held over a step the rear axle moves exactly along an arc
of radius `wheelbase_m / tan(delta)` (closed-form integration, no Euler error).

Actuation delay and the steering-rate limit live in an explicit `ActuatorState` that `step` takes
and returns; nothing is kept in globals or mutated in place.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from pml_sumo.errors import ConfigError

X, Y, YAW, SPEED = 0, 1, 2, 3
STATE_DIM = 4

def saturated_steering(steering: np.ndarray) -> np.ndarray:
    """Steering commands saturated to [-1, 1]: `np.clip`'s values with less call overhead (hot path)."""
    return np.minimum(np.maximum(steering, -1.0), 1.0)


@dataclass(frozen=True)
class BicycleConfig:
    """Kinematic bicycle parameters; defaults describe a mid-size sedan.

    wheelbase_m: axle distance. max_steer_rad: road-wheel angle at |a| = 1.
    max_steer_rate_rad_s: limit on the road-wheel angle's rate of change (None: unlimited).
    delay_s: actuation delay; must be a whole number of simulation steps when stepped.
    """

    wheelbase_m: float = 2.8
    max_steer_rad: float = math.radians(35.0)
    max_steer_rate_rad_s: float | None = None
    delay_s: float = 0.0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.wheelbase_m) and 0.5 <= self.wheelbase_m <= 10.0):
            raise ConfigError(f"wheelbase_m must be in [0.5, 10] m, got {self.wheelbase_m!r}")
        if not (math.isfinite(self.max_steer_rad) and 0.0 < self.max_steer_rad < math.radians(80)):
            raise ConfigError(
                f"max_steer_rad must be in (0, {math.radians(80):.3f}) rad, got {self.max_steer_rad!r}")
        rate = self.max_steer_rate_rad_s
        if rate is not None and not (math.isfinite(rate) and rate > 0.0):
            raise ConfigError(f"max_steer_rate_rad_s must be positive or None, got {rate!r}")
        if not (math.isfinite(self.delay_s) and 0.0 <= self.delay_s <= 5.0):
            raise ConfigError(f"delay_s must be in [0, 5] s, got {self.delay_s!r}")

    def delay_steps(self, dt_s: float) -> int:
        """The delay as a whole number of steps of `dt_s`; ConfigError if it is not one."""
        _check_dt(dt_s)
        n = round(self.delay_s / dt_s)
        if abs(n * dt_s - self.delay_s) > 1e-6:
            raise ConfigError(
                f"delay_s={self.delay_s} is not a whole number of steps of dt_s={dt_s}; "
                f"use a multiple such as {n * dt_s:g} s")
        return int(n)

    def steering_to_angle_rad(self, steering: np.ndarray) -> np.ndarray:
        """Road-wheel angle (counter-clockwise positive) for commands in [-1, 1] (saturated)."""
        return -saturated_steering(steering) * self.max_steer_rad

    def angle_to_steering(self, angle_rad: np.ndarray) -> np.ndarray:
        """Inverse of `steering_to_angle_rad`, saturated to [-1, 1]."""
        return np.clip(-np.asarray(angle_rad, dtype=float) / self.max_steer_rad, -1.0, 1.0)

    def steering_to_curvature_1pm(self, steering: np.ndarray) -> np.ndarray:
        """Path curvature (1/m, counter-clockwise positive) the rear axle follows under steering
        commands in [-1, 1] (saturated), the wheels at their target angle."""
        return np.tan(self.steering_to_angle_rad(steering)) / self.wheelbase_m


@dataclass(frozen=True)
class ActuatorState:
    """Actuator memory for a batch of vehicles.

    angle_rad: `(B,)` current road-wheel angle (counter-clockwise positive).
    pending: `(B, D)` commands in [-1, 1] still in the delay line, oldest first (D = delay steps).
    """

    angle_rad: np.ndarray
    pending: np.ndarray

    @classmethod
    def initial(cls, n: int, config: BicycleConfig, dt_s: float,
                steering: float | np.ndarray = 0.0) -> ActuatorState:
        """Actuator at rest holding `steering` (also filling the delay line)."""
        if n < 0:
            raise ConfigError(f"batch size must be >= 0, got {n}")
        a = np.broadcast_to(np.asarray(steering, dtype=float), (n,)).copy()
        d = config.delay_steps(dt_s)
        pending = np.empty((n, d))
        pending[:] = saturated_steering(a)[:, None]   # repeated along the delay line
        return cls(angle_rad=config.steering_to_angle_rad(a), pending=pending)

    def select(self, rows: np.ndarray) -> ActuatorState:
        """The memory of a subset of the batch (`rows`: indices or boolean mask)."""
        return ActuatorState(self.angle_rad[rows], self.pending[rows])


def make_state(x_m: np.ndarray | float, y_m: np.ndarray | float, yaw_rad: np.ndarray | float,
               speed_m_s: np.ndarray | float) -> np.ndarray:
    """Stack broadcastable components into a `(B, 4)` state array."""
    parts = np.broadcast_arrays(*(np.atleast_1d(np.asarray(v, dtype=float))
                                  for v in (x_m, y_m, yaw_rad, speed_m_s)))
    return np.stack(parts, axis=1)


def step(state: np.ndarray, steering: np.ndarray, config: BicycleConfig, dt_s: float,
         memory: ActuatorState | None = None) -> tuple[np.ndarray, ActuatorState]:
    """Advance every vehicle by `dt_s`; returns `(next_state (B, 4), next_memory)`.

    state: `(B, 4)`; steering: `(B,)` commands (saturated to [-1, 1]); memory: the actuator state
    returned by the previous call (None: at rest, straight wheels). The command enters the delay
    line; the oldest command leaves it, the wheels turn towards it at most at the rate limit, and
    the resulting angle is held over the step. Speed is unchanged. Inputs are not modified.
    """
    _check_dt(dt_s)
    state = np.asarray(state, dtype=float)
    if state.ndim != 2 or state.shape[1] != STATE_DIM:
        raise ConfigError(f"state must have shape (B, 4), got {state.shape}")
    n = state.shape[0]
    steering = np.asarray(steering, dtype=float).reshape(-1) if np.ndim(steering) else \
        np.full(n, float(steering))
    if steering.shape != (n,):
        raise ConfigError(f"steering must have shape ({n},), got {steering.shape}")
    if not np.isfinite(steering).all():
        raise ConfigError(f"steering must be finite, got {steering[~np.isfinite(steering)][:5]}")
    if memory is None:
        memory = ActuatorState.initial(n, config, dt_s)
    d = config.delay_steps(dt_s)
    if memory.angle_rad.shape != (n,) or memory.pending.shape != (n, d):
        raise ConfigError(
            f"memory holds angle {memory.angle_rad.shape} and pending {memory.pending.shape}; "
            f"expected ({n},) and ({n}, {d}) for this batch and delay")

    command = saturated_steering(steering)
    if d:
        line = np.concatenate([memory.pending, command[:, None]], axis=1)  # (B, D + 1)
        applied, pending = line[:, 0], line[:, 1:]
    else:
        applied, pending = command, memory.pending
    target_rad = -applied * config.max_steer_rad   # steering_to_angle_rad of commands saturated already
    if config.max_steer_rate_rad_s is None:
        angle_rad = target_rad
    else:
        max_change = config.max_steer_rate_rad_s * dt_s
        angle_rad = memory.angle_rad + np.clip(target_rad - memory.angle_rad, -max_change, max_change)

    next_state = _integrate(state, angle_rad, config.wheelbase_m, dt_s)
    return next_state, ActuatorState(angle_rad=angle_rad, pending=pending)


@functools.cache
def _integrate_kernel():
    """`_step_kernels.integrate`, imported on first use (numba is slow to load)."""
    from pml_sumo.driving._step_kernels import integrate

    return integrate


def _integrate(state: np.ndarray, angle_rad: np.ndarray, wheelbase_m: float,
               dt_s: float) -> np.ndarray:
    """Exact rear-axle motion with the wheel angle held over `dt_s` (`_step_kernels.integrate`)."""
    return _integrate_kernel()(np.ascontiguousarray(state, dtype=float),
                               np.ascontiguousarray(np.tan(angle_rad), dtype=float).reshape(-1),
                               float(wheelbase_m), float(dt_s))


def _arc_chord_m(distance_m: np.ndarray | float, dyaw_rad: np.ndarray | float) -> np.ndarray | float:
    """Length of the chord of an arc `distance_m` long turning `dyaw_rad`: distance * sinc(dyaw / 2)
    (exact, stable at 0); the chord points along the heading at the arc's middle."""
    return distance_m * np.sinc(dyaw_rad / (2.0 * np.pi))


def arc_motion(distance_m: float, curvature_1pm: float) -> tuple[float, float, float]:
    """The rear axle's displacement (forward m, left m) and heading change (rad, left positive)
    over an arc of `distance_m` at `curvature_1pm` (left positive), in the frame it started in:
    one step of `step` seen from the vehicle (dead reckoning from its own speed and steering)."""
    dyaw = curvature_1pm * distance_m
    chord = float(_arc_chord_m(distance_m, dyaw))
    return chord * math.cos(0.5 * dyaw), chord * math.sin(0.5 * dyaw), dyaw


def _integrate_numpy(state: np.ndarray, angle_rad: np.ndarray, wheelbase_m: float,
                     dt_s: float) -> np.ndarray:
    """`_integrate` as numpy array operations (the reference the kernel is tested against)."""
    x, y, yaw, v = state[:, X], state[:, Y], state[:, YAW], state[:, SPEED]
    curvature = np.tan(angle_rad) / wheelbase_m  # (B,) 1/m, counter-clockwise positive
    dist = v * dt_s
    dyaw = curvature * dist
    chord = _arc_chord_m(dist, dyaw)
    mid_yaw = yaw + 0.5 * dyaw
    dx, dy = chord * np.cos(mid_yaw), chord * np.sin(mid_yaw)
    new_yaw = yaw + dyaw
    new_yaw = (new_yaw + np.pi) % (2.0 * np.pi) - np.pi
    return np.stack([x + dx, y + dy, new_yaw, v], axis=1)


def _check_dt(dt_s: float) -> None:
    if not (math.isfinite(dt_s) and 0.0 < dt_s <= 1.0):
        raise ConfigError(f"dt_s must be in (0, 1] s, got {dt_s!r}")
