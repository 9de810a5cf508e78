"""Preferences from the road's cross-section: any lane of any network, no straight track needed."""
from __future__ import annotations

import numpy as np
import pytest

from pml_sumo.agents.base import Observation, TrackInfo
from pml_sumo.agents.pml import CovertActionPlanner
from pml_sumo.driving.dynamics import BicycleConfig, make_state
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.errors import ImageError
from pml_sumo.towns.build import run_netconvert
from pml_sumo.towns.town import load_town
from pml_sumo.views.cross_section import CrossSection
from pml_sumo.views.ego_view import EgoView
from pml_sumo.views.preferences import CrossSectionPreferences, save_preference_png


class _Unused:
    """An imaginer these tests never call (they ask for preferences only)."""

    exact = True

    def __call__(self, obs, candidates):
        raise NotImplementedError

    def future(self, masks, states, steering, bicycle):
        raise NotImplementedError


@pytest.fixture(scope="module")
def three_lanes(tmp_path_factory):
    """A 400 m one-way road of three 3.25 m lanes with no tracks file, and a two-way street."""
    d = tmp_path_factory.mktemp("three")
    (d / "t.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="400" y="0"/>'
                                 '<node id="c" x="0" y="200"/><node id="d" x="400" y="200"/></nodes>')
    (d / "t.edg.xml").write_text('<edges><edge id="e" from="a" to="b" numLanes="3" width="3.25"/>'
                                 '<edge id="s" from="c" to="d" numLanes="1" width="3.5"/>'
                                 '<edge id="-s" from="d" to="c" numLanes="1" width="3.5"/></edges>')
    run_netconvert(["--node-files", str(d / "t.nod.xml"), "--edge-files", str(d / "t.edg.xml")], d / "t.net.xml")
    town = load_town(str(d / "t.net.xml"))
    town.find_missing_tracks = False          # no tracks at all, no straight track A
    assert town.tracks == {}
    return town


def test_cross_sections_name_lanes_position_widths_and_what_lies_beside(three_lanes):
    lib = CrossSectionPreferences(three_lanes.net, EgoView(three_lanes, image_size_px=64))
    outer = lib.of_lane("e_2")
    assert outer.widths_m == (3.25, 3.25, 3.25) and outer.position == 2 and outer.n_lanes == 3
    assert "kerb" in outer.label()
    street = lib.of_lane("s_0")
    assert street == CrossSection.simple((3.5,), 0, oncoming_widths_m=(3.5,))
    assert "1 oncoming" in street.label()


def test_outer_lane_of_a_three_lane_road_keeps_its_own_view(three_lanes):
    """Lane 2 (which no straight track has here) gets its own view, the mirror image of lane 0's,
    and it matches the view rendered in the network itself at that lane's centre."""
    view = EgoView(three_lanes, image_size_px=64)
    lib = CrossSectionPreferences(three_lanes.net, view)
    v0, v1, v2 = (lib.image(lib.of_lane(f"e_{k}")) for k in range(3))
    assert not np.array_equal(v2, v0) and not np.array_equal(v2, v1)
    assert np.mean(v2 != v0[:, ::-1]) < 0.01 and np.mean(v1 != v1[:, ::-1]) < 0.01
    y2 = float(np.mean(np.asarray(three_lanes.net.getLane("e_2").getShape())[:, 1]))
    in_town = view.render(np.array([[100.0, y2, 0.0, 0.0]]))[0]
    assert np.mean(in_town != v2) < 0.01


def _obs_on(lane_id: str, y_m: float, with_lanes: bool) -> Observation:
    path = ReferencePath.from_polyline(np.array([[10.0, y_m], [390.0, y_m]]))
    info = TrackInfo(path, "X", 0, None, (lane_id,) if with_lanes else ())
    return Observation(0.0, 0.1, make_state(np.array([50.0]), np.array([y_m]), np.zeros(1), 8.0), np.zeros(1),
                       np.array([40.0]), np.zeros(1), np.ones(1, bool), (info,), BicycleConfig(),
                       masks=np.zeros((1, 64, 64), np.uint8))


