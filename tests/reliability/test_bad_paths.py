"""Paths of the wrong kind (issue 32): a folder where a file is expected and the reverse, a routes
file or an OpenStreetMap file given as a network, an old SUMO net, names over the OS limit,
environment folders that are files, and results folders holding an entry of the wrong kind. Each is
one line naming the path and what would be valid (exit 2), with nothing written; or it works."""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from support.cli_checks import assert_one_line_error, run_cli, snapshot

from pml_sumo.errors import ConfigError, NetworkFileError

EV = ("--track", "A", "--lane", "0", "--agent", "mp", "--workers", "1", "--no-progress")


@pytest.fixture
def folder_net(tmp_path) -> Path:
    path = tmp_path / "town.net.xml"
    path.mkdir()
    return path


@pytest.mark.parametrize("argv", [
    lambda net, tmp: ("drive", "--town", net, "--track", "A"),
    lambda net, tmp: ("show-town", net, "-o", tmp / "t.png"),
    lambda net, tmp: ("evaluate", "--town", net, "--out", tmp / "ev", *EV),
    lambda net, tmp: ("find-tracks", net, "-o", tmp / "t.tracks.yaml"),
], ids=["drive", "show-town", "evaluate", "find-tracks"])
def test_a_folder_given_as_a_network(argv, folder_net, tmp_path):
    args = argv(folder_net, tmp_path)
    before = snapshot(tmp_path)
    assert_one_line_error(run_cli(*args), args[0], str(folder_net), "is a folder", ".net.xml")
    assert snapshot(tmp_path) == before


def test_load_town_of_a_folder(folder_net):
    from pml_sumo.towns.town import load_town

    with pytest.raises(NetworkFileError, match="is a folder"):
        load_town(folder_net)


NOT_NETS = {   # file name -> (text, needles)
    "trip.rou.xml": ('<routes><vehicle id="a" depart="0"/></routes>', ("<routes>", "not a SUMO network")),
    "old.net.xml": ('<net version="0.12"><location convBoundary="0,0,1,1"/></net>', ("'0.12'", "netconvert")),
    "empty.net.xml": ("", ("cannot read",)),
    "map.osm": ("<osm version='0.6'></osm>", ("OpenStreetMap", "import-osm")),
}


@pytest.mark.parametrize("name", list(NOT_NETS))
def test_a_file_that_is_not_a_network(name, tmp_path):
    from pml_sumo.towns.town import load_town

    text, needles = NOT_NETS[name]
    path = tmp_path / name
    path.write_text(text)
    before = snapshot(tmp_path)
    assert_one_line_error(run_cli("show-town", path, "-o", tmp_path / "t.png"), "show-town", name, *needles)
    with pytest.raises(NetworkFileError) as info:
        load_town(path).net
    assert all(n in str(info.value) for n in needles)
    assert snapshot(tmp_path) == before


def test_a_relative_gzipped_net_is_found(tmp_path, monkeypatch):
    import gzip

    from pml_sumo.towns.town import load_town

    village = load_town("village")
    (tmp_path / "vz.net.xml.gz").write_bytes(gzip.compress(Path(village.net_path).read_bytes()))
    monkeypatch.chdir(tmp_path)
    town = load_town("vz.net.xml.gz", tracks=village.tracks_path)
    assert town.name == "vz" and len(town.net.getEdges()) == len(village.net.getEdges())


def test_names_over_the_os_limit(tmp_path, monkeypatch):
    from pml_sumo.towns.town import load_town

    too_long = tmp_path / ("a" * 300 + ".net.xml")
    assert_one_line_error(run_cli("show-town", too_long, "-o", tmp_path / "t.png"), "show-town", "File name too long")
    # a net whose name fits but whose found-tracks cache file would not: the cache name is shortened
    monkeypatch.setenv("PML_SUMO_CACHE", str(tmp_path / "cache"))
    long_net = tmp_path / ("b" * 240 + ".net.xml")
    shutil.copy(load_town("village").net_path, long_net)
    result = run_cli("show-town", long_net, "-o", tmp_path / "t.png")
    assert result.code == 0, result.stderr
    assert len(list((tmp_path / "cache" / "found_tracks").glob("b*.tracks.yaml"))) == 1


