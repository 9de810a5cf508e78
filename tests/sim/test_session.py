"""The libsumo session: exact placement round trip, guards, insertion, background traffic."""
from __future__ import annotations

import math

import numpy as np
import pytest
from support.testnets import TEST_ROUTE, build_test_net, lane_route_centreline

from pml_sumo.driving.dynamics import make_state
from pml_sumo.errors import ConfigError, SimulationError
from pml_sumo.sim.pose import VehicleBody, front_bumper_to_rear_axle, rear_axle_to_front_bumper, yaw_to_sumo_angle_deg
from pml_sumo.sim.session import EgoStart, FlowSpec, SessionConfig, SumoSession
from pml_sumo.utils.geometry import cumulative_length_m

BODY = VehicleBody()


@pytest.fixture(scope="module")
def net_path(tmp_path_factory):
    return build_test_net(tmp_path_factory.mktemp("testnet"))


@pytest.fixture(scope="module")
def lane0(net_path):
    return lane_route_centreline(net_path, TEST_ROUTE, 0)


def _start(lane_id, centre_xy, yaw, edges=TEST_ROUTE, ego_id="ego", speed=8.0):
    return EgoStart(ego_id, tuple(edges), lane_id, float(centre_xy[0]), float(centre_xy[1]),
                    float(yaw), speed)


def _sample_route(centreline, step_m):
    """Front-bumper poses along the centreline: (K, 3) xyz and (K,) yaw."""
    s = cumulative_length_m(centreline)
    q = np.arange(5.0, s[-1] - 5.0, step_m)
    xyz = np.stack([np.interp(q, s, centreline[:, d]) for d in range(3)], axis=1)
    ahead = np.stack([np.interp(q + 0.5, s, centreline[:, d]) for d in range(2)], axis=1)
    yaw = np.arctan2(ahead[:, 1] - xyz[:, 1], ahead[:, 0] - xyz[:, 0])
    return xyz, yaw


def test_pose_sent_is_pose_reported_on_straight_curve_ramp_and_bridge(net_path, lane0):
    centreline, lane_ids = lane0
    xyz, yaw = _sample_route(centreline, 2.0)
    # perturb: lateral offsets within the lane and a few degrees of yaw, so nothing is snapped
    k = np.arange(len(yaw))
    lateral = 0.6 * np.sin(k / 7.0)
    yaw_sent = yaw + np.radians(4.0) * np.cos(k / 5.0)
    front = xyz[:, :2] + lateral[:, None] * np.stack([-np.sin(yaw), np.cos(yaw)], axis=1)
    rear = front_bumper_to_rear_axle(front, yaw_sent, BODY)
    seen = {"straight": 0, "curve": 0, "ramp": 0, "bridge": 0}
    with SumoSession(net_path, SessionConfig(seed=1)) as sess:
        start_centre = xyz[0, :2] - BODY.length_m / 2 * np.array([math.cos(yaw[0]),
                                                                  math.sin(yaw[0])])
        sess.add_egos([_start("ab_0", start_centre, yaw[0])])
        for i in range(len(yaw)):
            state = make_state(rear[i, 0], rear[i, 1], yaw_sent[i], 8.0)
            assert sess.move_egos(["ego"], state[:, :2], state[:, 2]).all()
            sess.step()
            rb = sess.read_egos(["ego"])
            assert rb.present[0]
            np.testing.assert_allclose(rb.xyz_m[0, :2], front[i], atol=0.01)
            angle_err = (yaw_to_sumo_angle_deg(rb.yaw_rad[0]) - yaw_to_sumo_angle_deg(yaw_sent[i])
                         + 180.0) % 360.0 - 180.0
            assert abs(angle_err) < 0.1
            lane = rb.lane_ids[0]
            x, y = front[i]
            if lane.startswith("ab"):
                seen["straight"] += 1
            elif lane.startswith("bc"):
                seen["curve"] += 1
            elif lane.startswith("cd"):  # climbing 8 m over 200 m
                seen["ramp"] += 1
                assert rb.xyz_m[0, 2] == pytest.approx(8.0 * (y - 100.0) / 200.0, abs=0.05)
            elif lane.startswith("de") and 395.0 < y < 405.0:  # over road fg at z = 0
                seen["bridge"] += 1
                slope = 0.02 if y < 400.0 else 0.06  # shape 300,300,8 300,400,6 300,500,0
                assert rb.xyz_m[0, 2] == pytest.approx(6.0 - slope * (y - 400.0), abs=0.05)
            if lane:
                assert lane in lane_ids, f"mapped to {lane} at {x:.1f}, {y:.1f}"
            assert rb.lane_offset_m[0] == pytest.approx(lateral[i], abs=0.35) or not lane
    assert all(v >= 2 for v in seen.values()), seen


