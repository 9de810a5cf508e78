"""Only drivable tracks: kinks and turns tighter than the bicycle can follow are rejected by the
finder and warned about when a hand-written tracks file holds them."""
from __future__ import annotations

import warnings

import numpy as np
import pytest

from pml_sumo.towns.build import run_netconvert
from pml_sumo.towns.track_finder import FinderConfig, find_tracks, read_net, tracks_yaml
from pml_sumo.towns.tracks import DrivableLimits, UndrivableTrackWarning, drivability_problems, load_tracks


def _arc(radius_m: float, turn_deg: float = 90.0, lead_m: float = 60.0) -> np.ndarray:
    a = np.radians(np.linspace(0.0, turn_deg, 200))
    arc = np.column_stack([lead_m + radius_m * np.sin(a), radius_m * (1 - np.cos(a))])
    end = arc[-1] + lead_m * np.array([np.cos(a[-1]), np.sin(a[-1])])
    return np.vstack([[0.0, 0.0], arc, end])


def test_limits_reject_kinks_and_tight_turns_and_keep_wide_ones():
    lim = DrivableLimits()
    assert lim.curvature_max_1_m <= np.tan(np.radians(35.0)) / 2.8           # never beyond the bicycle
    assert drivability_problems(_arc(30.0), lim) == []
    (tight,) = drivability_problems(_arc(3.5), lim)
    assert tight.startswith("curvature") and "(radius 3." in tight
    kink = np.array([[0.0, 0.0], [60.0, 0.0], [60.0, 60.0]])                  # a 90 deg corner
    assert drivability_problems(kink, lim)[0].startswith("heading jump of 90 deg")
    # the lateral acceleration bound: a 6 m radius is fine slowly, not at 60 km/h
    assert drivability_problems(_arc(6.0), DrivableLimits(speed_kmh=20.0)) == []
    assert drivability_problems(_arc(6.0), DrivableLimits(speed_kmh=60.0))


def _corner_net(tmp_path, name: str, shape: str) -> object:
    """One two-way road with a corner: edge `e` from (0, 0) to (150, 150) along `shape`."""
    (tmp_path / f"{name}.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="150" y="150"/></nodes>')
    (tmp_path / f"{name}.edg.xml").write_text(
        f'<edges><edge id="e" from="a" to="b" numLanes="1" shape="{shape}"/>'
        f'<edge id="-e" from="b" to="a" numLanes="1" shape="{" ".join(reversed(shape.split()))}"/></edges>')
    net = tmp_path / f"{name}.net.xml"
    run_netconvert(["--node-files", str(tmp_path / f"{name}.nod.xml"),
                    "--edge-files", str(tmp_path / f"{name}.edg.xml")], net)
    return read_net(net)


def test_finder_rejects_a_kinked_corner_and_says_why(tmp_path):
    net = _corner_net(tmp_path, "kink", "0,0 150,0 150,150")                   # a sharp 90 deg corner
    search = find_tracks(net, FinderConfig(max_start_lanes=10))
    assert "B" not in search.tracks
    assert search.rejected["B"].get("heading jump (kink)", 0) >= 1
    text = tracks_yaml(search, "kink")
    assert "# B: 0 of 4 variants; candidates rejected:" in text and "heading jump" in text


def test_finder_keeps_a_rounded_corner(tmp_path):
    pts = np.vstack([[0.0, 0.0], _arc(40.0, lead_m=100.0)[1:-1], [150.0, 150.0]])
    shape = " ".join(f"{x:.2f},{y:.2f}" for x, y in pts)
    net = _corner_net(tmp_path, "round", shape)
    search = find_tracks(net, FinderConfig(max_start_lanes=10))
    assert "B" in search.tracks and len(search.tracks["B"].variants) == 2     # both directions


def test_hand_written_undrivable_track_loads_with_a_warning(tmp_path):
    net = _corner_net(tmp_path, "kink2", "0,0 150,0 150,150")
    path = tmp_path / "kink2.tracks.yaml"
    path.write_text("tracks:\n  B:\n    kind: one_turn\n    variants:\n"
                    "      - {edges: [e], start: [20, -1.6], end: [151.6, 130]}\n")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        tracks = load_tracks(net, path)
    assert "B" in tracks
    assert any(issubclass(w.category, UndrivableTrackWarning) and "heading jump" in str(w.message) for w in caught)
    with pytest.warns(UndrivableTrackWarning):
        load_tracks(net, path, DrivableLimits())