@pytest.mark.parametrize("var", ["PML_SUMO_TOWNS", "PML_SUMO_CACHE"])
def test_environment_folder_that_is_a_file(var, tmp_path, monkeypatch):
    from pml_sumo.towns.town import load_town

    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    monkeypatch.setenv(var, str(a_file))
    net = tmp_path / "v.net.xml"          # no tracks file beside it: tracks are found and cached
    shutil.copy(load_town("village").net_path, net)
    argv = ("drive", "--town", "imported_town", "--track", "A") if var == "PML_SUMO_TOWNS" else \
        ("show-town", net, "-o", tmp_path / "t.png")
    before = snapshot(tmp_path)
    assert_one_line_error(run_cli(*argv), argv[0], f"{var}={a_file}", "not a folder")
    assert snapshot(tmp_path) == before


def test_a_matrix_naming_a_missing_tracks_file_is_refused_before_anything_is_written(tmp_path):
    matrix = tmp_path / "m.yaml"
    matrix.write_text(f"towns: [village]\ntracks: [A]\ntracks_files: {{village: {tmp_path / 'gone.yaml'}}}\n")
    assert_one_line_error(run_cli("evaluate", "--config", matrix, "--out", tmp_path / "ev", *EV), "evaluate",
                          "gone.yaml", "does not exist")
    assert not (tmp_path / "ev").exists()


def test_output_of_the_wrong_kind(tmp_path):
    from pml_sumo.towns.town import load_town

    (tmp_path / "a_file").write_text("x")
    before = snapshot(tmp_path)
    assert_one_line_error(run_cli("find-tracks", load_town("village").net_path, "-o", tmp_path, "--force"),
                          "find-tracks", str(tmp_path), "is a folder", ".yaml")
    assert_one_line_error(run_cli("make-networks", "--family", "grid", "--out", tmp_path / "a_file"),
                          "make-networks", "a_file", "is a file, not a folder")
    assert snapshot(tmp_path) == before


RESULTS_ENTRIES = {   # entry -> how it is made of the wrong kind
    "results.csv": lambda p: p.mkdir(),
    "matrix.yaml": lambda p: p.mkdir(),
    "traces": lambda p: p.write_text("x"),
    "errors": lambda p: p.write_text("x"),
}


@pytest.mark.parametrize("entry", list(RESULTS_ENTRIES))
def test_results_folder_entry_of_the_wrong_kind(entry, tmp_path):
    out = tmp_path / "ev"
    out.mkdir()
    RESULTS_ENTRIES[entry](out / entry)
    before = snapshot(out)
    result = run_cli("evaluate", "--town", "village", "--out", out, *EV)
    assert_one_line_error(result, "evaluate", str(out / entry), "another --out")
    assert snapshot(out) == before and sorted(p.name for p in out.iterdir()) == [entry]


def test_bad_perturbations_file_in_out(tmp_path):
    out = tmp_path / "ev"
    out.mkdir()
    (out / "perturbations.yaml").write_text("- just\n- a list\n")
    before = snapshot(out)
    assert_one_line_error(run_cli("evaluate", "--town", "village", "--out", out, *EV), "evaluate",
                          "perturbations.yaml")
    assert snapshot(out) == before and sorted(p.name for p in out.iterdir()) == ["perturbations.yaml"]


@pytest.mark.parametrize("key", ["out_dir", "report_dir"])
def test_evaluate_api_output_that_is_a_file(key, tmp_path):
    import pml_sumo

    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    dirs = {"out_dir": tmp_path / "ev", key: a_file}
    with pytest.raises(ConfigError, match=f"{key} {a_file} is a file"):
        pml_sumo.evaluate(towns=["village"], tracks=["A"], lanes=[0], agents=["mp"], progress=False, **dirs)
    assert not (tmp_path / "ev").exists()


UNWRITABLE = Path("/sys/pml_sumo_test")   # even root may not create anything under /sys


