"""Real files the reliability tests corrupt, built once per session (the tiny exploration dataset
`tiny_dataset` is in tests/conftest.py): an untrained forward-model checkpoint of its size, a results folder of a
one-episode evaluation, a copy of the village net with its tracks file, and a preference PNG."""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
from support.cli_checks import run_cli

IMAGE_PX = 32


@pytest.fixture(scope="session")
def forward_ckpt(tmp_path_factory) -> Path:
    from pml_sumo.models.checkpoint import save_checkpoint
    from pml_sumo.models.forward import ForwardModel, ForwardModelConfig
    from pml_sumo.models.loading import FORWARD_MODEL_TYPE

    cfg = ForwardModelConfig(image_size_px=IMAGE_PX, width=0.1)
    out = tmp_path_factory.mktemp("rel") / "model"
    save_checkpoint(ForwardModel(cfg), out, FORWARD_MODEL_TYPE, cfg.to_dict(),
                    {"command": "test", "data": {"dir": "", "held_out_sections": []}, "history": []})
    return out


@pytest.fixture(scope="session")
def results_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("rel") / "results"
    result = run_cli("evaluate", "--out", out, "--town", "village", "--track", "A", "--lane", "0",
                     "--agent", "mp", "--workers", "1", "--no-progress")
    assert result.code == 0, result.stderr
    return out


@pytest.fixture(scope="session")
def village_copy(tmp_path_factory) -> Path:
    """A folder holding `village.net.xml` and `village.tracks.yaml` (returns the net path)."""
    from pml_sumo.towns.town import load_town

    town = load_town("village")
    folder = tmp_path_factory.mktemp("rel") / "village"
    folder.mkdir()
    shutil.copy(town.net_path, folder / "village.net.xml")
    shutil.copy(town.tracks_path, folder / "village.tracks.yaml")
    return folder / "village.net.xml"


@pytest.fixture(scope="session")
def preference_png(tmp_path_factory) -> Path:
    from pml_sumo.views.preferences import save_preference_png

    mask = np.zeros((IMAGE_PX, IMAGE_PX), np.uint8)
    mask[:, 10:22] = 255
    return save_preference_png(mask, tmp_path_factory.mktemp("rel") / "pref.png")


@pytest.fixture(autouse=True)
def _keep_torch_threads():
    """In-process `train-forward --threads N` must not change the thread count of later tests."""
    import torch

    n = torch.get_num_threads()
    yield
    torch.set_num_threads(n)
