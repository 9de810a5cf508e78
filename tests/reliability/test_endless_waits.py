"""Nothing can hang a command (issue 32, endless waits): a never-ending weights file, a YAML alias
bomb or a pipe as a data file, a stuck agent in `evaluate`, a stopped `collect` worker. Each runs as
a real process under a timeout (and a memory cap), so the old behaviour fails the test instead of
hanging it."""
from __future__ import annotations

import json
import os
import resource
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from support.cli_checks import CliResult, assert_one_line_error

MEMORY_CAP_BYTES = 6 << 30   # address space of each command: an expanding bomb fails, not the machine


def _capped() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP_BYTES, MEMORY_CAP_BYTES))


def run_capped(*argv: object, timeout_s: float = 120.0, env: dict[str, str] | None = None) -> CliResult:
    """`pml-sumo ARGV` as a real process under `timeout_s` and `MEMORY_CAP_BYTES` (a timeout fails the test)."""
    try:
        proc = subprocess.run([sys.executable, "-m", "pml_sumo.cli", *map(str, argv)], capture_output=True,
                              text=True, timeout=timeout_s, preexec_fn=_capped,
                              env={**os.environ, "PYTHONUNBUFFERED": "1", **(env or {})})
    except subprocess.TimeoutExpired:
        pytest.fail(f"pml-sumo {' '.join(map(str, argv))} still ran after {timeout_s:.0f} s")
    return CliResult(proc.returncode, proc.stdout, proc.stderr)


# -- a checkpoint's weights that never end, or are not what the card says ------------------------------
def _weights_symlink_to_dev_zero(m: Path) -> None:
    (m / "model.safetensors").unlink()
    (m / "model.safetensors").symlink_to("/dev/zero")


def _weights_one_byte_longer(m: Path) -> None:
    with open(m / "model.safetensors", "ab") as fh:
        fh.write(b"\0")


def _old_card_huge_sparse_weights(m: Path) -> None:
    card = json.loads((m / "card.json").read_text())
    card.pop("weights_bytes", None)                 # a card written before sizes were recorded
    (m / "card.json").write_text(json.dumps(card))
    with open(m / "model.safetensors", "r+b") as fh:
        fh.truncate(64 << 30)                       # 64 GiB of holes: hashing it would take minutes


WEIGHTS_CASES = {
    "dev_zero": (_weights_symlink_to_dev_zero, ("model.safetensors", "not a regular file")),
    "size_differs": (_weights_one_byte_longer, ("model.safetensors", "bytes, the card says")),
    "old_card_huge": (_old_card_huge_sparse_weights, ("model.safetensors", str(64 << 30), "more than")),
}


@pytest.mark.parametrize("name", list(WEIGHTS_CASES))
def test_weights_file_that_never_ends_is_refused_before_hashing(name, forward_ckpt, tiny_dataset, tmp_path):
    m = tmp_path / "model"
    shutil.copytree(forward_ckpt, m)
    card = json.loads((m / "card.json").read_text())
    assert card["weights_bytes"] == (m / "model.safetensors").stat().st_size   # recorded when saved
    WEIGHTS_CASES[name][0](m)
    result = run_capped("eval-forward", "--model", m, "--data", tiny_dataset, "--no-ceiling",
                        "--grid", tmp_path / "grid.png", timeout_s=90)
    assert_one_line_error(result, "eval-forward", *WEIGHTS_CASES[name][1])


# -- YAML data files: an alias bomb, a pipe --------------------------------------------------------------
# a billion laughs as YAML list items: anchors a..i, each of 9 aliases of the one before (9**9 strings under *i)
BOMB_ITEMS = (["- &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
              + [f"- &{chr(98 + k)} [{', '.join([f'*{chr(97 + k)}'] * 9)}]" for k in range(8)])


def _bomb_tracks_file(village_copy: Path, tmp_path: Path) -> Path:
    """The village's tracks file with a billion laughs (9**9 strings) as track A's description."""
    text = (village_copy.parent / "village.tracks.yaml").read_text()
    head = "laughs:\n" + "".join(f"  {line}\n" for line in BOMB_ITEMS)
    lines = text.splitlines()
    at = next(i for i, ln in enumerate(lines) if ln.strip().startswith("description:"))
    lines[at] = lines[at].split("description:")[0] + "description: *i"
    bomb = tmp_path / "bomb.tracks.yaml"
    bomb.write_text(head + "\n".join(lines) + "\n")
    return bomb


def test_alias_bomb_in_a_tracks_file_is_refused(village_copy, tmp_path):
    bomb = _bomb_tracks_file(village_copy, tmp_path)
    result = run_capped("show-town", village_copy, "--tracks", bomb, "-o", tmp_path / "town.png", timeout_s=90)
    assert_one_line_error(result, "show-town", str(bomb), "aliases")
    assert not (tmp_path / "town.png").exists()


def test_alias_bomb_in_a_matrix_file_is_refused(tmp_path):
    config = tmp_path / "matrix.yaml"
    config.write_text("tracks: [A]\ntowns:\n" + "".join(f"  {line}\n" for line in BOMB_ITEMS) + "  - *i\n")
    result = run_capped("evaluate", "--config", config, "--out", tmp_path / "out", "--no-progress", timeout_s=90)
    assert_one_line_error(result, "evaluate", str(config), "aliases")
    assert not (tmp_path / "out").exists()


def test_pipe_as_the_tracks_file_beside_a_net_is_refused(village_copy, tmp_path):
    net = tmp_path / "village.net.xml"
    shutil.copy(village_copy, net)
    fifo = tmp_path / "village.tracks.yaml"
    os.mkfifo(fifo)     # opening it for reading would wait for a writer forever
    result = run_capped("show-town", net, "-o", tmp_path / "town.png", timeout_s=90)
    assert_one_line_error(result, "show-town", str(fifo), "not a regular file")
