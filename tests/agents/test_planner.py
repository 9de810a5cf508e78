"""PML planner: decision rule, preferences, oracle and the shipped model driving unseen towns."""
from __future__ import annotations

import numpy as np
import pytest
from support.planner_fixtures import FunctionImaginer
from support.planner_fixtures import straight_obs as _obs

from pml_sumo.agents.base import Observation, TrackInfo
from pml_sumo.agents.pml import ROUTE_PLANNER, CovertActionPlanner, PlannerConfig, make_oracle, make_pml
from pml_sumo.driving.dynamics import BicycleConfig, make_state
from pml_sumo.driving.episode import run_episodes
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.towns.town import load_town
from pml_sumo.views.ego_view import EgoView, episode_renderer
from pml_sumo.views.preferences import lane_preferences


def test_planner_picks_the_candidate_whose_future_matches_the_preference():
    rng = np.random.default_rng(0)
    pref = (rng.random((16, 16)) > 0.5).astype(np.uint8) * 255
    cands = np.round(np.linspace(-1, 1, 21), 2)
    target = {0: 3, 1: 17}  # ego -> index of the candidate that reproduces the preference

    def imaginer(obs, candidates):
        out = rng.random((obs.n_egos, len(candidates), 16, 16)).astype(np.float32)
        for b, k in target.items():
            out[b, k] = pref / 255.0
            out[b, k - 1] = np.clip(pref / 255.0 + 0.3 * rng.standard_normal((16, 16)), 0, 1)  # a near miss
        return out

    planner = CovertActionPlanner(FunctionImaginer(imaginer), {0: pref}, config=PlannerConfig(candidates=tuple(cands)))
    steering = planner.act(_obs(2))
    np.testing.assert_allclose(steering, [cands[3], cands[17]])
    assert planner.last.scores.shape == (2, 21) and planner.last.imagined.shape == (2, 21, 16, 16)
    assert np.allclose(planner.last.scores[[0, 1], [3, 17]], 0.0, atol=1e-6)


def test_planner_rejects_bad_config_and_preferences():
    from pml_sumo.errors import ConfigError, ImageError

    with pytest.raises(ConfigError):
        PlannerConfig(candidates=(0.0, 2.0))
    with pytest.raises(ImageError, match="differ in shape"):
        CovertActionPlanner(FunctionImaginer(lambda o, c: None), {0: np.zeros((8, 8), np.uint8), 1: np.zeros((9, 9), np.uint8)})


