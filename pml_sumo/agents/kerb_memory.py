"""The right kerb as a camera agent remembers it: points its masks showed, carried along by
dead reckoning (the speedometer, the steering it applied and its own bicycle's geometry).

The near rows of a 64 px camera see only a few metres to each side: from the second or third lane
of a wide road the kerb is in view only some 8-25 m ahead, and out of view again before the ego
gets there. Remembered for a few seconds and moved with the ego (odometry: the exact rear-axle arc
of the steering it applied, `pml_sumo.driving.dynamics.arc_motion`), those sightings give the
kerb beside and just ahead of the ego. No map, pose or progress is read.
"""
from __future__ import annotations

import math

import numpy as np

from pml_sumo.driving.dynamics import arc_motion

MAX_POINTS = 4000   # per ego: the newest are kept


class KerbMemory:
    """One ego's remembered kerb points `(N, 2)` (ego frame: forward, left metres) with their age in steps."""

    def __init__(self, keep_steps: int, behind_m: float = 3.0) -> None:
        self.keep_steps = int(keep_steps)
        self.behind_m = float(behind_m)
        self.points_m = np.zeros((0, 2))
        self.age = np.zeros(0, np.int64)

    def move(self, distance_m: float, curvature_1pm: float) -> None:
        """Carry the points into the frame of the ego after it drove `distance_m` on an arc of
        `curvature_1pm`; forget those older than `keep_steps` or further than `behind_m` behind."""
        if not len(self.age):
            return
        dx, dy, dyaw = arc_motion(distance_m, curvature_1pm)
        c, s = math.cos(dyaw), math.sin(dyaw)
        rel = self.points_m - (dx, dy)
        self.points_m = np.column_stack([c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]])
        self.age = self.age + 1
        keep = (self.age <= self.keep_steps) & (self.points_m[:, 0] >= -self.behind_m)
        self.points_m, self.age = self.points_m[keep], self.age[keep]

    def add(self, forward_m: np.ndarray, left_m: np.ndarray) -> None:
        """Remember this step's sightings (the finite ones)."""
        seen = np.isfinite(left_m)
        new = np.column_stack([forward_m[seen], left_m[seen]])
        self.points_m = np.concatenate([self.points_m, new])[-MAX_POINTS:]
        self.age = np.concatenate([self.age, np.zeros(len(new), np.int64)])[-MAX_POINTS:]


def parallel_point_m(kerb_m: np.ndarray, offset_m: float, look_m: float, n_angles: int = 181) -> np.ndarray | None:
    """The point `(forward, left)` m at `look_m` from the rear axle that lies `offset_m` from the
    right kerb's points `kerb_m` `(N, 2)` on the road's side: scanning the circle of radius
    `look_m` from straight left toward straight right, the first point no further than `offset_m`
    from the nearest kerb point (linearly interpolated between the scan's angles). The lane kept
    `offset_m` from the kerb is the kerb's parallel curve, so this follows a corner as the lane
    does, not as the kerb's lateral position at the same distance ahead would. None where no point
    of the scan comes that near, or where the kerb is not known beside the ego (no point of it
    within `look_m + offset_m + 1` lies less than `look_m / 2` ahead)."""
    if not len(kerb_m):
        return None
    near = kerb_m[np.hypot(kerb_m[:, 0], kerb_m[:, 1]) <= look_m + offset_m + 1.0]
    if not len(near) or near[:, 0].min() > 0.5 * look_m:
        return None   # the kerb only seen beyond: its nearest point would be its end, not beside the lane
    angles = np.linspace(0.5 * math.pi, -0.5 * math.pi, n_angles)
    circle = look_m * np.column_stack([np.cos(angles), np.sin(angles)])
    dist = np.sqrt(((circle[:, None, :] - near[None, :, :]) ** 2).sum(axis=2).min(axis=1))
    inside = np.flatnonzero(dist <= offset_m)
    if not len(inside):
        return None
    j = int(inside[0])
    if j == 0:
        return circle[0]
    d0, d1 = dist[j - 1], dist[j]
    t = (d0 - offset_m) / (d0 - d1) if d0 != d1 else 1.0
    angle = angles[j - 1] + t * (angles[j] - angles[j - 1])
    return look_m * np.array([math.cos(angle), math.sin(angle)])
