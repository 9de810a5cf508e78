"""Towns: rebuilds match the committed nets, tracks validate, geometric promises hold."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pml_sumo.errors import NetworkBuildError, TrackFileError, UnknownTownError
from pml_sumo.towns.build import build_from_sources
from pml_sumo.towns.town import BUILTIN_TOWNS, builtin_networks_dir, known_towns, load_town
from pml_sumo.towns.tracks import load_tracks, measure_turns_deg, split_chain
from pml_sumo.utils.geometry import cumulative_length_m

TOWNS = list(BUILTIN_TOWNS)


@pytest.fixture(scope="module")
def towns():
    return {name: load_town(name) for name in TOWNS}


def _lanes(net):
    return {lane.getID(): np.asarray(lane.getShape3D()) for e in net.getEdges(withInternal=True)
            for lane in e.getLanes()}


@pytest.mark.parametrize("name", TOWNS)
def test_rebuild_matches_committed_network(name, towns, tmp_path):
    import sumolib

    built = build_from_sources(builtin_networks_dir() / name, name, tmp_path)
    fresh = _lanes(sumolib.net.readNet(str(built), withInternal=True))
    committed = _lanes(towns[name].net)
    assert set(fresh) == set(committed)
    for lane_id, shape in committed.items():
        assert fresh[lane_id].shape == shape.shape, lane_id
        assert np.abs(fresh[lane_id] - shape).max() < 0.01, lane_id


def test_known_towns_and_unknown_town_error():
    assert set(TOWNS) <= set(known_towns())
    with pytest.raises(UnknownTownError) as err:
        load_town("atlantis")
    assert "atlantis" in str(err.value) and "bridges" in str(err.value)


def test_load_town_from_net_path(towns):
    town = load_town(str(towns["village"].net_path))
    assert town.name == "village" and set(town.tracks) == set(towns["village"].tracks)


@pytest.mark.parametrize("name", TOWNS)
def test_every_town_has_abc_tracks_with_four_variants_and_a_junction_track(name, towns):
    tracks = towns[name].tracks
    for tid, kind in (("A", "straight"), ("B", "one_turn"), ("C", "two_turns")):
        assert tracks[tid].kind == kind
        assert len(tracks[tid].variants) == 4
        assert len({v.lane_ids for v in tracks[tid].variants}) == 4, "variants must use distinct lanes"
    junction = [t for t in tracks.values() if t.kind == "junction"]
    assert junction and all(v.route_command in ("left", "right") for t in junction for v in t.variants)


@pytest.mark.parametrize("name", TOWNS)
def test_track_geometry_matches_kind(name, towns):
    for track in towns[name].tracks.values():
        for v in track.variants:
            assert np.all(np.diff(v.s_m) > 0)
            step = np.diff(v.s_m)
            assert step.max() <= 0.51
            big = [t for t in v.turns_deg if abs(t) >= 60]
            if track.kind == "straight":
                assert not big and v.length_m >= 150
            elif track.kind == "one_turn":
                assert len(big) == 1
            elif track.kind == "two_turns":
                assert len(big) == 2
            # the centreline follows its lanes: every point lies on some lane of the sequence
            net = towns[name].net
            from pml_sumo.utils.geometry import project_to_polyline
            pts = np.vstack([np.asarray(net.getLane(l).getShape()) for l in v.lane_ids])
            d, _, _ = project_to_polyline(v.centreline_xyz[::20, :2], pts)
            assert d.max() < 0.6


def test_highway_promises(towns):
    net = towns["highway"].net
    chains = {m: split_chain(net, m) for m in ("eb_a", "eb_b", "eb_c", "wb_a", "wb_b", "wb_c")}
    main = [e for m in ("eb_a", "eb_b", "eb_c") for e in chains[m]]
    assert all(e.getLaneNumber() == 4 and all(abs(l.getWidth() - 3.5) < 1e-6 for l in e.getLanes()) for e in main)
    assert sum(e.getLength() for e in main) >= 3000
    # long edges come as pieces of at most 50 m (cheap moveToXY mapping; netconvert stretches a
    # piece into a diverging junction), joined end to end
    assert np.median([e.getLength() for e in main]) <= 50.5 and max(e.getLength() for e in main) < 80
    assert len(chains["eb_c"]) >= 2900 / 50
    main_ids = {e.getID() for c in chains.values() for e in c}
    off = [e for e in net.getEdges() if e.getFromNode().getID() in {c[-1].getToNode().getID()
           for c in chains.values()} and e.getID() not in main_ids]
    on = [e for e in net.getEdges() if e.getToNode().getID() in {c[0].getFromNode().getID()
          for c in chains.values()} and e.getID() not in main_ids]
    assert len(off) >= 2 and len(on) >= 2
    for ramp in off:  # off-ramps lead to local roads where one can turn
        assert len(ramp.getToNode().getOutgoing()) >= 2


def test_mountain_promises(towns):
    town = towns["mountain"]
    net = town.net
    east, west = split_chain(net, "loop_e"), split_chain(net, "loop_w")
    assert east[-1].getToNode() == west[0].getFromNode() and west[-1].getToNode() == east[0].getFromNode()
    loop = east + west
    length = sum(e.getLength() for e in loop)
    assert 2000 <= length <= 4000
    assert all(e.getLaneNumber() == 2 for e in loop)
    assert all(e.getLaneNumber() == 2 for c in ("-loop_e", "-loop_w") for e in split_chain(net, c))
    shape = np.vstack([np.asarray(e.getShape3D()) for e in loop])
    assert shape[:, 2].max() - shape[:, 2].min() >= 30
    s = cumulative_length_m(shape)
    grade = np.abs(np.diff(shape[:, 2])) / np.maximum(np.diff(s), 1e-6)
    assert grade.max() <= 0.085
    # curves: radius from three points every ~10 m, where the loop bends
    pts = shape[::5, :2]
    a, b, c = pts[:-2], pts[1:-1], pts[2:]
    area2 = np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
    r = (np.linalg.norm(b - a, axis=1) * np.linalg.norm(c - b, axis=1) * np.linalg.norm(c - a, axis=1)
         / np.maximum(2 * area2, 1e-9))
    bends = r[r < 1000]  # samples straddling an arc's end read a little above its radius
    assert len(bends) > 0 and bends.min() >= 80 and 80 <= np.median(bends) <= 300
    assert np.mean(bends <= 300) > 0.9
    inner = [e for e in net.getEdges() if e.getID().startswith(("town", "ramp", "-town", "-ramp"))]
    assert inner and all(e.getLaneNumber() == 1 for e in inner)


def _bridge_count(town) -> int:
    from shapely.geometry import LineString, Polygon

    river = [Polygon(p) for _i, t, p in town.polygons if t == "water"]
    decks = 0
    for edge in town.net.getEdges(withInternal=False):
        if edge.getID().startswith("-"):
            continue
        shape = np.asarray(edge.getLanes()[0].getShape3D())
        over = [w for w in river if w.intersects(LineString(shape[:, :2]))]
        if over:
            inside = np.array([over[0].contains(LineString(shape[i:i + 2, :2]).centroid)
                               for i in range(len(shape) - 1)])
            assert shape[:-1][inside, 2].min() >= 2.5, f"{edge.getID()} is not raised over the river"
            decks += 1
    return decks


@pytest.mark.parametrize("name,width,max_extent", [("bridges", 4.0, (450, 350)), ("village", 3.5, (300, 220))])
def test_two_lane_towns(name, width, max_extent, towns):
    town = towns[name]
    for e in town.net.getEdges(withInternal=False):
        assert e.getLaneNumber() == 1 and abs(e.getLanes()[0].getWidth() - width) < 1e-6
        assert town.net.hasEdge(e.getID()[1:] if e.getID().startswith("-") else "-" + e.getID())
    xmin, ymin, xmax, ymax = town.bounds_xy()
    assert xmax - xmin <= max_extent[0] and ymax - ymin <= max_extent[1]
    t_junctions = [n for n in town.net.getNodes()
                   if len([e for e in n.getIncoming() if e.getFunction() != "internal"]) == 3]
    assert len(t_junctions) >= 2


def test_bridges_cross_the_river(towns):
    assert _bridge_count(towns["bridges"]) >= 2
    assert _bridge_count(towns["village"]) == 0


def test_turn_measurement_on_synthetic_arcs():
    t = np.radians(np.linspace(0, 90, 200))
    arc = np.stack([50 * np.sin(t), 50 - 50 * np.cos(t)], axis=1)  # left quarter circle, R 50 m
    straight = np.stack([np.linspace(-100, 0, 100), np.zeros(100)], axis=1)
    turns, total = measure_turns_deg(np.vstack([straight, arc[1:]]))
    assert len(turns) == 1 and abs(turns[0] - 90) < 3 and abs(total - 90) < 1
    turns, total = measure_turns_deg(straight)
    assert turns == [] and total < 1e-6


def _write_tracks(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "bad.tracks.yaml"
    p.write_text(text)
    return p


def test_tracks_file_errors_name_file_track_variant_and_edge(towns, tmp_path):
    net = towns["bridges"].net
    p = _write_tracks(tmp_path, "tracks:\n  A:\n    kind: straight\n    variants:\n"
                                "      - {edges: [mid], start: [200, 15], end: [200, 285]}\n"
                                "      - {edges: [nowhere], start: [200, 15], end: [200, 285]}\n")
    with pytest.raises(TrackFileError) as err:
        load_tracks(net, p)
    msg = str(err.value)
    assert "bad.tracks.yaml" in msg and "track A" in msg and "variant 1" in msg and "nowhere" in msg
    p = _write_tracks(tmp_path, "tracks:\n  B:\n    kind: one_turn\n    variants:\n"
                                "      - {edges: [mid, west], start: [200, 15], end: [0, 100]}\n")
    with pytest.raises(TrackFileError, match="disconnected.*west"):
        load_tracks(net, p)
    p = _write_tracks(tmp_path, "tracks:\n  A:\n    kind: one_turn\n    variants:\n"
                                "      - {edges: [mid], start: [200, 15], end: [200, 285]}\n")
    with pytest.raises(TrackFileError, match="needs 1 turns"):
        load_tracks(net, p)
    p = _write_tracks(tmp_path, "tracks:\n  A:\n    kind: straight\n    colour: red\n    variants: []\n")
    with pytest.raises(TrackFileError, match="unknown keys"):
        load_tracks(net, p)
    p = _write_tracks(tmp_path, "tracks: [1, 2\n")
    with pytest.raises(TrackFileError, match="not valid YAML"):
        load_tracks(net, p)


def test_netconvert_failure_carries_its_message_and_leaves_nothing(tmp_path):
    (tmp_path / "bad.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/></nodes>')
    (tmp_path / "bad.edg.xml").write_text('<edges><edge id="e" from="a" to="missing"/></edges>')
    with pytest.raises(NetworkBuildError) as err:
        build_from_sources(tmp_path, "bad")
    assert "missing" in str(err.value)
    assert not (tmp_path / "bad.net.xml").exists()
    assert not list(tmp_path.glob("*.tmp"))


def test_tracks_name_split_edges_by_their_base_id(towns):
    """`eb_c` in a tracks file means the chain of 50 m pieces; a variant keeps the pieces it uses."""
    net = towns["highway"].net
    chain = [e.getID() for e in split_chain(net, "eb_c")]
    assert chain[0] == "eb_c" and all(e.startswith("eb_c.") for e in chain[1:])
    a0 = towns["highway"].track("A").variants[0]
    assert set(a0.edges) <= set(chain) and 0 < len(a0.edges) < len(chain)
    assert a0.edges == tuple(sorted(a0.edges, key=chain.index))  # in driving order
    first = net.getLane(a0.lane_ids[0])
    start = a0.centreline_xyz[0, :2]
    from pml_sumo.utils.geometry import project_to_polyline
    assert project_to_polyline(start[None], np.asarray(first.getShape()))[0][0] < 0.5  # starts on it
    assert a0.length_m == pytest.approx(360.0, abs=1.0)


def test_trim_start_moves_lanes_edges_and_commands_with_the_start(towns):
    from pml_sumo.towns.tracks import trim_start

    town = towns["highway"]
    net = town.net
    j0 = town.track("J").variants[0]
    late = trim_start(net, j0, 120.0)
    assert late.length_m == pytest.approx(j0.length_m - 120.0, abs=0.6)
    first = np.asarray(net.getLane(late.lane_ids[0]).getShape())
    from pml_sumo.utils.geometry import project_to_polyline
    d, s, _ = project_to_polyline(late.centreline_xyz[:1, :2], first)
    assert d[0] < 0.5 and s[0] <= net.getLane(late.lane_ids[0]).getLength() + 0.5  # starts on its first lane
    assert late.edges[0] == net.getLane(late.lane_ids[0]).getEdge().getID() and late.edges[0] != j0.edges[0]
    assert [c.s_m for c in late.junction_commands] == pytest.approx([c.s_m - 120.0 for c in j0.junction_commands],
                                                                      abs=0.6)
    assert trim_start(net, j0, 0.0) is j0
    with pytest.raises(TrackFileError, match="outside track"):
        trim_start(net, j0, j0.length_m)


def test_town_png_leaves_no_figure_open_even_when_drawing_fails(towns, tmp_path):
    """A long script that draws many towns, some of them bad, must not accumulate figures (matplotlib
    keeps every pyplot figure until closed; a failed draw used to skip the close)."""
    import matplotlib.pyplot as plt

    from pml_sumo.errors import PmlSumoError
    from pml_sumo.plots.town_plot import save_town_png

    town = load_town("village")
    before = plt.get_fignums()
    out = save_town_png(town, tmp_path / "village.png", tracks=["A"])
    assert out.stat().st_size > 10_000
    for _ in range(3):
        with pytest.raises(PmlSumoError, match="has no track .nope."):
            save_town_png(town, tmp_path / "bad.png", tracks=["nope"])
    assert plt.get_fignums() == before and not (tmp_path / "bad.png").exists()
