"""OSM import and the track finder: a hand-made test town imports, yields A/B/C and junction
tracks that `mp` drives; bad inputs raise OsmImportError and leave nothing behind."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from support.paths import FIXTURES

from pml_sumo.cli import main
from pml_sumo.errors import OsmImportError, PmlSumoError
from pml_sumo.towns import osm_import
from pml_sumo.towns.osm_import import example_osm_path, import_osm
from pml_sumo.towns.town import builtin_networks_dir, known_towns, load_town, user_towns_dir
from pml_sumo.towns.track_finder import FinderConfig, find_tracks, read_net, turn_runs
from pml_sumo.towns.tracks import TURN_MIN_DEG, load_tracks, measure_turns_deg

OSM = FIXTURES / "small_town.osm"


@pytest.fixture(scope="module")
def towns_dir(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("towns")


@pytest.fixture(autouse=True)
def _towns_env(towns_dir, monkeypatch):
    monkeypatch.setenv("PML_SUMO_TOWNS", str(towns_dir))


@pytest.fixture(scope="module")
def imported(towns_dir):
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("PML_SUMO_TOWNS", str(towns_dir))
        return import_osm(OSM, "lindenau")


def _leftovers(folder: Path, name: str) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name == name or p.name.startswith(f".{name}."))


def test_import_stores_a_town_that_load_town_finds(imported, towns_dir):
    assert user_towns_dir() == towns_dir
    town = load_town("lindenau")
    assert town.net_path == towns_dir / "lindenau" / "lindenau.net.xml"
    assert town.tracks_path.is_file() and "lindenau" in known_towns()
    names = {e.getName() for e in town.net.getEdges(withInternal=False)}
    # footway dropped (not for cars), the disconnected streets dropped (largest component only)
    assert {"Lindenauer Straße", "Am Lindenbogen", "Mühlgasse", "Kirchweg"} == names
    assert all(lane.allows("passenger") for e in town.net.getEdges() for lane in e.getLanes())
    # Mühlgasse is one-way: one edge; the four-lane main road has two lanes each way
    assert len([e for e in town.net.getEdges() if e.getName() == "Mühlgasse"]) == 1
    assert {e.getLaneNumber() for e in town.net.getEdges() if e.getName() == "Lindenauer Straße"} == {2}
    s = imported.summary
    assert s.n_lanes == 27 and s.n_junctions == 5
    assert 1.9 < s.road_km < 2.4 and s.lane_km > 2 * s.road_km  # main road has four lanes
    assert imported.contents.n_car_ways == 6 and imported.contents.highway_counts["footway"] == 1


def test_tracks_of_every_kind_with_distinct_lane_variants(imported):
    town = load_town("lindenau")
    tracks = town.tracks  # loading validates them
    assert {tid: t.kind for tid, t in tracks.items()} == {
        "A": "straight", "B": "one_turn", "C": "two_turns", "JB": "junction", "JC": "junction"}
    for tid, n_turns in (("A", 0), ("B", 1), ("C", 2), ("JB", 1), ("JC", 2)):
        variants = tracks[tid].variants
        assert 2 <= len(variants) <= 4
        assert len({v.lane_ids for v in variants}) == len(variants)
        for v in variants:
            big = [t for t in measure_turns_deg(v.centreline_xyz)[0] if abs(t) >= TURN_MIN_DEG]
            assert len(big) == n_turns, (v.name, big)
            # road-made turns need no route command; junction turns do
            assert (v.route_command is None) == (tid in ("A", "B", "C")), v.name
    assert all(v.length_m >= 150.0 for v in tracks["A"].variants)
    assert len(tracks["A"].variants) == 4 and len(tracks["B"].variants) == 4
    # the one-way loop is used, and only in its own direction (no edge runs against it)
    assert any("102" in v.edges for t in tracks.values() for v in t.variants)
    assert not town.net.hasEdge("-102")
    assert set(imported.town.tracks) == set(tracks)


def test_mp_drives_every_kind_of_track(imported):
    from pml_sumo.agents.base import make_agent
    from pml_sumo.driving.episode import run_episodes

    town = load_town("lindenau")
    variants = [town.variant(tid, 0) for tid in ("A", "B", "C", "JB")]
    run = run_episodes(town, variants, make_agent("mp"), record=False)
    for v, res in zip(variants, run.results):
        assert res.success, (v.name, res.outcome, res.reason)
        assert res.mean_deviation_m < 0.2 and res.progress_m > v.length_m - 7.0


def test_lefthand_import(towns_dir):
    result = import_osm(OSM, "lindenau_lh", lefthand=True)
    text = result.town.net_path.read_text()
    assert 'lefthand="true"' in text[:3000]
    assert {"A", "B", "C"} <= set(result.town.tracks)


def test_cli_import_prints_summary_and_refuses_a_taken_name(imported, capsys):
    assert main(["import-osm", str(OSM), "--name", "cli_town", "--max-variants", "2"]) == 0
    out = capsys.readouterr().out
    assert "km of road" in out and "27 lanes" in out and "5 junctions" in out and "C (two_turns)" in out
    assert max(len(t.variants) for t in load_town("cli_town").tracks.values()) == 2
    assert main(["import-osm", str(OSM), "--name", "cli_town"]) == 2
    assert "already exists" in capsys.readouterr().err


def test_force_replaces_and_a_failed_replacement_keeps_the_old_town(towns_dir, monkeypatch):
    import_osm(OSM, "replace_me")
    with pytest.raises(OsmImportError, match="already exists"):
        import_osm(OSM, "replace_me")
    first = (towns_dir / "replace_me" / "replace_me.tracks.yaml").read_text()

    def broken(*args, **kwargs):
        raise RuntimeError("finder crashed")

    monkeypatch.setattr(osm_import, "find_tracks", broken)
    with pytest.raises(RuntimeError, match="finder crashed"):
        import_osm(OSM, "replace_me", force=True)
    assert _leftovers(towns_dir, "replace_me") == ["replace_me"]
    assert (towns_dir / "replace_me" / "replace_me.tracks.yaml").read_text() == first
    monkeypatch.undo()
    monkeypatch.setenv("PML_SUMO_TOWNS", str(towns_dir))
    import_osm(OSM, "replace_me", force=True, finder_config=FinderConfig(max_variants=1))
    assert all(len(t.variants) == 1 for t in load_town("replace_me").tracks.values())
    assert _leftovers(towns_dir, "replace_me") == ["replace_me"]


def _write(path: Path, text: str | bytes) -> Path:
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    return path


FOOTWAY_ONLY = """<?xml version="1.0"?>
<osm version="0.6">
  <node id="1" lat="51.34" lon="12.33"/><node id="2" lat="51.341" lon="12.331"/>
  <way id="9"><nd ref="1"/><nd ref="2"/><tag k="highway" v="footway"/></way>