def test_second_session_in_process_is_refused(net_path):
    with SumoSession(net_path) as sess:
        assert sess.is_open
        with pytest.raises(SimulationError, match="already open"):
            SumoSession(net_path).start()
    with SumoSession(net_path) as again:  # closing frees the slot
        assert again.time_s == 0.0
    assert not again.is_open


def test_bad_inputs_raise_clear_errors(net_path, tmp_path, lane0):
    with pytest.raises(SimulationError, match="does not exist"):
        SumoSession(tmp_path / "missing.net.xml").start()
    with pytest.raises(ConfigError, match="collision_action"):
        SessionConfig(collision_action="explode")
    with pytest.raises(SimulationError, match="'nope'"):
        SumoSession(net_path, SessionConfig(flows=(FlowSpec("nope", "ab", 100.0),))).start()
    centreline, _ = lane0
    with SumoSession(net_path) as sess:
        with pytest.raises(ConfigError, match="not on the first route edge"):
            sess.add_egos([_start("bc_0", centreline[0, :2], 0.0)])
        with pytest.raises(ConfigError, match="from lane"):
            sess.add_egos([_start("ab_0", (50.0, 30.0), 0.0)])
        with pytest.raises(ConfigError, match="route edge 'zz'"):
            sess.add_egos([_start("ab_0", (50.0, -5.25), 0.0, edges=("ab", "zz"))])


def test_many_egos_inserted_on_lanes_and_dropped_ones_detected(net_path):
    starts = [_start(f"ab_{lane}", (20.0 + 15.0 * k, -5.25 + 3.5 * lane), 0.0, ego_id=f"e{lane}{k}")
              for lane in (0, 1) for k in range(8)]
    ids = [s.ego_id for s in starts]
    with SumoSession(net_path) as sess:
        sess.add_egos(starts)
        assert set(sess.ego_ids) == set(ids)
        rb = sess.read_egos(ids)
        assert rb.present.all() and not rb.collided.any()
        assert [l for l in rb.lane_ids] == [s.lane_id for s in starts]
        np.testing.assert_allclose(rb.xyz_m[:, 0], [s.x_m + 2.3 for s in starts], atol=0.01)
        # one ego is sent 800 m away from any road, then left alone: SUMO drops it
        states = make_state(rb.xyz_m[:, 0] - 3.7, rb.xyz_m[:, 1], 0.0, 8.0)
        states[3, :2] = (-600.0, -600.0)
        for k in range(3):
            states[:, 0] += 0.8
            live = [i for i, e in enumerate(ids) if e in sess.ego_ids and (i != 3 or k == 0)]
            assert sess.move_egos([ids[i] for i in live], states[live, :2], states[live, 2]).all()
            sess.step()
        rb = sess.read_egos(ids)
        assert not rb.present[3] and rb.present[np.arange(16) != 3].all()
        assert np.isnan(rb.xyz_m[3]).all() and rb.lane_ids[3] == ""
        assert ids[3] not in sess.ego_ids
        sess.remove_ego(ids[3])  # removing a gone ego is a no-op
        sess.remove_ego(ids[0])
        sess.step()
        assert ids[0] not in sess.vehicle_ids()


