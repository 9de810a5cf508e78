"""The road ahead as the camera sees it: cross-section and curvature estimated from one road mask.

A camera agent has no map: what it knows of the road comes from its mask. Each image row of a
pitched pinhole camera sees a ground line at one forward distance; on the rows between
`near_m` and `far_m` ahead, the run of road pixels holding the ego (or nearest to it) gives the
road's left and right edges in metres (the camera's ground points). From them:
- the road's width, and so its lanes (`nominal_lane_width_m` apart; on one carriageway of a
  two-way road, the right half of them run the ego's way, right-hand traffic; where another run
  of road lies beyond a gap on the left, the ego's run is one carriageway and all its lanes are
  the ego's direction, the other run the oncoming one);
- the ego's lane (the one under the camera's axis) and its centre's lateral offset;
- the curvature of the road ahead: the quadratic term of a least-squares fit of the visible
  edge(s) over distance (a heading error only tilts the line; the curve bends it).
The result is a `CrossSection` and a curvature, the keys of a synthetic preference
(`pml_sumo.views.preferences.cross_section_view`): the paper's rule (one target image, compared
by SSIM) without a map.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pml_sumo.errors import ConfigError
from pml_sumo.views.cross_section import CrossSection

NOMINAL_LANE_WIDTH_M = 3.5


@dataclass(frozen=True)
class RoadEstimate:
    """What one mask shows of the road: `section` (None where too little road edge was seen),
    `curvature_1pm` of the ego lane ahead (left positive), the ego lane centre's lateral offset
    `centre_offset_m` at the camera (left positive) and the number of rows that gave an edge."""

    section: CrossSection | None
    curvature_1pm: float
    centre_offset_m: float
    rows_used: int


@dataclass(frozen=True)
class MaskRoadConfig:
    """near_m / far_m: ground distances ahead of the rear axle whose rows are read; min_rows:
    fewer rows with an edge give no estimate; nominal_lane_width_m: lanes per road width;
    max_curvature_1pm: estimates beyond it are clipped (a turn at a junction, not a bend)."""

    near_m: float = 4.0
    far_m: float = 30.0
    min_rows: int = 4
    nominal_lane_width_m: float = NOMINAL_LANE_WIDTH_M
    max_lanes: int = 6
    max_curvature_1pm: float = 0.08

    def __post_init__(self) -> None:
        if not 0.0 < self.near_m < self.far_m:
            raise ConfigError(f"near_m={self.near_m}, far_m={self.far_m}: need 0 < near_m < far_m")
        if self.min_rows < 3:
            raise ConfigError(f"min_rows={self.min_rows} must be >= 3 (a quadratic fit)")
        if not 2.0 <= self.nominal_lane_width_m <= 6.0:
            raise ConfigError(f"nominal_lane_width_m={self.nominal_lane_width_m} must lie in 2..6 m")


class MaskRoadEstimator:
    """Estimates `RoadEstimate`s from masks `(H, W)` of one camera (`renderers.camera.Camera`)."""

    def __init__(self, camera: object, config: MaskRoadConfig | None = None) -> None:
        self.config = config or MaskRoadConfig()
        h, w = camera.shape
        self.width_px = w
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

    def _edges(self, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, bool]:
        """Per read row: right and left edge (m, nan where the run reaches the image border) of the
        run of road holding (or nearest to) the camera axis; whether road lies beyond a gap left of it."""
        road = np.asarray(mask)[self.rows] > 0                    # (R, W)
        w = self.width_px
        right = np.full(len(self.rows), np.nan)
        left = np.full(len(self.rows), np.nan)
        beyond = 0
        for i, row in enumerate(road):
            cols = np.flatnonzero(row)
            if len(cols) == 0:
                continue
            breaks = np.flatnonzero(np.diff(cols) > 1)
            starts = np.concatenate([[cols[0]], cols[breaks + 1]])
            ends = np.concatenate([cols[breaks], [cols[-1]]])
            inside = np.flatnonzero((starts <= self.centre_u) & (self.centre_u <= ends))
            k = int(inside[0]) if len(inside) else int(np.argmin(np.minimum(np.abs(starts - self.centre_u),
                                                                             np.abs(ends - self.centre_u))))
            if starts[k] > 0:
                left[i] = self.lateral_m[i, starts[k]]
            if ends[k] < w - 1:
                right[i] = self.lateral_m[i, ends[k] + 1]
            beyond += k > 0
        return right, left, self.x_m, beyond >= max(2, len(self.rows) // 4)

    def estimate(self, mask: np.ndarray) -> RoadEstimate:
        cfg = self.config
        right, left, x, divided = self._edges(mask)
        both = np.isfinite(right) & np.isfinite(left)
        if both.sum() < 2:
            return RoadEstimate(None, 0.0, 0.0, int(np.isfinite(right).sum() + np.isfinite(left).sum()))
        width = float(np.median((left - right)[both]))
        n = int(np.clip(round(width / cfg.nominal_lane_width_m), 1, cfg.max_lanes))
        lane_w = float(np.clip(width / n, 2.5, 5.5))
        # the ego's lane position from the nearest rows that see both edges (right edge is negative)
        near = np.flatnonzero(both)[-3:]
        from_right_m = float(np.median(-right[near]))
        k = int(np.clip(np.floor(from_right_m / lane_w), 0, n - 1))
        # the ego's lane and those right of it run its way; of a two-way road, at least the right half
        n_own = n if (divided or n == 1) else max(n // 2, k + 1)
        # the ego lane's centre line, from whichever edges are seen
        centre = np.where(np.isfinite(right), right + lane_w * (k + 0.5), left - lane_w * (n - k - 0.5))
        seen = np.isfinite(centre)
        if seen.sum() < cfg.min_rows:
            curvature = 0.0
        else:
            _, _, c2 = np.polynomial.polynomial.polyfit(x[seen], centre[seen], 2)
            curvature = float(np.clip(2.0 * c2, -cfg.max_curvature_1pm, cfg.max_curvature_1pm))
        directions = tuple([1] * n_own + [-1] * (n - n_own))
        if divided and n_own == n:   # the oncoming carriageway beyond the median is not modelled
            directions = tuple([1] * n)
        section = CrossSection(tuple([round(round(lane_w / 0.05) * 0.05, 3)] * n), directions, tuple([0.0] * n), k)
        offset = float(np.median(centre[near])) if np.isfinite(centre[near]).any() else 0.0
        return RoadEstimate(section, curvature, offset, int(seen.sum()))
