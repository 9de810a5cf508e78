"""Report figures from the results rows and their per-step traces.

- `trajectory_figure`: one agent on one track: the town map around the track, each lane
  variant's reference (dashed) and driven trajectory (coloured by deviation), failures marked.
- `deviation_figure`: deviation along the track, one panel per lane variant, one line per agent.
- `robustness_curve_figure`: one perturbation family: success and deviation (95 % intervals)
  against severity, one line per agent.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.figure import Figure  # not pyplot: no global registry to leak figures into

from pml_sumo.plots.town_plot import draw_town
from pml_sumo.towns.town import Town

AGENT_COLOURS = {"mp": "tab:gray", "pml": "tab:blue", "oracle-pml": "tab:green", "pml-road": "tab:purple",
                 "oracle-pml-road": "tab:olive", "pml-map": "tab:brown", "oracle-pml-map": "gold",
                 "pml-tuned": "teal", "oracle-pml-tuned": "tab:pink", "pml-straight": "tab:cyan",
                 "bc": "tab:red", "ppo": "tab:orange"}


def load_trace(results_dir: Path, row: Any):  # -> pandas.DataFrame | None

    rel = getattr(row, "trace", "") or ""
    path = Path(results_dir) / rel
    if not rel or not path.is_file():
        return None
    return pd.read_csv(path)


def trajectory_figure(town: Town, track_id: str, agent: str, rows: Any, results_dir: Path,
                      path: Path, dpi: int = 90) -> Path:
    """Trajectories of `agent` over every lane variant in `rows` (one town and track)."""
    fig = Figure(figsize=(7.5, 6.0))
    ax = fig.subplots()
    draw_town(ax, town, tracks=())
    pts = []
    sc = None
    vmax = max(float(rows["max_deviation_m"].max()) if len(rows) else 0.1, 0.1)
    for row in rows.sort_values("lane").itertuples():
        v = town.variant(track_id, int(row.lane))
        ref = v.centreline_xyz
        ax.plot(ref[:, 0], ref[:, 1], "--", color="tab:orange", lw=0.7, zorder=8)
        pts.append(ref[:, :2])
        trace = load_trace(results_dir, row)
        if trace is None or not len(trace):
            continue
        x, y, dev = (trace[c].to_numpy() for c in ("x_m", "y_m", "deviation_m"))
        sc = ax.scatter(x, y, c=dev, cmap="viridis", s=3, zorder=9, vmin=0.0, vmax=vmax)
        ax.plot(x[:1], y[:1], "o", color="tab:green", ms=4, zorder=10)
        if not row.success:
            ax.plot(x[-1:], y[-1:], "x", color="red", ms=9, mew=2, zorder=11)
            ax.annotate(str(row.outcome), (x[-1], y[-1]), fontsize=7, color="red", zorder=11,
                        xytext=(4, 4), textcoords="offset points")
        pts.append(np.stack([x, y], axis=1))
    if pts:
        allp = np.concatenate(pts)
        lo, hi = np.nanmin(allp, axis=0), np.nanmax(allp, axis=0)
        pad = 0.08 * float(np.max(hi - lo)) + 15.0
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
    if sc is not None:
        fig.colorbar(sc, ax=ax, label="deviation [m]", shrink=0.8)
    n_ok = int(rows["success"].sum())
    ax.set_title(f"{town.name} track {track_id}, agent {agent}: {n_ok}/{len(rows)} success, "
                 f"mean deviation {rows['mean_deviation_m'].mean():.3f} m", fontsize=9)
    return _save(fig, path, dpi)


def deviation_figure(town_name: str, track_id: str, rows: Any, results_dir: Path, path: Path,
                     max_deviation_m: float = 2.0, dpi: int = 90) -> Path:
    """Deviation over progress, one panel per lane variant, one line per agent."""
    lanes = sorted(int(v) for v in rows["lane"].unique())
    fig = Figure(figsize=(8.0, 1.9 * len(lanes) + 0.6))
    axes = fig.subplots(len(lanes), 1, sharex=True, squeeze=False)
    for ax, lane in zip(axes[:, 0], lanes):
        for row in rows[rows["lane"] == lane].sort_values("agent").itertuples():
            trace = load_trace(results_dir, row)
            if trace is None or not len(trace):
                continue
            ax.plot(trace["progress_m"] + float(row.start_offset_m), trace["deviation_m"],
                    lw=0.9, color=AGENT_COLOURS.get(row.agent), label=f"{row.agent} ({row.outcome})")
        ax.axhline(max_deviation_m, color="red", lw=0.6, ls=":")
        ax.set_ylabel(f"lane {lane}\ndev. [m]", fontsize=8)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, loc="upper right")
    axes[-1, 0].set_xlabel("progress along the track [m]")
    fig.suptitle(f"{town_name} track {track_id}: deviation from the lane centre", fontsize=10)
    return _save(fig, path, dpi)


def robustness_curve_figure(curves: Any, family: str, path: Path, title: str = "", dpi: int = 90) -> Path:
    """Success and average deviation against severity for one family (rows of
    `eval.tables.robustness_curves` of one dynamics), one line per agent, 95 % intervals shaded."""
    fig = Figure(figsize=(9.0, 3.4))
    ax_s, ax_d = fig.subplots(1, 2)
    g = curves[curves["family"] == family]
    for agent, ga in g.groupby("agent", sort=False):
        ga = ga.sort_values("severity")
        x = ga["severity"].to_numpy()
        colour = AGENT_COLOURS.get(agent)
        ax_s.plot(x, ga["success_pct"], "o-", color=colour, label=agent, lw=1.2, ms=3)
        ax_s.fill_between(x, ga["success_lo_pct"], ga["success_hi_pct"], color=colour, alpha=0.15)
        ax_d.plot(x, ga["avg_deviation_m"], "o-", color=colour, label=agent, lw=1.2, ms=3)
        ax_d.fill_between(x, ga["deviation_lo_m"], ga["deviation_hi_m"], color=colour, alpha=0.15)
    ax_s.set_ylim(-3, 103)
    ax_s.set_ylabel("success [%]")
    ax_d.set_ylabel("average deviation [m]")
    for ax in (ax_s, ax_d):
        ax.set_xlabel("severity (0 = baseline)")
        ax.set_xticks(range(0, 6))
        ax.grid(alpha=0.3)
    ax_s.legend(fontsize=7, loc="lower left")
    fig.suptitle(title or f"robustness: {family}", fontsize=10)
    return _save(fig, path, dpi)


def _save(fig: Any, path: Path, dpi: int) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    return path
