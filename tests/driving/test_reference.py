"""Reference paths and the batched, windowed progress tracker."""
from __future__ import annotations

import math

import numpy as np
import pytest

from pml_sumo.driving.reference import ProgressTracker, ReferencePath
from pml_sumo.errors import ConfigError
from pml_sumo.utils.geometry import project_to_polyline


def _figure_eight(radius_m: float = 30.0) -> np.ndarray:
    """A closed figure eight crossing itself at the origin, (N, 2)."""
    t = np.linspace(0.0, 2.0 * math.pi, 800)
    return np.stack([radius_m * np.sin(t), radius_m * np.sin(t) * np.cos(t)], axis=1)


def test_reference_path_is_uniform_and_keeps_geometry():
    pts = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 7.3]])
    path = ReferencePath.from_polyline(pts, max_spacing_m=0.5)
    seg = np.linalg.norm(np.diff(path.xyz_m[:, :2], axis=0), axis=1)
    assert seg.max() <= 0.5 + 1e-9 and np.sum(seg < seg.max() - 1e-6) == 1  # chord at the corner
    assert path.length_m == pytest.approx(17.3, abs=0.15)  # the chord cuts the 90 deg corner
    assert path.heading_rad[0] == pytest.approx(0.0) and path.heading_rad[-1] == pytest.approx(math.pi / 2)
    assert path.xyz_m.shape[1] == 3 and (path.xyz_m[:, 2] == 0).all()
    np.testing.assert_allclose(path.end_xy_m, [10.0, 7.3])
    already = ReferencePath.from_polyline(path.xyz_m)  # uniform input is used as is
    np.testing.assert_array_equal(already.xyz_m, path.xyz_m)
    with pytest.raises(ConfigError, match="shape"):
        ReferencePath.from_polyline(np.zeros((1, 2)))
    with pytest.raises(ConfigError, match="positive length"):
        ReferencePath.from_polyline(np.zeros((3, 2)))


def test_projection_matches_brute_force_search():
    rng = np.random.default_rng(7)
    paths = [ReferencePath.from_polyline(np.stack([np.linspace(0, 80, 50),
                                                   5 * np.sin(np.linspace(0, 80, 50) / 9)], 1)),
             ReferencePath.from_polyline(np.array([[0.0, 0.0], [0.0, 60.0], [-40.0, 60.0]]))]
    tracker = ProgressTracker([paths[0], paths[1], paths[0]], window_m=200.0)
    xy = np.stack([rng.uniform(5, 75, 3), rng.uniform(-3, 3, 3)], 1)
    xy[1] = (1.2, 30.0)
    proj = tracker.project(xy, np.array([40.0, 30.0, 40.0]))
    for i, p in enumerate([paths[0], paths[1], paths[0]]):
        d, s, off = project_to_polyline(xy[i:i + 1], p.xyz_m[:, :2], p.s_m)
        assert proj.deviation_m[i] == pytest.approx(d[0], abs=1e-9)
        assert proj.s_m[i] == pytest.approx(s[0], abs=1e-9)
        assert proj.offset_m[i] == pytest.approx(off[0], abs=1e-9)
    assert proj.offset_m[1] < 0  # x = 1.2 is right of a path heading north


def test_window_keeps_the_right_pass_at_a_crossing():
    path = ReferencePath.from_polyline(_figure_eight())
    tracker = ProgressTracker([path, path], window_m=10.0)
    # both passes go through the origin; near it, progress must continue from its own hint
    first, second = 0.0, 0.5 * path.length_m
    near = np.array([[0.3, 0.2], [0.3, 0.2]])
    proj = tracker.project(near, np.array([first, second]))
    assert abs(proj.s_m[0] - first) < 2.0
    assert abs(proj.s_m[1] - second) < 2.0
    assert (proj.deviation_m < 0.5).all()
    # an unwindowed search would take one of the passes for both
    full = ProgressTracker([path, path], window_m=10 * path.length_m).project(
        near, np.array([first, second]))
    assert full.s_m[0] == pytest.approx(full.s_m[1])


def test_rows_subset_and_point_at():
    a = ReferencePath.from_polyline(np.array([[0.0, 0.0], [100.0, 0.0]]))
    b = ReferencePath.from_polyline(np.array([[0.0, 0.0], [0.0, 50.0]]))
    tracker = ProgressTracker([a, b])
    proj = tracker.project(np.array([[3.0, 20.0]]), np.array([20.0]), rows=np.array([1]))
    assert proj.s_m[0] == pytest.approx(20.0) and proj.deviation_m[0] == pytest.approx(3.0)
    pts = tracker.point_at(np.array([12.25, 70.0]))
    np.testing.assert_allclose(pts, [[12.25, 0.0], [0.0, 50.0]])  # clamped at b's end
    np.testing.assert_allclose(tracker.lengths_m, [100.0, 50.0])
    with pytest.raises(ConfigError, match="window_m"):
        ProgressTracker([a], window_m=0.0)
    with pytest.raises(ConfigError, match="xy_m"):
        tracker.project(np.zeros((3, 2)), np.zeros(3))


def test_kernel_projection_equals_numpy_projection():
    """The numba kernel and the numpy formulation agree exactly, ties and clamped ends included."""
    rng = np.random.default_rng(3)
    paths = [ReferencePath.from_polyline(_figure_eight(20.0 + 5 * k)) for k in range(3)]
    tracker = ProgressTracker([paths[i % 3] for i in range(40)])
    s = rng.uniform(-5.0, paths[2].length_m + 5.0, 40)  # some hints beyond the ends
    xy = tracker.point_at(s) + rng.normal(0.0, 1.0, (40, 2))
    hint = s + rng.normal(0.0, 2.0, 40)
    a, b = tracker.project(xy, hint), tracker.project_numpy(xy, hint)
    np.testing.assert_array_equal(a.deviation_m, b.deviation_m)
    np.testing.assert_array_equal(a.s_m, b.s_m)
    np.testing.assert_array_equal(a.offset_m, b.offset_m)
    rows = np.array([5, 2, 2, 39])
    np.testing.assert_array_equal(tracker.project(xy[rows], hint[rows], rows=rows).s_m,
                                  tracker.project_numpy(xy[rows], hint[rows], rows=rows).s_m)


