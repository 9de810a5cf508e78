"""Shared fixtures. This folder is on sys.path (pytest's rootdir conftest), so tests import
`support.*` helpers: test networks built with netconvert (`support.testnets`) and paths."""
from __future__ import annotations

import pytest
from support.cli_checks import TINY_COLLECT, run_cli

from pml_sumo.models.loading import shipped_model_dir
from pml_sumo.towns.town import Town, load_town


@pytest.fixture(scope="session")
def village() -> Town:
    return load_town("village")


@pytest.fixture(scope="session")
def highway() -> Town:
    return load_town("highway")


@pytest.fixture(scope="session")
def shipped_forward_dir():
    """The shipped forward model's folder; a missing model fails the tests that need it."""
    path = shipped_model_dir("forward")
    assert (path / "card.json").is_file(), f"the shipped forward model is missing at {path}"
    return path


@pytest.fixture(scope="session")
def tiny_dataset(tmp_path_factory):
    """A tiny exploration dataset made by `pml-sumo collect` (160 pairs of 32 px masks)."""
    out = tmp_path_factory.mktemp("tiny") / "tiny"
    result = run_cli("collect", "--out", out, *TINY_COLLECT)
    assert result.code == 0, result.stderr
    return out
