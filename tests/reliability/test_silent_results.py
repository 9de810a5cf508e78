"""Inputs that used to give a result without a word of warning (issue 32): tracks files with unknown
top-level keys, a repeated or null track id; a matrix file with a repeated key (the last one won);
`--agent-option` replacing a matrix file's options for that agent; `--town` not restricting the
CoRL2017 suite; an OSM file loaded as an empty town; a network without car roads evaluated into
"0 episodes ... nan m"; a missing track reported as a missing lane; a model with NaN weights scored
NaN. Each is now refused in one line naming the value, or does what the user asked."""
from __future__ import annotations

import shutil
import warnings

import pytest
import torch
from support.cli_checks import assert_one_line_error, run_cli, snapshot

from pml_sumo.errors import CheckpointError, ConfigError, PmlSumoError, UnknownTownError

EV = ("--track", "A", "--lane", "0", "--agent", "mp", "--workers", "1", "--no-progress")
FIRST_TRACK = "  A:\n    kind: straight\n"


@pytest.fixture
def edit_tracks(village_copy, tmp_path):
    def make(edit) -> tuple:
        folder = tmp_path / "town"
        shutil.copytree(village_copy.parent, folder)
        path = folder / "village.tracks.yaml"
        path.write_text(edit(path.read_text()))
        return folder / "village.net.xml", path
    return make


TRACKS_EDITS = {   # name -> (edit of the village tracks file, needles)
    "unknown_top_level_key": (lambda t: t.replace("tracks:", "trakcs_extra: 1\ntracks:", 1),
                              ("unknown top-level keys ['trakcs_extra']", "'tracks'")),
    "misspelt_tracks_key_beside_tracks": (lambda t: t + "trakcs:\n  Z: {}\n", ("['trakcs']",)),
    "duplicate_track_id": (lambda t: t + "  A:\n    kind: straight\n    variants: []\n",
                           ("key 'A' is given twice", "first on line")),
    "same_id_as_number_and_text": (lambda t: t.replace("  A:", "  1:", 1) + "  '1':\n    kind: straight\n",
                                   ("track id '1' is given twice",)),
    "null_track_id": (lambda t: t.replace("  A:", "  null:", 1), ("track id None is not a name",)),
    "empty_track_id": (lambda t: t.replace("  A:", "  '':", 1), ("track id '' is not a name",)),
    "duplicate_variant_key": (lambda t: t.replace("lane: 0, start: [30, 0]", "lane: 0, lane: 1, start: [30, 0]", 1),
                              ("key 'lane' is given twice",)),
}


@pytest.mark.parametrize("name", list(TRACKS_EDITS))
def test_tracks_file_that_used_to_load_silently(name, edit_tracks, tmp_path):
    from pml_sumo.towns.town import load_town

    edit, needles = TRACKS_EDITS[name]
    net, tracks = edit_tracks(edit)
    before = snapshot(net.parent)
    assert_one_line_error(run_cli("show-town", net, "-o", tmp_path / "t.png"), "show-town", "village.tracks.yaml",
                          *needles)
    with pytest.raises(PmlSumoError):
        load_town(net).tracks
    assert snapshot(net.parent) == before and not (tmp_path / "t.png").exists()


@pytest.mark.parametrize("text, needle", [
    ("towns: [highway]\ntowns: [village]\n", "key 'towns' is given twice"),
    ("towns: [village]\nagent_options:\n  mp: {}\n  mp: {}\n", "key 'mp' is given twice"),
])
def test_matrix_file_with_a_repeated_key(text, needle, tmp_path):
    config = tmp_path / "m.yaml"
    config.write_text(text)
    before = snapshot(tmp_path)
    assert_one_line_error(run_cli("evaluate", "--config", config, "--out", tmp_path / "ev", *EV),
                          "evaluate", "m.yaml", needle)
    assert snapshot(tmp_path) == before


def test_agent_option_adds_to_the_matrix_files_options(tmp_path):
    from pml_sumo.eval.api import build_matrix

    config = tmp_path / "m.yaml"
    config.write_text("towns: [village]\ntracks: [A]\nagents: [oracle-pml]\n"
                      "agent_options:\n  oracle-pml: {candidates: [-0.5, 0.0, 0.5], horizon: 3}\n  mp: {x: 1}\n")
    matrix = build_matrix(config, agent_options={"oracle-pml": {"horizon": 5}, "pml": {"k": 2}})
    assert matrix.to_dict()["agent_options"] == {
        "oracle-pml": {"candidates": (-0.5, 0.0, 0.5), "horizon": 5}, "mp": {"x": 1}, "pml": {"k": 2}}


