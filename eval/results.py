"""The results table: one CSV row per finished episode attempt, appended as it finishes.

Layout of a results folder:
    results.csv                 one row per episode attempt (columns: `COLUMNS`)
    traces/<episode_id>.csv.gz  per-step trace of each finished episode
    errors/<episode_id>-<attempt>.txt  the full error of a failed attempt
    matrix.yaml                 the matrix of the latest run (provenance)
    perturbations.yaml          every perturbation run into the folder, by name
    tracks.json                 the geometry each track lane was driven on (`eval.track_record`)

Columns: the scenario (`episode_id` .. `step_length_s`; `lane_width_m` is measured on the net
driven), the outcome (`outcome`, `reason`, `success`, mean / max deviation from the reference in
metres, `lane_departure_s` and `steering_change_*` from `eval.metrics`, `steps`, `duration_s`,
`progress_m`, `length_m`, `time_budget_s`) and the run (`wall_s`: the episode's share of its
session's wall time, by steps; `session_egos`: egos in that session; `attempt`; `worker`
(backend:host:pid); `trace`: path of the trace file; `finished_at`, UTC).

Rows are written whole and flushed one by one by a single writer (the driver process); a partial
last line left by a hard kill is cut off when the file is next opened. An episode counts as
finished once it has a row whose outcome is not `error`; reruns skip finished episodes.
"""
from __future__ import annotations

import csv
import io
import os
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Iterable

import numpy as np
import pandas as pd

from pml_sumo.driving.outcomes import Outcome
from pml_sumo.errors import ConfigError, ResultsFileError
from pml_sumo.utils.temp_dirs import temp_directory

ERROR = "error"
SCENARIO_COLUMNS = (
    "episode_id", "suite", "town", "track", "track_kind", "lane", "agent", "seed", "perturbation",
    "speed_kmh", "steer_noise_std", "delay_s", "mask_flip_prob", "mask_blur_sigma_px",
    "mask_drop_rows_prob", "traffic_veh_h", "lane_width_m", "start_offset_m", "step_length_s",
    "dynamics", "speed_profile", "start", "start_lateral_offset_m", "start_heading_error_deg",
    "mask_blobs", "camera_height_delta_m", "camera_pitch_delta_deg", "family", "severity",
)
# values of the columns added later, for reading tables written before them
LEGACY_DEFAULTS = {"dynamics": "kinematic", "speed_profile": "constant", "start": "ideal",
                   "start_lateral_offset_m": 0.0, "start_heading_error_deg": 0.0, "mask_blobs": 0.0,
                   "camera_height_delta_m": 0.0, "camera_pitch_delta_deg": 0.0, "family": "",
                   "severity": 0}
OUTCOME_COLUMNS = (
    "outcome", "reason", "success", "mean_deviation_m", "max_deviation_m", "lane_departure_s",
    "steering_change_mean", "steering_change_max", "steps", "duration_s", "progress_m",
    "length_m", "time_budget_s",
)
RUN_COLUMNS = ("wall_s", "session_egos", "attempt", "worker", "trace", "finished_at")
COLUMNS = SCENARIO_COLUMNS + OUTCOME_COLUMNS + RUN_COLUMNS
_DTYPES = {"episode_id": str, "suite": str, "town": str, "track": str, "track_kind": str,
           "agent": str, "perturbation": str, "outcome": str, "reason": str, "worker": str,
           "trace": str, "finished_at": str, "dynamics": str, "speed_profile": str, "start": str,
           "family": str}


RESULTS_FOLDER_KINDS = {"results.csv": "file", "matrix.yaml": "file", "perturbations.yaml": "file",
                        "tracks.json": "file", "traces": "folder", "errors": "folder"}


def check_results_folder(folder: str | os.PathLike[str]) -> None:
    """Each entry a results folder holds (results.csv, traces/, ...) is of its kind where present,
    and perturbations.yaml is a mapping: checked before anything in the folder changes."""
    folder = Path(folder)
    for name, kind in RESULTS_FOLDER_KINDS.items():
        path = folder / name
        if not os.path.lexists(path):
            continue
        is_folder = path.is_dir() and not path.is_symlink()
        if is_folder != (kind == "folder") or (kind == "file" and not path.is_file()):
            actual = "a folder" if is_folder else "not a regular file" if kind == "file" else "a file"
            raise ConfigError(f"{path} is {actual}; a results folder holds {name} as a {kind} "
                              "(remove it, or choose another --out)")
    read_known_perturbations(folder)