</osm>
"""
BAD_INPUTS = {
    "plain_text": ("this is not xml at all\n", r"not well-formed XML.*line 1"),
    "html": ("<html><body>Not found</body></html>", r"not OSM XML: its root element is <html>"),
    "sumo_net": ('<?xml version="1.0"?><net version="1.20"></net>', r"<net>.*find-tracks"),
    "truncated": (OSM.read_text()[: len(OSM.read_text()) // 2], r"not well-formed XML.*truncated"),
    "empty": ("", r"is empty"),
    "no_roads": (FOOTWAY_ONLY, r"no road cars may use.*footway: 1"),
    "nodes_only": ('<osm version="0.6"><node id="1" lat="51.0" lon="12.0"/></osm>',
                   r"no road cars may use: 1 nodes, 0 ways"),
    "dangling_nodes": ('<osm version="0.6"><way id="1"><nd ref="5"/><nd ref="6"/>'
                       '<tag k="highway" v="residential"/></way></osm>', r"netconvert could not build"),
}


@pytest.mark.parametrize("case", sorted(BAD_INPUTS))
def test_bad_osm_input_raises_and_leaves_nothing(case, tmp_path, towns_dir):
    text, message = BAD_INPUTS[case]
    path = _write(tmp_path / f"{case}.osm", text)
    with pytest.raises(OsmImportError, match=message) as err:
        import_osm(path, f"bad_{case}")
    assert isinstance(err.value, PmlSumoError) and (str(path) in str(err.value) or case == "dangling_nodes")
    assert _leftovers(towns_dir, f"bad_{case}") == []


def test_missing_file_and_bad_names(tmp_path, towns_dir):
    with pytest.raises(OsmImportError, match="does not exist"):
        import_osm(tmp_path / "nope.osm", "nope")
    for bad in ("../escape", "", "with space", "village"):
        with pytest.raises(OsmImportError, match="not valid|built-in"):
            import_osm(OSM, bad)
    assert not (towns_dir.parent / "escape").exists()


def test_gzipped_osm_is_accepted_by_the_check(tmp_path):
    import gzip

    path = _write(tmp_path / "town.osm.gz", gzip.compress(OSM.read_bytes()))
    contents = osm_import.check_osm_file(path)
    assert contents.n_car_ways == 6 and contents.n_nodes == 56


def test_find_tracks_command_on_a_builtin_net(tmp_path, capsys):
    net_path = builtin_networks_dir() / "village" / "village.net.xml"
    out = tmp_path / "village.tracks.yaml"
    assert main(["find-tracks", str(net_path), "-o", str(out)]) == 0
    tracks = load_tracks(read_net(net_path), out)
    assert {"A", "B", "C"} <= set(tracks) and tracks["C"].kind == "two_turns"
    assert main(["find-tracks", str(net_path), "-o", str(out)]) == 2  # exists, no --force
    capsys.readouterr()
    assert main(["find-tracks", str(net_path), "--max-variants", "1"]) == 0
    printed = capsys.readouterr()
    assert printed.out.startswith("# Tracks of village.net.xml") and "A (straight): 1 variants" in printed.err


def test_find_tracks_on_a_net_without_roads_reports_why(tmp_path):
    net = read_net(builtin_networks_dir() / "village" / "village.net.xml")
    search = find_tracks(net, FinderConfig(vclass="rail"))
    assert not search.tracks and "rail" in search.missing["A"]


def test_turn_runs_agree_with_measure_turns_deg():
    # straight 100 m, left quarter circle r=30, straight 80 m, right half circle r=40, straight 50 m
    a = np.linspace(-np.pi / 2, 0, 40)
    b = np.linspace(np.pi, 0, 60)
    pts = np.vstack([np.c_[np.linspace(-100, 0, 50), np.full(50, -30.0)],
                     np.c_[30 * np.cos(a), 30 + 30 * np.sin(a)] + [0, -30],
                     np.c_[np.full(40, 30.0), np.linspace(0, 80, 40)],
                     np.c_[70 + 40 * np.cos(b), 80 + 40 * np.sin(b)],
                     np.c_[np.full(25, 110.0), np.linspace(80, 30, 25)]])
    runs = turn_runs(pts)
    angles, _ = measure_turns_deg(pts)
    assert [round(r.angle_deg, 6) for r in runs] == [round(t, 6) for t in angles]
    big = [r for r in runs if abs(r.angle_deg) >= 60]
    assert [round(r.angle_deg / 10) * 10 for r in big] == [90, -180]
    # the bends span 100..147 m and 227..353 m of arc length (smoothing widens them by ~4 m)
    for run, (s0, s1) in zip(big, ((100.0, 147.1), (227.1, 352.8))):
        assert abs(run.s_start_m - s0) < 6.0 and abs(run.s_end_m - s1) < 6.0, run


def test_example_town_ships_with_the_package():
    path = example_osm_path()
    assert path.is_file() and path.stat().st_size < 200_000
    contents = osm_import.check_osm_file(path)
    assert contents.n_car_ways >= 15 and "roundabout" in path.read_text()
