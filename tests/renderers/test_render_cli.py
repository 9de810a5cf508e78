"""`pml-sumo render`: drives a track with mp and writes the ego-view video and PNG strip."""
from __future__ import annotations

import pytest

from pml_sumo.cli import main


def test_render_command_writes_video_and_strip(tmp_path, capsys):
    cv2 = pytest.importorskip("cv2")
    out = tmp_path / "run.mp4"
    rc = main(["render", "--town", "village", "--track", "B", "--lane", "0", "-o", str(out),
               "--size", "32", "--strip-frames", "5", "--markings"])
    assert rc == 0
    cap = cv2.VideoCapture(str(out))
    n_frames = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
    ok, frame = cap.read()
    cap.release()
    assert ok and n_frames > 50
    assert frame.shape[:2] == (320, 320)              # 32 px upscaled x10 to >= 320 px
    strip = cv2.imread(str(tmp_path / "run.png"), cv2.IMREAD_GRAYSCALE)
    assert strip.shape == (320, (5 * 32 + 4 * 2) * 10)
    assert (strip[-10:] > 0).mean() > 0.3             # the near road fills the bottom rows
    assert "success" in capsys.readouterr().out


def test_render_command_rejects_other_containers(tmp_path, capsys):
    assert main(["render", "--town", "village", "--track", "B", "-o", str(tmp_path / "x.avi")]) == 2
    assert ".mp4" in capsys.readouterr().err
