"""eval-forward on a tiny dataset of an unseen town: the shipped model's action identifiability and
the exact simulator's ceiling, through the command line."""
from __future__ import annotations

import pandas as pd
import pytest

from pml_sumo.cli import main


@pytest.fixture(scope="module")
def village_pairs(tmp_path_factory):
    out = tmp_path_factory.mktemp("village_pairs")
    assert main(["collect", "--town", "village", "--out", str(out), "--preset", "tiny", "--workers", "1"]) == 0
    return out


def test_identifiability_of_the_shipped_model_on_an_unseen_town(village_pairs, tmp_path, shipped_forward_dir):
    csv, grid = tmp_path / "table.csv", tmp_path / "grid.png"
    assert main(["eval-forward", "--data", str(village_pairs), "--max-pairs", "150", "--csv", str(csv),
                 "--grid", str(grid)]) == 0
    (row,) = pd.read_csv(csv).to_dict(orient="records")
    assert row["town"] == "village" and row["split"] == "all (unseen town)"
    assert row["n_pairs"] == 150
    # the exact simulator nearly always tells the held steering from its neighbours; the model most of the time
    assert row["identifiability_exact_sim"] >= 0.95
    assert 0.6 <= row["identifiability"] <= row["identifiability_exact_sim"] + 0.02
    assert row["pred_ssim"] > row["copy_ssim"]          # better than copying the current frame
    assert grid.stat().st_size > 1000


def test_both_shipped_models_side_by_side_per_family_on_a_corpus(tmp_path, capsys):
    nets = tmp_path / "nets"
    assert main(["make-networks", "--family", "spider", "--count", "1", "--seed", "9", "--out", str(nets)]) == 0
    corpus = tmp_path / "corpus"
    assert main(["collect", "--town", "village", "--town-set", str(nets), "--out", str(corpus), "--preset", "tiny",
                 "--pairs", "160", "--workers", "1"]) == 0
    csv = tmp_path / "table.csv"
    assert main(["eval-forward", "--model", "forward", "--model", "forward-highway", "--data", str(corpus),
                 "--max-pairs", "40", "--no-ceiling", "--csv", str(csv), "--grid", str(tmp_path / "g.png")]) == 0
    table = pd.read_csv(csv)
    assert sorted(table["model"].unique()) == ["forward", "forward-highway"]
    assert sorted(table["family"].unique()) == ["builtin", "spider"]          # one row per member network
    assert set(table["n_pairs"]) == {40}
    out = capsys.readouterr().out
    assert "per family" in out and (tmp_path / "g_forward-highway.png").is_file()
    assert main(["eval-forward", "--model", str(tmp_path), "--data", str(corpus)]) != 0
    assert "neither a checkpoint folder" in capsys.readouterr().err
