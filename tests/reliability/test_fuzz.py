"""Bad inputs through the command line and the Python API: generated corruptions of real files
(a tiny dataset from `pml-sumo collect`, a checkpoint, a results folder, a tracks file, PNGs) and bad
options. Each must give a one-line error naming the bad value, exit code 2, no traceback, and leave
every file already written unchanged (and no new output behind)."""
from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Callable

import cv2
import numpy as np
import pytest
from support.cli_checks import assert_one_line_error, run_cli, snapshot

from pml_sumo.errors import PmlSumoError

# -- dataset corruptions ---------------------------------------------------------------------------------
S0, S1 = "shard_00000", "shard_00001"


def _rewrite_npz(d: Path, stem: str, **changes: np.ndarray | None) -> None:
    with np.load(d / f"{stem}.npz", allow_pickle=False) as z:
        arrays = {k: z[k] for k in z.files}
    for k, v in changes.items():
        if v is None:
            arrays.pop(k)
        else:
            arrays[k] = v
    np.savez(d / f"{stem}.npz", **arrays)


def _arr(d: Path, stem: str, key: str) -> np.ndarray:
    with np.load(d / f"{stem}.npz", allow_pickle=False) as z:
        return z[key]


def _edit_csv(d: Path, stem: str, edit: Callable[[list[str]], list[str]]) -> None:
    p = d / f"{stem}.csv"
    p.write_text("\n".join(edit(p.read_text().splitlines())) + "\n")


def _set_cell(col: str, line: int, value: str) -> Callable[[list[str]], list[str]]:
    def edit(lines: list[str]) -> list[str]:
        header = lines[0].split(",")
        cells = lines[line - 1].split(",")
        cells[header.index(col)] = value
        lines[line - 1] = ",".join(cells)
        return lines
    return edit


def _edit_meta(d: Path, edit: Callable[[dict], None]) -> None:
    meta = json.loads((d / "dataset.json").read_text())
    edit(meta)
    (d / "dataset.json").write_text(json.dumps(meta))


def _object_npz(d: Path) -> None:
    n = len(_arr(d, S0, "steering"))
    np.savez(d / f"{S0}.npz", obs=np.array([{"a": 1}] * n, dtype=object),
             future=_arr(d, S0, "future"), steering=_arr(d, S0, "steering"))


def _drop_column(col: str) -> Callable[[list[str]], list[str]]:
    def edit(lines: list[str]) -> list[str]:
        k = lines[0].split(",").index(col)
        return [",".join(c for j, c in enumerate(ln.split(",")) if j != k) for ln in lines]
    return edit


