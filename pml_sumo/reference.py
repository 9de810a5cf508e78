"""Reference centrelines of tracks and batched, windowed progress tracking along them.

A `ReferencePath` is a track's centreline with uniform vertex spacing, so arc length maps to a
vertex index without a search. `ProgressTracker` projects a batch of points, each onto its own
path, searching only segments within `window_m` of a progress hint: where a track crosses or
loops over itself the nearest point is never taken from the wrong pass. Pure numpy, 2-D (x, y);
z is carried along for records and plots.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from pml_sumo.errors import ConfigError
from pml_sumo.geometry import cumulative_length_m, resample_polyline

_UNIFORM_TOLERANCE = 1e-3  # relative spread of segment lengths accepted as uniform


@dataclass(frozen=True, eq=False)
class ReferencePath:
    """A centreline with uniformly spaced vertices.

    xyz_m: `(N, 3)`; s_m: `(N,)` 2-D arc length from 0 to `length_m`; heading_rad: `(N,)`
    direction of travel at each vertex (segment direction; the last repeats the previous).
    """

    xyz_m: np.ndarray
    s_m: np.ndarray
    heading_rad: np.ndarray
    length_m: float
    spacing_m: float

    @classmethod
    def from_polyline(cls, points: np.ndarray, max_spacing_m: float = 0.5) -> "ReferencePath":
        """Build from `(N, 2)` or `(N, 3)` points; resampled unless already uniform and fine."""
        pts = np.asarray(points, dtype=float)
        if pts.ndim != 2 or pts.shape[1] not in (2, 3) or len(pts) < 2:
            raise ConfigError(f"a reference polyline must have shape (N>=2, 2 or 3), got {pts.shape}")
        if not np.all(np.isfinite(pts)):
            raise ConfigError("a reference polyline contains non-finite coordinates")
        if pts.shape[1] == 2:
            pts = np.concatenate([pts, np.zeros((len(pts), 1))], axis=1)
        seg = np.linalg.norm(np.diff(pts[:, :2], axis=0), axis=1)
        uniform = (seg.min() > 0.0 and seg.max() <= max_spacing_m * (1 + _UNIFORM_TOLERANCE)
                   and seg.max() - seg.min() <= _UNIFORM_TOLERANCE * seg.max())
        if not uniform:
            pts = resample_polyline(pts, max_spacing_m)
        s = cumulative_length_m(pts[:, :2])
        if len(pts) < 2 or s[-1] <= 0.0:
            raise ConfigError("a reference polyline must have positive length")
        d = np.diff(pts[:, :2], axis=0)
        heading = np.arctan2(d[:, 1], d[:, 0])
        heading = np.concatenate([heading, heading[-1:]])
        return cls(xyz_m=pts, s_m=s, heading_rad=heading, length_m=float(s[-1]),
                   spacing_m=float(s[-1] / (len(pts) - 1)))

    @property
    def end_xy_m(self) -> np.ndarray:
        """Last vertex `(2,)`."""
        return self.xyz_m[-1, :2]


@dataclass(frozen=True)
class Projection:
    """Result of `ProgressTracker.project`, each `(B,)`.

    deviation_m: distance to the nearest point; s_m: arc length there; offset_m: signed distance,
    positive left of the direction of travel.
    """

    deviation_m: np.ndarray
    s_m: np.ndarray
    offset_m: np.ndarray


class ProgressTracker:
    """Windowed nearest-point search for a batch of points, row `i` on `paths[i]`."""

    def __init__(self, paths: Sequence[ReferencePath], window_m: float = 10.0) -> None:
        if not (math.isfinite(window_m) and window_m > 0.0):
            raise ConfigError(f"window_m must be positive and finite, got {window_m!r}")
        self.paths = tuple(paths)
        unique: dict[int, int] = {}
        for p in self.paths:
            unique.setdefault(id(p), len(unique))
        distinct = list({id(p): p for p in self.paths}.values())
        self._row_path = np.array([unique[id(p)] for p in self.paths], dtype=np.intp)  # (B,)
        n_max = max((len(p.s_m) for p in distinct), default=2)
        pts = np.empty((len(distinct), n_max + 1, 2))
        for k, p in enumerate(distinct):  # pad by repeating the last vertex
            pts[k, :len(p.s_m)] = p.xyz_m[:, :2]
            pts[k, len(p.s_m):] = p.xyz_m[-1, :2]
        # per segment, flattened over paths: start point, direction, 1 / squared length
        ab = np.diff(pts, axis=1, append=pts[:, -1:])  # (P, N_max + 1, 2), last one zero
        self._stride = n_max + 1
        self._ax, self._ay = pts[..., 0].ravel(), pts[..., 1].ravel()
        self._abx, self._aby = ab[..., 0].ravel(), ab[..., 1].ravel()
        self._inv_len2 = 1.0 / np.maximum(self._abx ** 2 + self._aby ** 2, 1e-12)
        s_pad = np.zeros((len(distinct), n_max + 1))
        for k, p in enumerate(distinct):
            s_pad[k, :len(p.s_m)] = p.s_m
            s_pad[k, len(p.s_m):] = p.s_m[-1]
        self._s = s_pad.ravel()
        self._seg_len = np.diff(s_pad, axis=1, append=s_pad[:, -1:]).ravel()
        self._spacing = np.array([p.spacing_m for p in self.paths])  # (B,)
        self._n_seg = np.array([len(p.s_m) - 1 for p in self.paths], dtype=np.intp)  # (B,)
        self._length = np.array([p.length_m for p in self.paths])  # (B,)
        half = int(math.ceil(window_m / min((p.spacing_m for p in distinct), default=1.0)))
        self._offsets = np.arange(-half, half + 1, dtype=np.intp)  # (W,)
        self.window_m = window_m

    @property
    def lengths_m(self) -> np.ndarray:
        """Track length of each row `(B,)`."""
        return self._length

    def project(self, xy_m: np.ndarray, hint_s_m: np.ndarray,
                rows: np.ndarray | None = None) -> Projection:
        """Project `xy_m (B, 2)` onto the rows' paths near `hint_s_m (B,)`.

        rows: optional indices selecting which tracker rows the points belong to (default all).
        """
        xy_m = np.asarray(xy_m, dtype=float)
        rows = np.arange(len(self.paths)) if rows is None else np.asarray(rows, dtype=np.intp)
        if xy_m.shape != (len(rows), 2):
            raise ConfigError(f"xy_m must have shape ({len(rows)}, 2), got {xy_m.shape}")
        spacing, n_seg = self._spacing[rows], self._n_seg[rows]
        centre = np.floor(np.asarray(hint_s_m, dtype=float) / spacing).astype(np.intp)
        seg = np.clip(centre[:, None] + self._offsets[None, :], 0, (n_seg - 1)[:, None])  # (B, W)
        flat = seg + (self._row_path[rows] * self._stride)[:, None]  # (B, W) into the flat arrays
        abx, aby = self._abx[flat], self._aby[flat]
        apx = xy_m[:, :1] - self._ax[flat]
        apy = xy_m[:, 1:] - self._ay[flat]
        t = np.clip((apx * abx + apy * aby) * self._inv_len2[flat], 0.0, 1.0)  # (B, W)
        dx, dy = apx - t * abx, apy - t * aby
        dist2 = dx * dx + dy * dy
        j = np.argmin(dist2, axis=1)  # (B,)
        r = np.arange(len(rows))
        best = flat[r, j]
        cross = abx[r, j] * apy[r, j] - aby[r, j] * apx[r, j]
        dev = np.sqrt(dist2[r, j])
        return Projection(deviation_m=dev, s_m=self._s[best] + t[r, j] * self._seg_len[best],
                          offset_m=np.where(cross >= 0.0, dev, -dev))

    def point_at(self, s_m: np.ndarray, rows: np.ndarray | None = None) -> np.ndarray:
        """Points `(B, 2)` at arc lengths `s_m (B,)` (clamped to each path's ends)."""
        rows = np.arange(len(self.paths)) if rows is None else np.asarray(rows, dtype=np.intp)
        spacing, n_seg = self._spacing[rows], self._n_seg[rows]
        u = np.clip(np.asarray(s_m, dtype=float) / spacing, 0.0, n_seg.astype(float))
        i = np.minimum(np.floor(u).astype(np.intp), n_seg - 1)
        f = u - i
        flat = i + self._row_path[rows] * self._stride
        x = (1.0 - f) * self._ax[flat] + f * self._ax[flat + 1]
        y = (1.0 - f) * self._ay[flat] + f * self._ay[flat + 1]
        return np.stack([x, y], axis=1)
