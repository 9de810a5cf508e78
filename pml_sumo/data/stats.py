"""Dataset statistics: steering histogram in 0.1 bins, deviation spread, places and roads covered."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # files only, never a window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np
import pandas as pd

from pml_sumo.data.shards import finished_shards, read_manifest, read_meta, verify_arrays
from pml_sumo.errors import ConfigError
from pml_sumo.towns.pieces import base_edge_of


def dataset_stats(data_dir: Path) -> dict[str, Any]:
    meta = read_meta(data_dir)
    manifest = read_manifest(data_dir)
    verify_arrays(data_dir)
    if manifest.empty:
        raise ConfigError(f"dataset {data_dir} has no finished shards yet")
    a = manifest["steering"].to_numpy()
    edges = np.round(np.linspace(-1.0, 1.0, 21), 2)
    counts, _ = np.histogram(a, bins=edges)
    dev = manifest["deviation_m"].to_numpy()
    return {
        "pairs": int(len(manifest)), "shards": len(finished_shards(data_dir)),
        "image_size_px": meta.get("image_size_px"), "horizon_steps": meta.get("horizon_steps"),
        "control_period_s": meta.get("control_period_s"),
        "bin_edges": edges.tolist(), "bin_counts": counts.tolist(), "bin_shares": (counts / counts.sum()).tolist(),
        "deviation_m": {"mean": float(dev.mean()), "p50": float(np.median(dev)),
                        "p90": float(np.percentile(dev, 90)), "max": float(dev.max())},
        "sections": int(manifest["section"].nunique()), "lanes": int(manifest["lane"].nunique()),
        "road_shares": road_shares(manifest["lane"]),
    }


JUNCTIONS = "(junctions)"


def road_shares(lane_ids: Any) -> dict[str, float]:
    """Share of pairs per road (an edge with all its pieces), largest first; pairs that start on a
    junction's internal lane count under `JUNCTIONS`."""

    lanes = pd.Series(lane_ids, dtype=str)
    roads = lanes.str.rsplit("_", n=1).str[0].map(lambda e: JUNCTIONS if e.startswith(":") else base_edge_of(e))
    return {str(k): float(v) for k, v in roads.value_counts(normalize=True).items()}


def save_histogram_png(stats: dict[str, Any], path: Path) -> Path:

    edges = np.array(stats["bin_edges"])
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.bar(edges[:-1] + 0.05, 100 * np.array(stats["bin_shares"]), width=0.09)
    ax.axhline(3.0, color="tab:red", ls="--", lw=1, label="3 % floor")
    ax.set_xlabel("steering a (negative = left)")
    ax.set_ylabel("share of pairs [%]")
    ax.set_title(f"{stats['pairs']} pairs")
    ax.legend()
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
