"""Matplotlib figure of one driven episode: the trajectory over the town map, and its deviation."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure  # not pyplot: no global registry to leak figures into

from pml_sumo.plots.town_plot import draw_town
from pml_sumo.towns.town import Town


def save_trajectory_png(town: Town, centreline_xyz: np.ndarray, records: Any, title: str,
                        path: str | Path, dpi: int = 150) -> Path:
    """Write a PNG: map around the reference (dashed) and trajectory (coloured by deviation),
    beside deviation over progress. `records`: one ego's rows of the per-step records table."""


    ref = np.asarray(centreline_xyz, dtype=float)
    x, y = records["x_m"].to_numpy(), records["y_m"].to_numpy()
    dev = records["deviation_m"].to_numpy()
    fig = Figure(figsize=(12, 5.5))
    ax_map, ax_dev = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.3, 1.0]})
    draw_town(ax_map, town, tracks=())
    ax_map.plot(ref[:, 0], ref[:, 1], "--", color="tab:orange", lw=0.8, zorder=8, label="reference")
    sc = ax_map.scatter(x, y, c=dev, cmap="viridis", s=4, zorder=7,
                        vmin=0.0, vmax=max(float(np.nanmax(dev)) if len(dev) else 0.1, 0.1))
    ax_map.plot(x[:1], y[:1], "o", color="tab:green", zorder=8, label="start")
    ax_map.plot(ref[-1:, 0], ref[-1:, 1], "*", color="tab:red", ms=10, zorder=8, label="track end")
    pts = np.concatenate([ref[:, :2], np.stack([x, y], axis=1)])
    lo, hi = np.nanmin(pts, axis=0), np.nanmax(pts, axis=0)
    pad = 0.1 * float(np.max(hi - lo)) + 20.0
    ax_map.set_xlim(lo[0] - pad, hi[0] + pad)
    ax_map.set_ylim(lo[1] - pad, hi[1] + pad)
    ax_map.legend(loc="best", fontsize=7)
    fig.colorbar(sc, ax=ax_map, label="deviation [m]", shrink=0.8)
    ax_dev.plot(records["progress_m"].to_numpy(), dev, lw=1.0)
    ax_dev.set_xlabel("progress along the track [m]")
    ax_dev.set_ylabel("deviation from the reference [m]")
    ax_dev.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    return path
