"""Sharded pair datasets on disk: `shard_NNNNN.npz` (uint8 masks, float32 steering) + CSV manifests.

A dataset folder holds `dataset.json` (how it was made), one `shard_NNNNN.npz` per shard and one
`shard_NNNNN.csv` manifest per shard, each written atomically, so an interrupted collection leaves
every finished shard readable and a rerun can skip them. Arrays are loaded with
`allow_pickle=False`.
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import sys
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from pml_sumo.errors import ConfigError, DatasetError

META_FILE = "dataset.json"


def shard_stem(index: int) -> str:
    return f"shard_{index:05d}"


def write_shard(out_dir: Path, index: int, arrays: dict[str, np.ndarray], manifest: pd.DataFrame) -> None:
    """Write one shard's arrays and manifest atomically (the .npz last, so it marks completion)."""
    out_dir = Path(out_dir)
    stem = shard_stem(index)
    tmp_csv = out_dir / f"{stem}.csv.tmp"
    manifest.to_csv(tmp_csv, index=False)
    os.replace(tmp_csv, out_dir / f"{stem}.csv")
    tmp_npz = out_dir / f"{stem}.tmp.npz"
    np.savez(tmp_npz, **arrays)
    os.replace(tmp_npz, out_dir / f"{stem}.npz")


def finished_shards(data_dir: Path) -> list[int]:
    """Indices of shards whose arrays and manifest both exist."""
    data_dir = Path(data_dir)
    out = []
    for p in sorted(data_dir.glob("shard_*.npz")):
        if ".tmp" in p.name:
            continue
        match = re.fullmatch(r"shard_(\d+)", p.stem)
        if match is None:
            continue
        idx = int(match.group(1))
        if (data_dir / f"{shard_stem(idx)}.csv").exists():
            out.append(idx)
    return out


def write_meta(data_dir: Path, meta: dict[str, Any]) -> None:
    data_dir = Path(data_dir)
    data_dir.mkdir(parents=True, exist_ok=True)
    tmp = data_dir / (META_FILE + ".tmp")
    tmp.write_text(json.dumps(meta, indent=2))
    os.replace(tmp, data_dir / META_FILE)


REQUIRED_META_KEYS = ("kind", "config", "image_size_px")
KINDS = ("exploration_pairs", "bc_demonstrations")


