"""Vehicle reference points and SUMO's angle convention: the one place where they are converted.

The bicycle model's state point is the centre of the rear axle; metrics use the vehicle's centre;
SUMO's `moveToXY` and `getPosition` use the centre of the front bumper. All lie on the vehicle's
axis at fixed distances given by `VehicleBody`. SUMO's vehicle angle is navigational degrees
(0 = north, clockwise); ours is `yaw_rad`, counter-clockwise from +x (east). Pure numpy.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from pml_sumo.errors import ConfigError


@dataclass(frozen=True)
class VehicleBody:
    """Body dimensions of an ego vehicle (mid-size sedan by default).

    rear_overhang_m: from the rear bumper forward to the rear axle.
    """

    length_m: float = 4.6
    width_m: float = 1.8
    rear_overhang_m: float = 0.9

    def __post_init__(self) -> None:
        if not (math.isfinite(self.length_m) and 1.0 <= self.length_m <= 20.0):
            raise ConfigError(f"length_m must be in [1, 20] m, got {self.length_m!r}")
        if not (math.isfinite(self.width_m) and 0.5 <= self.width_m <= 4.0):
            raise ConfigError(f"width_m must be in [0.5, 4] m, got {self.width_m!r}")
        if not (math.isfinite(self.rear_overhang_m) and 0.0 <= self.rear_overhang_m < self.length_m):
            raise ConfigError(
                f"rear_overhang_m must be in [0, length_m={self.length_m}) m, "
                f"got {self.rear_overhang_m!r}")

    @property
    def rear_axle_to_centre_m(self) -> float:
        """Distance from the rear axle forward to the vehicle's centre."""
        return 0.5 * self.length_m - self.rear_overhang_m

    @property
    def rear_axle_to_front_m(self) -> float:
        """Distance from the rear axle forward to the front bumper."""
        return self.length_m - self.rear_overhang_m

    def check_wheelbase(self, wheelbase_m: float) -> None:
        """ConfigError unless the front axle lies inside the body."""
        if wheelbase_m >= self.rear_axle_to_front_m:
            raise ConfigError(
                f"wheelbase_m={wheelbase_m} puts the front axle ahead of the bumper: it must be "
                f"below length_m - rear_overhang_m = {self.rear_axle_to_front_m} m")


def yaw_to_sumo_angle_deg(yaw_rad: np.ndarray | float) -> np.ndarray:
    """Yaw (rad, CCW from east) -> SUMO angle (deg, clockwise from north) in [0, 360)."""
    return np.mod(90.0 - np.degrees(yaw_rad), 360.0)


def sumo_angle_deg_to_yaw(angle_deg: np.ndarray | float) -> np.ndarray:
    """SUMO angle (deg, clockwise from north) -> yaw (rad, CCW from east) in [-pi, pi)."""
    yaw = np.radians(90.0 - np.asarray(angle_deg, dtype=float))
    return (yaw + np.pi) % (2.0 * np.pi) - np.pi


@functools.cache
def _offset_kernel():
    """`_pose_kernel.offset`, imported on first use (numba is slow to load)."""
    from pml_sumo.sim._pose_kernel import offset

    return offset


def offset_along_heading(xy_m: np.ndarray, yaw_rad: np.ndarray, distance_m: float) -> np.ndarray:
    """Points `distance_m` ahead (negative: behind) of `xy_m (B, 2)` along `yaw_rad (B,)`."""
    xy_m = np.asarray(xy_m, dtype=float)
    yaw_rad = np.asarray(yaw_rad, dtype=float)
    if xy_m.ndim == 2 and xy_m.shape[1] == 2 and yaw_rad.shape == xy_m.shape[:1]:   # (B, 2) and (B,): one kernel
        return _offset_kernel()(xy_m, yaw_rad, float(distance_m))
    return xy_m + distance_m * np.stack([np.cos(yaw_rad), np.sin(yaw_rad)], axis=-1)


def rear_axle_to_centre(xy_m: np.ndarray, yaw_rad: np.ndarray, body: VehicleBody) -> np.ndarray:
    """Vehicle centre `(B, 2)` from rear-axle positions."""
    return offset_along_heading(xy_m, yaw_rad, body.rear_axle_to_centre_m)


def centre_to_rear_axle(xy_m: np.ndarray, yaw_rad: np.ndarray, body: VehicleBody) -> np.ndarray:
    """Rear-axle positions `(B, 2)` from vehicle centres."""
    return offset_along_heading(xy_m, yaw_rad, -body.rear_axle_to_centre_m)


def rear_axle_to_front_bumper(xy_m: np.ndarray, yaw_rad: np.ndarray,
                              body: VehicleBody) -> np.ndarray:
    """Front-bumper centres `(B, 2)` (SUMO's vehicle position) from rear-axle positions."""
    return offset_along_heading(xy_m, yaw_rad, body.rear_axle_to_front_m)


def front_bumper_to_rear_axle(xy_m: np.ndarray, yaw_rad: np.ndarray,
                              body: VehicleBody) -> np.ndarray:
    """Rear-axle positions `(B, 2)` from front-bumper centres."""
    return offset_along_heading(xy_m, yaw_rad, -body.rear_axle_to_front_m)