def read_known_perturbations(folder: Path) -> dict[str, dict[str, Any]]:
    """perturbations.yaml of a results folder (every perturbation run into it, by name), or {}."""
    from pml_sumo.utils.data_yaml import load_yaml_data

    path = Path(folder) / "perturbations.yaml"
    if not path.is_file():
        return {}
    data = load_yaml_data(path, ConfigError, "perturbations file") or {}
    if not isinstance(data, dict) or not all(isinstance(v, dict) for v in data.values()):
        raise ConfigError(f"perturbations file {path} must map each perturbation name to its parameters; "
                          "remove it (it is rewritten by the next run) or choose another --out")
    return data


class ResultsStore:
    """Append-only results of one folder."""

    def __init__(self, folder: str | os.PathLike[str]) -> None:
        self.folder = Path(folder)
        self.csv_path = self.folder / "results.csv"
        self.traces_dir = self.folder / "traces"
        self.errors_dir = self.folder / "errors"
        self._fh: io.TextIOWrapper | None = None
        self._writer: Any = None

    # -- reading ---------------------------------------------------------------------------------
    def load(self):  # -> pandas.DataFrame
        """Every complete row in file order (empty table with `COLUMNS` if none)."""
        return read_results(self.csv_path)

    def finished_ids(self) -> set[str]:
        df = self.load()
        return set(df.loc[df["outcome"] != ERROR, "episode_id"])

    def attempts(self) -> dict[str, int]:
        """Attempts recorded so far per episode id."""
        df = self.load()
        return df.groupby("episode_id")["attempt"].max().astype(int).to_dict() if len(df) else {}

    # -- writing ---------------------------------------------------------------------------------
    def open(self) -> ResultsStore:
        """Open for appending; a foreign `results.csv` is refused before anything in the folder
        changes, and a last row cut short by a crash is dropped (a complete one only lacking its
        newline is kept)."""
        check_results_folder(self.folder)
        new = not self.csv_path.exists() or self.csv_path.stat().st_size == 0
        if not new:
            with open(self.csv_path, newline="", encoding="utf-8") as fh:
                header = next(csv.reader(fh), [])
            if tuple(header) != COLUMNS:
                raise ConfigError(f"{self.csv_path} has columns {header[:6]}...; expected the "
                                  f"results schema {list(COLUMNS[:6])}... (use another folder)")
        self.folder.mkdir(parents=True, exist_ok=True)
        self.traces_dir.mkdir(exist_ok=True)
        self.errors_dir.mkdir(exist_ok=True)
        _mend_last_line(self.csv_path)
        self._fh = open(self.csv_path, "a", newline="", encoding="utf-8")
        self._writer = csv.DictWriter(self._fh, fieldnames=COLUMNS, lineterminator="\n",
                                      extrasaction="raise")
        if new:
            self._writer.writeheader()
            self._fh.flush()
        return self

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None

    def __enter__(self) -> ResultsStore:
        return self.open()

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def write_trace(self, episode_id: str, trace_csv_gz: bytes) -> str:
        """Store an episode's gzipped trace atomically; returns its path relative to the folder."""
        path = self.traces_dir / f"{episode_id}.csv.gz"
        tmp = path.with_suffix(".tmp")
        tmp.write_bytes(trace_csv_gz)
        os.replace(tmp, path)
        return str(path.relative_to(self.folder))

    def write_error(self, episode_id: str, attempt: int, text: str) -> None:
        (self.errors_dir / f"{episode_id}-{attempt}.txt").write_text(text, encoding="utf-8")

    def append(self, row: dict[str, Any]) -> None:
        """Append one row (all of `COLUMNS`) and flush it to disk."""
        if self._writer is None or self._fh is None:
            raise RuntimeError("ResultsStore.append needs open()")
        missing = [c for c in COLUMNS if c not in row]
        if missing:
            raise ValueError(f"results row lacks columns {missing}")
        clean = {k: _one_line(v) for k, v in row.items()}
        clean.setdefault("finished_at", datetime.now(timezone.utc).isoformat(timespec="seconds"))
        if not clean["finished_at"]:
            clean["finished_at"] = datetime.now(timezone.utc).isoformat(timespec="seconds")
        self._writer.writerow(clean)
        self._fh.flush()
        os.fsync(self._fh.fileno())


def read_results(path: str | os.PathLike[str]):  # -> pandas.DataFrame
    """Complete rows of a results CSV (a partial last line is ignored)."""
    path = Path(path)
    if not path.exists() or path.stat().st_size == 0:
        return pd.DataFrame({c: pd.Series(dtype=object) for c in COLUMNS})
    raw = path.read_bytes()
    if not raw.endswith(b"\n"):
        raw = raw[: raw.rfind(b"\n") + 1]
    try:
        df = pd.read_csv(io.BytesIO(raw), dtype=str, keep_default_na=False)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise ResultsFileError(f"{path} cannot be parsed as a results table: "
                               f"{str(exc).strip().splitlines()[-1]}") from None
    for c, v in LEGACY_DEFAULTS.items():   # tables written before a column existed
        if c not in df.columns:
            df[c] = str(v)
    missing = [c for c in COLUMNS if c not in df.columns]
    if missing:
        raise ConfigError(f"{path} is not a results table: it lacks columns {missing}")
    return _checked(df, path)