def test_blocked_start_raises(net_path):
    with SumoSession(net_path) as sess:
        with pytest.raises(SimulationError, match="did not insert"):
            sess.add_egos([_start("ab_0", (50.0, -5.25), 0.0, ego_id="a"),
                           _start("ab_0", (51.0, -5.25), 0.0, ego_id="b")])


def test_background_traffic_brakes_behind_a_slow_ego(net_path):
    """Flow on the single-lane road fg; the ego creeps along it; followers queue, nobody hits it."""
    flows = (FlowSpec("fg", "fg", 1800.0, depart_lane="0", depart_speed="max"),)
    ego_speed = 3.0
    with SumoSession(net_path, SessionConfig(flows=flows, seed=3)) as sess:
        sess.add_egos([_start("fg_0", (240.0, 398.25), 0.0, edges=("fg",), speed=ego_speed)])
        x_rear = 240.0 - BODY.rear_axle_to_centre_m
        slowest_follower = np.inf
        followers = set()
        collided = False
        for _ in range(250):
            x_rear += ego_speed * sess.step_length_s
            sess.move_egos(["ego"], np.array([[x_rear, 398.25]]), np.zeros(1))
            sess.step()
            rb = sess.read_egos(["ego"])
            collided |= bool(rb.collided[0])
            import libsumo  # the test may peek at SUMO directly

            for v in sess.vehicle_ids():
                if v != "ego" and libsumo.vehicle.getPosition(v)[0] < rb.xyz_m[0, 0]:
                    followers.add(v)
                    if libsumo.vehicle.getPosition(v)[0] > 200.0 + 10.0:
                        slowest_follower = min(slowest_follower, libsumo.vehicle.getSpeed(v))
        assert len(followers) >= 3
        assert not collided
        assert slowest_follower < ego_speed + 0.5


def test_egos_added_without_a_step_enter_where_their_first_move_places_them(net_path):
    starts = [_start("ab_0", (30.0 + 20.0 * k, -5.25), 0.0, ego_id=f"q{k}") for k in range(3)]
    ids = [s.ego_id for s in starts]
    with SumoSession(net_path) as sess:
        sess.add_egos(starts[:1])
        t0 = sess.time_s
        sess.add_egos(starts[1:], insert_now=False)   # no SUMO step: nothing else moves for it
        assert sess.time_s == t0 and set(sess.ego_ids) == set(ids)
        rear = make_state([s.x_m - 1.0 for s in starts], [s.y_m for s in starts], 0.0, 8.0)   # 1 m behind the centre
        rear[:, 0] += 0.8
        assert sess.move_egos(ids, rear[:, :2], rear[:, 2]).all()
        sess.step()
        rb = sess.read_egos(ids)
        assert rb.present.all() and rb.lane_ids == ["ab_0"] * 3
        front = rear_axle_to_front_bumper(rear[:, :2], rear[:, 2], BODY)
        np.testing.assert_allclose(rb.xyz_m[:, :2], front, atol=1e-6)
        # one that never enters (removed while still waiting to depart) does not enter later
        sess.add_egos([_start("ab_0", (120.0, -5.25), 0.0, ego_id="late")], insert_now=False)
        sess.remove_ego("late")
        sess.step()
        sess.step()
        assert "late" not in sess.vehicle_ids() and "late" not in sess.ego_ids


def test_offset_kernel_is_the_stacked_formula():
    from pml_sumo.sim.pose import offset_along_heading

    rng = np.random.default_rng(2)
    yaw = np.concatenate([rng.uniform(-10.0, 10.0, 5000), [0.0, -0.0, math.pi, -math.pi]])
    xy = rng.uniform(-5e3, 5e3, (len(yaw), 2))
    for d in (2.3, -1.37, 0.0):
        want = xy + d * np.stack([np.cos(yaw), np.sin(yaw)], axis=-1)
        np.testing.assert_array_equal(offset_along_heading(xy, yaw, d), want)
    np.testing.assert_array_equal(offset_along_heading(xy[0], yaw[0], 1.5), xy[0] + 1.5 * np.array([np.cos(yaw[0]), np.sin(yaw[0])]))
