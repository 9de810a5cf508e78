"""Synthetic scenes for tests and benchmarks: a Manhattan grid city of lane and junction polygons."""
from __future__ import annotations

import numpy as np

from pml_sumo.errors import ConfigError

from .scene import MarkingLine, RoadScene


def _rect(x0: float, y0: float, x1: float, y1: float) -> np.ndarray:
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=float)


def grid_city_scene(size_m: float = 5000.0, block_m: float = 100.0, lane_width_m: float = 3.5,
                    arterial_every: int = 5, markings: bool = True, marking_width_m: float = 0.15,
                    edge_line_inset_m: float = 0.1) -> RoadScene:
    """A square city `size_m` wide with two-way streets every `block_m`.

    Streets have one lane per direction; every `arterial_every`-th street has two (dashed lines
    between them). Each lane between two junctions is its own rectangle and each junction a square,
    as a SUMO network would give. Markings: solid edge lines, a solid centre line, dashed lane lines.
    """
    if not 10.0 <= block_m <= size_m:
        raise ConfigError(f"block_m={block_m} must be in 10..size_m ({size_m})")
    if arterial_every < 1:
        raise ConfigError(f"arterial_every={arterial_every} must be >= 1")
    n = int(size_m // block_m) + 1
    pos = np.arange(n) * block_m
    lanes_per_dir = np.where(np.arange(n) % arterial_every == 0, 2, 1)
    half_w = lanes_per_dir * lane_width_m                 # half width of each street
    polys: list[np.ndarray] = []
    lines: list[MarkingLine] = []
    inset = marking_width_m / 2.0 + edge_line_inset_m

    def street(horizontal: bool, i: int) -> None:
        c, hw, k = pos[i], half_w[i], lanes_per_dir[i]
        other_hw = half_w
        for j in range(n - 1):
            a = pos[j] + other_hw[j]          # street piece between junctions j and j+1
            b = pos[j + 1] - other_hw[j + 1]
            if b <= a:
                continue
            for lane in range(2 * k):
                lo = c - hw + lane * lane_width_m
                polys.append(_rect(a, lo, b, lo + lane_width_m) if horizontal
                             else _rect(lo, a, lo + lane_width_m, b))
            offsets = [(-hw + inset, "solid"), (hw - inset, "solid"), (0.0, "solid")]
            if k == 2:
                offsets += [(-lane_width_m, "dashed"), (lane_width_m, "dashed")]
            for off, kind in offsets:
                pts = np.array([[a, c + off], [b, c + off]]) if horizontal else np.array([[c + off, a], [c + off, b]])
                lines.append(MarkingLine(pts, kind))

    for i in range(n):
        street(True, i)
        street(False, i)
    for i in range(n):
        for j in range(n):
            polys.append(_rect(pos[j] - half_w[j], pos[i] - half_w[i], pos[j] + half_w[j], pos[i] + half_w[i]))
    return RoadScene(tuple(polys), tuple(lines) if markings else (), marking_width_m=marking_width_m,
                     name=f"grid-city-{size_m / 1000:g}km")
