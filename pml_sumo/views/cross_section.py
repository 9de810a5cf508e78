"""The road's cross-section at a lane: what a preference image depends on.

Measured on a lateral line through the middle of a normal lane: the car lanes it crosses that run
parallel (same direction or oncoming), outward from the lane itself while they touch (gaps under
`CONTIGUOUS_GAP_M`), and across one median of up to `MEDIAN_MAX_M` to an oncoming carriageway.
The result is a hashable `CrossSection`, right to left: every lane's width and direction and the
gap before it, and the ego lane's place. Nothing beyond the outermost lanes is road (a kerb).

A SUMO lane index is not a cross-section: a three-lane ramp's lane 2 and a four-lane highway's
lane 2 see different roads, and a lane that SUMO numbers 0 may have a parallel ramp beside it.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely

from pml_sumo.errors import ConfigError, NetworkFileError

CONTIGUOUS_GAP_M = 0.5     # lanes closer than this touch (lane borders meet)
MEDIAN_MAX_M = 15.0        # an oncoming carriageway this far from the inner border is part of the road
PARALLEL_COS = float(np.cos(np.radians(25.0)))
SEARCH_HALF_WIDTH_M = 40.0
WIDTH_STEP_M = 0.05        # key resolution of lane widths
GAP_STEP_M = 0.25          # key resolution of gaps (medians)


def _quantise(value_m: float, step_m: float) -> float:
    return round(round(float(value_m) / step_m) * step_m, 3)


@dataclass(frozen=True)
class CrossSection:
    """A road cross-section, lanes listed right to left (seen in the ego's direction).

    widths_m: width of each lane; directions: +1 the ego's direction, -1 oncoming; gaps_m: the gap
    before each lane (from the previous lane's border; 0 for the first and for touching lanes);
    ego: index of the ego's lane in the lists.
    """

    widths_m: tuple[float, ...]
    directions: tuple[int, ...]
    gaps_m: tuple[float, ...]
    ego: int

    def __post_init__(self) -> None:
        n = len(self.widths_m)
        if n == 0 or len(self.directions) != n or len(self.gaps_m) != n:
            raise ConfigError(f"a cross-section needs one width, direction and gap per lane, got "
                              f"{len(self.widths_m)}, {len(self.directions)}, {len(self.gaps_m)}")
        if not 0 <= self.ego < n or self.directions[self.ego] != 1:
            raise ConfigError(f"cross-section ego index {self.ego} must name a lane of direction +1 in 0..{n - 1}")
        if any(not 0.5 <= w <= 10.0 for w in self.widths_m):
            raise ConfigError(f"lane widths {self.widths_m} must lie in 0.5..10 m")
        if any(d not in (1, -1) for d in self.directions):
            raise ConfigError(f"lane directions {self.directions} must be +1 or -1")

    @classmethod
    def simple(cls, widths_m: tuple[float, ...], position: int, oncoming_widths_m: tuple[float, ...] = (),
               median_m: float = 0.0) -> CrossSection:
        """Lanes in the ego's direction (right to left), its position among them, then oncoming
        lanes (nearest first) beyond a median (0: a shared centre line)."""
        w = tuple(_quantise(x, WIDTH_STEP_M) for x in widths_m) + \
            tuple(_quantise(x, WIDTH_STEP_M) for x in oncoming_widths_m)
        gaps = [0.0] * len(w)
        if oncoming_widths_m:
            gaps[len(widths_m)] = _quantise(median_m, GAP_STEP_M)
        return cls(w, (1,) * len(widths_m) + (-1,) * len(oncoming_widths_m), tuple(gaps), int(position))

    # -- what a user reads ------------------------------------------------------------------------
    @property
    def own_lanes(self) -> list[int]:
        """Indices of the contiguous run of lanes in the ego's direction that holds the ego."""
        lo = hi = self.ego
        while lo > 0 and self.directions[lo - 1] == 1 and self.gaps_m[lo] == 0.0:
            lo -= 1
        while hi + 1 < len(self.widths_m) and self.directions[hi + 1] == 1 and self.gaps_m[hi + 1] == 0.0:
            hi += 1
        return list(range(lo, hi + 1))

    @property
    def position(self) -> int:
        """The ego lane's position among the lanes in its direction, 0 = rightmost."""
        return self.own_lanes.index(self.ego)

    @property
    def n_lanes(self) -> int:
        return len(self.own_lanes)

    def centre_offsets_m(self) -> np.ndarray:
        """Lateral offset `(L,)` of each lane's centre from the ego lane's centre (left positive)."""
        w, g = np.asarray(self.widths_m), np.asarray(self.gaps_m)
        right = np.concatenate([[0.0], np.cumsum(w[:-1])]) + np.cumsum(g)   # right border of each lane
        centre = right + w / 2.0
        return centre - centre[self.ego]

    def label(self) -> str:
        """Short text: lanes and widths, position, and what lies to the left."""
        own = self.own_lanes
        widths = "/".join(f"{self.widths_m[i]:g}" for i in own)
        oncoming = [i for i in range(len(self.widths_m)) if self.directions[i] == -1]
        if oncoming:
            gap = max(self.gaps_m[i] for i in oncoming)
            beside = f"{len(oncoming)} oncoming" + (f" beyond {gap:g} m median" if gap > 0 else "")
        else:
            beside = "kerb"
        return f"lane {self.position + 1} of {len(own)} ({widths} m), left: {beside}"


class CrossSections:
    """Cross-sections of the car lanes of one sumolib network (read with internal lanes), cached."""

    def __init__(self, net: Any, vclass: str = "passenger") -> None:
        self.net = net
        self.vclass = vclass
        self._lanes = [ln for e in net.getEdges(withInternal=False) for ln in e.getLanes() if ln.allows(vclass)]
        if not self._lanes:
            raise NetworkFileError(f"network has no lanes that allow {vclass!r}")
        self._lines = [shapely.LineString(np.asarray(ln.getShape(), dtype=float)[:, :2]) for ln in self._lanes]
        self._tree = shapely.STRtree(self._lines)
        self._index = {ln.getID(): i for i, ln in enumerate(self._lanes)}
        self._cache: dict[str, CrossSection] = {}

    def of_lane(self, lane_id: str) -> CrossSection:
        """The cross-section through the middle of normal lane `lane_id`."""
        if lane_id not in self._cache:
            if lane_id not in self._index:
                raise NetworkFileError(f"lane {lane_id!r} is not a normal lane that allows {self.vclass!r}")
            self._cache[lane_id] = self._measure(self._index[lane_id])
        return self._cache[lane_id]

    def lane_at(self, x_m: float, y_m: float, yaw_rad: float, radius_m: float = 6.0) -> str:
        """The normal car lane nearest to a point whose direction is within 25 degrees of `yaw_rad`."""
        p = shapely.Point(x_m, y_m)
        best, best_d = None, radius_m
        for i in self._tree.query(p.buffer(radius_m)):
            line = self._lines[int(i)]
            d = float(line.distance(p))
            if d < best_d and self._direction_at(line, p) @ [np.cos(yaw_rad), np.sin(yaw_rad)] > PARALLEL_COS:
                best, best_d = int(i), d
        if best is None:
            raise NetworkFileError(f"no car lane within {radius_m:g} m of ({x_m:.1f}, {y_m:.1f}) heading "
                                   f"{np.degrees(yaw_rad):.0f} deg")
        return self._lanes[best].getID()

    @staticmethod
    def _direction_at(line: Any, point: Any) -> np.ndarray:
        s = line.project(point)
        a = np.asarray(line.interpolate(max(s - 0.5, 0.0)).coords[0])
        b = np.asarray(line.interpolate(min(s + 0.5, line.length)).coords[0])
        d = b - a
        return d / max(float(np.linalg.norm(d)), 1e-9)

    def _measure(self, i: int) -> CrossSection:
        line = self._lines[i]
        mid = line.interpolate(0.5, normalized=True)
        p = np.asarray(mid.coords[0])
        d = self._direction_at(line, mid)
        n = np.array([-d[1], d[0]])                  # left normal
        ray = shapely.LineString([p - SEARCH_HALF_WIDTH_M * n, p + SEARCH_HALF_WIDTH_M * n])
        hits = []  # (offset_m, width_m, direction)
        for j in self._tree.query(ray):
            j = int(j)
            if j == i:
                continue
            x = self._lines[j].intersection(ray)
            for pt in shapely.get_parts(x):
                if pt.geom_type != "Point":
                    continue
                c = self._direction_at(self._lines[j], pt) @ d
                if abs(c) < PARALLEL_COS:
                    continue
                hits.append((float((np.asarray(pt.coords[0]) - p) @ n),
                             float(self._lanes[j].getWidth()), 1 if c > 0 else -1))
        own = (0.0, float(self._lanes[i].getWidth()), 1)
        left = self._outward(own, sorted(h for h in hits if h[0] > 0.05))
        right = self._outward(own, sorted((h for h in hits if h[0] < -0.05), reverse=True))
        lanes = right[::-1] + [own] + left
        widths, dirs, gaps = [], [], []
        for k, (off, w, dr) in enumerate(lanes):
            gap = 0.0 if k == 0 else (off - lanes[k - 1][0]) - (w + lanes[k - 1][1]) / 2.0
            widths.append(_quantise(w, WIDTH_STEP_M))
            dirs.append(dr)
            gaps.append(0.0 if gap < CONTIGUOUS_GAP_M else _quantise(gap, GAP_STEP_M))
        return CrossSection(tuple(widths), tuple(dirs), tuple(gaps), len(right))

    @staticmethod
    def _outward(own: tuple[float, float, int], hits: list[tuple[float, float, int]]
                 ) -> list[tuple[float, float, int]]:
        """Lanes beside `own` on one side (hits nearest first): touching lanes, and across one
        median an oncoming carriageway (seen from a lane in the ego's direction)."""
        out: list[tuple[float, float, int]] = []
        last = own
        crossed_median = False
        for off, w, dr in hits:
            if out and abs(off - out[-1][0]) < 0.2:
                continue                               # the same place (overlapping lane shapes)
            gap = abs(off - last[0]) - (w + last[1]) / 2.0
            if gap < CONTIGUOUS_GAP_M:
                if last[2] == -1 and dr == 1:          # beyond the oncoming carriageway: another road
                    break
            elif (not crossed_median and last[2] == 1 and dr == -1 and gap <= MEDIAN_MAX_M):
                crossed_median = True
            else:
                break
            out.append((off, w, dr))
            last = (off, w, dr)
        return out