def test_spikes_where_lane_shapes_overlap_are_removed():
    """A lane that starts behind the previous lane's end would make the centreline step back."""
    from pml_sumo.utils.geometry import remove_spikes, spike_free_indices

    pts = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 0.0], [12.0, -0.1], [10.2, 0.5], [30.0, 0.0]])
    idx = spike_free_indices(pts)
    assert list(idx) == [0, 1, 4, 5]                  # the duplicate and the point past the turn-back go
    clean = remove_spikes(pts)
    d = np.diff(clean[:, :2], axis=0)
    assert np.all(d[:, 0] > 0)                        # never steps backwards
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    assert np.array_equal(remove_spikes(square), square)  # right angles stay


def test_track_centrelines_never_turn_back():
    from pml_sumo.towns.town import load_town

    town = load_town("highway")
    for v in town.track("J").variants:       # the off-ramp starts inside the junction behind its end
        turn = np.abs(np.diff(np.unwrap(v.heading_rad)))
        assert turn.max() < 0.5, (v.name, turn.max())


def _assert_projects_as_a_fresh_tracker(tracker, rows, rng, part: int) -> ProgressTracker:
    """`tracker` projects points near `1/part` along each row's path (and reads points back) exactly
    as a tracker built afresh for `rows`; returns that fresh tracker."""
    fresh = ProgressTracker(rows)
    xy = np.stack([p.xyz_m[len(p.s_m) // part, :2] for p in rows]) + rng.normal(0, 0.7, (len(rows), 2))
    hint = np.array([p.s_m[len(p.s_m) // part] for p in rows])
    got, want = tracker.project(xy, hint), fresh.project(xy, hint)
    np.testing.assert_array_equal(got.s_m, want.s_m)
    np.testing.assert_array_equal(got.offset_m, want.offset_m)
    np.testing.assert_array_equal(got.deviation_m, want.deviation_m)
    np.testing.assert_array_equal(tracker.point_at(hint), fresh.point_at(hint))
    return fresh


def test_reassigned_tracker_projects_as_a_fresh_one():
    rng = np.random.default_rng(4)
    pool = [ReferencePath.from_polyline(_figure_eight(15.0 + 4 * k)) for k in range(4)]
    pool.append(ReferencePath.from_polyline(np.array([[0.0, 0.0], [90.0, 0.0]]), max_spacing_m=0.3))
    rows = [pool[0], pool[1], pool[0]]
    tracker = ProgressTracker(rows)
    for _ in range(8):
        row = int(rng.integers(len(rows)))
        rows[row] = pool[int(rng.integers(len(pool)))]
        tracker = tracker.reassigned([row], [rows[row]])
        fresh = _assert_projects_as_a_fresh_tracker(tracker, rows, rng, 3)
        np.testing.assert_array_equal(tracker.lengths_m, fresh.lengths_m)
    # a tracker that has seen every pool path re-points rows in place
    seen = ProgressTracker(rows, pool=pool)
    assert seen.reassigned([0], [pool[3]]) is seen


def test_tracker_keeps_packed_paths_and_starts_again_past_its_budget(monkeypatch):
    from pml_sumo.driving import reference

    rng = np.random.default_rng(5)
    pool = [ReferencePath.from_polyline(_figure_eight(12.0 + 2 * k), max_spacing_m=0.4 + 0.05 * (k % 3))
            for k in range(30)]
    rows = [pool[0], pool[1]]
    tracker = ProgressTracker(rows)
    monkeypatch.setattr(reference, "POOL_MAX_VERTICES", 8 * max(len(p.s_m) for p in pool))
    restarts = 0
    for _ in range(60):
        row = int(rng.integers(len(rows)))
        rows[row] = pool[int(rng.integers(len(pool)))]
        before = tracker._n_vertices
        assert tracker.reassigned([row], [rows[row]]) is tracker
        restarts += tracker._n_vertices < before
        assert tracker._n_vertices <= max(reference.POOL_MAX_VERTICES, 4 * sum(len(p.s_m) for p in rows)) + \
            max(len(p.s_m) for p in pool)
        fresh = _assert_projects_as_a_fresh_tracker(tracker, rows, rng, 2)
        np.testing.assert_array_equal(tracker._offsets, fresh._offsets)   # the same search window
    assert restarts > 0   # the packing started again at least once


def test_window_follows_the_median_vertex_gap_of_the_rows_paths():
    rng = np.random.default_rng(9)
    pool = [ReferencePath.from_polyline(_figure_eight(10.0 + k), max_spacing_m=s)
            for k, s in enumerate((0.5, 0.499, 0.45, 0.3, 0.5, 0.61, 0.2, 0.5))]
    for _ in range(60):
        rows = [pool[int(i)] for i in rng.integers(len(pool), size=int(rng.integers(1, 6)))]
        window = float(rng.choice([6.0, 3.0, 1.4]))
        tracker = ProgressTracker(rows, window_m=window)
        distinct = {id(p): p for p in rows}.values()
        median = float(np.median(np.concatenate([np.diff(p.s_m) for p in distinct])))
        half = int(np.ceil(window / max(median, 1e-3)))
        np.testing.assert_array_equal(tracker._offsets, np.arange(-half, half + 1))
