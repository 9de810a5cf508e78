"""The main job (`pml-sumo demo`) end to end on one track: exit 0, every agent succeeds, the
plots and decision videos it promises exist."""
from __future__ import annotations

from pml_sumo.cli import main


def test_demo_drives_every_agent_on_one_track(tmp_path, capsys):
    assert main(["demo", "--tracks", "A", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "numeric path: " in out
    assert out.count(": success, mean deviation") == 4, out          # mp, pml, bc, pml-map
    assert "pml: reads mask + speed + command\n" in out and "mp: reads speed + map (privileged: map)" in out
    assert list(tmp_path.glob("town_*.png")) and list(tmp_path.glob("*.mp4"))
