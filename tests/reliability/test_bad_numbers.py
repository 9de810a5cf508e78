"""Numbers out of range or of the wrong type (issue 32): negative seeds, thread counts and learning
rates no training can use, a step length that is no number, NaN or inf in a tracks file, a model card
with an impossible image size, a lane variant that is no integer, too few pairs to train on. Each is
one line naming the value and what would be valid (exit 2), refused before anything is written."""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from support.cli_checks import assert_one_line_error, run_cli, snapshot

from pml_sumo.errors import ConfigError, PmlSumoError


def _seed_commands(tmp):
    return {
        "drive": ("drive", "--town", "village", "--track", "A", "--seed", "-1"),
        "find-tracks": ("find-tracks", "village.net.xml", "--seed", "-3", "-o", tmp / "t.yaml"),
        "make-networks": ("make-networks", "--family", "grid", "--out", tmp / "nets", "--seed", "-2"),
        "collect": ("collect", "--preset", "tiny", "--out", tmp / "data", "--seed", "-5"),
        "evaluate": ("evaluate", "--town", "village", "--agent", "mp", "--out", tmp / "ev", "--seed", "-1"),
        "render": ("render", "--town", "village", "--track", "A", "--seed", str(2**40), "-o", tmp / "r.png"),
    }


@pytest.mark.parametrize("command", list(_seed_commands(Path("."))))
def test_seed_out_of_range(command, tmp_path):
    argv = _seed_commands(tmp_path)[command]
    assert_one_line_error(run_cli(*argv), command, "--seed", argv[argv.index("--seed") + 1], "0..4294967295")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("command", ["train-forward", "train-bc"])
@pytest.mark.parametrize("option, value, needles", [
    ("--threads", "-4", ("threads=-4", "positive")),
    ("--lr", "1e30", ("lr=1e+30", "(0, 1]")),
    ("--lr", "nan", ("lr=nan",)),
    ("--lr", "-0.1", ("lr=-0.1",)),
])
def test_training_numbers(command, option, value, needles, tmp_path):
    result = run_cli(command, "--data", tmp_path / "data", "--out", tmp_path / "run", option, value)
    assert_one_line_error(result, command, option, *needles)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("kwargs, needle", [
    (dict(threads=-4), "threads=-4"), (dict(lr=1e30), "lr=1e+30"), (dict(lr=float("inf")), "lr=inf"),
    (dict(seed=-1), "seed -1"),
])
def test_training_numbers_through_the_api(kwargs, needle):
    from pml_sumo.training.train_bc import BCTrainConfig
    from pml_sumo.training.train_forward import TrainConfig

    for config in (TrainConfig, BCTrainConfig):
        with pytest.raises(ConfigError, match=needle.replace("+", r"\+")):
            config(**kwargs)


@pytest.mark.parametrize("text, needle", [
    ("step_length_s: abc", "'abc'"), ("step_length_s: [1]", "[1]"), ("step_length_s: -0.1", "-0.1"),
    ("step_length_s: .nan", "nan"), ("step_length_s: 30", "30"),
])
def test_step_length_in_a_matrix_file(text, needle, tmp_path):
    config = tmp_path / "m.yaml"
    config.write_text(f"towns: [village]\ntracks: [A]\nagents: [mp]\n{text}\n")
    before = snapshot(tmp_path)
    assert_one_line_error(run_cli("evaluate", "--config", config, "--out", tmp_path / "ev", "--no-progress"),
                          "evaluate", "step_length_s", needle)
    assert snapshot(tmp_path) == before


def test_binary_matrix_file(tmp_path):
    config = tmp_path / "m.yaml"
    config.write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe")
    assert_one_line_error(run_cli("evaluate", "--config", config, "--out", tmp_path / "ev"), "evaluate",
                          "m.yaml", "not UTF-8")
    assert not (tmp_path / "ev").exists()


FIRST = "{edges: [south], lane: 0, start: [30, 0], end: [230, 0]}"