def test_town_restricts_the_corl_suite():
    from pml_sumo.eval.api import build_matrix

    matrix = build_matrix(None, corl2017=True, lane_suite=False, towns=["village"], agents=["mp"])
    scenarios = matrix.scenarios()
    assert matrix.corl_towns == ("village",) and scenarios and {s.town for s in scenarios} == {"village"}
    both = build_matrix(None, corl2017=True, lane_suite=False, towns=["village"], corl_towns=["bridges"])
    assert both.corl_towns == ("bridges",)   # an explicit corl_towns still wins


def test_missing_track_is_named_not_its_lanes():
    from pml_sumo.eval.scenario import Matrix

    with pytest.raises(UnknownTownError) as info:
        Matrix(towns=("village",), tracks=("JB",), lanes=(0,), agents=("mp",)).scenarios()
    assert "track(s) ['JB']" in str(info.value) and "lane variant" not in str(info.value)


def test_osm_file_is_not_an_empty_town(tmp_path, monkeypatch):
    from pml_sumo.errors import NetworkFileError
    from pml_sumo.towns.town import load_town

    (tmp_path / "x.osm").write_text("<osm version='0.6'><node id='1' lat='0' lon='0'/></osm>")
    monkeypatch.chdir(tmp_path)
    with pytest.raises(NetworkFileError, match="import-osm"):
        load_town("x.osm")


@pytest.fixture
def footpath_net(tmp_path):
    """A 300 m network of two footpaths: no lane a passenger car may use."""
    from pml_sumo.towns.build import run_netconvert

    (tmp_path / "walk.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="300" y="0"/>'
                                           '<node id="c" x="300" y="300"/></nodes>')
    (tmp_path / "walk.edg.xml").write_text('<edges><edge id="ab" from="a" to="b" allow="pedestrian"/>'
                                           '<edge id="bc" from="b" to="c" allow="pedestrian"/></edges>')
    return run_netconvert(["--node-files", "walk.nod.xml", "--edge-files", "walk.edg.xml"],
                          tmp_path / "walk.net.xml")


def test_evaluate_on_a_network_without_car_roads(footpath_net, tmp_path, monkeypatch):
    monkeypatch.setenv("PML_SUMO_CACHE", str(tmp_path / "cache"))
    result = run_cli("evaluate", "--town", footpath_net, "--out", tmp_path / "ev", *EV)
    assert result.code == 2 and "Traceback" not in result.stderr, result.stderr
    error = [ln for ln in result.error_lines if ": error: " in ln]   # after the notes on the tracks found
    assert len(error) == 1 and "no town of the matrix has track(s) ['A']" in error[0] and "'walk': []" in error[0]
    assert not (tmp_path / "ev").exists()


def test_an_empty_matrix_is_refused(tmp_path):
    from pml_sumo.eval.runner import run_matrix
    from pml_sumo.eval.scenario import Matrix

    with pytest.raises(ConfigError, match="no episode to run"):
        run_matrix(Matrix(towns=("village",), tracks=("A",), agents=("mp",)), tmp_path / "ev", scenarios=[])
    assert not (tmp_path / "ev").exists()


@pytest.mark.parametrize("value", [float("nan"), float("inf")])
def test_model_with_non_finite_weights(value, forward_ckpt, tmp_path):
    from pml_sumo.models.checkpoint import save_checkpoint
    from pml_sumo.models.loading import FORWARD_MODEL_TYPE, load_forward_model

    model, card = load_forward_model(forward_ckpt)
    with torch.no_grad():
        next(model.parameters()).view(-1)[0] = value
    bad = tmp_path / "model"
    save_checkpoint(model, bad, FORWARD_MODEL_TYPE, card["config"], {k: card[k] for k in ("command", "data", "history")})
    with pytest.raises(CheckpointError, match="NaN or inf"):
        load_forward_model(bad)


@pytest.fixture
def huge_weights_ckpt(forward_ckpt, tmp_path):
    """A checkpoint of finite weights (1e38) that predict NaN masks."""
    from pml_sumo.models.checkpoint import save_checkpoint
    from pml_sumo.models.loading import FORWARD_MODEL_TYPE, load_forward_model

    model, card = load_forward_model(forward_ckpt)
    with torch.no_grad():
        for p in model.parameters():
            p.fill_(1e38)
    out = tmp_path / "huge"
    save_checkpoint(model, out, FORWARD_MODEL_TYPE, card["config"], {k: card[k] for k in ("command", "data", "history")})
    return out


