"""The road as a camera agent sees it: edges, width and bend read off a mask of a synthetic road
of known geometry, and the lane kept from the edge that is seen."""
from __future__ import annotations

import numpy as np
import pytest
from pml_sumo.renderers.camera import Camera

from pml_sumo.agents.camera_preferences import lane_centre_section, section_from_edge
from pml_sumo.views.cross_section import CrossSection
from pml_sumo.views.ego_view import EgoView
from pml_sumo.views.mask_road import MaskRoadEstimator
from pml_sumo.views.preferences import cross_section_view

VIEW = EgoView(None, image_size_px=64)
TWO_LANES = CrossSection((3.5, 3.5), (1, -1), (0.0, 0.0), 0)


def _estimate(section: CrossSection, curvature_1pm: float = 0.0):
    return MaskRoadEstimator(Camera(VIEW.camera_config)).estimate(cross_section_view(VIEW, section, curvature_1pm))


def test_edges_and_width_of_a_straight_two_lane_road():
    est = _estimate(TWO_LANES)                       # the ego on the right lane's centre
    assert est.right_m == pytest.approx(-1.75, abs=0.25) and est.left_m == pytest.approx(5.25, abs=0.35)
    assert est.width_m == pytest.approx(7.0, abs=0.4)
    assert abs(est.curvature_1pm) < 0.003


@pytest.mark.parametrize("curvature_1pm", [1 / 60.0, -1 / 60.0])
def test_the_bend_is_read_with_its_sign(curvature_1pm):
    est = _estimate(TWO_LANES, curvature_1pm)
    assert np.sign(est.curvature_1pm) == np.sign(curvature_1pm)
    assert abs(est.curvature_1pm) == pytest.approx(abs(curvature_1pm), rel=0.6)


def test_a_lane_kept_from_its_edge_puts_the_ego_that_far_from_it():
    for side, edge in (("right", 1.75), ("right", 5.0), ("left", 1.6)):
        section = section_from_edge(side, edge)
        centres = section.centre_offsets_m()
        widths = np.asarray(section.widths_m)
        if side == "right":
            edge_y = centres[0] - widths[0] / 2.0
        else:
            edge_y = centres[-1] + widths[-1] / 2.0
        assert abs(edge_y - centres[section.ego]) == pytest.approx(edge, abs=0.06)
    assert len(section_from_edge("right", 1.75, width_m=7.0).widths_m) == 2


def test_the_lane_centre_rule_puts_the_preference_on_the_centre_of_the_lane_the_ego_is_in():
    """Off its lane's centre in the lane next to the kept edge, the ego's preference is still the view
    from that centre: lanes of the road's width split into lanes of about 3.3 m (3.3 m where the
    width is unknown). Further in, where the ego is (`section_from_edge`)."""
    for side, edge, width, lane, centre, n in (("right", 1.25, 7.0, 3.5, 1.75, 2),   # 0.5 m right of centre
                                               ("right", 2.3, 7.0, 3.5, 1.75, 2),    # 0.55 m left of it
                                               ("left", 1.0, 10.5, 3.5, 1.75, 3),
                                               ("right", 1.0, float("nan"), 3.3, 1.65, 5),
                                               ("right", 4.0, 7.0, 4.0 * 2 / 3, 4.0, 3)):   # the second lane: as seen
        section, centre_m = lane_centre_section(side, edge, width)
        assert centre_m == pytest.approx(centre) and len(section.widths_m) == n
        centres, widths = section.centre_offsets_m(), np.asarray(section.widths_m)
        assert widths == pytest.approx(lane, abs=1e-3)
        edge_y = centres[0] - widths[0] / 2.0 if side == "right" else centres[-1] + widths[-1] / 2.0
        assert abs(edge_y - centres[section.ego]) == pytest.approx(centre, abs=1e-3)
        if edge > lane:
            assert section == section_from_edge(side, edge, width)