def test_planner_uses_the_egos_cross_section_never_another_lanes(three_lanes, tmp_path):
    view = EgoView(three_lanes, image_size_px=64)
    lib = CrossSectionPreferences(three_lanes.net, view)
    planner = CovertActionPlanner(_Unused(), library=lib, ego_view=view)
    y2 = float(np.asarray(three_lanes.net.getLane("e_2").getShape())[0, 1])
    want = lib.image(lib.of_lane("e_2")) / 255.0
    for with_lanes in (True, False):       # from the track's lanes, or from the lane under the ego
        np.testing.assert_allclose(planner.preference_for(_obs_on("e_2", y2, with_lanes))[0], want)
    # hand-picked images (PNG) by lane position: a position without one is an error, not lane 0's
    save_preference_png(lib.image(lib.of_lane("e_0")), tmp_path / "p0.png")
    from pml_sumo.views.preferences import load_preference_png

    picked = CovertActionPlanner(_Unused(), {0: load_preference_png(tmp_path / "p0.png")}, library=lib)
    with pytest.raises(ImageError, match="lane position 2"):
        picked.preference_for(_obs_on("e_2", y2, True))


@pytest.fixture(scope="module")
def tight_bend(tmp_path_factory):
    """A one-way road of two 3.25 m lanes: 60 m straight, then a half circle of radius 30 m to the left."""
    d = tmp_path_factory.mktemp("bend")
    arc = " ".join(f"{60 + 30 * np.sin(a):.3f},{30 - 30 * np.cos(a):.3f}" for a in np.linspace(0, np.pi, 61))
    (d / "t.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="60" y="0"/>'
                                 '<node id="c" x="60" y="60"/></nodes>')
    (d / "t.edg.xml").write_text('<edges><edge id="s" from="a" to="b" numLanes="2" width="3.25"/>'
                                 f'<edge id="k" from="b" to="c" numLanes="2" width="3.25" shape="{arc}"/></edges>')
    run_netconvert(["--node-files", str(d / "t.nod.xml"), "--edge-files", str(d / "t.edg.xml")], d / "t.net.xml")
    town = load_town(str(d / "t.net.xml"))
    town.find_missing_tracks = False
    return town


def test_a_bent_preference_is_the_view_in_a_bend_of_that_radius(tight_bend):
    """The cross-section bent to the lane's curvature is what a camera on the lane centre inside a
    real bend of that radius sees (and a straight road is not); a right bend mirrors a left one."""
    view = EgoView(tight_bend, image_size_px=64)
    lib = CrossSectionPreferences(tight_bend.net, view)
    section = lib.of_lane("k_0")
    assert section.n_lanes == 2 and section.position == 0
    lane = np.asarray(tight_bend.net.getLane("k_0").getShape())[:, :2]
    radius = float(np.median(np.hypot(lane[:, 0] - 60.0, lane[:, 1] - 30.0)))
    a = 0.3                                        # rear axle on the lane centre, 0.3 rad into the bend
    state = np.array([[60 + radius * np.sin(a), 30 - radius * np.cos(a), a, 0.0]])
    in_bend = view.render(state)[0]
    bent, straight = lib.image(section, 1.0 / radius), lib.image(section)
    assert np.mean(bent != in_bend) < 0.02 < np.mean(straight != in_bend)
    one_lane = CrossSection.simple((3.5,), 0)
    left, right = lib.image(one_lane, 0.02), lib.image(one_lane, -0.02)
    assert not np.array_equal(left, right) and np.mean(left != right[:, ::-1]) < 0.01


def test_bends_are_keyed_on_a_coarse_radius_grid():
    from pml_sumo.views.preferences import quantise_curvature_1pm as q

    assert q(0.001) == 0.0 and q(-0.0019) == 0.0             # flatter than 1/500 m: straight
    assert q(0.0333) == q(0.0334) and q(-0.0333) == -q(0.0333)
    assert abs(q(0.0333) / 0.0333 - 1.0) < 0.05 and q(0.05) != q(0.0333)


