"""Corpora: one dataset per town (network) inside one folder, read as a single dataset, split by network.

A corpus folder holds `corpus.json` and one ordinary dataset folder per member town (see
`pml_sumo.data.shards`); shards of one network never mix with another's. Each member has a role,
`train` or `val`: validation members are whole networks no training pair comes from. The readers
here accept a plain dataset folder or a corpus folder alike, so training and statistics need not
care which they were given:

- `read_dataset_meta(dir)`: a dataset's `dataset.json`, or a corpus' shared description (members
  must agree on image size, horizon, control period, speed and camera);
- `read_dataset_manifest(dir)`: manifests with `town`, `family` and `role` columns; a corpus'
  sections are prefixed by their town, so places of two networks never share a label;
- `load_dataset_arrays(dir, keys)`, `dataset_fingerprint(dir)`, `held_out_rows(manifest, ...)`.
"""
from __future__ import annotations

import hashlib
import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from pml_sumo.data import shards
from pml_sumo.errors import ConfigError, DatasetError

CORPUS_FILE = "corpus.json"
ROLES = ("train", "val")
# what every member must share for the corpus to be one dataset
SHARED_META_KEYS = ("kind", "image_size_px", "horizon_steps", "control_period_s", "speed_kmh")


@dataclass(frozen=True)
class CorpusMember:
    """One town of a corpus: its dataset folder (relative to the corpus), town, family and role."""

    name: str
    town: str
    family: str
    role: str = "train"
    lanes: int | None = None
    lane_width_m: float | None = None

    def __post_init__(self) -> None:
        if self.role not in ROLES:
            raise ConfigError(f"corpus member {self.name!r}: role {self.role!r} is not one of {list(ROLES)}")
        if not self.name or "/" in self.name or self.name.startswith("."):
            raise ConfigError(f"corpus member name {self.name!r} must be a plain folder name")


def is_corpus(data_dir: Path) -> bool:
    return (Path(data_dir) / CORPUS_FILE).is_file()


def write_corpus(out_dir: Path, kind: str, members: list[CorpusMember], command: str = "") -> None:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    names = [m.name for m in members]
    if len(set(names)) != len(names):
        raise ConfigError(f"corpus towns must have distinct names, got {names}")
    body = {"kind": kind, "members": [asdict(m) for m in members], "command": command}
    tmp = out_dir / (CORPUS_FILE + ".tmp")
    tmp.write_text(json.dumps(body, indent=2) + "\n")
    os.replace(tmp, out_dir / CORPUS_FILE)