def _edges_row_by_row(est: MaskRoadEstimator, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The edges read one row at a time: the runs of road of each row, the one holding the axis
    column or else the nearest (the left one on a tie), its outer pixel boundaries."""
    right, left = np.full(len(est.rows), np.nan), np.full(len(est.rows), np.nan)
    for i, row in enumerate(mask[est.rows] > 0):
        runs, start = [], None
        for u, on in enumerate(list(row) + [False]):
            if on and start is None:
                start = u
            elif not on and start is not None:
                runs.append((start, u - 1))
                start = None
        if not runs:
            continue
        a, b = min(runs, key=lambda run: 0 if run[0] <= est.centre_u <= run[1]
                   else min(abs(run[0] - est.centre_u), abs(run[1] - est.centre_u)))
        if a > 0:
            left[i] = est.lateral_m[i, a]
        if b < est.width_px - 1:
            right[i] = est.lateral_m[i, b + 1]
    return right, left


def test_edges_of_masks_with_gaps_islands_and_empty_rows_are_those_read_row_by_row():
    est = MaskRoadEstimator(Camera(VIEW.camera_config))
    rng = np.random.default_rng(3)
    for density in (0.05, 0.3, 0.7, 0.95, 1.0):
        for _ in range(40):
            mask = (rng.random((64, 64)) < density).astype(np.uint8) * 255
            mask[rng.integers(0, 64, 5)] = 0      # empty rows
            got, want = est.edges_m(mask), _edges_row_by_row(est, mask)
            for g, w in zip(got, want):
                np.testing.assert_array_equal(g, w)


def test_an_unknown_lane_centre_rule_is_refused_with_the_valid_ones():
    from pml_sumo.agents.camera_preferences import CameraPreferences
    from pml_sumo.errors import ConfigError

    with pytest.raises(ConfigError, match="'middle'.*where_seen.*lane_centre"):
        CameraPreferences(VIEW, lane_centre="middle")


def _keys_along(prefs, commands: list[str], speed_m_s: float = 10.0, dt_s: float = 0.1,
                masks: dict[int, np.ndarray] | None = None) -> list:
    """The preference key of one ego driving a straight two-lane road at `speed_m_s`, one step per
    command (from step i on, the mask `masks[i]` where given)."""
    from pml_sumo.driving.dynamics import BicycleConfig
    from pml_sumo.driving.interface import Observation

    mask = cross_section_view(VIEW, TWO_LANES, 0.0)
    prefs.reset(1)
    keys = []
    for i, command in enumerate(commands):
        mask = (masks or {}).get(i, mask)
        obs = Observation(time_s=i * dt_s, dt_s=dt_s, states=np.zeros((1, 4)), z_m=np.zeros(1),
                          progress_m=np.zeros(1), deviation_m=np.zeros(1), active=np.ones(1, bool), tracks=(),
                          bicycle=BicycleConfig(), masks=mask[None], speed_m_s=np.array([speed_m_s]),
                          commands=(command,))
        keys.append(prefs.keys(obs, np.array([0]))[0])
    return keys


def test_before_a_commanded_junction_the_heading_is_held_then_the_turn_follows():
    from pml_sumo.agents.camera_preferences import CameraPreferences
    from pml_sumo.driving.interface import COMMAND_ISSUE_M

    prefs = CameraPreferences(VIEW, turn_curvature_1pm=1 / 16, right_turn_curvature_1pm=1 / 7, junction_hold_m=20.0)
    # 1 m a step; the command comes COMMAND_ISSUE_M (25 m) before the junction
    keys = _keys_along(prefs, ["follow"] * 3 + ["right"] * 40)
    kinds = [k[0] if isinstance(k[0], str) else "lane" for k in keys]
    onset = 3
    to_junction = [COMMAND_ISSUE_M - (i - onset) for i in range(len(keys))]
    for i, k in enumerate(keys):
        if i < onset or to_junction[i] > 20.0:
            assert kinds[i] == "lane", (i, k)
        elif to_junction[i] > 0.0:
            assert k == ("turn", 0.0), (i, k)              # the junction's mouth in view: hold the heading
        elif to_junction[i] >= -0.5 * np.pi * 7:
            assert k == ("turn", -1 / 7), (i, k)           # the right turn's quarter circle
    assert kinds[-1] == "lane"                               # past the turn: the lane of the new road
    # off (the paper's rule and before): the lane is kept right up to the turn
    plain = _keys_along(CameraPreferences(VIEW, junction_hold_m=0.0), ["follow"] * 3 + ["left"] * 26)
    assert all(not isinstance(k[0], str) for k in plain[:onset + 25])
    # straight on: held up to the junction, then the lane again
    straight = _keys_along(prefs, ["follow"] * 3 + ["straight"] * 30)
    assert straight[onset + 10] == ("turn", 0.0) and not isinstance(straight[onset + 27][0], str)


def test_a_junction_hold_longer_than_the_commands_lead_is_refused():
    from pml_sumo.agents.camera_preferences import CameraPreferences
    from pml_sumo.errors import ConfigError

    with pytest.raises(ConfigError, match=r"junction_hold_m=30.0 must lie in \[0, 25.0\]"):
        CameraPreferences(VIEW, junction_hold_m=30.0)


def test_straight_on_the_heading_is_held_across_the_junction_then_the_lane_again():
    from pml_sumo.agents.camera_preferences import CameraPreferences
    from pml_sumo.driving.interface import COMMAND_ISSUE_M
    from pml_sumo.errors import ConfigError

    prefs = CameraPreferences(VIEW, junction_hold_m=20.0, straight_through_m=10.0)
    keys = _keys_along(prefs, ["follow"] * 3 + ["straight"] * 45)   # 1 m a step
    onset = 3
    for i, k in enumerate(keys):
        to_junction = COMMAND_ISSUE_M - (i - onset)
        held = i >= onset and -10.0 <= to_junction <= 20.0
        assert (k == ("turn", 0.0)) == held, (i, to_junction, k)
    assert not isinstance(keys[onset + 36][0], str)          # 11 m past the junction's start: the lane
    # turns are not held past the junction's start: their quarter circle begins there
    right = _keys_along(CameraPreferences(VIEW, right_turn_curvature_1pm=1 / 7, junction_hold_m=20.0,
                                          straight_through_m=10.0), ["follow"] * 3 + ["right"] * 30)
    assert right[onset + 26] == ("turn", -1 / 7)
    with pytest.raises(ConfigError, match=r"straight_through_m=30.0 must lie in \[0, 25.0\]"):
        CameraPreferences(VIEW, straight_through_m=30.0)


def test_through_a_right_turn_the_kerb_seen_near_sets_the_curvature():
    """Pure pursuit toward the point `kerb_lookahead_m` ahead that lies as far left of the
    right kerb as the lane kept it: straight where the kerb runs straight, the kerb's bend where it
    bends, back toward the lane where the ego is off it, the fixed curvature where no kerb is seen."""
    from pml_sumo.agents.camera_preferences import CameraPreferences
    from pml_sumo.driving.interface import COMMAND_ISSUE_M
    from pml_sumo.views.preferences import cross_section_scene

    def prefs() -> CameraPreferences:
        return CameraPreferences(VIEW, right_turn_curvature_1pm=1 / 7, kerb_lookahead_m=4.5)

    onset = 3
    at_junction = onset + int(COMMAND_ISSUE_M) + 1              # 1 m a step: 1 m past the junction's start
    commands = ["follow"] * onset + ["right"] * (at_junction + 2 - onset)
    bent = cross_section_view(VIEW, TWO_LANES, -1 / 10)
    left_of_lane = VIEW.render_scene(cross_section_scene(TWO_LANES), np.array([[0.0, 0.5, 0.0]]))[0]
    straight_k = _keys_along(prefs(), commands)[at_junction]
    bent_k = _keys_along(prefs(), commands, masks={at_junction: bent})[at_junction]
    off_k = _keys_along(prefs(), commands, masks={at_junction: left_of_lane})[at_junction]
    unseen_k = _keys_along(prefs(), commands, masks={at_junction: np.zeros_like(bent)})[at_junction]
    assert straight_k[0] == "turn" and abs(straight_k[1]) < 0.01
    assert bent_k[1] == pytest.approx(-1 / 10, rel=0.4)
    assert -0.08 < off_k[1] < -0.02                               # 0.5 m left of the lane: back right
    assert unseen_k == ("turn", -1 / 7)
    # without the rule the turn's fixed curvature; left turns keep theirs (the right kerb opens there)
    plain = CameraPreferences(VIEW, right_turn_curvature_1pm=1 / 7)
    assert _keys_along(plain, commands, masks={at_junction: bent})[at_junction] == ("turn", -1 / 7)
    lefts = ["follow"] * onset + ["left"] * (at_junction + 2 - onset)
    left_bent = cross_section_view(VIEW, TWO_LANES, 1 / 10)
    assert _keys_along(prefs(), lefts, masks={at_junction: left_bent})[at_junction] == ("turn", 1 / 15)


def test_a_sharp_bend_without_command_is_driven_along_the_kerb_a_gentle_one_by_the_synthetic_view():
    from pml_sumo.agents.camera_preferences import CameraPreferences
    from pml_sumo.errors import ConfigError

    prefs = CameraPreferences(VIEW, kerb_lookahead_m=4.5, kerb_bends_above_1pm=0.04)
    for curvature_1pm in (-1 / 15, 1 / 15):                     # sharp, either side: the right kerb's bend
        key = _keys_along(prefs, ["follow"] * 4, masks={2: cross_section_view(VIEW, TWO_LANES, curvature_1pm)})
        assert not isinstance(key[1][0], str)                    # on the straight: the synthetic view
        assert key[3][0] == "turn" and key[3][1] == pytest.approx(curvature_1pm, rel=0.4)
    gentle = _keys_along(prefs, ["follow"] * 3, masks={1: cross_section_view(VIEW, TWO_LANES, -1 / 60)})
    assert not isinstance(gentle[2][0], str) and gentle[2][1]   # a bent synthetic view
    with pytest.raises(ConfigError, match=r"kerb_lookahead_m=1.0 must be 0 \(off\) or lie in \[3.0, 15.0\]"):
        CameraPreferences(VIEW, kerb_lookahead_m=1.0)
    with pytest.raises(ConfigError, match=r"kerb_bends_above_1pm=0.04 .* with kerb_lookahead_m > 0"):
        CameraPreferences(VIEW, kerb_bends_above_1pm=0.04)


def _junction_mask(mouth_m: float, crossing_width_m: float) -> np.ndarray:
    """The mask of an ego on the right lane (centre 1.75 m from the kerb) of a 7 m two-way street
    that meets, `mouth_m` ahead, a crossing road `crossing_width_m` wide running across the view."""
    from pml_sumo.renderers.camera import Camera

    camera = Camera(VIEW.camera_config)
    h, w = camera.shape
    u, v = np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5)
    ground = camera.image_to_ground_points(np.column_stack([u.ravel(), v.ravel()])).reshape(h, w, 2)
    x, y = ground[..., 0], ground[..., 1]
    with np.errstate(invalid="ignore"):
        street = (x > 0) & (x < mouth_m) & (y > -1.75) & (y < 5.25)
        crossing = (x >= mouth_m) & (x <= mouth_m + crossing_width_m)
    return np.where(street | crossing, 255, 0).astype(np.uint8)


@pytest.mark.parametrize("mouth_m, crossing_width_m", [(3.0, 6.0), (4.0, 6.5), (5.0, 7.0)])
def test_a_left_turn_heads_for_the_lane_inside_the_far_side_of_the_crossing_road(mouth_m, crossing_width_m):
    """Pure pursuit `left_turn_lookahead_m` away toward the line as far inside the crossing road's
    far edge as the lane was kept from its kerb: a nearer, narrower crossing turns tighter."""
    import math

    from pml_sumo.agents.camera_preferences import CameraPreferences
    from pml_sumo.driving.interface import COMMAND_ISSUE_M

    look_m = 12.0
    prefs = CameraPreferences(VIEW, turn_curvature_1pm=0.0625, left_turn_lookahead_m=look_m)
    onset = 3
    at_junction = onset + int(COMMAND_ISSUE_M) + 1
    commands = ["follow"] * onset + ["left"] * (at_junction + 2 - onset)
    key = _keys_along(prefs, commands, masks={at_junction: _junction_mask(mouth_m, crossing_width_m)})[at_junction]
    target_x_m = mouth_m + crossing_width_m - 1.75               # the lane's line, ahead
    expected_1pm = 2.0 * math.sqrt(look_m ** 2 - target_x_m ** 2) / look_m ** 2
    assert key[0] == "turn" and key[1] == pytest.approx(expected_1pm, rel=0.2)
    # no crossing road in view (the street runs on): the fixed arc
    plain = _keys_along(prefs, commands)[at_junction]
    assert plain == ("turn", 0.0625)


def test_the_left_turn_look_ahead_is_checked():
    from pml_sumo.agents.camera_preferences import CameraPreferences
    from pml_sumo.errors import ConfigError

    with pytest.raises(ConfigError, match=r"left_turn_lookahead_m=40.0 must be 0 \(off\) or lie in \[3.0, 30.0\]"):
        CameraPreferences(VIEW, left_turn_lookahead_m=40.0)


def test_on_an_inner_lane_the_remembered_kerb_keeps_the_lane_where_the_near_rows_see_no_kerb():
    """Third lane of six (the kerb 8.75 m right): the near rows never see the kerb, so the kerb rule
    alone falls back to the synthetic view; with the kerb memory the sightings 9-25 m ahead,
    carried along, give the kerb beside the ego and the lane is kept by pursuit: straight on the
    lane's centre, back right from 0.5 m left of it. Next to the kerb the synthetic view stays."""
    from pml_sumo.agents.camera_preferences import CameraPreferences
    from pml_sumo.errors import ConfigError
    from pml_sumo.views.preferences import cross_section_scene

    wide = CrossSection((3.5,) * 6, (1, 1, 1, -1, -1, -1), (0.0,) * 6, 2)
    on_lane = cross_section_view(VIEW, wide, 0.0)
    left_of_lane = VIEW.render_scene(cross_section_scene(wide), np.array([[0.0, 0.5, 0.0]]))[0]

    def prefs(memory_s: float) -> CameraPreferences:
        return CameraPreferences(VIEW, kerb_lookahead_m=6.0, kerb_bends_above_1pm=0.02, kerb_memory_s=memory_s,
                                 kerb_lane_keeping=True)

    steps = 30                                                  # 1 m a step: the sightings reach the ego
    without = _keys_along(prefs(0.0), ["follow"] * steps, masks={0: on_lane})
    assert not any(isinstance(k[0], str) for k in without)      # the synthetic view throughout
    kept = _keys_along(prefs(3.0), ["follow"] * steps, masks={0: on_lane})
    assert not isinstance(kept[0][0], str)                      # nothing remembered near yet
    assert kept[-1][0] == "turn" and abs(kept[-1][1]) < 0.01
    # the lane taken on its centre, then the ego 0.5 m left of it: once what it remembers near was
    # seen from there, the pursuit steers back right
    back = _keys_along(prefs(3.0), ["follow"] * steps, masks={0: on_lane, 2: left_of_lane})
    assert back[-1][0] == "turn" and -0.06 < back[-1][1] < -0.01
    # the lane next to the kerb, whose near rows see it: the synthetic view (the paper's rule)
    outer = _keys_along(prefs(3.0), ["follow"] * steps)
    assert not any(isinstance(k[0], str) for k in outer)
    with pytest.raises(ConfigError, match=r"kerb_memory_s=20.0 must be 0 \(off\) or lie in \[0.5, 10.0\]"):
        CameraPreferences(VIEW, kerb_lookahead_m=6.0, kerb_memory_s=20.0)


def _memory_at(command: str, past_junction_m: float, kerb_m: np.ndarray, turn_1pm: float = float("nan")):
    """An ego's preference memory `past_junction_m` past a commanded junction's start, its lane
    kept 1.75 m from a remembered right kerb `kerb_m` `(N, 2)`."""
    from pml_sumo.agents.camera_preferences import _EgoMemory
    from pml_sumo.agents.kerb_memory import KerbMemory
    from pml_sumo.driving.interface import COMMAND_ISSUE_M

    kerb = KerbMemory(20)
    kerb.add(kerb_m[:, 0], kerb_m[:, 1])
    return _EgoMemory(side="right", edge_m=1.75, command=command, since_onset_m=COMMAND_ISSUE_M + past_junction_m,
                      kerb=kerb, turn_1pm=turn_1pm)


def test_past_a_straight_junction_a_kerb_bending_off_is_not_followed_and_a_lost_kerb_turns_on():
    """Lane keeping by the remembered kerb: on 'straight' past the junction's start the kerb that
    rounds into the crossing road is not the lane (the heading is held); on 'follow' the same kerb
    is a bend and is followed; in a right turn whose kerb is lost in an open junction the turn goes
    on at the kerb's last curvature."""
    from pml_sumo.agents.camera_preferences import CameraPreferences

    prefs = CameraPreferences(VIEW, kerb_lookahead_m=4.5, kerb_bends_above_1pm=0.02, kerb_memory_s=2.0,
                              kerb_lane_keeping=True, junction_hold_m=20.0, straight_through_m=10.0,
                              right_turn_curvature_1pm=1 / 7)
    t = np.linspace(0.0, np.pi / 2, 30)                          # the kerb rounds right on 5 m from 1 m ahead
    corner = np.column_stack([1.0 + 5.0 * np.sin(t), -1.75 - 5.0 + 5.0 * np.cos(t)])
    kerb_m = np.concatenate([np.column_stack([np.linspace(-3.0, 1.0, 9), np.full(9, -1.75)]), corner])
    no_rows = np.full(len(prefs.estimator.x_m), np.nan)
    follow = prefs._key(_memory_at("follow", 12.0, kerb_m), None, no_rows)
    assert follow[0] == "turn" and follow[1] < -0.05                          # a bend: along the kerb
    assert prefs._key(_memory_at("straight", 12.0, kerb_m), None, no_rows) == ("turn", 0.0)
    assert prefs._key(_memory_at("straight", 12.0, np.zeros((0, 2))), None, no_rows) == ("turn", 0.0)
    lost = _memory_at("right", 15.0, np.zeros((0, 2)), turn_1pm=-0.12)         # past the 11 m quarter circle
    assert prefs._key(lost, None, no_rows) == ("turn", -0.12)
