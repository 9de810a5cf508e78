"""A resume never reuses rows driven on other geometry (issue 32, data destroyed, second case):
episode ids name a track by its id, so `OUT/tracks.json` records each track lane's geometry and
a resume with another `--tracks` file that moves a finished track is refused, the folder untouched;
the same geometry (even from a copied file) still resumes with every row kept."""
from __future__ import annotations

import json
import shutil

from support.cli_checks import assert_one_line_error, run_cli, snapshot

EVAL_ONE = ("--town", "village", "--track", "A", "--lane", "0", "--agent", "mp", "--workers", "1", "--no-progress")


def _copy(results_dir, tmp_path):
    out = tmp_path / "results"
    shutil.copytree(results_dir, out)
    return out


def test_results_record_the_geometry_they_were_driven_on(results_dir):
    record = json.loads((results_dir / "tracks.json").read_text())
    assert list(record) == ["village|A|0"] and len(record["village|A|0"]) == 16


def test_resume_with_a_moved_track_is_refused_and_changes_nothing(results_dir, village_copy, tmp_path):
    out = _copy(results_dir, tmp_path)
    tracks = (village_copy.parent / "village.tracks.yaml").read_text()
    assert "start: [30, 0], end: [230, 0]" in tracks
    moved = tmp_path / "moved.tracks.yaml"
    moved.write_text(tracks.replace("start: [30, 0], end: [230, 0]", "start: [60, 0], end: [230, 0]"))
    before = snapshot(out)
    result = run_cli("evaluate", "--out", out, *EVAL_ONE, "--tracks", moved)
    assert_one_line_error(result, "evaluate", "track A lane 0 of village", "1 row(s)", "new --out")
    assert snapshot(out) == before


def test_resume_with_the_same_geometry_keeps_every_row(results_dir, village_copy, tmp_path):
    out = _copy(results_dir, tmp_path)
    same = tmp_path / "same.tracks.yaml"
    shutil.copy(village_copy.parent / "village.tracks.yaml", same)
    rows_before = (out / "results.csv").read_bytes()
    result = run_cli("evaluate", "--out", out, *EVAL_ONE, "--tracks", same)
    assert result.code == 0, result.stderr
    assert "1 of 1 episodes already finished" in result.stderr
    assert (out / "results.csv").read_bytes() == rows_before


def test_a_folder_without_a_record_resumes_and_gets_one(results_dir, tmp_path):
    out = _copy(results_dir, tmp_path)
    (out / "tracks.json").unlink()          # a folder written before the record existed
    result = run_cli("evaluate", "--out", out, *EVAL_ONE)
    assert result.code == 0 and "1 of 1 episodes already finished" in result.stderr, result.stderr
    assert json.loads((out / "tracks.json").read_text()) == json.loads((results_dir / "tracks.json").read_text())
