"""The road ahead as the camera sees it: edges, width and bend estimated from one road mask.

A camera agent has no map: what it knows of the road comes from its mask. Each image row of a
pitched pinhole camera sees a ground line at one forward distance; on the rows between
`near_m` and `far_m` ahead, the run of road pixels holding the ego (or nearest to it) gives the
road's left and right edges in metres (the camera's ground points). From them:
- each edge's lateral position at `near_m` ahead (a quadratic least-squares fit over the rows
  that see it: the near rows of a narrow camera often see only one edge of a wide road);
- the road's width where both edges are seen on the same rows;
- the curvature of the road ahead: the quadratic term of the fit (a heading error only tilts
  the line; the curve bends it).
`pml_sumo.agents.camera_preferences` turns these into the key of a synthetic preference
(`pml_sumo.views.preferences.cross_section_view`): the paper's rule (one target image, compared
by SSIM) without a map.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pml_sumo.errors import ConfigError


@dataclass(frozen=True)
class RoadEstimate:
    """What one mask shows of the road ahead (lateral positions left positive, metres):
    `right_m` / `left_m` the road's right and left edge at `near_m` ahead (nan where that
    edge was not seen on enough rows), `width_m` the road's width (nan unless both were seen on
    common rows), `curvature_1pm` of the road ahead (left positive; 0 where too little was seen)
    and the rows that saw each edge."""

    right_m: float
    left_m: float
    width_m: float
    curvature_1pm: float
    rows_right: int
    rows_left: int

    @property
    def seen(self) -> bool:
        return bool(np.isfinite(self.right_m) or np.isfinite(self.left_m))


@dataclass(frozen=True)
class MaskRoadConfig:
    """near_m / far_m: ground distances ahead of the rear axle whose rows are read; min_rows:
    rows an edge needs for a bend (a quadratic fit; two give a line); max_curvature_1pm:
    estimates beyond it are clipped (a turn at a junction, not a bend)."""

    near_m: float = 4.0
    far_m: float = 60.0
    min_rows: int = 4
    max_curvature_1pm: float = 0.08

    def __post_init__(self) -> None:
        if not 0.0 < self.near_m < self.far_m:
            raise ConfigError(f"near_m={self.near_m}, far_m={self.far_m}: need 0 < near_m < far_m")
        if self.min_rows < 3:
            raise ConfigError(f"min_rows={self.min_rows} must be >= 3 (a quadratic fit)")


class MaskRoadEstimator:
    """Estimates `RoadEstimate`s from masks `(H, W)` of one camera (`renderers.camera.Camera`)."""

    def __init__(self, camera: object, config: MaskRoadConfig | None = None) -> None:
        self.config = config or MaskRoadConfig()
        h, w = camera.shape
        self.width_px = w
        self.camera = camera
        # per row: forward distance of the row's ground line, and the lateral position (left +) of
        # every pixel boundary u = 0 .. W (boundary j lies between pixels j - 1 and j)
        rows, xs, lateral = [], [], []
        for v in range(h):
            uv = np.column_stack([np.arange(w + 1, dtype=float), np.full(w + 1, v + 0.5)])
            ray = camera.image_to_ground_points(uv)
            if not np.all(np.isfinite(ray)):
                continue
            x = float(np.median(ray[:, 0]))
            if not (self.config.near_m <= x <= self.config.far_m) or not np.all(np.diff(ray[:, 1]) < 0):
                continue   # above the horizon (no ground), out of range, or not left-to-right
            rows.append(v)
            xs.append(x)
            lateral.append(ray[:, 1])
        if len(rows) < self.config.min_rows:
            raise ConfigError(f"the camera sees only {len(rows)} rows of ground between {self.config.near_m} and "
                              f"{self.config.far_m} m ahead; at least {self.config.min_rows} are needed")
        self.rows = np.asarray(rows)
        self.x_m = np.asarray(xs)
        self.lateral_m = np.asarray(lateral)            # (R, W + 1)
        self.centre_u = int(np.argmin(np.abs(self.lateral_m[-1])))   # the column under the camera axis

    def edges_m(self, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Per read row: right and left edge (m, nan where the run reaches the image border) of the
        run of road holding (or nearest to) the camera axis (on a tie, the run on the left)."""
        road = np.asarray(mask)[self.rows] > 0                    # (R, W)
        r, w = road.shape
        cols = np.arange(w)
        # per row the road pixel nearest the axis column (the first of two equally near)
        nearest = np.argmin(np.where(road, np.abs(cols - self.centre_u), w + 1), axis=1)
        seen = road.any(axis=1)
        # the run around it: from the pixel after the last gap before it to the one before the next gap
        last_gap = np.maximum.accumulate(np.where(road, -1, cols), axis=1)
        next_gap = np.minimum.accumulate(np.where(road, w, cols)[:, ::-1], axis=1)[:, ::-1]
        rows = np.arange(r)
        start = last_gap[rows, nearest] + 1
        end = next_gap[rows, nearest] - 1
        left = np.where(seen & (start > 0), self.lateral_m[rows, start], np.nan)
        right = np.where(seen & (end < w - 1), self.lateral_m[rows, np.minimum(end + 1, w)], np.nan)
        return right, left

    def far_edge_points_m(self, mask: np.ndarray, min_left_m: float = 1.0) -> np.ndarray:
        """Ground points `(N, 2)` (ego frame, metres) where each image column's run of road from
        the bottom row ends (the far edge of the road ahead), of the columns whose bottom pixel is
        road and whose point lies between 0 and `far_m` ahead and more than `min_left_m` to the left."""
        road = np.asarray(mask) > 0
        h, _ = road.shape
        top = np.where(~road, np.arange(h)[:, None], -1).max(axis=0) + 1   # the run's first row
        cols = np.flatnonzero(road[-1] & (top > 0))
        if not len(cols):
            return np.zeros((0, 2))
        ground = self.camera.image_to_ground_points(np.column_stack([cols + 0.5, top[cols].astype(float)]))
        with np.errstate(invalid="ignore"):
            ok = (np.all(np.isfinite(ground), axis=1) & (ground[:, 0] > 0.0) & (ground[:, 0] < self.config.far_m)
                  & (ground[:, 1] > min_left_m))
        return ground[ok]

    def estimate(self, mask: np.ndarray, edges_m: tuple[np.ndarray, np.ndarray] | None = None) -> RoadEstimate:
        """Edges, width and bend of the road in `mask` `(H, W)` (road > 0); `edges_m`: its
        `edges_m(mask)` where already read."""
        cfg = self.config
        right, left = self.edges_m(mask) if edges_m is None else edges_m
        x = self.x_m
        fits, curvatures = {}, []
        for side, edge in (("right", right), ("left", left)):
            seen = np.isfinite(edge)
            if seen.sum() >= cfg.min_rows:        # enough rows for a bend: a quadratic fit
                c0, c1, c2 = np.polynomial.polynomial.polyfit(x[seen], edge[seen], 2)
                fits[side] = (float(c0 + c1 * cfg.near_m + c2 * cfg.near_m ** 2), int(seen.sum()))
                curvatures.append((int(seen.sum()), 2.0 * float(c2)))
            elif seen.sum() >= 2:                 # a wide road's far edge on a few rows: a line
                c0, c1 = np.polynomial.polynomial.polyfit(x[seen], edge[seen], 1)
                fits[side] = (float(c0 + c1 * cfg.near_m), int(seen.sum()))
            else:
                fits[side] = (float("nan"), int(seen.sum()))
        both = np.isfinite(right) & np.isfinite(left)
        width = float(np.median((left - right)[both])) if both.sum() >= 2 else float("nan")
        # the edge seen on more rows bends the estimate (both when equally seen)
        curvature = 0.0
        if curvatures:
            most = max(n for n, _ in curvatures)
            curvature = float(np.mean([k for n, k in curvatures if n == most]))
        curvature = float(np.clip(curvature, -cfg.max_curvature_1pm, cfg.max_curvature_1pm))
        return RoadEstimate(fits["right"][0], fits["left"][0], width, curvature, fits["right"][1], fits["left"][1])