OUTCOMES = tuple(o.value for o in Outcome if o.value) + (ERROR,)
_BOOL_TEXT = {"true": True, "false": False, "1": True, "0": False}


def _checked(df, path: Path):  # (pandas.DataFrame of str, Path) -> pandas.DataFrame
    """Typed columns; a row that is not a results row is named with its line (header = line 1)."""
    def fail(k: int, col: str, value: Any, valid: str) -> None:
        raise ResultsFileError(f"{path} line {k + 2}: {col} {value!r} is not {valid}; the row is not a "
                               "results row (remove it or use another folder)")

    raw_attempt = df["attempt"].copy()
    bad = np.flatnonzero(df["episode_id"].str.strip() == "")
    if len(bad):
        fail(int(bad[0]), "episode_id", df["episode_id"].iloc[bad[0]], "an episode id")
    bad = np.flatnonzero(~df["outcome"].isin(OUTCOMES))
    if len(bad):
        fail(int(bad[0]), "outcome", df["outcome"].iloc[bad[0]], f"one of {list(OUTCOMES)}")
    success = df["success"].str.lower()
    bad = np.flatnonzero(~success.isin(list(_BOOL_TEXT)))
    if len(bad):
        fail(int(bad[0]), "success", df["success"].iloc[bad[0]], "True or False")
    for col in COLUMNS:
        if col in _DTYPES or col == "success":
            continue
        text = df[col]
        values = pd.to_numeric(text.where(~text.isin(["", "nan", "NaN"])), errors="coerce")
        bad = np.flatnonzero(values.isna().to_numpy() & ~text.isin(["", "nan", "NaN"]).to_numpy())
        if len(bad):
            fail(int(bad[0]), col, text.iloc[bad[0]], "a number")
        df[col] = values
    attempt = df["attempt"].to_numpy(float)
    bad = np.flatnonzero(~(np.isfinite(attempt) & (attempt >= 1) & (attempt == np.round(attempt))))
    if len(bad):
        fail(int(bad[0]), "attempt", raw_attempt.iloc[bad[0]], "a whole number >= 1")
    df["success"] = success.map(_BOOL_TEXT).astype(bool)
    return df


def final_rows(df):  # (pandas.DataFrame) -> pandas.DataFrame
    """One row per episode: its last non-error row, else its last error row."""
    if not len(df):
        return df.copy()
    order = df.assign(_ok=(df["outcome"] != ERROR).astype(int), _pos=range(len(df)))
    order = order.sort_values(["episode_id", "_ok", "_pos"])
    return order.drop_duplicates("episode_id", keep="last").drop(columns=["_ok", "_pos"]) \
        .sort_values("episode_id").reset_index(drop=True)


def _is_timestamp(text: str) -> bool:
    """Whether `text` is a whole `finished_at` (the last column: a row cut inside it is not)."""
    try:
        return datetime.fromisoformat(text).tzinfo is not None and len(text) == 25
    except ValueError:
        return False


def _mend_last_line(path: Path) -> None:
    """A last line without its newline: completed if it is a whole row (its last column a whole
    timestamp) or the header, else cut (a row a crash left half-written)."""
    if not path.exists() or path.stat().st_size == 0:
        return
    with open(path, "rb+") as fh:
        fh.seek(-1, os.SEEK_END)
        if fh.read(1) == b"\n":
            return
        fh.seek(0)
        data = fh.read()
        start = data.rfind(b"\n") + 1
        fields = next(csv.reader([data[start:].decode("utf-8", errors="replace")]), [])
        if tuple(fields) == COLUMNS or (len(fields) == len(COLUMNS) and _is_timestamp(fields[-1])):
            fh.seek(0, os.SEEK_END)
            fh.write(b"\n")
        else:
            fh.truncate(start)


def _one_line(value: Any) -> Any:
    if isinstance(value, str):
        return value.replace("\r", " ").replace("\n", " | ")
    return value


def rows_from(records: Iterable[dict[str, Any]]):  # -> pandas.DataFrame
    """A results table from hand-made row dicts (missing columns empty); for tests and tools."""

    rows = [{c: r.get(c, "") for c in COLUMNS} for r in records]
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    return read_results_text(buf.getvalue())


def read_results_text(text: str):  # -> pandas.DataFrame

    with temp_directory("results") as tmp:
        p = Path(tmp) / "results.csv"
        p.write_text(text, encoding="utf-8")
        return read_results(p)