DATASET_CORRUPTIONS: dict[str, tuple[Callable[[Path], None], tuple[str, ...]]] = {
    "npz_truncated": (lambda d: (d / f"{S1}.npz").write_bytes((d / f"{S1}.npz").read_bytes()[:2000]),
                      (f"{S1}.npz",)),
    "npz_garbage": (lambda d: (d / f"{S1}.npz").write_bytes(np.random.default_rng(0).bytes(5000)), (f"{S1}.npz",)),
    "npz_empty": (lambda d: (d / f"{S1}.npz").write_bytes(b""), (f"{S1}.npz",)),
    "npz_text": (lambda d: (d / f"{S0}.npz").write_text("not a shard\n"), (f"{S0}.npz",)),
    "npz_object_array": (_object_npz, (f"{S0}.npz",)),
    "npz_other_image_size": (lambda d: _rewrite_npz(d, S0, obs=_arr(d, S0, "obs")[:, :16, :16],
                                                    future=_arr(d, S0, "future")[:, :16, :16]),
                             (f"{S0}.npz", "(16, 16)")),
    "npz_missing_array": (lambda d: _rewrite_npz(d, S1, future=None), (f"{S1}.npz", "'future'")),
    "npz_steering_float64": (lambda d: _rewrite_npz(d, S0, steering=_arr(d, S0, "steering").astype(np.float64)),
                             (f"{S0}.npz", "float64")),
    "npz_fewer_rows": (lambda d: _rewrite_npz(d, S1, **{k: _arr(d, S1, k)[:40] for k in ("obs", "future", "steering")}),
                       (f"{S1}.npz", "40 rows")),
    "npz_nan_steering": (lambda d: _rewrite_npz(d, S0, steering=np.where(np.arange(len(_arr(d, S0, "steering"))) == 3,
                                                                         np.nan, _arr(d, S0, "steering")
                                                                         ).astype(np.float32)),
                         (f"{S0}.npz", "steering[3]")),
    "npz_missing": (lambda d: (d / f"{S1}.npz").unlink(), (S1, "incomplete")),
    "csv_missing": (lambda d: (d / f"{S1}.csv").unlink(), (S1, "incomplete")),
    "csv_truncated": (lambda d: _edit_csv(d, S0, lambda ls: ls[:30]), (f"{S0}.csv", "29 rows")),
    "csv_cut_mid_row": (lambda d: (d / f"{S1}.csv").write_bytes((d / f"{S1}.csv").read_bytes()[:-25]),
                        (f"{S1}.csv",)),
    "csv_nan_steering": (lambda d: _edit_csv(d, S0, _set_cell("steering", 4, "nan")), (f"{S0}.csv", "line 4", "steering")),
    "csv_text_steering": (lambda d: _edit_csv(d, S1, _set_cell("steering", 7, "abc")), (f"{S1}.csv", "line 7", "'abc'")),
    "csv_steering_out_of_range": (lambda d: _edit_csv(d, S0, _set_cell("steering", 2, "3.5")), ("line 2", "3.5")),
    "csv_header_only": (lambda d: _edit_csv(d, S1, lambda ls: ls[:1]), (f"{S1}.csv", "0 rows")),
    "csv_empty": (lambda d: (d / f"{S0}.csv").write_text(""), (f"{S0}.csv",)),
    "csv_no_section": (lambda d: _edit_csv(d, S0, _drop_column("section")), (f"{S0}.csv", "'section'")),
    "csv_inf_x": (lambda d: _edit_csv(d, S1, _set_cell("x", 9, "inf")), (f"{S1}.csv", "line 9", "'inf'")),
    "meta_truncated": (lambda d: (d / "dataset.json").write_text((d / "dataset.json").read_text()[:200]),
                       ("dataset.json", "not valid JSON")),
    "meta_binary": (lambda d: (d / "dataset.json").write_bytes(b"\xff\xfe\x00\x81garbage"), ("dataset.json",)),
    "meta_list": (lambda d: (d / "dataset.json").write_text("[1, 2]"), ("dataset.json", "JSON object")),
    "meta_no_image_size": (lambda d: _edit_meta(d, lambda m: m.pop("image_size_px")), ("image_size_px",)),
    "meta_image_size_text": (lambda d: _edit_meta(d, lambda m: m.update(image_size_px="32")), ("image_size_px", "'32'")),
    "meta_image_size_other": (lambda d: _edit_meta(d, lambda m: m.update(image_size_px=64)), ("64",)),
    "meta_unknown_kind": (lambda d: _edit_meta(d, lambda m: m.update(kind="pictures")), ("'pictures'",)),
    "meta_negative_pairs": (lambda d: _edit_meta(d, lambda m: m["config"].update(pairs=-1)), ("config.pairs", "-1")),
    "meta_no_shard_size": (lambda d: _edit_meta(d, lambda m: m["config"].pop("shard_size")), ("'shard_size'",)),
    "meta_more_pairs_than_on_disk": (lambda d: _edit_meta(d, lambda m: m["config"].update(pairs=240)),
                                     ("incomplete", "shard_00002")),
    "extra_shard": (lambda d: [shutil.copy(d / f"{S1}.{x}", d / f"shard_00007.{x}") for x in ("npz", "csv")],
                    ("shard_00007",)),
}

