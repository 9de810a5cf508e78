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
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from pml_sumo.errors import ConfigError, ImageError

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
        idx = int(p.stem.split("_")[1])
        if (data_dir / f"{shard_stem(idx)}.csv").exists():
            out.append(idx)
    return out


def write_meta(data_dir: Path, meta: dict[str, Any]) -> None:
    data_dir = Path(data_dir)
    data_dir.mkdir(parents=True, exist_ok=True)
    tmp = data_dir / (META_FILE + ".tmp")
    tmp.write_text(json.dumps(meta, indent=2))
    os.replace(tmp, data_dir / META_FILE)


def read_meta(data_dir: Path) -> dict[str, Any]:
    path = Path(data_dir) / META_FILE
    if not path.exists():
        raise ConfigError(f"{data_dir} is not a pml_sumo dataset (no {META_FILE}); create one with `pml-sumo collect`")
    return json.loads(path.read_text())


def read_manifest(data_dir: Path) -> pd.DataFrame:
    """All finished shards' manifests, concatenated (columns include `shard` and `row`)."""
    frames = [pd.read_csv(Path(data_dir) / f"{shard_stem(i)}.csv") for i in finished_shards(data_dir)]
    if not frames:
        return pd.DataFrame()
    return pd.concat(frames, ignore_index=True)


def load_arrays(data_dir: Path, keys: tuple[str, ...]) -> dict[str, np.ndarray]:
    """Concatenate arrays `keys` over all finished shards (no pickles)."""
    parts: dict[str, list[np.ndarray]] = {k: [] for k in keys}
    for i in finished_shards(data_dir):
        with np.load(Path(data_dir) / f"{shard_stem(i)}.npz", allow_pickle=False) as z:
            for k in keys:
                if k not in z:
                    raise ImageError(f"shard {i} of {data_dir} lacks array {k!r} (has {sorted(z.files)})")
                parts[k].append(z[k])
    if not parts[keys[0]]:
        raise ConfigError(f"dataset {data_dir} has no finished shards")
    return {k: np.concatenate(v) for k, v in parts.items()}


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
