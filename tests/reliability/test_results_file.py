"""Nothing finished is destroyed: a complete last row lacking only its newline is kept, a row cut
short is dropped, and a foreign results.csv is refused with the folder left byte for byte."""
from __future__ import annotations

import pytest
from pml_sumo.eval.results import COLUMNS, ResultsStore

from pml_sumo.errors import ConfigError


def _row(i: int) -> dict:
    row = {c: "" for c in COLUMNS}
    row.update(episode_id=f"ep{i}", outcome="success", success=True, mean_deviation_m=0.1 * i,
               finished_at="2026-12-18T13:59:39+00:00")
    return row


def _written(folder, n: int) -> bytes:
    with ResultsStore(folder) as store:
        for i in range(n):
            store.append(_row(i))
    return (folder / "results.csv").read_bytes()


def test_a_complete_last_row_without_its_newline_is_kept_and_a_cut_one_dropped(tmp_path):
    data = _written(tmp_path / "a", 3)
    (tmp_path / "a" / "results.csv").write_bytes(data[:-1])            # only the final newline lost
    with ResultsStore(tmp_path / "a"):
        pass
    assert (tmp_path / "a" / "results.csv").read_bytes() == data
    (tmp_path / "a" / "results.csv").write_bytes(data[:-10])           # cut inside the last row's timestamp
    with ResultsStore(tmp_path / "a"):
        pass
    assert (tmp_path / "a" / "results.csv").read_bytes() == data[:data[:-1].rfind(b"\n") + 1]
    header_only = _written(tmp_path / "b", 0)
    (tmp_path / "b" / "results.csv").write_bytes(header_only[:-1])     # a one-line file without newline
    with ResultsStore(tmp_path / "b"):
        pass
    assert (tmp_path / "b" / "results.csv").read_bytes() == header_only


def test_a_foreign_results_file_is_refused_and_left_as_it_was(tmp_path):
    folder = tmp_path / "out"
    folder.mkdir()
    foreign = b"name,value\nx,1\ny,2"
    (folder / "results.csv").write_bytes(foreign)
    with pytest.raises(ConfigError, match="use another folder"):
        ResultsStore(folder).open()
    assert (folder / "results.csv").read_bytes() == foreign
    assert sorted(p.name for p in folder.iterdir()) == ["results.csv"]      # no traces/, errors/ made