DATASET_COMMANDS = {
    "dataset-stats": lambda d, tmp, ckpt: ("dataset-stats", d, "-o", tmp / "hist.png"),
    "train-forward": lambda d, tmp, ckpt: ("train-forward", "--data", d, "--out", tmp / "run", "--image-size", "32",
                                           "--width", "0.1", "--epochs", "1"),
    "eval-forward": lambda d, tmp, ckpt: ("eval-forward", "--model", ckpt, "--data", d, "--no-ceiling",
                                          "--grid", tmp / "grid.png"),
}


@pytest.fixture
def bad_dataset(tiny_dataset, tmp_path):
    def make(name: str) -> Path:
        d = tmp_path / "data"
        shutil.copytree(tiny_dataset, d)
        DATASET_CORRUPTIONS[name][0](d)
        return d
    return make


@pytest.mark.parametrize("command", list(DATASET_COMMANDS))
@pytest.mark.parametrize("name", list(DATASET_CORRUPTIONS))
def test_corrupt_dataset_through_the_cli(name, command, bad_dataset, forward_ckpt, tmp_path):
    d = bad_dataset(name)
    outputs = (tmp_path / "hist.png", tmp_path / "run", tmp_path / "grid.png")
    before = snapshot(d, forward_ckpt, *outputs)
    result = run_cli(*DATASET_COMMANDS[command](d, tmp_path, forward_ckpt))
    needles = DATASET_CORRUPTIONS[name][1]
    if command == "eval-forward" and name == "meta_image_size_other":
        needles = ("64 px", "32 px")       # refused against the model before any shard is read
    assert_one_line_error(result, command, *needles)
    assert snapshot(d, forward_ckpt, *outputs) == before


@pytest.mark.parametrize("name", list(DATASET_CORRUPTIONS))
def test_corrupt_dataset_through_the_api(name, bad_dataset):
    from pml_sumo.data.pairs import load_pair_splits
    from pml_sumo.data.stats import dataset_stats

    d = bad_dataset(name)
    before = snapshot(d)
    for call in (dataset_stats, load_pair_splits):
        with pytest.raises(PmlSumoError) as info:
            call(d)
        message = str(info.value)
        assert "\n" not in message and all(n in message for n in DATASET_CORRUPTIONS[name][1]), message
    assert snapshot(d) == before


# -- checkpoint cards ------------------------------------------------------------------------------------
def _edit_card(edit: Callable[[dict], None]) -> Callable[[Path], None]:
    def apply(m: Path) -> None:
        card = json.loads((m / "card.json").read_text())
        edit(card)
        (m / "card.json").write_text(json.dumps(card))
    return apply


CARD_CORRUPTIONS: dict[str, tuple[Callable[[Path], None], tuple[str, ...]]] = {
    "card_truncated": (lambda m: (m / "card.json").write_text((m / "card.json").read_text()[:100]),
                       ("card.json", "not valid JSON")),
    "card_binary": (lambda m: (m / "card.json").write_bytes(b"\x89\xff garbage"), ("card.json",)),
    "card_list": (lambda m: (m / "card.json").write_text("[]"), ("card.json", "JSON object")),
    "card_no_sha": (_edit_card(lambda c: c.pop("weights_sha256")), ("'weights_sha256'",)),
    "card_other_model_type": (_edit_card(lambda c: c.update(model_type="toaster")), ("'toaster'",)),
    "card_config_text": (_edit_card(lambda c: c.update(config="abc")), ("config", "'abc'")),
    "card_config_unknown_key": (_edit_card(lambda c: c["config"].update(colour=1)), ("colour",)),
    "card_history_text": (_edit_card(lambda c: c.update(history="x")), ("history",)),
    "card_missing": (lambda m: (m / "card.json").unlink(), ("card.json",)),
    "weights_truncated": (lambda m: (m / "model.safetensors").write_bytes((m / "model.safetensors").read_bytes()[:500]),
                          ("model.safetensors", "sha256")),
    "weights_missing": (lambda m: (m / "model.safetensors").unlink(), ("model.safetensors",)),
}


