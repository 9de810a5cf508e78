"""How the egos move: the kinematic bicycle (default) or the dynamic single-track model.

The stepping core (`pml_sumo.driving.stepper.EgoBatch`) keeps every ego's rear-axle pose `(B, 4)`
(`x_m, y_m, yaw_rad, speed_m_s`, the layout agents observe) and its actuator memory; with the
single-track model it also keeps the model's own state `(B, 7)` (`pml_sumo.driving.single_track`).
A step takes steering commands in [-1, 1] through the actuation delay line of
`BicycleConfig.delay_s`, then
- kinematic: `pml_sumo.driving.dynamics.step` at the requested speed (held exactly);
- single-track: the command's wheel angle (`BicycleConfig.steering_to_angle_rad`, the same mapping)
  is the target of the model's first-order steering actuator, and the speed follows the request
  through a longitudinal acceleration `(request - speed) / speed_time_constant_s` (bounded).
Agents keep imagining with the kinematic model, so the single-track choice measures model mismatch.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from pml_sumo.driving import single_track
from pml_sumo.driving.dynamics import ActuatorState, BicycleConfig
from pml_sumo.driving.dynamics import step as bicycle_step
from pml_sumo.errors import ConfigError

DYNAMICS = ("kinematic", "single-track")


@dataclass(frozen=True)
class DynamicsConfig:
    """Which model moves the egos; `vehicle` names a `single_track.VEHICLES` parameter set."""

    kind: str = "kinematic"
    vehicle: str = single_track.DEFAULT_VEHICLE
    single_track: single_track.SingleTrackConfig | None = field(default=None, repr=False)
    speed_time_constant_s: float = 0.5
    max_long_accel_m_s2: float = 3.0

    def __post_init__(self) -> None:
        if self.kind not in DYNAMICS:
            raise ConfigError(f"dynamics {self.kind!r} is not one of {DYNAMICS}")
        st = self.single_track or single_track.SingleTrackConfig(vehicle=single_track.vehicle(self.vehicle))
        object.__setattr__(self, "single_track", st)
        for name in ("speed_time_constant_s", "max_long_accel_m_s2"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0.0):
                raise ConfigError(f"{name} must be positive, got {v!r}")

    @property
    def is_kinematic(self) -> bool:
        return self.kind == "kinematic"

    def wheelbase_m(self, bicycle: BicycleConfig) -> float:
        return bicycle.wheelbase_m if self.is_kinematic else self.single_track.vehicle.wheelbase_m

    def initial(self, poses: np.ndarray) -> np.ndarray | None:
        """The model's own state for rear-axle poses `(K, 4)` (None for the kinematic model)."""
        if self.is_kinematic:
            return None
        poses = np.asarray(poses, dtype=float)
        return single_track.from_pose(poses[:, :2], poses[:, 2], poses[:, 3], self.single_track)


def advance(config: DynamicsConfig, poses: np.ndarray, model_state: np.ndarray | None,
            steering: np.ndarray, speed_m_s: np.ndarray | None, bicycle: BicycleConfig, dt_s: float,
            memory: ActuatorState | None) -> tuple[np.ndarray, np.ndarray | None, ActuatorState]:
    """One step of `K` egos: `(poses (K, 4), model_state (K, 7) or None, memory)` after it.

    speed_m_s: requested speeds `(K,)` (None: keep each pose's speed).
    """
    if config.is_kinematic:
        start = np.array(poses, dtype=float)
        if speed_m_s is not None:
            start[:, 3] = speed_m_s
        new, mem = bicycle_step(start, steering, bicycle, dt_s, memory)
        return new, None, mem
    if model_state is None:
        raise ConfigError("the single-track model needs its state (DynamicsConfig.initial)")
    if memory is None:
        memory = ActuatorState.initial(len(poses), bicycle, dt_s)
    # the kinematic actuator's delay line, without its rate limit (the single-track actuator has its own)
    plain = BicycleConfig(bicycle.wheelbase_m, bicycle.max_steer_rad, None, bicycle.delay_s)
    _, mem = bicycle_step(np.asarray(poses, dtype=float), steering, plain, dt_s, memory)
    command = np.clip(np.asarray(steering, dtype=float), -1.0, 1.0)
    applied = memory.pending[:, 0] if memory.pending.shape[1] else command
    target = single_track.steering_target_rad(applied, bicycle)
    speed = model_state[:, single_track.SPEED] if speed_m_s is None else np.asarray(speed_m_s, float)
    accel = np.clip((speed - model_state[:, single_track.SPEED]) / config.speed_time_constant_s,
                    -config.max_long_accel_m_s2, config.max_long_accel_m_s2)
    st = single_track.step(model_state, target, config.single_track, dt_s, accel)
    return single_track.to_pose(st, config.single_track), st, mem
