"""tools/compare_results.py: the behaviour-unchanged check finds every changed episode value."""
from __future__ import annotations

import subprocess
import sys

import pandas as pd
from support.paths import REPO_ROOT

SCRIPT = REPO_ROOT / "tools" / "compare_results.py"


def run_compare(old: pd.DataFrame, new: pd.DataFrame, tmp_path, *flags: str) -> subprocess.CompletedProcess:
    old.to_csv(tmp_path / "old.csv", index=False)
    new.to_csv(tmp_path / "new.csv", index=False)
    return subprocess.run([sys.executable, str(SCRIPT), str(tmp_path / "old.csv"), str(tmp_path / "new.csv"), *flags],
                          capture_output=True, text=True)


def results(ids: list[str], deviation: list[float], wall: list[float]) -> pd.DataFrame:
    return pd.DataFrame({"episode_id": ids, "outcome": ["success"] * len(ids), "mean_deviation_m": deviation,
                         "wall_s": wall})


def test_equal_runs_pass_and_a_changed_value_fails(tmp_path):
    old = results(["lane-village-A0-pml-s0-none-0123456789", "lane-village-B0-pml-s0-none-abcdef0123"],
                  [0.1, 0.2], [1.0, 2.0])
    same = run_compare(old, old.assign(wall_s=[5.0, 6.0]), tmp_path)       # wall time describes the run
    assert same.returncode == 0 and "2 episodes compared, 0 differences" in same.stdout
    changed = run_compare(old, old.assign(mean_deviation_m=[0.1, 0.2000001]), tmp_path)
    assert changed.returncode == 1 and "B0-pml-s0-none-abcdef0123: mean_deviation_m" in changed.stdout


def test_ignore_options_matches_ids_without_their_hash(tmp_path):
    old = results(["lane-village-A0-pml-s0-none-0123456789"], [0.1], [1.0])
    new = results(["lane-village-A0-pml-s0-none-fedcba9876"], [0.1], [1.0])   # another agent option
    assert "only in the old results" in run_compare(old, new, tmp_path).stdout
    assert run_compare(old, new, tmp_path, "--ignore-options").returncode == 0
    twice = results(["lane-village-A0-pml-s0-none-fedcba9876", "lane-village-A0-pml-s0-none-0000000000"],
                    [0.1, 0.3], [1.0, 1.0])
    clash = run_compare(old, twice, tmp_path, "--ignore-options")
    assert clash.returncode != 0 and "differ only in their hash" in clash.stderr
