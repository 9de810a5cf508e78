"""Reference centrelines of tracks and batched, windowed progress tracking along them.

A `ReferencePath` is a track's centreline with vertices at most `max_spacing_m` apart.
`ProgressTracker` projects a batch of points, each onto its own path, searching only the segments
within about `window_m` of a progress hint: where a track crosses or loops over itself the nearest
point is never taken from the wrong pass. 2-D (x, y), numpy plus one numba kernel for the
projection (`pml_sumo.driving._projection_kernel`); z is carried along for records and plots.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from pml_sumo.driving._projection_kernel import project_window
from pml_sumo.errors import ConfigError
from pml_sumo.utils.geometry import cumulative_length_m, dedupe_polyline, resample_polyline


@dataclass(frozen=True, eq=False)
class ReferencePath:
    """A centreline with closely spaced vertices.

    xyz_m: `(N, 3)`; s_m: `(N,)` 2-D arc length from 0 to `length_m`; heading_rad: `(N,)`
    direction of travel at each vertex (segment direction; the last repeats the previous).
    """

    xyz_m: np.ndarray
    s_m: np.ndarray
    heading_rad: np.ndarray
    length_m: float

    @classmethod
    def from_polyline(cls, points: np.ndarray, max_spacing_m: float = 0.5) -> ReferencePath:
        """Build from `(N, 2)` or `(N, 3)` points, resampled only where vertices are farther
        apart than `max_spacing_m` (a town's 0.5 m centrelines are used as they are)."""
        pts = np.asarray(points, dtype=float)
        if pts.ndim != 2 or pts.shape[1] not in (2, 3) or len(pts) < 2:
            raise ConfigError(f"a reference polyline must have shape (N>=2, 2 or 3), got {pts.shape}")
        if not np.all(np.isfinite(pts)):
            raise ConfigError("a reference polyline contains non-finite coordinates")
        if pts.shape[1] == 2:
            pts = np.concatenate([pts, np.zeros((len(pts), 1))], axis=1)
        pts = dedupe_polyline(pts)
        if len(pts) < 2:
            raise ConfigError("a reference polyline must have positive length")
        seg = np.linalg.norm(np.diff(pts[:, :2], axis=0), axis=1)
        if seg.max() > max_spacing_m * (1.0 + 1e-6):
            pts = resample_polyline(pts, max_spacing_m)
        s = cumulative_length_m(pts[:, :2])
        d = np.diff(pts[:, :2], axis=0)
        heading = np.arctan2(d[:, 1], d[:, 0])
        heading = np.concatenate([heading, heading[-1:]])
        return cls(xyz_m=pts, s_m=s, heading_rad=heading, length_m=float(s[-1]))

    @property
    def spacing_m(self) -> float:
        """Mean vertex spacing (index of a vertex near arc length s: round(s / spacing_m))."""
        return self.length_m / (len(self.s_m) - 1)

    @property
    def end_xy_m(self) -> np.ndarray:
        """Last vertex `(2,)`."""
        return self.xyz_m[-1, :2]

    def curvature_1pm(self, s_m: float, ahead_m: float = 10.0) -> float:
        """Mean signed curvature (1/m, positive = left) over the `ahead_m` after arc length `s_m`."""
        n = len(self.s_m)
        i = min(max(int(round(s_m / self.spacing_m)), 0), n - 1)
        j = min(i + max(int(round(ahead_m / self.spacing_m)), 1), n - 1)
        if j <= i:
            return 0.0
        turn = math.remainder(float(self.heading_rad[j] - self.heading_rad[i]), math.tau)
        return turn / float(self.s_m[j] - self.s_m[i])


@dataclass(frozen=True)
class Projection:
    """Result of `ProgressTracker.project`, each `(B,)`.

    deviation_m: distance to the nearest point; s_m: arc length there; offset_m: signed distance,
    positive left of the direction of travel.
    """

    deviation_m: np.ndarray
    s_m: np.ndarray
    offset_m: np.ndarray


POOL_PER_ROW, POOL_SLACK = 1, 0   # a rebuilt tracker keeps the old paths only while they are at most one per row


class ProgressTracker:
    """Windowed nearest-point search for a batch of points, row `i` on `paths[i]`.

    The distinct paths are packed into flat arrays (one block per path), so a whole batch is
    projected with a handful of vectorised operations.
    """

    def __init__(self, paths: Sequence[ReferencePath], window_m: float = 6.0,
                 pool: Sequence[ReferencePath] = ()) -> None:
        if not (math.isfinite(window_m) and window_m > 0.0):
            raise ConfigError(f"window_m must be positive and finite, got {window_m!r}")
        if not paths:
            raise ConfigError("a ProgressTracker needs at least one path")
        self.window_m = window_m
        # every distinct path packed: those of the rows and those of `pool` (paths rows may get later)
        self._block: dict[int, int] = {}
        self._distinct: list[ReferencePath] = []
        for p in list(pool) + list(paths):
            if id(p) not in self._block:
                self._block[id(p)] = len(self._distinct)
                self._distinct.append(p)
        distinct = self._distinct
        sizes = np.array([len(p.s_m) for p in distinct])
        start = np.concatenate([[0], np.cumsum(sizes)[:-1]])  # first vertex of each block
        pts = np.concatenate([p.xyz_m[:, :2] for p in distinct])  # (V, 2)
        s = np.concatenate([p.s_m for p in distinct])  # (V,)
        # segment k runs from vertex k to k + 1; the last vertex of a block starts a dummy one
        ab = np.diff(pts, axis=0, append=pts[-1:])
        ab[start[1:] - 1] = 0.0
        self._ax, self._ay = pts[:, 0].copy(), pts[:, 1].copy()
        self._abx, self._aby = ab[:, 0].copy(), ab[:, 1].copy()
        self._inv_len2 = 1.0 / np.maximum(self._abx ** 2 + self._aby ** 2, 1e-12)
        self._s = s
        self._seg_len = np.diff(s, append=s[-1:])
        self._seg_len[start[1:] - 1] = 0.0
        # arc length made increasing across blocks, for one vectorised searchsorted
        self._block_gap = float(max(p.length_m for p in distinct)) + 1.0
        block = np.repeat(np.arange(len(distinct)), sizes)
        self._s_global = s + block * self._block_gap
        self._block_first, self._block_sizes = start, sizes
        gaps = np.diff(s, append=np.nan)   # (V,) vertex k to k + 1; a block's last vertex has none
        keep = np.ones(len(s), dtype=bool)
        keep[start + sizes - 1] = False
        self._vertex_ds, self._vertex_block = gaps[keep], block[keep]
        self._set_rows(tuple(paths))

    def _set_rows(self, paths: tuple[ReferencePath, ...]) -> None:
        """Point the rows at their paths' blocks; the search window follows the rows' vertex spacing."""
        self.paths = paths
        rows = np.array([self._block[id(p)] for p in paths], dtype=np.intp)
        start, sizes = self._block_first, self._block_sizes
        self._row_block = rows  # (B,)
        self._row_first = start[rows]  # (B,) first vertex of the row's block
        self._row_last_seg = start[rows] + sizes[rows] - 2  # (B,) last real segment
        self._length = np.array([p.length_m for p in paths])  # (B,)
        used = np.zeros(len(self._distinct), dtype=bool)
        used[rows] = True
        spacing = float(np.median(self._vertex_ds[used[self._vertex_block]]))   # the rows' paths' vertex gaps
        half = int(math.ceil(self.window_m / max(spacing, 1e-3)))
        self._offsets = np.arange(-half, half + 1, dtype=np.intp)  # (W,)

    def reassigned(self, rows: Sequence[int], paths: Sequence[ReferencePath]) -> ProgressTracker:
        """The tracker with `rows` on `paths` (projections as a fresh `ProgressTracker` of the new
        rows gives): this one, re-pointed, where every path is packed already; else a new one that
        packs the old paths too, so that rows going back to a known path cost no rebuild."""
        new = list(self.paths)
        for r, p in zip(rows, paths):
            new[int(r)] = p
        if all(id(p) in self._block for p in paths):
            self._set_rows(tuple(new))
            return self
        keep = self._distinct if len(self._distinct) <= POOL_PER_ROW * len(new) + POOL_SLACK else ()
        return ProgressTracker(new, window_m=self.window_m, pool=keep)

    @property
    def lengths_m(self) -> np.ndarray:
        """Track length of each row `(B,)`."""
        return self._length

    def _rows(self, rows: np.ndarray | None) -> np.ndarray:
        return np.arange(len(self.paths)) if rows is None else np.asarray(rows, dtype=np.intp)

    def _segment_at(self, s_m: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """Flat index of the segment containing arc length `s_m` on each row's path (clamped)."""
        key = np.asarray(s_m, dtype=float) + self._row_block[rows] * self._block_gap
        k = np.searchsorted(self._s_global, key, side="right") - 1
        return np.clip(k, self._row_first[rows], self._row_last_seg[rows])

    def project(self, xy_m: np.ndarray, hint_s_m: np.ndarray,
                rows: np.ndarray | None = None) -> Projection:
        """Project `xy_m (B, 2)` onto the rows' paths near `hint_s_m (B,)`.

        rows: optional indices selecting which tracker rows the points belong to (default all).
        """
        xy_m = np.asarray(xy_m, dtype=float)
        rows = self._rows(rows)
        if xy_m.shape != (len(rows), 2):
            raise ConfigError(f"xy_m must have shape ({len(rows)}, 2), got {xy_m.shape}")
        centre = self._segment_at(hint_s_m, rows)

        dev, s_m, offset = project_window(
            np.ascontiguousarray(xy_m[:, 0]), np.ascontiguousarray(xy_m[:, 1]), centre,
            self._row_first[rows], self._row_last_seg[rows], len(self._offsets) // 2, self._ax, self._ay,
            self._abx, self._aby, self._inv_len2, self._s, self._seg_len)
        return Projection(deviation_m=dev, s_m=s_m, offset_m=offset)

    def project_numpy(self, xy_m: np.ndarray, hint_s_m: np.ndarray,
                      rows: np.ndarray | None = None) -> Projection:
        """`project` as plain numpy array operations (the reference the kernel is tested against)."""
        xy_m = np.asarray(xy_m, dtype=float)
        rows = self._rows(rows)
        centre = self._segment_at(hint_s_m, rows)
        seg = np.clip(centre[:, None] + self._offsets[None, :], self._row_first[rows, None],
                      self._row_last_seg[rows, None])  # (B, W) flat segment indices
        abx, aby = self._abx[seg], self._aby[seg]
        apx = xy_m[:, :1] - self._ax[seg]
        apy = xy_m[:, 1:] - self._ay[seg]
        t = np.clip((apx * abx + apy * aby) * self._inv_len2[seg], 0.0, 1.0)  # (B, W)
        dx, dy = apx - t * abx, apy - t * aby
        dist2 = dx * dx + dy * dy
        j = np.argmin(dist2, axis=1)  # (B,)
        r = np.arange(len(rows))
        best = seg[r, j]
        cross = abx[r, j] * apy[r, j] - aby[r, j] * apx[r, j]
        dev = np.sqrt(dist2[r, j])
        return Projection(deviation_m=dev, s_m=self._s[best] + t[r, j] * self._seg_len[best],
                          offset_m=np.where(cross >= 0.0, dev, -dev))

    def point_at(self, s_m: np.ndarray, rows: np.ndarray | None = None) -> np.ndarray:
        """Points `(B, 2)` at arc lengths `s_m (B,)` (clamped to each path's ends)."""
        rows = self._rows(rows)
        s_m = np.clip(np.asarray(s_m, dtype=float), 0.0, self._length[rows])
        k = self._segment_at(s_m, rows)
        f = np.clip((s_m - self._s[k]) / np.maximum(self._seg_len[k], 1e-12), 0.0, 1.0)
        return np.stack([self._ax[k] + f * self._abx[k], self._ay[k] + f * self._aby[k]], axis=1)
