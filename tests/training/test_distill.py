"""A smaller forward model from a trained one: its decoder's filters, its start from the trained
encoder, its loss partly the teacher's predictions, all recorded on the card and kept on resume."""
from __future__ import annotations

from pathlib import Path

import pytest
import torch
from support.cli_checks import run_cli

from pml_sumo.errors import ConfigError
from pml_sumo.models.loading import load_forward_model
from pml_sumo.training.train_forward import TrainConfig


@pytest.fixture(scope="module")
def teacher(tiny_dataset, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("distill") / "teacher"
    result = run_cli("train-forward", "--data", tiny_dataset, "--out", out, "--image-size", "32", "--width", "0.5",
                     "--epochs", "1", "--lr", "1e-3", "--threads", "1")
    assert result.code == 0, result.stderr
    return out / "best"


def test_student_starts_from_the_teachers_encoder_learns_from_it_and_records_it(tiny_dataset, teacher, tmp_path):
    out = tmp_path / "student"
    result = run_cli("train-forward", "--data", tiny_dataset, "--out", out, "--image-size", "32", "--width", "0.5",
                     "--up-filters", "128,64,32,16", "--init-from", teacher, "--distill-from", teacher,
                     "--epochs", "1", "--lr", "1e-9", "--threads", "1")
    assert result.code == 0, result.stderr
    student, card = load_forward_model(out / "best")
    trained, _ = load_forward_model(teacher)
    assert card["config"]["up_filters"] == [128, 64, 32, 16]
    assert card["train"]["distill_from"] == str(teacher) and card["train"]["distill_weight"] == 0.5
    ours, theirs = student.state_dict(), trained.state_dict()
    # at lr 1e-9 the copied encoder is still the teacher's; the decoder is smaller, so its own
    encoder = [k for k in theirs if k.startswith("down.") and k.endswith("weight")]
    assert encoder and all(torch.allclose(ours[k], theirs[k], atol=1e-5) for k in encoder)
    assert ours["up.0.body.1.weight"].shape[1] < theirs["up.0.body.1.weight"].shape[1]
    # a resume with another teacher weight is refused (the loss would change under the run)
    again = run_cli("train-forward", "--data", tiny_dataset, "--out", out, "--image-size", "32", "--width", "0.5",
                    "--up-filters", "128,64,32,16", "--init-from", teacher, "--distill-from", teacher,
                    "--distill-weight", "0.9", "--epochs", "2", "--threads", "1")
    assert again.code != 0 and "distill_weight" in again.stderr


def test_distillation_options_are_checked_before_training(tiny_dataset, tmp_path):
    with pytest.raises(ConfigError, match="distill_weight=0.5"):
        TrainConfig(distill_weight=0.5)                      # a weight without a teacher
    with pytest.raises(ConfigError, match="distill_weight=1.5"):
        TrainConfig(distill_from="forward", distill_weight=1.5)
    bad = run_cli("train-forward", "--data", tiny_dataset, "--out", tmp_path / "x", "--image-size", "32",
                  "--distill-from", "forward", "--epochs", "1")
    assert bad.code == 2 and "takes 64 px masks" in bad.stderr and not (tmp_path / "x" / "last").exists()
    bad = run_cli("train-forward", "--data", tiny_dataset, "--out", tmp_path / "y", "--image-size", "32",
                  "--init-from", tmp_path, "--epochs", "1")
    assert bad.code == 2 and "neither a checkpoint folder" in bad.stderr
    bad = run_cli("train-forward", "--data", tiny_dataset, "--out", tmp_path / "z", "--up-filters", "64,x")
    assert bad.code == 2 and "comma-separated" in bad.stderr
