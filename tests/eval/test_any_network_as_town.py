"""Any network as a town: --tracks files anywhere, tracks found on the fly, matrices over towns whose
track sets differ (skipped cells reported, typos fail), drive printing a junction track's route."""
from __future__ import annotations

import os
import shutil
import warnings

import pytest
from pml_sumo.eval.scenario import Matrix, Perturbation

from pml_sumo.cli import main
from pml_sumo.errors import ConfigError, TrackFileError
from pml_sumo.towns.build import run_netconvert
from pml_sumo.towns.town import load_town


@pytest.fixture()
def readonly_net(tmp_path, monkeypatch):
    """A straight two-way road in a read-only folder, its net called osm.net.xml, no tracks file."""
    monkeypatch.setenv("PML_SUMO_CACHE", str(tmp_path / "cache"))
    src = tmp_path / "src"
    src.mkdir()
    (src / "r.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="400" y="0"/></nodes>')
    (src / "r.edg.xml").write_text('<edges><edge id="e" from="a" to="b" numLanes="1"/>'
                                   '<edge id="-e" from="b" to="a" numLanes="1"/></edges>')
    folder = tmp_path / "ro"
    folder.mkdir()
    run_netconvert(["--node-files", str(src / "r.nod.xml"), "--edge-files", str(src / "r.edg.xml")],
                   folder / "osm.net.xml")
    folder.chmod(0o555)
    yield folder / "osm.net.xml"
    folder.chmod(0o755)


def test_tracks_file_from_anywhere_for_a_read_only_folder(readonly_net, tmp_path):
    tracks = tmp_path / "mine.tracks.yaml"
    tracks.write_text("tracks:\n  A:\n    kind: straight\n    variants:\n"
                      "      - {edges: [e], start: [20, -1.6], end: [380, -1.6]}\n")
    before = sorted(os.listdir(readonly_net.parent))
    town = load_town(readonly_net, tracks=tracks)
    assert town.tracks_path == tracks and list(town.tracks) == ["A"]
    with pytest.raises(TrackFileError, match="does not exist"):
        load_town(readonly_net, tracks=tmp_path / "missing.yaml")
    # without a file: found on the fly, said so, kept in the cache, nothing written beside the net
    found = load_town(readonly_net)
    assert "A" in found.tracks and found.tracks_path.is_relative_to(tmp_path / "cache")
    assert sorted(os.listdir(readonly_net.parent)) == before


def test_mixed_track_matrix_skips_and_reports_and_typos_fail(readonly_net, tmp_path):
    net = tmp_path / "plain" / "plain.net.xml"
    net.parent.mkdir()
    shutil.copy(readonly_net, net)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        m = Matrix(towns=("village", str(net)), tracks=("A", "J"), agents=("mp",),
                   perturbations=(Perturbation(), Perturbation(name="wide", lane_width_m=4.0)))
        scen = m.scenarios()
    said = [str(w.message) for w in caught]
    assert any(f"skipping {net} track J" in s for s in said), said
    assert any("skipping plain under perturbation 'wide'" in s for s in said), said
    assert {(s.town, s.track) for s in scen} == {("village", "A"), ("village", "J"), (str(net), "A")}
    assert not any(s.town == str(net) and s.perturbation.name == "wide" for s in scen)
    with pytest.raises(ConfigError, match=r"unknown track id\(s\) \['Q'\]"):
        Matrix(towns=("village",), tracks=("A", "Q"), agents=("mp",)).scenarios()


def test_drive_prints_the_route_of_a_junction_track(capsys):
    assert main(["drive", "--town", "village", "--track", "J", "--lane", "0", "--agent", "mp"]) == 0
    out = capsys.readouterr().out
    assert "route: " in out and ("left at junction" in out or "right at junction" in out), out


def test_evaluate_tracks_option_reaches_get_town(readonly_net, tmp_path):
    """`--tracks` goes into the matrix (`Matrix.tracks_files`, kept in matrix.yaml) and from there into
    every batch; a process that registers the matrix's files loads the town with them."""
    from pml_sumo.eval.api import build_matrix
    from pml_sumo.eval.plan import plan_batches
    from pml_sumo.eval.scenario import matrix_from_dict

    from pml_sumo.commands.evaluate import _tracks_files
    from pml_sumo.scenario import town_cache

    tracks = tmp_path / "t.yaml"
    tracks.write_text("tracks:\n  A:\n    kind: straight\n    variants:\n"
                      "      - {edges: [e], start: [20, -1.6], end: [380, -1.6]}\n")
    files = _tracks_files([str(tracks)], [str(readonly_net)])
    assert files == {str(readonly_net): str(tracks)}
    with pytest.raises(ConfigError, match="name the town"):
        _tracks_files([str(tracks)], ["village", str(readonly_net)])
    matrix = build_matrix(towns=[str(readonly_net)], tracks=["A"], agents=["mp"], tracks_files=files)
    assert matrix.tracks_files == ((str(readonly_net), str(tracks)),)
    assert matrix_from_dict(matrix.to_dict()) == matrix            # as matrix.yaml keeps it
    saved = dict(town_cache._TRACKS_FILES)
    try:
        scenarios = matrix.scenarios()                               # registers the files in this process
        assert town_cache.get_town(str(readonly_net)).tracks_path == tracks.resolve()
        (batch,) = plan_batches([(sc, 1) for sc in scenarios], 16, tracks_files=matrix.tracks_files)
        assert batch.tracks_files == matrix.tracks_files             # what a worker registers
    finally:
        town_cache._TRACKS_FILES.clear()
        town_cache._TRACKS_FILES.update(saved)
        town_cache._TOWNS.clear()