@pytest.mark.parametrize("new, needle", [
    (FIRST.replace("start: [30, 0]", "start: [.nan, 0]"), "start [nan, 0]"),
    (FIRST.replace("end: [230, 0]", "end: [.inf, 0]"), "end [inf, 0]"),
    (FIRST.replace("start: [30, 0]", "start: [30, -.inf]"), "start [30, -inf]"),
])
def test_non_finite_points_in_a_tracks_file(new, needle, village_copy, tmp_path):
    folder = tmp_path / "town"
    shutil.copytree(village_copy.parent, folder)
    tracks = folder / "village.tracks.yaml"
    tracks.write_text(tracks.read_text().replace(FIRST, new, 1))
    before = snapshot(folder)
    assert_one_line_error(run_cli("show-town", folder / "village.net.xml", "-o", tmp_path / "t.png"), "show-town",
                          "village.tracks.yaml", needle, "finite")
    assert snapshot(folder) == before and not (tmp_path / "t.png").exists()


@pytest.mark.parametrize("size, needle", [(1e9, "1000000000.0"), (10**9, "1000000000"), ("64", "'64'"),
                                          (True, "True")])
def test_card_with_an_impossible_image_size(size, needle, forward_ckpt, tmp_path):
    from pml_sumo.errors import CheckpointError
    from pml_sumo.models.loading import load_forward_model

    model = tmp_path / "model"
    shutil.copytree(forward_ckpt, model)
    card = json.loads((model / "card.json").read_text())
    card["config"]["image_size_px"] = size
    (model / "card.json").write_text(json.dumps(card))
    with pytest.raises(CheckpointError) as info:
        load_forward_model(model)
    assert f"image_size_px={needle}" in str(info.value) and "1024" in str(info.value)


@pytest.mark.parametrize("lane", [1.5, "0", True, [0]])
def test_lane_variant_that_is_no_integer(lane):
    from pml_sumo.towns.town import load_town

    with pytest.raises(PmlSumoError, match="no lane variant"):
        load_town("village").variant("A", lane)


@pytest.mark.parametrize("spec, needle", [("x:delay_s=0.15", "delay_s=0.15"), ("x:delay_s=0.05", "delay_s=0.05")])
def test_delay_that_is_no_whole_number_of_steps(spec, needle, tmp_path):
    """Refused before the run (every episode used to fail with it)."""
    argv = ("evaluate", "--town", "village", "--track", "A", "--lane", "0", "--agent", "mp", "--workers", "1",
            "--perturbation", spec, "--out", tmp_path / "ev", "--no-progress")
    assert_one_line_error(run_cli(*argv), "evaluate", "perturbation 'x'", needle, "0.1 s steps")
    assert not (tmp_path / "ev").exists()


TRAIN = ("--image-size", "32", "--width", "0.1", "--batch-size", "64", "--threads", "1")


def test_train_forward_on_one_pair(tmp_path):
    data = tmp_path / "one"
    collected = run_cli("collect", "--out", data, "--preset", "tiny", "--pairs", "1", "--shard-size", "1",
                        "--image-size", "32", "--egos", "1", "--workers", "1", "--seed", "5")
    assert collected.code == 0, collected.stderr
    before = snapshot(data)
    result = run_cli("train-forward", "--data", data, "--out", tmp_path / "run", *TRAIN, "--epochs", "1")
    assert_one_line_error(result, "train-forward", "training and", "validation pairs", "collect more pairs")
    assert snapshot(data) == before and not (tmp_path / "run").exists()


def test_fewer_epochs_than_already_trained(tiny_dataset, tmp_path):
    """Was 'resuming after epoch 2 of 1' and a success."""
    run = tmp_path / "run"
    first = run_cli("train-forward", "--data", tiny_dataset, "--out", run, *TRAIN, "--epochs", "2")
    assert first.code == 0, first.stderr
    before = snapshot(run)
    result = run_cli("train-forward", "--data", tiny_dataset, "--out", run, *TRAIN, "--epochs", "1")
    assert_one_line_error(result, "train-forward", "already holds 2 trained epochs", "--epochs 3")
    assert snapshot(run) == before
    again = run_cli("train-forward", "--data", tiny_dataset, "--out", run, *TRAIN, "--epochs", "2")
    assert again.code == 0, again.stderr                 # the same command again: nothing left to do