def test_one_road_has_one_bend_key_and_the_same_view():
    """Pieces that do not change the curvature are dropped, and the road drawn is the same."""
    from pml_sumo.views.preferences import as_bends, cross_section_scene

    pieces = ((0.0, 0.0), (3.0, 0.05), (6.0, 0.05), (10.0, -0.02), (15.0, -0.02), (25.0, 0.0))
    assert as_bends(pieces) == ((3.0, 0.05), (10.0, -0.02), (25.0, 0.0))
    assert as_bends(((0.0, 0.0), (3.0, 0.0))) == () and as_bends(0.0) == ()
    section = CrossSection.simple((3.5, 3.5), 1)
    full, short = cross_section_scene(section, curvature_1pm=pieces), cross_section_scene(section, curvature_1pm=as_bends(pieces))
    assert all(np.array_equal(a, b) for a, b in zip(full.road_polygons, short.road_polygons))


def test_the_planner_bends_its_lane_preference_only_when_asked(tight_bend):
    view = EgoView(tight_bend, image_size_px=64)
    lib = CrossSectionPreferences(tight_bend.net, view)
    lane = np.asarray(tight_bend.net.getLane("k_0").getShape())[:, :2]
    path = ReferencePath.from_polyline(lane)
    obs = Observation(0.0, 0.1, make_state(lane[10:11, 0], lane[10:11, 1], np.array([0.5]), 8.0), np.zeros(1),
                      np.array([float(path.s_m[20])]), np.zeros(1), np.ones(1, bool),
                      (TrackInfo(path, "B", 0, None, ("k_0",)),), BicycleConfig(),
                      masks=np.zeros((1, 64, 64), np.uint8))
    from pml_sumo.agents.pml import PlannerConfig

    straight = CovertActionPlanner(_Unused(), library=lib, ego_view=view).preference_for(obs)[0]
    bent = CovertActionPlanner(_Unused(), library=lib, ego_view=view,
                               config=PlannerConfig(bend_ahead_m=10.0)).preference_for(obs)[0]
    np.testing.assert_array_equal(straight, lib.image(lib.of_lane("k_0")) / 255.0)
    assert np.mean(np.abs(bent - straight)) > 0.02
    with pytest.raises(Exception, match="bend_ahead_m"):
        PlannerConfig(bend_ahead_m=-1.0)


def test_route_poses_and_curvatures_per_ego_whichever_paths_the_egos_share():
    """The routes stacked end to end (one lookup for every ego) give each ego the pose and window
    curvatures of its own route, shared with other egos or not."""
    from pml_sumo.driving.reference import ReferencePath
    from pml_sumo.views.preferences import centreline_poses, route_poses, route_window_curvatures_1_m

    straight = ReferencePath.from_polyline(np.array([[0.0, 0.0], [200.0, 0.0]]))
    angle = np.linspace(0.0, np.pi / 2, 200)            # a quarter circle of radius 50 m, to the left
    arc = ReferencePath.from_polyline(np.column_stack([50.0 * np.sin(angle), 50.0 - 50.0 * np.cos(angle)]))
    paths = [arc, straight, arc, straight, arc]
    s = np.array([10.0, 20.0, 30.0, 40.0, 70.0])
    poses = route_poses(paths, s)
    for b, p in enumerate(paths):
        assert np.allclose(poses[b], centreline_poses(p.s_m, p.xyz_m, p.heading_rad, s[b:b + 1])[0])
    edges = np.column_stack([s, s + 10.0, s + 500.0])   # the second window runs past each route's end
    k = route_window_curvatures_1_m(paths, edges)
    assert k.shape == (5, 2)
    assert np.allclose(k[[1, 3]], 0.0)                              # the straight
    assert np.allclose(k[[0, 2, 4], 0], 1 / 50.0, rtol=0.06)        # the arc (its last ego up to its end)
    assert np.allclose(k[[0, 2], 1], 1 / 50.0, rtol=0.02)
    assert k[4, 1] == 0.0                                           # a window beyond the end is empty