@pytest.mark.parametrize("name", list(CARD_CORRUPTIONS))
def test_corrupt_checkpoint(name, forward_ckpt, tiny_dataset, tmp_path):
    m = tmp_path / "model"
    shutil.copytree(forward_ckpt, m)
    CARD_CORRUPTIONS[name][0](m)
    before = snapshot(m, tiny_dataset, tmp_path / "grid.png")
    result = run_cli("eval-forward", "--model", m, "--data", tiny_dataset, "--no-ceiling", "--grid", tmp_path / "grid.png")
    assert_one_line_error(result, "eval-forward", *CARD_CORRUPTIONS[name][1])
    assert snapshot(m, tiny_dataset, tmp_path / "grid.png") == before


# -- results.csv -----------------------------------------------------------------------------------------
def _results_edit(edit: Callable[[list[str]], list[str]]) -> Callable[[Path], None]:
    def apply(r: Path) -> None:
        p = r / "results.csv"
        p.write_text("\n".join(edit(p.read_text().splitlines())) + "\n")
    return apply


def _results_cell(col: str, value: str) -> Callable[[Path], None]:
    return _results_edit(_set_cell(col, 2, value))


RESULTS_CORRUPTIONS: dict[str, tuple[Callable[[Path], None], tuple[str, ...]]] = {
    "garbage_row": (_results_edit(lambda ls: ls + ["garbage"]), ("results.csv", "line 3")),
    "unknown_outcome": (_results_cell("outcome", "maybe"), ("line 2", "'maybe'")),
    "success_text": (_results_cell("success", "perhaps"), ("line 2", "'perhaps'")),
    "deviation_text": (_results_cell("mean_deviation_m", "abc"), ("mean_deviation_m", "'abc'")),
    "attempt_zero": (_results_cell("attempt", "0"), ("attempt", "'0'")),
    "empty_episode_id": (_results_cell("episode_id", ""), ("line 2", "episode_id")),
    "too_many_fields": (_results_edit(lambda ls: ls + [",".join(["x"] * (ls[0].count(",") + 5))]), ("results.csv",)),
    "renamed_column": (_results_edit(lambda ls: [ls[0].replace("outcome", "result")] + ls[1:]), ("outcome",)),
    "header_only": (_results_edit(lambda ls: ls[:1]), ("no episodes",)),
    "binary": (lambda r: (r / "results.csv").write_bytes(b"\xff\xfe\x00\x81\n\x00\x99\n"), ("results.csv",)),
    "missing": (lambda r: (r / "results.csv").unlink(), ("no results.csv",)),
}


@pytest.mark.parametrize("name", list(RESULTS_CORRUPTIONS))
def test_corrupt_results_report_only(name, results_dir, tmp_path):
    r = tmp_path / "results"
    shutil.copytree(results_dir, r)
    RESULTS_CORRUPTIONS[name][0](r)
    before = snapshot(r, tmp_path / "report")
    result = run_cli("evaluate", "--out", r, "--report-only", "--report", tmp_path / "report", "--no-plots")
    assert_one_line_error(result, "evaluate", *RESULTS_CORRUPTIONS[name][1])
    assert snapshot(r, tmp_path / "report") == before


@pytest.mark.parametrize("name", ["garbage_row", "unknown_outcome", "deviation_text", "too_many_fields"])
def test_corrupt_results_on_resume(name, results_dir, tmp_path):
    r = tmp_path / "results"
    shutil.copytree(results_dir, r)
    RESULTS_CORRUPTIONS[name][0](r)
    before = snapshot(r)
    result = run_cli("evaluate", "--out", r, "--town", "village", "--track", "A", "--lane", "0", "--agent", "mp",
                     "--workers", "1", "--no-progress")
    assert_one_line_error(result, "evaluate", *RESULTS_CORRUPTIONS[name][1])
    assert snapshot(r) == before


