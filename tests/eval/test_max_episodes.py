"""`evaluate --max-episodes N` (matrix key `max_episodes`): exactly the first N episodes of the
matrix's stable order run, and the cut is recorded (matrix.yaml, the command's summary, the report)
so that a cut-down run is never taken for the full one."""
from __future__ import annotations

import pytest
import yaml
from pml_sumo.eval.api import build_matrix
from pml_sumo.eval.results import read_results
from pml_sumo.eval.scenario import Matrix, matrix_from_dict
from support.cli_checks import run_cli

from pml_sumo.errors import ConfigError

SMALL = dict(towns=("village",), tracks=("A", "B"), agents=("mp",))


def test_max_episodes_keeps_the_first_n_in_order():
    full = Matrix(**SMALL).scenarios()
    cut = Matrix(**SMALL, max_episodes=3).scenarios()
    assert len(full) > 3
    assert [s.episode_id for s in cut] == [s.episode_id for s in full[:3]]
    assert len(Matrix(**SMALL, max_episodes=10_000).scenarios()) == len(full)


def test_max_episodes_travels_through_the_config_schema():
    m = build_matrix(None, **SMALL, max_episodes=2)
    assert m.to_dict()["max_episodes"] == 2
    assert matrix_from_dict(m.to_dict()) == m
    assert Matrix(**SMALL).to_dict()["max_episodes"] is None
    for bad in (0, -1):
        with pytest.raises(ConfigError, match="max_episodes"):
            Matrix(**SMALL, max_episodes=bad)
    with pytest.raises(ConfigError, match="max_episodes"):
        matrix_from_dict({"max_episodes": "two"})


def test_limited_evaluate_runs_exactly_n_episodes_and_says_so(tmp_path):
    out, report = tmp_path / "run", tmp_path / "report"
    res = run_cli("evaluate", "--town", "village", "--track", "A", "--track", "B", "--agent", "mp",
                  "--max-episodes", "2", "--workers", "1", "--no-progress", "--no-plots",
                  "--out", out, "--report", report)
    assert res.code == 0, res.stderr
    rows = read_results(out / "results.csv")
    assert len(rows) == 2
    expected = [s.episode_id for s in Matrix(**SMALL).scenarios()[:2]]
    assert sorted(rows["episode_id"]) == sorted(expected)
    assert yaml.safe_load((out / "matrix.yaml").read_text())["max_episodes"] == 2
    assert "cut-down run" in res.stdout
    assert "cut-down run" in (report / "index.md").read_text()
