"""The kerb a camera agent remembers: carried by its own odometry, and the point on the kerb's
parallel curve that its pursuit steers for."""
from __future__ import annotations

import math

import numpy as np
import pytest

from pml_sumo.agents.kerb_memory import KerbMemory, parallel_point_m
from pml_sumo.driving.dynamics import _integrate, arc_motion


@pytest.mark.parametrize("curvature_1pm", [0.0, 0.05, -0.2])
def test_the_odometry_arc_is_the_bicycles_own_motion(curvature_1pm):
    dx, dy, dyaw = arc_motion(0.83, curvature_1pm)
    angle = math.atan(curvature_1pm * 2.8)
    moved = _integrate(np.array([[0.0, 0.0, 0.0, 8.3]]), np.array([angle]), 2.8, 0.1)[0]   # the numba kernel
    assert (dx, dy, dyaw) == pytest.approx((moved[0], moved[1], moved[2]), abs=1e-9)


def test_remembered_points_move_back_and_around_as_the_ego_drives_and_are_forgotten_behind():
    memory = KerbMemory(keep_steps=100, behind_m=3.0)
    memory.add(np.array([12.0, 20.0]), np.array([-14.0, np.nan]))   # the unseen row is not remembered
    memory.move(2.0, 0.0)
    assert memory.points_m == pytest.approx(np.array([[10.0, -14.0]]))
    memory.move(math.pi / 2 * 10.0, -0.1)         # a quarter circle of 10 m radius to the right
    # the ego at (10, -10) of the first frame, heading -y: the point (10, -14) lies 4 m ahead
    assert memory.points_m == pytest.approx(np.array([[4.0, 0.0]]), abs=1e-9)
    memory.move(5.0, 0.0)
    assert memory.points_m == pytest.approx(np.array([[-1.0, 0.0]]), abs=1e-9)
    memory.move(2.5, 0.0)
    assert len(memory.points_m) == 0                             # now 3.5 m behind: forgotten
    old = KerbMemory(keep_steps=2)
    old.add(np.array([20.0]), np.array([-2.0]))
    for _ in range(3):
        old.move(0.1, 0.0)
    assert len(old.points_m) == 0                                # older than keep_steps


def _kerb_line(lateral_m: float) -> np.ndarray:
    x = np.arange(-3.0, 20.0, 0.25)
    return np.column_stack([x, np.full_like(x, lateral_m)])


def test_on_a_straight_kerb_the_parallel_point_is_pure_pursuits_point_on_the_lane_line():
    on_lane = parallel_point_m(_kerb_line(-1.75), 1.75, 4.5)
    assert on_lane == pytest.approx([4.5, 0.0], abs=0.02)
    left_of_lane = parallel_point_m(_kerb_line(-2.25), 1.75, 4.5)   # 0.5 m left: the lane line 0.5 m right
    assert left_of_lane[1] == pytest.approx(-0.5, abs=0.02)
    assert np.hypot(*left_of_lane) == pytest.approx(4.5)
    assert parallel_point_m(_kerb_line(-12.0), 1.75, 4.5) is None     # no kerb that near
    assert parallel_point_m(np.zeros((0, 2)), 1.75, 4.5) is None
    seen_far_only = _kerb_line(-8.75)
    seen_far_only = seen_far_only[seen_far_only[:, 0] >= 9.0]      # an inner lane's first sightings
    assert parallel_point_m(seen_far_only, 8.75, 6.0) is None       # its nearest point is its end
    assert parallel_point_m(_kerb_line(-8.75), 8.75, 6.0) == pytest.approx([6.0, 0.0], abs=0.05)


def test_around_a_right_corner_the_point_keeps_the_lanes_distance_from_the_kerb():
    """The kerb runs straight, 10.6 m to the right, then turns right on a 3 m radius 4 m ahead:
    the lane kept 10.6 m from it turns on a 13.6 m radius about the same centre, not (as the
    kerb's lateral position 4.5 m ahead would have it) 10.6 m left of wherever the kerb is."""
    centre = np.array([4.0, -13.6])
    straight = np.column_stack([np.arange(-3.0, 4.0, 0.2), np.full(35, -10.6)])
    t = np.linspace(0.0, math.pi / 2, 40)
    corner = centre + 3.0 * np.column_stack([np.sin(t), np.cos(t)])
    after = np.column_stack([np.full(40, 7.0), np.linspace(-13.6, -30.0, 40)])
    point = parallel_point_m(np.concatenate([straight, corner, after]), 10.6, 6.0)
    assert np.hypot(*(point - centre)) == pytest.approx(13.6, abs=0.05)
    assert point[1] < -0.1                                       # the pursuit turns right