def read_corpus(data_dir: Path) -> tuple[str, list[CorpusMember]]:
    """`(kind, members)` of a corpus folder, checked."""
    path = Path(data_dir) / CORPUS_FILE
    try:
        body = json.loads(path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise DatasetError(f"{path} is not valid JSON ({exc}); it is truncated or was edited") from None
    if not isinstance(body, dict) or not isinstance(body.get("members"), list) or not body["members"]:
        raise DatasetError(f"{path} must hold a JSON object with a non-empty list 'members'")
    if body.get("kind") not in shards.KINDS:
        raise DatasetError(f"{path}: kind {body.get('kind')!r} is not one of {list(shards.KINDS)}")
    members = []
    for i, m in enumerate(body["members"]):
        try:
            members.append(CorpusMember(**m))
        except TypeError as exc:
            raise DatasetError(f"{path}: member {i} is malformed ({exc})") from None
    return body["kind"], members


def member_dirs(data_dir: Path) -> list[tuple[CorpusMember, Path]]:
    _, members = read_corpus(data_dir)
    return [(m, Path(data_dir) / m.name) for m in members]


def read_dataset_meta(data_dir: Path) -> dict[str, Any]:
    """`dataset.json` of a dataset, or a corpus' shared description (with `members`)."""
    if not is_corpus(data_dir):
        return shards.read_meta(data_dir)
    kind, members = read_corpus(data_dir)
    metas = [(m, shards.read_meta(Path(data_dir) / m.name)) for m in members]
    first_member, first = metas[0]
    for m, meta in metas[1:]:
        for key in SHARED_META_KEYS:
            if meta.get(key) != first.get(key):
                raise DatasetError(f"corpus {data_dir}: member {m.name!r} has {key}={meta.get(key)!r} but "
                                   f"{first_member.name!r} has {first.get(key)!r}; a corpus' towns must share it")
        cam = {k: v for k, v in (meta.get("camera") or {}).items() if k != "town"}
        cam0 = {k: v for k, v in (first.get("camera") or {}).items() if k != "town"}
        if cam != cam0:
            raise DatasetError(f"corpus {data_dir}: member {m.name!r} was collected with another camera than "
                               f"{first_member.name!r}")
    if kind != first["kind"]:
        raise DatasetError(f"corpus {data_dir} declares kind {kind!r} but its members hold {first['kind']!r}")
    camera = {k: v for k, v in (first.get("camera") or {}).items() if k != "town"}
    return {**{k: first.get(k) for k in SHARED_META_KEYS}, "camera": camera or None,
            "config": {**first["config"], "town": "corpus"},
            "members": [dict(asdict(m), pairs=_rows(meta)) for m, meta in metas]}


def _rows(meta: dict[str, Any]) -> int:
    return sum(shards.declared_shards(meta).values())


def read_dataset_manifest(data_dir: Path) -> pd.DataFrame:
    """Manifests of a dataset or of every corpus member, with `town`, `family` and `role` columns."""
    if not is_corpus(data_dir):
        df = shards.read_manifest(data_dir)
        meta = shards.read_meta(data_dir)
        if "town" not in df.columns:
            df["town"] = str(meta["config"].get("town"))
        df["family"] = "town"
        df["role"] = "train"
        return df
    frames = []
    for m, folder in member_dirs(data_dir):
        df = shards.read_manifest(folder)
        df["town"] = m.name
        df["family"] = m.family
        df["role"] = m.role
        df["section"] = m.name + "/" + df["section"].astype(str)
        if "lane_width_m" not in df.columns and m.lane_width_m is not None:
            df["lane_width_m"] = m.lane_width_m
        frames.append(df)
    return pd.concat(frames, ignore_index=True)


def load_dataset_arrays(data_dir: Path, keys: tuple[str, ...]) -> dict[str, np.ndarray]:
    """Arrays `keys` of a dataset, or of every corpus member in `corpus.json`'s order."""
    if not is_corpus(data_dir):
        return shards.load_arrays(data_dir, keys)
    parts = [shards.load_arrays(folder, keys) for _, folder in member_dirs(data_dir)]
    return {k: np.concatenate([p[k] for p in parts]) for k in keys}


def dataset_fingerprint(data_dir: Path) -> str:
    """A dataset's fingerprint, or one over `corpus.json` and every member's."""
    if not is_corpus(data_dir):
        return shards.dataset_fingerprint(data_dir)
    h = hashlib.sha256((Path(data_dir) / CORPUS_FILE).read_bytes())
    for _, folder in member_dirs(data_dir):
        h.update(shards.dataset_fingerprint(folder).encode())
    return h.hexdigest()[:16]


def held_out_rows(manifest: pd.DataFrame, holdout_fraction: float, seed: int) -> np.ndarray:
    """Boolean mask of validation rows: a corpus' `val` towns when it has any, else whole places
    (`shards.place_split` over sections; in a corpus without `val` towns, whole towns)."""
    roles = manifest["role"].astype(str).to_numpy() if "role" in manifest.columns else None
    if roles is not None and (roles == "val").any():
        return roles == "val"
    if "town" in manifest.columns and manifest["town"].nunique() > 1:
        return shards.place_split(manifest["town"].to_numpy(), holdout_fraction, seed)
    return shards.place_split(manifest["section"].to_numpy(), holdout_fraction, seed)


def corpus_summary(data_dir: Path) -> dict[str, Any]:
    """Families, networks and rows per role, for model cards."""
    meta = read_dataset_meta(data_dir)
    members = meta.get("members")
    if not members:
        return {"families": ["town"], "networks": [str(meta["config"].get("town"))]}
    return {"families": sorted({m["family"] for m in members}),
            "networks": {role: [m["name"] for m in members if m["role"] == role] for role in ROLES},
            "pairs_by_family": {f: sum(m["pairs"] for m in members if m["family"] == f)
                                for f in sorted({m["family"] for m in members})}}
