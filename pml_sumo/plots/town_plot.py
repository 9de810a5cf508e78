"""Matplotlib drawings of a town: lanes, junctions, bridges, display polygons and tracks."""
from __future__ import annotations

from pathlib import Path
from typing import Any, Iterable

import numpy as np
from matplotlib.figure import Figure  # not pyplot: no global registry to leak figures into
from matplotlib.patches import Polygon as MplPolygon
from shapely.geometry import LineString, Polygon

from pml_sumo.towns.town import Town

TRACK_COLOURS = {"A": "tab:green", "B": "tab:orange", "C": "tab:red", "J": "tab:purple"}
BRIDGE_MIN_Z_M = 0.5


def _lane_polygon(shape: np.ndarray, width_m: float) -> Any:
    if len(shape) < 2:
        return None
    return LineString(shape[:, :2]).buffer(width_m / 2.0, cap_style="flat", join_style="round")


def draw_town(ax: Any, town: Town, tracks: Iterable[str] | None = (), label_tracks: bool = True) -> None:
    """Draw the road network of `town` on a matplotlib axis (equal aspect, metres)."""
    for _pid, ptype, pts in town.polygons:
        ax.add_patch(MplPolygon(pts, closed=True, facecolor="#9cc3e6" if ptype == "water" else "#dddddd",
                                edgecolor="none", zorder=0))
    for node in town.net.getNodes():
        shape = node.getShape()
        if len(shape) >= 3:
            ax.add_patch(MplPolygon(np.asarray(shape)[:, :2], closed=True, facecolor="#555555",
                                    edgecolor="none", zorder=1))
    for edge in town.net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            shape = np.asarray(lane.getShape3D(), dtype=float)
            poly = _lane_polygon(shape, lane.getWidth())
            if poly is None or poly.is_empty:
                continue
            for geom in getattr(poly, "geoms", [poly]):
                ax.add_patch(MplPolygon(np.asarray(geom.exterior.coords), closed=True, facecolor="#555555",
                                        edgecolor="none", zorder=2))
            for deck in bridge_decks(town, shape):
                deck_poly = _lane_polygon(deck, lane.getWidth() + 1.0)
                for geom in getattr(deck_poly, "geoms", [deck_poly]):
                    ax.add_patch(MplPolygon(np.asarray(geom.exterior.coords), closed=True, facecolor="#8d6e63",
                                            edgecolor="black", lw=0.5, zorder=2.5))
    for track_id in (town.tracks if tracks is None else tracks):
        track = town.track(track_id)
        colour = TRACK_COLOURS.get(track_id[:1], "tab:blue")
        for v in track.variants:
            c = v.centreline_xyz
            ax.plot(c[:, 0], c[:, 1], color=colour, lw=1.2, zorder=3)
            ax.annotate("", xy=c[-1, :2], xytext=c[max(len(c) - 8, 0), :2], zorder=4,
                        arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.2))
            if label_tracks:
                ax.text(c[0, 0], c[0, 1], v.name, fontsize=6, color=colour, zorder=5,
                        bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.7))
    xmin, ymin, xmax, ymax = town.bounds_xy()
    pad = 0.04 * max(xmax - xmin, ymax - ymin)
    ax.set_xlim(xmin - pad, xmax + pad)
    ax.set_ylim(ymin - pad, ymax + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def bridge_decks(town: Town, shape: np.ndarray) -> list[np.ndarray]:
    """Pieces of a lane shape raised above its ends by more than 0.5 m that cross water."""
    ground = float(min(shape[0, 2], shape[-1, 2]))
    raised = shape[:, 2] - ground > BRIDGE_MIN_Z_M
    water = [Polygon(p) for _i, t, p in town.polygons if t == "water"]
    decks, start = [], None
    for i, r in enumerate(np.append(raised, False)):
        if r and start is None:
            start = i
        elif not r and start is not None:
            piece = shape[start:i]
            if len(piece) >= 2 and any(w.intersects(LineString(piece[:, :2])) for w in water):
                decks.append(piece)
            start = None
    return decks


def save_town_png(town: Town, path: str | Path, tracks: Iterable[str] | None = None, dpi: int = 150) -> Path:
    """Write a PNG of the town with its tracks (all by default)."""

    xmin, ymin, xmax, ymax = town.bounds_xy()
    aspect = (ymax - ymin) / max(xmax - xmin, 1.0)
    fig = Figure(figsize=(8, max(3.0, min(8 * aspect, 10))))
    ax = fig.subplots()
    draw_town(ax, town, tracks)
    ax.set_title(f"{town.name}: {len(town.tracks)} tracks "
                 f"({', '.join(f'{t}={len(tr.variants)}' for t, tr in town.tracks.items())})")
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    return path