def test_preference_of_a_centred_straight_is_symmetric(tmp_path):
    """On a one-lane one-way straight road the lane-centre view is left-right symmetric."""
    from pml_sumo.towns.build import run_netconvert

    (tmp_path / "s.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="400" y="0"/></nodes>')
    (tmp_path / "s.edg.xml").write_text('<edges><edge id="e" from="a" to="b" numLanes="1" width="4"/></edges>')
    run_netconvert(["--node-files", str(tmp_path / "s.nod.xml"), "--edge-files", str(tmp_path / "s.edg.xml")],
                   tmp_path / "s.net.xml")
    (tmp_path / "s.tracks.yaml").write_text(
        "tracks:\n  A:\n    kind: straight\n    variants:\n      - {edges: [e], start: [10, -2], end: [390, -2]}\n")
    town = load_town(str(tmp_path / "s.net.xml"))
    view = EgoView(town, image_size_px=64)
    pref = lane_preferences(town, view)[0]
    assert pref.max() == 255 and pref.min() == 0
    assert np.array_equal(pref, pref[:, ::-1])


def test_oracle_keeps_every_lane_of_the_straight_tracks():
    for name in ("village", "bridges", "mountain", "highway"):
        town = load_town(name)
        agent = make_oracle(town)
        run = run_episodes(town, list(town.track("A").variants), agent, concurrent=True,
                           renderer=episode_renderer(agent.ego_view), record=False)
        assert all(r.success for r in run.results), [(r.track_id, r.variant_index, r.reason) for r in run.results]
        assert max(r.mean_deviation_m for r in run.results) < 0.1


def test_shipped_pml_completes_every_track_kind_in_an_unseen_town():
    town = load_town("village")
    agent = make_pml(town)
    for track_id in ("A", "B", "C"):
        run = run_episodes(town, [town.variant(track_id, 0)], agent, renderer=episode_renderer(agent.ego_view),
                           record=False)
        (res,) = run.results
        assert res.success, (track_id, res.reason)
        assert res.mean_deviation_m < 0.3, (track_id, res.mean_deviation_m)


def test_route_views_are_followed_in_step_with_progress():
    """Inside a command window the preference is the route view one horizon ahead; outside, the lane's."""
    lane_pref = np.zeros((16, 16), np.uint8)
    grid = np.arange(0.0, 60.0, 0.5)
    views = np.stack([np.full((16, 16), int(k), np.uint8) for k in range(len(grid))])  # view k shows k
    windows = np.array([[20.0, 40.0]])
    planner = CovertActionPlanner(FunctionImaginer(lambda o, c: None), {0: lane_pref}, ego_view=None,
                                  route_views={("J", 0): (windows, grid, views)}, horizon_s=0.5)
    path = ReferencePath.from_polyline(np.array([[0.0, 0.0], [100.0, 0.0]]))
    obs = Observation(0.0, 0.1, make_state(np.zeros(3), np.zeros(3), np.zeros(3), 8.0), np.zeros(3),
                      np.array([10.0, 25.0, 39.0]), np.zeros(3), np.ones(3, bool),
                      (TrackInfo(path, "J", 0, "right", ("e_0",)),) * 3, BicycleConfig(),
                      masks=np.zeros((3, 16, 16), np.uint8))
    prefs = planner.preference_for(obs)
    assert np.all(prefs[0] == 0.0)                                      # before the window: lane view
    assert prefs[1, 0, 0] * 255 == pytest.approx(np.searchsorted(grid, 25.0 + 8.0 * 0.5))
    assert prefs[2, 0, 0] * 255 == pytest.approx(np.searchsorted(grid, 39.0 + 4.0))
    off = CovertActionPlanner(FunctionImaginer(lambda o, c: None), {0: lane_pref}, config=PlannerConfig(use_route_commands=False),
                              route_views={("J", 0): (windows, grid, views)})
    assert np.all(off.preference_for(obs) == 0.0)
    with pytest.raises(Exception, match="command_mode"):
        PlannerConfig(command_mode="teleport")


def test_oracle_follows_the_route_views_through_a_junction():
    town = load_town("village")
    agent = make_oracle(town)
    run = run_episodes(town, [town.variant("J", 0)], agent, renderer=episode_renderer(agent.ego_view), record=False)
    assert run.results[0].success, run.results[0].reason
    off = make_oracle(town, use_route_commands=False)
    run = run_episodes(town, [town.variant("J", 0)], off, renderer=episode_renderer(off.ego_view), record=False)
    assert not run.results[0].success  # without the command it does not take the turn


def test_refined_steering_is_the_vertex_of_the_parabola_through_the_best_scores():
    from pml_sumo.agents.pml import refine_minimum

    cands = np.round(np.linspace(-1, 1, 21), 2)
    true = np.array([0.03, -0.57, 0.99, -1.0])
    scores = (cands[None, :] - true[:, None]) ** 2 + 0.1  # parabolas: the vertex is exact
    best = scores.argmin(axis=1)
    # 0.99 lies next to the last candidate, which is the best: an end keeps its candidate
    np.testing.assert_allclose(refine_minimum(cands, scores, best), [0.03, -0.57, 1.0, -1.0], atol=1e-9)
    flat = np.zeros((1, 21))  # no curvature: keep the best candidate
    assert refine_minimum(cands, flat, np.array([7]))[0] == cands[7]
    uneven = np.array([-1.0, -0.2, 0.0, 0.05, 1.0])  # uneven spacing, still exact on a parabola
    sc = ((uneven - 0.01) ** 2)[None]
    assert refine_minimum(uneven, sc, sc.argmin(axis=1))[0] == pytest.approx(0.01)


class _BiasedShiftImaginer:
    """A stand-in forward model whose futures are the mask shifted by `gain * steering` columns
    plus a constant `bias` columns: a model with a systematic error."""

    exact = False

    def __init__(self, gain: int = 10, bias: int = 2) -> None:
        self.gain, self.bias = gain, bias

    def _shift(self, mask: np.ndarray, steering: float) -> np.ndarray:
        return np.roll(mask, int(round(self.gain * steering)) + self.bias, axis=-1).astype(np.float32) / 255.0

    def __call__(self, obs, candidates):
        return np.stack([[self._shift(m, c) for c in candidates] for m in obs.masks])

    def future(self, masks, states, steering, bicycle):
        return np.stack([self._shift(m, s) for m, s in zip(masks, steering)])


def test_imagined_preference_cancels_a_model_bias():
    """Shown its own preference, a biased model steers off unless the preference is imagined too."""
    pref = np.zeros((16, 16), np.uint8)
    pref[:, 4:9] = 255
    cands = tuple(np.round(np.linspace(-1, 1, 21), 2))
    obs = _obs(1)
    obs = Observation(**{**obs.__dict__, "masks": pref[None]})
    plain = CovertActionPlanner(_BiasedShiftImaginer(), {0: pref}, config=PlannerConfig(candidates=cands))
    imagined = CovertActionPlanner(_BiasedShiftImaginer(), {0: pref},
                                   config=PlannerConfig(candidates=cands, imagined_preference=True))
    np.testing.assert_allclose(plain.act(obs), [-0.2])    # undoes the 2-column bias: steers off
    np.testing.assert_allclose(imagined.act(obs), [0.0])  # bias on both sides: holds its line


def test_named_candidate_sets_and_preference_modes():
    from pml_sumo.agents.pml import FINE_CANDIDATES, SYMMETRIC_CANDIDATES
    from pml_sumo.errors import ConfigError

    assert PlannerConfig(candidates="fine").candidates == FINE_CANDIDATES
    assert PlannerConfig().candidates == SYMMETRIC_CANDIDATES == PlannerConfig(candidates="paper").candidates
    assert len(FINE_CANDIDATES) == 21 and np.allclose(FINE_CANDIDATES, -np.array(FINE_CANDIDATES[::-1]))
    with pytest.raises(ConfigError, match="candidate set 'coarse'"):
        PlannerConfig(candidates="coarse")
    with pytest.raises(ConfigError, match="preference 'map'"):
        PlannerConfig(preference="map")


def test_route_preference_is_the_centreline_view_one_lookahead_ahead():
    """The oracle's route preference equals the view rendered from the centreline at progress +
    speed x look-ahead, with the rear axle on the line behind the vehicle centre."""
    from pml_sumo.sim.pose import VehicleBody
    from pml_sumo.views.preferences import centreline_poses

    town = load_town("village")
    agent = make_oracle(town, preference="route")
    variant = town.variant("B", 0)
    path = ReferencePath.from_polyline(variant.centreline_xyz)
    s = np.array([30.0, 95.0])
    poses = centreline_poses(path.s_m, path.xyz_m, path.heading_rad, s)
    # rear axles lie on the centreline, rear_axle_to_centre_m behind the centre's arc length
    back = VehicleBody().rear_axle_to_centre_m
    for (x, y, yaw, _), s_b in zip(poses, s):
        i = np.argmin(np.hypot(path.xyz_m[:, 0] - x, path.xyz_m[:, 1] - y))
        assert np.hypot(path.xyz_m[i, 0] - x, path.xyz_m[i, 1] - y) < 0.3
        assert abs(path.s_m[i] - (s_b - back)) < 0.6
        assert abs(np.remainder(yaw - path.heading_rad[i] + np.pi, 2 * np.pi) - np.pi) < 0.05
    obs = Observation(0.0, 0.1, poses.copy(), np.zeros(2), s - 8.0 * agent.lookahead_s, np.zeros(2),
                      np.ones(2, bool), tuple(TrackInfo(path, "B", 0, None, variant.lane_ids) for _ in s),
                      BicycleConfig(), masks=np.zeros((2, 64, 64), np.uint8))
    obs.states[:, 3] = 8.0
    expected = agent.ego_view.render(poses).astype(np.float32) / 255.0
    np.testing.assert_array_equal(agent.preference_for(obs), expected)


@pytest.mark.parametrize("agent_name", ["pml-map", "pml-tuned"])
def test_shipped_pml_route_and_tuned_keep_close_to_the_lane_centre_in_an_unseen_town(agent_name):
    """With a taught route, or with imagined lane preferences, fine candidates and the near-field
    crop, the shipped model keeps village's curves within a tenth of a metre (the paper-style
    planner: about 0.13 m on this variant)."""
    town = load_town("village")
    agent = make_agent_by_name(agent_name, town)
    run = run_episodes(town, [town.variant("C", 0)], agent, renderer=episode_renderer(agent.ego_view), record=False)
    (res,) = run.results
    assert res.success, res.reason
    assert res.mean_deviation_m < 0.10, res.mean_deviation_m


def make_agent_by_name(name: str, town):
    from pml_sumo.agents.base import make_agent

    return make_agent(name, town=town)


def test_median_filter_option_removes_pixel_flips_before_imagining():
    from pml_sumo.errors import ConfigError

    clean = np.zeros((16, 16), np.uint8)
    clean[8:, :] = 255                                   # a road below the horizon
    noisy = clean.copy()
    rng = np.random.default_rng(1)
    for r, c in rng.integers(1, 15, size=(6, 2)):        # isolated flips
        noisy[r, c] = 255 - noisy[r, c]
    seen = []

    def imaginer(obs, candidates):
        seen.append(obs.masks.copy())
        return np.repeat(obs.masks[:, None].astype(np.float32) / 255.0, len(candidates), axis=1)

    obs = Observation(**{**_obs(1).__dict__, "masks": noisy[None]})
    CovertActionPlanner(FunctionImaginer(imaginer), {0: clean}, config=PlannerConfig(median_filter_px=3)).act(obs)
    CovertActionPlanner(FunctionImaginer(imaginer), {0: clean}).act(obs)
    assert np.array_equal(seen[0][0], clean) and np.array_equal(seen[1][0], noisy)
    with pytest.raises(ConfigError, match="median_filter_px=4"):
        PlannerConfig(median_filter_px=4)
    # the preference passes the same filter: a 1-px sliver the filter erases is gone on both sides
    sliver = clean.copy()
    sliver[2:6, 7] = 255
    planner = CovertActionPlanner(FunctionImaginer(imaginer), {0: sliver}, config=PlannerConfig(median_filter_px=3))
    np.testing.assert_array_equal(planner.lane_prefs[0], clean / 255.0)


@pytest.mark.parametrize("search", ["all", "ladder"])
def test_route_preference_imagined_with_the_candidates_equals_imagining_it_apart(search):
    """`pml-map` encodes its route views with the egos' masks and decodes them with the first round
    of candidates: the same preferences, scores and steering as imagining them apart
    (`preference_for`), for chunks of several egos and for the ladder search."""
    town = load_town("village")
    settings = dict(ROUTE_PLANNER, chunk_images=50, search=search, search_stride=4)   # 2 egos per chunk
    merged, apart = make_pml(town, **settings), make_pml(town, **settings)
    assert merged._imagines_preference_with_candidates
    apart._imagines_preference_with_candidates = False
    variant = town.variant("B", 0)
    path = ReferencePath.from_polyline(variant.centreline_xyz)
    s = np.linspace(20.0, 120.0, 5)
    i = (s / path.spacing_m).astype(int)
    rng = np.random.default_rng(4)
    states = np.stack([path.xyz_m[i, 0] + rng.normal(0, 0.3, 5), path.xyz_m[i, 1] + rng.normal(0, 0.3, 5),
                       path.heading_rad[i] + rng.normal(0, 0.03, 5), np.full(5, 8.0)], 1)
    obs = Observation(0.0, 0.1, states, np.zeros(5), s, np.zeros(5), np.ones(5, bool),
                      tuple(TrackInfo(path, "B", 0, None, variant.lane_ids) for _ in s), BicycleConfig(),
                      masks=merged.ego_view.render(states))
    steering = merged.act(obs)
    np.testing.assert_array_equal(steering, apart.act(obs))
    np.testing.assert_array_equal(merged.last.preferences, apart.last.preferences)
    # as floats: bit for bit on the bf16 path; on fp32 oneDNN picks kernels by batch size, so to rounding
    exact = merged.imaginer.precision == "bf16"
    check = np.testing.assert_array_equal if exact else (lambda a, b: np.testing.assert_allclose(a, b, atol=1e-5, rtol=0))
    check(merged.last._prefs, apart.preference_for(obs))
    check(merged.last.scores, apart.last.scores)
    assert merged.last.preferences.std() > 0.05        # real views, not blanks
