"""Dataset statistics: steering histogram in 0.1 bins, deviation spread, places and roads covered."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.figure import Figure  # not pyplot: no global registry to leak figures into

from pml_sumo.data.corpus import is_corpus, member_dirs, read_dataset_manifest, read_dataset_meta
from pml_sumo.data.shards import finished_shards, verify_arrays
from pml_sumo.errors import ConfigError
from pml_sumo.towns.pieces import base_edge_of

LANE_WIDTH_BINS_M = (0.0, 3.0, 3.25, 3.5, 3.75, 99.0)
CURVATURE_BINS_1PM = (0.0, 0.002, 0.01, 0.03, 0.1, 99.0)   # straight, 500 m, 100 m, 33 m, 10 m radius


def dataset_stats(data_dir: Path) -> dict[str, Any]:
    """Size, steering histogram, deviation spread and spread over roads, families, lane widths, curvature."""
    meta = read_dataset_meta(data_dir)
    manifest = read_dataset_manifest(data_dir)
    folders = [folder for _, folder in member_dirs(data_dir)] if is_corpus(data_dir) else [Path(data_dir)]
    for folder in folders:
        verify_arrays(folder)
    if manifest.empty:
        raise ConfigError(f"dataset {data_dir} has no finished shards yet")
    a = manifest["steering"].to_numpy()
    edges = np.round(np.linspace(-1.0, 1.0, 21), 2)
    counts, _ = np.histogram(a, bins=edges)
    dev = manifest["deviation_m"].to_numpy()
    return {
        "pairs": int(len(manifest)), "shards": sum(len(finished_shards(f)) for f in folders),
        "image_size_px": meta.get("image_size_px"), "horizon_steps": meta.get("horizon_steps"),
        "control_period_s": meta.get("control_period_s"),
        "bin_edges": edges.tolist(), "bin_counts": counts.tolist(), "bin_shares": (counts / counts.sum()).tolist(),
        "deviation_m": {"mean": float(dev.mean()), "p50": float(np.median(dev)),
                        "p90": float(np.percentile(dev, 90)), "max": float(dev.max())},
        "sections": int(manifest["section"].nunique()), "lanes": int(manifest["lane"].nunique()),
        "road_shares": road_shares(manifest["lane"]),
        "towns": int(manifest["town"].nunique()),
        "by_role": _shares(manifest["role"]),
        "by_family": _shares(manifest["family"] + " (" + manifest["role"] + ")"),
        "by_lane_width_m": _binned(manifest, "lane_width_m", LANE_WIDTH_BINS_M, "m"),
        "by_curvature_1pm": _binned(manifest, "curvature_1pm", CURVATURE_BINS_1PM, "1/m", absolute=True),
    }


def _shares(values: pd.Series) -> dict[str, float]:
    return {str(k): float(v) for k, v in values.astype(str).value_counts(normalize=True).sort_index().items()}


def _binned(manifest: pd.DataFrame, column: str, bins: tuple[float, ...], unit: str,
            absolute: bool = False) -> dict[str, float]:
    """Share of rows per bin of `column` (`|column|` if `absolute`); empty when the dataset predates it."""
    if column not in manifest.columns:
        return {}
    v = pd.to_numeric(manifest[column], errors="coerce").to_numpy(float)
    v = np.abs(v) if absolute else v
    counts, _ = np.histogram(v[np.isfinite(v)], bins=np.asarray(bins))
    total = max(int(counts.sum()), 1)
    names = [f"{lo:g}-{hi:g} {unit}" if i < len(counts) - 1 else f">= {lo:g} {unit}"
             for i, (lo, hi) in enumerate(zip(bins[:-1], bins[1:]))]
    return {name: c / total for name, c in zip(names, counts)}


JUNCTIONS = "(junctions)"


def road_shares(lane_ids: Any) -> dict[str, float]:
    """Share of pairs per road (an edge with all its pieces), largest first; pairs that start on a
    junction's internal lane count under `JUNCTIONS`."""

    lanes = pd.Series(lane_ids, dtype=str)
    roads = lanes.str.rsplit("_", n=1).str[0].map(lambda e: JUNCTIONS if e.startswith(":") else base_edge_of(e))
    return {str(k): float(v) for k, v in roads.value_counts(normalize=True).items()}


def save_histogram_png(stats: dict[str, Any], path: Path) -> Path:

    edges = np.array(stats["bin_edges"])
    fig = Figure(figsize=(6, 3))
    ax = fig.subplots()
    ax.bar(edges[:-1] + 0.05, 100 * np.array(stats["bin_shares"]), width=0.09)
    ax.axhline(3.0, color="tab:red", ls="--", lw=1, label="3 % floor")
    ax.set_xlabel("steering a (negative = left)")
    ax.set_ylabel("share of pairs [%]")
    ax.set_title(f"{stats['pairs']} pairs")
    ax.legend()
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=120)
    return path