def read_meta(data_dir: Path) -> dict[str, Any]:
    """dataset.json, checked: valid JSON, a mapping with `REQUIRED_META_KEYS`, sizes that make sense."""
    path = Path(data_dir) / META_FILE
    if not path.exists():
        raise ConfigError(f"{data_dir} is not a pml_sumo dataset (no {META_FILE}); create one with `pml-sumo collect`")
    try:
        meta = json.loads(path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise DatasetError(f"{path} is not valid JSON ({exc}); it is truncated or was edited") from None
    if not isinstance(meta, dict):
        raise DatasetError(f"{path} must hold a JSON object with keys {list(REQUIRED_META_KEYS)}, "
                           f"got {type(meta).__name__}")
    missing = [k for k in REQUIRED_META_KEYS if k not in meta]
    if missing:
        raise DatasetError(f"{path} lacks key(s) {missing} (a dataset.json has {list(REQUIRED_META_KEYS)})")
    if meta["kind"] not in KINDS:
        raise DatasetError(f"{path}: kind {meta['kind']!r} is not one of {list(KINDS)}")
    size = meta["image_size_px"]
    if isinstance(size, bool) or not isinstance(size, int) or not 8 <= size <= 1024:
        raise DatasetError(f"{path}: image_size_px {size!r} must be an integer in 8..1024")
    cfg = meta["config"]
    if not isinstance(cfg, dict):
        raise DatasetError(f"{path}: config must be a JSON object, got {cfg!r}")
    need = ("town", "shard_size") + (("pairs",) if meta["kind"] == "exploration_pairs" else ("demos", "recovery"))
    for key in need:
        if key not in cfg:
            raise DatasetError(f"{path}: config lacks key {key!r}")
    for key in need[1:]:
        v = cfg[key]
        if isinstance(v, bool) or not isinstance(v, int) or v < (1 if key in ("shard_size", "pairs") else 0):
            raise DatasetError(f"{path}: config.{key} {v!r} must be a {'positive' if key in ('shard_size', 'pairs') else 'non-negative'} integer")
    return meta


def declared_shards(meta: dict[str, Any]) -> dict[int, int]:
    """Rows each shard must hold, by index, from the counts dataset.json declares."""
    cfg = meta["config"]
    size = int(cfg["shard_size"])
    totals = [int(cfg["pairs"])] if meta["kind"] == "exploration_pairs" else [int(cfg["demos"]), int(cfg["recovery"])]
    rows: list[int] = []
    for total in totals:
        rows += [min(size, total - k * size) for k in range(-(-total // size))]
    return dict(enumerate(rows))


def check_complete(data_dir: Path, meta: dict[str, Any] | None = None) -> dict[int, int]:
    """Every shard dataset.json declares is on disk (arrays and manifest); returns `declared_shards`.

    A missing shard is an error (never silently fewer pairs): the message says how to finish the dataset.
    """
    data_dir = Path(data_dir)
    meta = read_meta(data_dir) if meta is None else meta
    declared = declared_shards(meta)
    done = set(finished_shards(data_dir))
    missing = [i for i in declared if i not in done]
    if missing:
        names = ", ".join(shard_stem(i) for i in missing[:3]) + (" ..." if len(missing) > 3 else "")
        raise DatasetError(f"dataset {data_dir} is incomplete: {len(missing)} of {len(declared)} declared shards "
                           f"missing ({names}); rerun the collection with the same options and --out to finish it")
    extra = sorted(done - set(declared))
    if extra:
        raise DatasetError(f"dataset {data_dir} holds {shard_stem(extra[0])} beyond the {len(declared)} shards "
                           f"its {META_FILE} declares; it mixes two collections")
    return declared


_FINITE_COLUMNS = ("x", "y", "yaw", "speed", "deviation_m")


def _read_shard_csv(path: Path, rows: int) -> pd.DataFrame:
    try:
        df = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError, ValueError) as exc:
        raise DatasetError(f"shard manifest {path} cannot be parsed: {str(exc).splitlines()[0] if str(exc) else exc!r}"
                           ) from None
    for col in ("shard", "row", "steering", "lane", "section"):
        if col not in df.columns:
            raise DatasetError(f"shard manifest {path} lacks column {col!r} (has {list(df.columns)[:8]})")
    if len(df) != rows:
        raise DatasetError(f"shard manifest {path} has {len(df)} rows, dataset.json declares {rows}; "
                           "the file is truncated")
    for col in ("steering",) + tuple(c for c in _FINITE_COLUMNS if c in df.columns):
        values = pd.to_numeric(df[col], errors="coerce").to_numpy(float)
        bad = ~np.isfinite(values) | ((np.abs(values) > 1.0 + 1e-6) if col == "steering" else False)
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            valid = "a number in [-1, 1]" if col == "steering" else "a finite number"
            raise DatasetError(f"shard manifest {path} line {k + 2}: {col} {str(df[col].iloc[k])!r} is not {valid}")
        df[col] = values
    return df


def read_manifest(data_dir: Path) -> pd.DataFrame:
    """All declared shards' manifests, checked and concatenated (columns include `shard` and `row`)."""
    data_dir = Path(data_dir)
    declared = check_complete(data_dir)
    frames = [_read_shard_csv(data_dir / f"{shard_stem(i)}.csv", n) for i, n in declared.items()]
    return pd.concat(frames, ignore_index=True)


_ARRAY_DTYPES = {"obs": np.uint8, "future": np.uint8, "steering": np.float32, "command": np.int8}


def _load_shard(path: Path, keys: tuple[str, ...], rows: int, size_px: int) -> dict[str, np.ndarray]:
    try:
        with np.load(path, allow_pickle=False) as z:
            missing = [k for k in keys if k not in z.files]
            if missing:
                raise DatasetError(f"shard {path} lacks array(s) {missing} (has {sorted(z.files)})")
            out = {k: z[k] for k in keys}
    except DatasetError:
        raise
    except (zipfile.BadZipFile, ValueError, OSError, EOFError, KeyError) as exc:
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise DatasetError(f"shard {path} cannot be read ({type(exc).__name__}: {first[:120]}); "
                           "it is truncated or not a pml_sumo shard: delete it and rerun the collection to "
                           "remake it") from None
    for k, a in out.items():
        want = _ARRAY_DTYPES.get(k)
        if want is not None and a.dtype != want:
            raise DatasetError(f"shard {path}: array {k!r} has dtype {a.dtype}, expected {np.dtype(want)}")
        if len(a) != rows:
            raise DatasetError(f"shard {path}: array {k!r} has {len(a)} rows, dataset.json declares {rows}")
        if k in ("obs", "future") and a.shape[1:] != (size_px, size_px):
            raise DatasetError(f"shard {path}: {k!r} masks are {a.shape[1:]} but dataset.json declares "
                               f"image_size_px {size_px}")
        if k == "steering":
            bad = np.flatnonzero(~np.isfinite(a) | (np.abs(a) > 1.0 + 1e-6))
            if len(bad):
                raise DatasetError(f"shard {path}: steering[{bad[0]}] = {a[bad[0]]!r} is not a number in [-1, 1]")
    return out


def load_arrays(data_dir: Path, keys: tuple[str, ...]) -> dict[str, np.ndarray]:
    """Concatenate arrays `keys` over every declared shard (no pickles; each shard checked)."""
    data_dir = Path(data_dir)
    meta = read_meta(data_dir)
    declared = check_complete(data_dir, meta)
    parts: dict[str, list[np.ndarray]] = {k: [] for k in keys}
    for i, n in declared.items():
        shard = _load_shard(data_dir / f"{shard_stem(i)}.npz", keys, n, int(meta["image_size_px"]))
        for k in keys:
            parts[k].append(shard[k])
    return {k: np.concatenate(v) for k, v in parts.items()}


def check_workers(workers: int) -> int:
    """A worker count: 0 (every core) or a positive integer."""
    if isinstance(workers, bool) or not isinstance(workers, int) or not 0 <= workers <= 512:
        raise ConfigError(f"workers={workers!r} must be 0 (every core) or a positive integer up to 512")
    return workers


def _shard_keys(meta: dict[str, Any]) -> tuple[str, ...]:
    return ("obs", "future", "steering") if meta["kind"] == "exploration_pairs" else ("obs", "steering")


def broken_shards(data_dir: Path, meta: dict[str, Any]) -> dict[int, str]:
    """Finished shards (both files present) that do not read back as `meta` declares: index -> why.

    A resumed collection collects these again instead of skipping them.
    """
    data_dir = Path(data_dir)
    declared = declared_shards(meta)
    out = {}
    for i in finished_shards(data_dir):
        if i not in declared:
            continue
        try:
            _read_shard_csv(data_dir / f"{shard_stem(i)}.csv", declared[i])
            _load_shard(data_dir / f"{shard_stem(i)}.npz", _shard_keys(meta), declared[i], int(meta["image_size_px"]))
        except DatasetError as exc:
            out[i] = str(exc)
    return out


def verify_arrays(data_dir: Path) -> None:
    """Open every declared shard's arrays and check them against dataset.json (see `load_arrays`)."""
    data_dir = Path(data_dir)
    meta = read_meta(data_dir)
    for i, n in check_complete(data_dir, meta).items():
        _load_shard(data_dir / f"{shard_stem(i)}.npz", _shard_keys(meta), n, int(meta["image_size_px"]))


def dataset_fingerprint(data_dir: Path) -> str:
    """sha256 over the finished shards' manifests and dataset.json (identifies a dataset)."""
    h = hashlib.sha256()
    data_dir = Path(data_dir)
    h.update((data_dir / META_FILE).read_bytes() if (data_dir / META_FILE).exists() else b"")
    for i in finished_shards(data_dir):
        h.update((data_dir / f"{shard_stem(i)}.csv").read_bytes())
    return h.hexdigest()[:16]


def place_split(sections: np.ndarray, holdout_fraction: float, seed: int) -> np.ndarray:
    """Boolean mask of held-out rows: whole road sections (places) are held out, not random frames."""
    if not 0.0 <= holdout_fraction < 1.0:
        raise ConfigError(f"holdout_fraction={holdout_fraction} must lie in [0, 1)")
    uniq = np.unique(sections.astype(str))
    rng = np.random.default_rng(seed)
    n_hold = int(round(holdout_fraction * len(uniq)))
    held = set(rng.choice(uniq, size=n_hold, replace=False).tolist()) if n_hold else set()
    return np.array([s in held for s in sections.astype(str)])


def shards_to_collect(out_dir: Path, meta: dict, n_shards: int, progress: bool = True) -> list[int]:
    """Indices of the shards a (resumed) collection still has to write: missing ones and finished
    ones that no longer read back (re-collected, with one line each on stderr)."""
    done = set(finished_shards(out_dir))
    for i, why in broken_shards(out_dir, meta).items():
        print(f"{why.split(';')[0]}; collecting {shard_stem(i)} again", file=sys.stderr)
        done.discard(i)
    if done and progress:
        print(f"resuming {out_dir}: {len(done)} of {n_shards} shards already collected", file=sys.stderr)
    return [i for i in range(n_shards) if i not in done]