# -- tracks files ----------------------------------------------------------------------------------------
FIRST = "{edges: [south], lane: 0, start: [30, 0], end: [230, 0]}"
TRACKS_CORRUPTIONS: dict[str, tuple[str, str, tuple[str, ...]]] = {   # (old, new, needles)
    "lane_text": (FIRST, FIRST.replace("lane: 0", 'lane: "zero"'), ("lane", "'zero'")),
    "lane_bool": (FIRST, FIRST.replace("lane: 0", "lane: true"), ("lane", "True")),
    "lane_missing_on_edge": (FIRST, FIRST.replace("lane: 0", "lane: 7"), ("lane 7",)),
    "edges_string": (FIRST, FIRST.replace("[south]", '"-3014"'), ("'edges'", "'-3014'")),
    "edges_empty": (FIRST, FIRST.replace("[south]", "[]"), ("'edges' is empty",)),
    "edges_null": (FIRST, FIRST.replace("[south]", "[null]"), ("None",)),
    "edge_unknown": (FIRST, FIRST.replace("[south]", "[nowhere]"), ("'nowhere'",)),
    "lanes_string": (FIRST, FIRST.replace("lane: 0", 'lanes: "1"'), ("'lanes'", "'1'")),
    "lanes_entry_text": (FIRST, FIRST.replace("lane: 0", "lanes: [zero]"), ("'zero'",)),
    "start_text": (FIRST, FIRST.replace("start: [30, 0]", "start: here"), ("'start'",)),
    "start_far_away": (FIRST, FIRST.replace("start: [30, 0]", "start: [5000, 5000]"), ("start point lies",)),
    "end_before_start": (FIRST, "{edges: [south], lane: 0, start: [230, 0], end: [30, 0]}", ("end lies before start",)),
    "unknown_key": (FIRST, FIRST.replace("lane: 0", "lane: 0, colour: red"), ("colour",)),
    "kind_unknown": ("kind: straight", "kind: spiral", ("'spiral'",)),
    "variants_text": ("    variants:\n      - " + FIRST, "    variants: lots\n    x_variants:\n      - " + FIRST,
                      ("x_variants",)),
    "not_yaml": ("tracks:", "tracks: [unclosed", ("not valid YAML",)),
}


@pytest.fixture
def bad_tracks(village_copy, tmp_path):
    def make(old: str, new: str) -> Path:
        folder = tmp_path / "town"
        shutil.copytree(village_copy.parent, folder)
        p = folder / "village.tracks.yaml"
        text = p.read_text()
        assert old in text
        p.write_text(text.replace(old, new, 1))
        return folder / "village.net.xml"
    return make


@pytest.mark.parametrize("name", list(TRACKS_CORRUPTIONS))
def test_corrupt_tracks_file(name, bad_tracks, tmp_path):
    old, new, needles = TRACKS_CORRUPTIONS[name]
    net = bad_tracks(old, new)
    before = snapshot(net.parent, tmp_path / "town.png")
    result = run_cli("show-town", net, "-o", tmp_path / "town.png")
    assert_one_line_error(result, "show-town", "village.tracks.yaml", *needles)
    assert snapshot(net.parent, tmp_path / "town.png") == before


@pytest.mark.parametrize("name", ["lane_text", "edges_string", "variants_text"])
def test_corrupt_tracks_file_through_drive_and_api(name, bad_tracks):
    from pml_sumo.towns.town import load_town

    old, new, needles = TRACKS_CORRUPTIONS[name]
    net = bad_tracks(old, new)
    assert_one_line_error(run_cli("drive", "--town", net, "--track", "A"), "drive", *needles)
    with pytest.raises(PmlSumoError, match="village.tracks.yaml"):
        load_town(net).tracks


def test_tracks_file_that_is_not_text(bad_tracks, tmp_path):
    net = bad_tracks("tracks:", "tracks:")
    (net.parent / "village.tracks.yaml").write_bytes(b"\xff\xfe\x00\x81garbage")
    assert_one_line_error(run_cli("show-town", net, "-o", tmp_path / "t.png"), "show-town", "village.tracks.yaml")
    assert not (tmp_path / "t.png").exists()


