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
