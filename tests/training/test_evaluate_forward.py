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