# -- preference PNGs (Python API) -------------------------------------------------------------------------
PNG_CORRUPTIONS: dict[str, tuple[Callable[[np.ndarray, Path], None], str]] = {
    "colour": (lambda m, p: cv2.imwrite(str(p), np.dstack([m, m // 2, m // 3])), "3 colour channels"),
    "rgba": (lambda m, p: cv2.imwrite(str(p), np.dstack([m, m, m, m])), "4 colour channels"),
    "sixteen_bit": (lambda m, p: cv2.imwrite(str(p), m.astype(np.uint16) * 257), "uint16"),
    "text": (lambda m, p: p.write_text("not an image"), "cannot read"),
    "empty": (lambda m, p: p.write_bytes(b""), "cannot read"),
}


@pytest.mark.parametrize("name", list(PNG_CORRUPTIONS))
def test_bad_preference_png(name, preference_png, tmp_path):
    from pml_sumo.errors import ImageError
    from pml_sumo.views.preferences import load_preference_png

    mask = load_preference_png(preference_png)
    bad = tmp_path / "bad.png"
    PNG_CORRUPTIONS[name][0](mask, bad)
    before = snapshot(bad)
    with pytest.raises(ImageError) as info:
        load_preference_png(bad)
    assert PNG_CORRUPTIONS[name][1] in str(info.value) and "bad.png" in str(info.value)
    assert "\n" not in str(info.value) and snapshot(bad) == before


# -- bad options ------------------------------------------------------------------------------------------
def _options(tiny, ckpt, tmp):  # name -> (argv, command, needles, paths that must stay absent)
    tmp.joinpath("a_file").write_text("x")
    ev = ("evaluate", "--town", "village", "--track", "A", "--lane", "0", "--no-progress")
    drive = ("drive", "--town", "village", "--track", "A")
    return {
        "max_pairs_zero": (("eval-forward", "--model", ckpt, "--data", tiny, "--max-pairs", "0"), ("--max-pairs 0",), ()),
        "max_pairs_negative": (("eval-forward", "--model", ckpt, "--data", tiny, "--max-pairs", "-5"), ("-5",), ()),
        "collect_workers_negative": (("collect", "--preset", "tiny", "--out", tmp / "new", "--workers", "-3"),
                                     ("workers=-3",), (tmp / "new",)),
        "demos_workers_negative": (("collect-demos", "--preset", "tiny", "--out", tmp / "new", "--workers", "-1"),
                                   ("workers=-1",), (tmp / "new",)),
        "evaluate_workers_zero": ((*ev, "--agent", "mp", "--out", tmp / "new", "--workers", "0"), ("workers", "0"),
                                  (tmp / "new",)),
        "evaluate_workers_negative": ((*ev, "--agent", "mp", "--out", tmp / "new", "--workers", "-2"), ("-2",),
                                      (tmp / "new",)),
        "agent_option_for_absent_agent": ((*ev, "--agent", "mp", "--agent-option", "pml:k=1", "--out", tmp / "new"),
                                          ("['pml']", "mp"), (tmp / "new",)),
        "video_for_agent_without_masks": ((*drive, "--agent", "mp", "--video", tmp / "x.mp4"), ("'mp'",),
                                          (tmp / "x.mp4",)),
        "video_format": ((*drive, "--video", tmp / "x.avi"), (".avi",), (tmp / "x.avi",)),
        "records_is_a_folder": ((*drive, "--records", tmp), ("is a folder",), ()),
        "records_format": ((*drive, "--records", tmp / "r.txt"), ("r.txt",), (tmp / "r.txt",)),
        "plot_format": ((*drive, "--plot", tmp / "x.txt"), ("x.txt", ".png"), (tmp / "x.txt",)),
        "show_town_format": (("show-town", "village", "-o", tmp / "x.txt"), ("x.txt",), (tmp / "x.txt",)),
        "show_town_folder": (("show-town", "village", "-o", tmp), ("is a folder",), ()),
        "stats_format": (("dataset-stats", tiny, "-o", tmp / "h.jpg"), ("h.jpg",), (tmp / "h.jpg",)),
        "grid_format": (("eval-forward", "--model", ckpt, "--data", tiny, "--grid", tmp / "g.jpg"), ("g.jpg",),
                        (tmp / "g.jpg",)),
        "csv_format": (("eval-forward", "--model", ckpt, "--data", tiny, "--csv", tmp / "t.txt"), ("t.txt",),
                       (tmp / "t.txt",)),
        "evaluate_out_is_a_file": ((*ev, "--agent", "mp", "--out", tmp / "a_file"), ("a_file", "is a file"), ()),
        "train_out_is_a_file": (("train-forward", "--data", tiny, "--out", tmp / "a_file"), ("is a file",), ()),
        "collect_out_is_a_file": (("collect", "--preset", "tiny", "--out", tmp / "a_file"), ("is a file",), ()),
        "report_only_without_results": (("evaluate", "--out", tmp / "none", "--report-only", "--report", tmp / "rep"),
                                        ("no results.csv",), (tmp / "none", tmp / "rep")),
        "report_only_without_report": (("evaluate", "--out", tmp / "none", "--report-only"), ("--report",),
                                       (tmp / "none",)),
        "unknown_perturbation": ((*ev, "--agent", "mp", "--perturbation", "hail", "--out", tmp / "new"), ("'hail'",),
                                 (tmp / "new",)),
        "unknown_agent": ((*ev, "--agent", "nobody", "--out", tmp / "new"), ("'nobody'",), (tmp / "new",)),
        "lane_variant_missing": ((*drive, "--lane", "9"), ("9",), ()),
    }


OPTION_CASES = ["max_pairs_zero", "max_pairs_negative", "collect_workers_negative", "demos_workers_negative",
                   "evaluate_workers_zero", "evaluate_workers_negative", "agent_option_for_absent_agent",
                   "video_for_agent_without_masks", "video_format", "records_is_a_folder", "records_format",
                   "plot_format", "show_town_format", "show_town_folder", "stats_format", "grid_format",
                   "csv_format", "evaluate_out_is_a_file", "train_out_is_a_file", "collect_out_is_a_file",
                   "report_only_without_results", "report_only_without_report", "unknown_perturbation",
                   "unknown_agent", "lane_variant_missing"]


@pytest.mark.parametrize("name", OPTION_CASES)
def test_bad_option(name, tiny_dataset, forward_ckpt, tmp_path):
    argv, needles, absent = _options(tiny_dataset, forward_ckpt, tmp_path)[name]
    before = snapshot(tmp_path, tiny_dataset, forward_ckpt)
    result = run_cli(*argv)
    assert_one_line_error(result, argv[0], *needles)
    assert snapshot(tmp_path, tiny_dataset, forward_ckpt) == before
    assert not any(Path(p).exists() for p in absent)


def test_every_option_case_is_listed(tmp_path):
    assert sorted(_options(Path("d"), Path("m"), tmp_path)) == sorted(OPTION_CASES)


@pytest.mark.parametrize("kwargs, needle", [
    (dict(agent_options={"pml": {"k": 1}}), "['pml']"),
    (dict(workers=-1), "-1"),
    (dict(backend="slurm"), "'slurm'"),
])
def test_bad_evaluate_arguments_through_the_api(kwargs, needle, tmp_path):
    import pml_sumo
    from pml_sumo.errors import ConfigError

    with pytest.raises(ConfigError) as info:
        pml_sumo.evaluate(towns=["village"], tracks=["A"], lanes=[0], agents=["mp"], out_dir=tmp_path / "new",
                          progress=False, **kwargs)
    assert needle in str(info.value) and not (tmp_path / "new").exists()


def test_enough_bad_inputs():
    n = (len(DATASET_CORRUPTIONS) * (len(DATASET_COMMANDS) + 1) + len(CARD_CORRUPTIONS) + len(RESULTS_CORRUPTIONS)
         + 4 + len(TRACKS_CORRUPTIONS) + 3 + 1 + len(PNG_CORRUPTIONS) + len(OPTION_CASES) + 3)
    assert n >= 60