@pytest.mark.skipif(not Path("/sys").is_dir(), reason="needs Linux /sys")
@pytest.mark.parametrize("argv, command", [
    (("evaluate", "--town", "village", "--out", UNWRITABLE / "ev", *EV), "evaluate"),
    (("evaluate", "--town", "village", "--out", "OUT", "--report", UNWRITABLE / "rep", *EV), "evaluate"),
    (("make-networks", "--family", "grid", "--out", UNWRITABLE / "nets"), "make-networks"),
], ids=["evaluate_out", "evaluate_report", "make_networks_out"])
def test_unwritable_output_folder(argv, command, tmp_path):
    argv = tuple(tmp_path / "ev" if a == "OUT" else a for a in argv)
    assert_one_line_error(run_cli(*argv), command, str(UNWRITABLE), "cannot write")
    assert not (tmp_path / "ev").exists()


@pytest.mark.skipif(not Path("/sys").is_dir(), reason="needs Linux /sys")
def test_unwritable_cache_folder(tmp_path, monkeypatch):
    from pml_sumo.towns.town import load_town

    monkeypatch.setenv("PML_SUMO_CACHE", str(UNWRITABLE))
    net = tmp_path / "v.net.xml"          # no tracks file beside it: tracks are found and cached
    shutil.copy(load_town("village").net_path, net)
    assert_one_line_error(run_cli("show-town", net, "-o", tmp_path / "t.png"), "show-town", str(UNWRITABLE),
                          "cannot write")
    assert not (tmp_path / "t.png").exists()


@pytest.mark.parametrize("name", ["trail\n", "two\nlines", "x" * 65, "_under", "a.b", ""])
def test_import_osm_town_name(name, tmp_path, monkeypatch):
    """A name with a line break used to pass the check and fail later as 'not valid YAML'."""
    monkeypatch.setenv("PML_SUMO_TOWNS", str(tmp_path / "towns"))
    (tmp_path / "m.osm").write_text("<osm version='0.6'></osm>")
    assert_one_line_error(run_cli("import-osm", tmp_path / "m.osm", "--name", name), "import-osm",
                          "is not valid", "letters, digits")
    assert not (tmp_path / "towns").exists()


@pytest.mark.parametrize("make, needle", [(lambda p: p.mkdir(), "is a directory"),
                                          (lambda p: p.symlink_to("/nonexistent/lock"), "is a symlink")],
                         ids=["folder", "dangling_symlink"])
def test_lock_of_the_wrong_kind(make, needle, tmp_path):
    out = tmp_path / "ev"
    out.mkdir()
    make(out / ".lock")
    assert_one_line_error(run_cli("evaluate", "--town", "village", "--out", out, *EV), "evaluate", ".lock", needle)
    assert sorted(p.name for p in out.iterdir()) == [".lock"]


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
def test_full_disk(tmp_path):
    """A write that finds the disk full (here: /dev/full behind the output name) is one line."""
    (tmp_path / "town.png").symlink_to("/dev/full")
    assert_one_line_error(run_cli("show-town", "village", "-o", tmp_path / "town.png"), "show-town",
                          "No space left on device", "disk is full")


def test_episode_ids_of_a_long_network_path_fit_a_file_name(tmp_path):
    """A town given by a long path used to make trace names over the OS limit (the episode was lost)."""
    from pml_sumo.eval.scenario import Scenario

    deep = tmp_path / ("d" * 200) / ("e" * 200)
    net = str(deep / ("b" * 240 + ".net.xml"))
    ids = {Scenario(net, "A", lane, "mp").episode_id for lane in range(4)}
    assert len(ids) == 4 and all(len(f"{i}-2.txt".encode()) <= 255 for i in ids)
    short = Scenario("village", "A", 0, "mp").episode_id
    assert short.startswith("lane-village-A0-mp-s0-none-")      # ids of usual names are unchanged


def test_report_only_with_a_bad_perturbations_file(results_dir, tmp_path):
    out = tmp_path / "ev"
    shutil.copytree(results_dir, out)
    (out / "perturbations.yaml").write_text("- a list\n")
    before = snapshot(out)
    result = run_cli("evaluate", "--out", out, "--report-only", "--report", tmp_path / "rep", "--no-plots")
    assert_one_line_error(result, "evaluate", "perturbations.yaml", "must map each perturbation name")
    assert snapshot(out) == before