def test_eval_forward_of_a_model_predicting_nan(huge_weights_ckpt, tiny_dataset, tmp_path):
    result = run_cli("eval-forward", "--model", huge_weights_ckpt, "--data", tiny_dataset, "--no-ceiling",
                     "--csv", tmp_path / "t.csv")
    assert result.code == 2 and "Traceback" not in result.stderr, result.stderr
    assert result.error_lines[-1].startswith("pml-sumo eval-forward: error: ")      # after the progress bar
    assert "non-finite masks" in result.error_lines[-1] and "NaN" in result.error_lines[-1]
    assert not (tmp_path / "t.csv").exists()


def test_drive_with_a_model_predicting_nan(huge_weights_ckpt):
    result = run_cli("drive", "--town", "village", "--track", "A", "--agent", "pml",
                     "--agent-option", f"model_dir={huge_weights_ckpt}")
    assert_one_line_error(result, "drive", "scores hold NaN")


def test_collect_on_a_network_without_car_roads(footpath_net, tmp_path):
    """Refused before dataset.json is written (a traceback left one behind)."""
    result = run_cli("collect", "--town", footpath_net, "--out", tmp_path / "data", "--preset", "tiny",
                     "--workers", "1")
    assert_one_line_error(result, "collect", "'walk'", "no lane a passenger car may use")
    assert not (tmp_path / "data").exists()


def _straight_town(folder, width_m: float, rise_m: float):
    """A 300 m one-lane road `ab` of `width_m` lanes climbing `rise_m`, with a tracks file."""
    from pml_sumo.towns.build import run_netconvert

    folder.mkdir()
    (folder / "road.nod.xml").write_text(f'<nodes><node id="a" x="0" y="0" z="0"/>'
                                         f'<node id="b" x="300" y="0" z="{rise_m}"/></nodes>')
    (folder / "road.edg.xml").write_text(f'<edges><edge id="ab" from="a" to="b" numLanes="1" '
                                         f'width="{width_m}" speed="13.9"/></edges>')
    net = run_netconvert(["--node-files", "road.nod.xml", "--edge-files", "road.edg.xml"], folder / "road.net.xml")
    (folder / "road.tracks.yaml").write_text("tracks:\n  A:\n    kind: straight\n    variants:\n"
                                             "      - {edges: [ab], lane: 0, start: [20, 0], end: [280, 0]}\n")
    return net


@pytest.mark.parametrize("width_m, rise_m, needle", [(0.8, 0.0, "0.80 m wide"), (3.5, 300.0, "grade of 100 %")])
def test_implausible_road_is_warned_of(width_m, rise_m, needle, tmp_path):
    """Success on 0.8 m lanes or a 100 % grade used to be reported without a word."""
    from pml_sumo.towns.town import load_town
    from pml_sumo.towns.tracks import ImplausibleTrackWarning

    net = _straight_town(tmp_path / "road", width_m, rise_m)
    with pytest.warns(ImplausibleTrackWarning, match=needle):
        load_town(net).tracks
    plain = _straight_town(tmp_path / "plain", 3.5, 3.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error", ImplausibleTrackWarning)
        assert list(load_town(plain).tracks) == ["A"]


def test_osm_file_with_a_repeated_node_id(tmp_path, monkeypatch):
    """netconvert keeps one of two nodes of one id and only warns; the import refuses the file."""
    from pml_sumo.towns.osm_import import example_osm_path

    text = example_osm_path().read_text(encoding="utf-8")
    first = text.index("<node ")
    node = text[first:text.index(">", first) + 1]
    assert node.endswith("/>")
    moved = node.replace('lat="47.', 'lat="46.', 1)            # same id, 100 km south
    (tmp_path / "dup.osm").write_text(text.replace(node, node + "\n  " + moved, 1), encoding="utf-8")
    monkeypatch.setenv("PML_SUMO_TOWNS", str(tmp_path / "towns"))
    node_id = node.split('id="', 1)[1].split('"', 1)[0]
    assert_one_line_error(run_cli("import-osm", tmp_path / "dup.osm", "--name", "dup"), "import-osm",
                          f"node id '{node_id}' appears twice")
    assert not (tmp_path / "towns" / "dup").exists()


def test_an_agent_option_of_false_is_false_not_a_non_empty_string():
    """`--agent-option camera_bends=false` used to pass the string 'false', which is true."""
    from pml_sumo.commands.arg_types import agent_option

    assert agent_option("camera_bends=false") == ("camera_bends", False)
    assert agent_option("kerb_lane_keeping=True") == ("kerb_lane_keeping", True)
    assert agent_option("search_window=6") == ("search_window", 6)
    assert agent_option("kerb_memory_s=2.5") == ("kerb_memory_s", 2.5)
    assert agent_option("model_dir=runs/falsehood") == ("model_dir", "runs/falsehood")
    from pml_sumo.commands.evaluate import _option

    assert _option("pml:kerb_lane_keeping=false") == ("pml", "kerb_lane_keeping", False)
