"""OSM-style extracts the project writes itself: an interchange with ramps, a lane drop and a
roundabout, as OpenStreetMap XML that netconvert imports like any downloaded map.

The layout (local metres, x east, y north; right-hand traffic), with sampled sizes: a dual
carriageway of `lanes` lanes per direction running north, closed at both ends by an east-west
street; an off-ramp leaves the northbound carriageway to the right and bends through 90 degrees
(radius `ramp_radius_m`) to a one-lane roundabout (radius `roundabout_radius_m`); an on-ramp
leaves the roundabout to the north, bends left and right again and merges back; after the merge
the carriageway has one lane more for `added_lane_m` (the lane then drops); the roundabout's east
arm ends at a T junction with a two-way street. `ramps_osm(layout)` returns the XML text.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pml_sumo.errors import ConfigError

STEP_M = 5.0                 # vertex spacing of the written ways
LAT0, LON0 = 52.0, 13.0      # where the extract lies (any place works: netconvert projects it)
TAPER_M = 80.0               # a ramp's diverge / merge taper
TAPER_OFFSET_M = 6.0         # how far beside the carriageway a ramp runs after its taper


@dataclass(frozen=True)
class RampsLayout:
    """Sizes of one interchange extract."""

    lanes: int = 2
    ramp_radius_m: float = 50.0
    roundabout_radius_m: float = 18.0
    added_lane_m: float = 250.0
    median_m: float = 4.0

    def __post_init__(self) -> None:
        if not 1 <= self.lanes <= 4:
            raise ConfigError(f"lanes={self.lanes} must be in 1..4")
        if not 20.0 <= self.ramp_radius_m <= 200.0:
            raise ConfigError(f"ramp_radius_m={self.ramp_radius_m} must be in 20..200 m")
        if not 10.0 <= self.roundabout_radius_m <= 60.0:
            raise ConfigError(f"roundabout_radius_m={self.roundabout_radius_m} must be in 10..60 m")
        if not 100.0 <= self.added_lane_m <= 1000.0 or not 1.0 <= self.median_m <= 15.0:
            raise ConfigError(f"added_lane_m={self.added_lane_m} must be in 100..1000 m and "
                              f"median_m={self.median_m} in 1..15 m")


class _Pen:
    """A polyline drawn by moving forward and turning (heading in radians, counter-clockwise)."""

    def __init__(self, x: float, y: float, heading_rad: float) -> None:
        self.points = [(x, y)]
        self.heading = heading_rad

    @property
    def at(self) -> tuple[float, float]:
        return self.points[-1]

    def straight(self, length_m: float) -> _Pen:
        x, y = self.at
        n = max(int(math.ceil(length_m / STEP_M)), 1)
        for k in range(1, n + 1):
            d = length_m * k / n
            self.points.append((x + d * math.cos(self.heading), y + d * math.sin(self.heading)))
        return self

    def arc(self, radius_m: float, turn_deg: float) -> _Pen:
        """Turn by `turn_deg` (left positive) along a circle of `radius_m`."""
        x, y = self.at
        side = 1.0 if turn_deg > 0 else -1.0
        cx, cy = x - side * radius_m * math.sin(self.heading), y + side * radius_m * math.cos(self.heading)
        turn = math.radians(turn_deg)
        n = max(int(math.ceil(abs(turn) * radius_m / STEP_M)), 2)
        a0 = self.heading - side * math.pi / 2.0
        for k in range(1, n + 1):
            a = a0 + turn * k / n
            self.points.append((cx + radius_m * math.cos(a), cy + radius_m * math.sin(a)))
        self.heading += turn
        return self

    def to(self, x: float, y: float) -> _Pen:
        """A straight line to a point (the heading follows it)."""
        x0, y0 = self.at
        self.heading = math.atan2(y - y0, x - x0)
        return self.straight(math.hypot(x - x0, y - y0))


def _line(*corners: tuple[float, float]) -> list[tuple[float, float]]:
    """Straight lines through `corners` (every corner a vertex: other ways can join there)."""
    pen = _Pen(*corners[0], 0.0)
    for x, y in corners[1:]:
        pen.to(x, y)
    return pen.points


class _Extract:
    """Nodes (shared where ways meet) and ways of an OSM file being written."""

    def __init__(self) -> None:
        self.nodes: dict[tuple[int, int], int] = {}
        self.ways: list[tuple[list[int], dict[str, str]]] = []

    def node(self, x: float, y: float) -> int:
        key = (round(x * 10), round(y * 10))          # points within 0.1 m are one node
        return self.nodes.setdefault(key, 1000 + len(self.nodes))

    def way(self, points: list[tuple[float, float]], **tags: str) -> list[int]:
        ids = [self.node(x, y) for x, y in points]
        ids = [n for i, n in enumerate(ids) if i == 0 or n != ids[i - 1]]
        self.ways.append((ids, tags))
        return ids

    def xml(self, comment: str) -> str:
        k = 1.0 / 111_320.0
        lines = ['<?xml version="1.0" encoding="UTF-8"?>', f"<!-- {comment} -->",
                 '<osm version="0.6" generator="pml_sumo osm_extracts">']
        for (xi, yi), nid in sorted(self.nodes.items(), key=lambda kv: kv[1]):
            lat = LAT0 + yi / 10.0 * k
            lon = LON0 + xi / 10.0 * k / math.cos(math.radians(LAT0))
            lines.append(f'  <node id="{nid}" version="1" lat="{lat:.7f}" lon="{lon:.7f}"/>')
        for i, (ids, tags) in enumerate(self.ways):
            lines.append(f'  <way id="{100 + i}" version="1">')
            lines += [f'    <nd ref="{n}"/>' for n in ids]
            lines += [f'    <tag k="{key}" v="{value}"/>' for key, value in tags.items()]
            lines.append("  </way>")
        lines.append("</osm>")
        return "\n".join(lines) + "\n"


def ramps_osm(layout: RampsLayout, lane_width_m: float = 3.5) -> str:
    """The interchange extract of `layout` as OSM XML text (see the module docstring)."""
    ex = _Extract()
    m = layout.median_m / 2.0 + layout.lanes * lane_width_m / 2.0    # carriageway axis from the centre
    rk, rr = layout.ramp_radius_m, layout.roundabout_radius_m
    lanes = str(layout.lanes)
    y_off = 250.0                                                      # the off-ramp leaves here
    # off-ramp: taper to the right, bend right to head east, on to the roundabout's west node
    off = _Pen(m, y_off, math.pi / 2).to(m + TAPER_OFFSET_M, y_off + TAPER_M).arc(rk, -90.0)
    xr_w, yr = off.at[0] + max(60.0, 2.0 * rk), off.at[1]
    off.to(xr_w, yr)
    cx, cy = xr_w + rr, yr
    # on-ramp: north from the roundabout's north node, left to head west, right to head north, merge
    on = _Pen(cx, cy + rr, math.pi / 2).straight(30.0).arc(rk, 90.0)
    on.to(m + TAPER_OFFSET_M + rk, on.at[1]).arc(rk, -90.0)
    y_merge = on.at[1] + TAPER_M
    on.to(m, y_merge)
    y_drop = y_merge + layout.added_lane_m
    y_top = y_drop + 300.0
    # the carriageways, closed by east-west streets at both ends
    street = {"highway": "primary", "lanes": "2"}          # two-way: one lane each way
    for y in (0.0, y_top):
        ex.way(_line((-300.0, y), (-m, y), (m, y), (300.0, y)), **street)
    north = {"highway": "motorway", "oneway": "yes"}
    ex.way(_line((m, 0.0), (m, y_off)), **north, lanes=lanes)
    ex.way(_line((m, y_off), (m, y_merge)), **north, lanes=lanes)
    ex.way(_line((m, y_merge), (m, y_drop)), **north, lanes=str(layout.lanes + 1))
    ex.way(_line((m, y_drop), (m, y_top)), **north, lanes=lanes)
    ex.way(_line((-m, y_top), (-m, 0.0)), highway="motorway", oneway="yes", lanes=lanes)
    link = {"highway": "motorway_link", "oneway": "yes", "lanes": "1"}
    ex.way(off.points, **link)
    ex.way(on.points, **link)
    # the roundabout, counter-clockwise from its west node, with its east arm and a T junction
    ring = [(cx + rr * math.cos(a), cy + rr * math.sin(a))
            for a in np.radians(np.arange(180.0, 180.0 + 360.0 + 1e-9, 15.0))]
    ex.way(ring, highway="primary", junction="roundabout", lanes="1")
    x_t = cx + rr + 200.0
    ex.way(_line((cx + rr, cy), (x_t, cy)), **street)
    ex.way(_line((x_t, cy - 150.0), (x_t, cy), (x_t, cy + 150.0)), highway="residential", lanes="2")
    return ex.xml(f"An interchange extract written by pml_sumo: {layout}")
