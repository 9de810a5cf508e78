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

from pml_sumo.driving._projection_kernel import project_near_hint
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


POOL_MAX_VERTICES = 500_000   # a tracker keeps every path it has packed up to this many vertices (about 32 MB)


class ProgressTracker:
    """Windowed nearest-point search for a batch of points, row `i` on `paths[i]`.

    The distinct paths are packed into flat arrays (one block per path), so a whole batch is
    projected with a handful of vectorised operations. Paths given to `reassigned` are appended
    to the packing (amortised, arrays grow by doubling) and kept, so rows going back to a known
    path cost nothing; past `POOL_MAX_VERTICES` (or four times the rows' own vertices, if more)
    the packing starts again from the rows' paths.
    """

    _FIELDS = ("ax", "ay", "abx", "aby", "inv_len2", "s", "seg_len", "s_global")
    DEFAULT_WINDOW_M = 6.0

    def __init__(self, paths: Sequence[ReferencePath], window_m: float = DEFAULT_WINDOW_M,
                 pool: Sequence[ReferencePath] = ()) -> None:
        if not (math.isfinite(window_m) and window_m > 0.0):
            raise ConfigError(f"window_m must be positive and finite, got {window_m!r}")
        if not paths:
            raise ConfigError("a ProgressTracker needs at least one path")
        self.window_m = window_m
        self._clear()
        self._pack(list(pool) + list(paths))
        self._set_rows(tuple(paths))

    # -- packing ------------------------------------------------------------------------------
    def _clear(self) -> None:
        """An empty packing."""
        self._block: dict[int, int] = {}
        self._distinct: list[ReferencePath] = []
        self._gaps: list[np.ndarray] = []          # per block: its vertex gaps (vertex k to k + 1), sorted
        self._median_bounds = np.zeros((0, 2))     # per block: lower and upper median of its gaps
        self._gap_counts = np.zeros(0, dtype=np.intp)
        self._levels: dict[int, np.ndarray] = {}   # window half h -> per block (count, last, first) (`_level`)
        self._block_first = np.zeros(0, dtype=np.intp)
        self._block_sizes = np.zeros(0, dtype=np.intp)
        self._block_gap = 0.0
        self._buf = np.zeros((len(self._FIELDS), 0))
        self._n_vertices = 0

    def _pack(self, paths: Sequence[ReferencePath]) -> None:
        """Append the blocks of the paths not packed yet."""
        new: list[ReferencePath] = []
        for p in paths:
            if id(p) not in self._block:
                self._block[id(p)] = len(self._distinct) + len(new)
                new.append(p)
        if not new:
            return
        sizes = np.array([len(p.s_m) for p in new], dtype=np.intp)
        total = int(sizes.sum())
        v0 = self._n_vertices
        if v0 + total > self._buf.shape[1]:
            grown = np.empty((len(self._FIELDS), max(2 * self._buf.shape[1], v0 + total)))
            grown[:, :v0] = self._buf[:, :v0]
            self._buf = grown
        start = v0 + np.concatenate([[0], np.cumsum(sizes)[:-1]])  # first vertex of each new block
        buf = self._buf
        first_block = len(self._distinct)
        bounds = []
        for p, a in zip(new, start.tolist()):
            n = len(p.s_m)
            pts, s = p.xyz_m[:, :2], p.s_m
            # segment k runs from vertex k to k + 1; the last vertex of a block starts a dummy one
            ab = np.diff(pts, axis=0, append=pts[-1:])
            buf[0, a:a + n], buf[1, a:a + n] = pts[:, 0], pts[:, 1]
            buf[2, a:a + n], buf[3, a:a + n] = ab[:, 0], ab[:, 1]
            buf[4, a:a + n] = 1.0 / np.maximum(ab[:, 0] ** 2 + ab[:, 1] ** 2, 1e-12)
            buf[5, a:a + n] = s
            buf[6, a:a + n] = np.diff(s, append=s[-1:])
            g = np.sort(np.diff(s))
            self._gaps.append(g)
            bounds.append((g[(len(g) - 1) // 2], g[len(g) // 2]))
        self._distinct += new
        self._n_vertices = v0 + total
        self._block_first = np.concatenate([self._block_first, start]).astype(np.intp)
        self._block_sizes = np.concatenate([self._block_sizes, sizes]).astype(np.intp)
        self._median_bounds = np.concatenate([self._median_bounds, np.array(bounds, dtype=float)])
        self._gap_counts = np.concatenate([self._gap_counts, sizes - 1]).astype(np.intp)
        # arc length made increasing across blocks, for one vectorised searchsorted
        gap = float(max(p.length_m for p in new)) + 1.0
        if gap > self._block_gap:   # a longer path: every block's offset changes
            self._block_gap = gap
            self._set_global(0)
        else:
            self._set_global(first_block)
        self._views()

    def _set_global(self, first_block: int) -> None:
        for b in range(first_block, len(self._distinct)):
            a, n = int(self._block_first[b]), int(self._block_sizes[b])
            self._buf[7, a:a + n] = self._buf[5, a:a + n] + b * self._block_gap

    def _views(self) -> None:
        v = self._n_vertices
        (self._ax, self._ay, self._abx, self._aby, self._inv_len2, self._s, self._seg_len,
         self._s_global) = (self._buf[i, :v] for i in range(len(self._FIELDS)))

    def _set_rows(self, paths: tuple[ReferencePath, ...]) -> None:
        """Point the rows at their paths' blocks; the search window follows the rows' vertex spacing."""
        self.paths = paths
        rows = np.array([self._block[id(p)] for p in paths], dtype=np.intp)
        start, sizes = self._block_first, self._block_sizes
        self._row_block = rows  # (B,)
        self._all_rows = np.arange(len(paths))  # (B,) (do not modify)
        self._row_first = start[rows]  # (B,) first vertex of the row's block
        self._row_last_seg = start[rows] + sizes[rows] - 2  # (B,) last real segment
        self._length = np.array([p.length_m for p in paths])  # (B,)
        half = self._window_half(np.flatnonzero(np.bincount(rows, minlength=len(self._distinct))))   # distinct blocks
        self._offsets = np.arange(-half, half + 1, dtype=np.intp)  # (W,)

    def _half(self, spacing: float) -> int:
        return int(math.ceil(self.window_m / max(spacing, 1e-3)))

    def _window_half(self, used: np.ndarray) -> int:
        """`_half` of the median of the vertex gaps of the `used` blocks' paths (each path once),
        without sorting them all: the median lies between the least lower and the greatest upper
        median of the paths, and for each window size between, counts per path tell on which side
        of it the median falls (`_level`)."""
        h_max = self._half(self._median_bounds[used, 0].min())
        h_min = self._half(self._median_bounds[used, 1].max())   # half(median) lies in [h_min, h_max]
        half = h_min
        if h_min == h_max:
            return half
        n = int(self._gap_counts[used].sum())
        k1, k2 = (n - 1) // 2, n // 2   # the median: the mean of these order statistics (0-based)
        for h in range(h_min + 1, h_max + 1):
            level = self._level(h)[used]
            count = int(level[:, 0].sum())   # gaps g with half(g) >= h: the `count` smallest
            if count >= k2 + 1:
                reached = True
            elif count <= k1:
                reached = False
            else:   # one order statistic on either side: the median is their mean, as numpy takes it
                reached = self._half((level[:, 1].max() + level[:, 2].min()) / 2) >= h
            if not reached:
                break
            half = h
        return half

    def _level(self, h: int) -> np.ndarray:
        """Per block `(count, largest, smallest)`: how many of its gaps g have `_half(g) >= h`, the
        largest of those (-inf if none) and the smallest of the others (+inf if none)."""
        have = self._levels.get(h)
        done = 0 if have is None else len(have)
        if done < len(self._gaps):
            rows = []
            for g in self._gaps[done:]:
                halves = np.ceil(self.window_m / np.maximum(g, 1e-3))   # non-increasing along the sorted gaps
                c = int(np.searchsorted(-halves, -h, side="right"))
                rows.append((c, g[c - 1] if c else -np.inf, g[c] if c < len(g) else np.inf))
            new = np.array(rows, dtype=float).reshape(-1, 3)
            have = new if have is None else np.concatenate([have, new])
            self._levels[h] = have
        return have

    def reassigned(self, rows: Sequence[int], paths: Sequence[ReferencePath]) -> ProgressTracker:
        """The tracker with `rows` on `paths` (projections as a fresh `ProgressTracker` of the new
        rows gives): this one, re-pointed, with the new paths packed beside the old ones (the
        packing starts again from the rows' paths when it has grown too large)."""
        new = list(self.paths)
        for r, p in zip(rows, paths):
            new[int(r)] = p
        fresh = [p for p in paths if id(p) not in self._block]
        if fresh:
            added = sum(len(p.s_m) for p in {id(p): p for p in fresh}.values())
            own = sum(len(p.s_m) for p in {id(p): p for p in new}.values())
            if self._n_vertices + added > max(POOL_MAX_VERTICES, 4 * own):
                self._clear()
            self._pack(new)
        self._set_rows(tuple(new))
        return self

    @property
    def lengths_m(self) -> np.ndarray:
        """Track length of each row `(B,)`."""
        return self._length

    def _rows(self, rows: np.ndarray | None) -> np.ndarray:
        return self._all_rows if rows is None else np.asarray(rows, dtype=np.intp)

    def _segment_at(self, s_m: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """Flat index of the segment containing arc length `s_m` on each row's path (clamped)."""
        key = np.asarray(s_m, dtype=float) + self._row_block[rows] * self._block_gap
        k = np.searchsorted(self._s_global, key, side="right") - 1
        return np.minimum(np.maximum(k, self._row_first[rows]), self._row_last_seg[rows])   # np.clip, faster

    def project(self, xy_m: np.ndarray, hint_s_m: np.ndarray,
                rows: np.ndarray | None = None) -> Projection:
        """Project `xy_m (B, 2)` onto the rows' paths near `hint_s_m (B,)`.

        rows: optional indices selecting which tracker rows the points belong to (default all).
        """
        xy_m = np.asarray(xy_m, dtype=float)
        rows = self._rows(rows)
        if xy_m.shape != (len(rows), 2):
            raise ConfigError(f"xy_m must have shape ({len(rows)}, 2), got {xy_m.shape}")
        every = len(rows) == len(self.paths) and (rows is self._all_rows or np.array_equal(rows, self._all_rows))
        block, first, last = ((self._row_block, self._row_first, self._row_last_seg) if every else
                              (self._row_block[rows], self._row_first[rows], self._row_last_seg[rows]))
        dev, s_m, offset = project_near_hint(
            xy_m, np.ascontiguousarray(hint_s_m, dtype=float).reshape(-1), block, self._block_gap, self._s_global,
            first, last, len(self._offsets) // 2, self._ax, self._ay, self._abx, self._aby, self._inv_len2, self._s,
            self._seg_len)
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
