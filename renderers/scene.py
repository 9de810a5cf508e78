"""What the renderer draws: road polygons, lane-marking polylines and the grey level of each class.

A `RoadScene` is plain geometry in world metres (x east, y north); it knows nothing of SUMO.
Road polygons may overlap (lane surfaces, junction areas, internal lanes): the road surface is
their union. Elevation is not represented: the scene is the 2-D map, seen by the camera as the
ground plane in the car's local frame (bridges over a road merge with it in the image).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from pml_sumo.errors import ConfigError

MARKING_KINDS = ("dashed", "solid")


def _as_points(points: np.ndarray, what: str, min_points: int) -> np.ndarray:
    arr = np.array(points, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] < 2:
        raise ConfigError(f"{what} must be an (N, 2) array of metres, got shape {arr.shape}")
    arr = np.ascontiguousarray(arr[:, :2])
    if len(arr) < min_points:
        raise ConfigError(f"{what} needs at least {min_points} points, got {len(arr)}")
    if not np.isfinite(arr).all():
        raise ConfigError(f"{what} has non-finite coordinates")
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True)
class MarkingLine:
    """A painted line along `points_m` `(N, 2)`; `kind` 'dashed' or 'solid'.

    Dashes start at arc length 0 of the polyline: paint on `[k P, k P + dash]`, `P = dash + gap`.
    """

    points_m: np.ndarray
    kind: str = "solid"

    def __post_init__(self) -> None:
        if self.kind not in MARKING_KINDS:
            raise ConfigError(f"marking kind {self.kind!r} is not one of {MARKING_KINDS}")
        object.__setattr__(self, "points_m", _as_points(self.points_m, "marking polyline", 2))

    def mirrored(self) -> MarkingLine:
        return MarkingLine(self.points_m * np.array([1.0, -1.0]), self.kind)


@dataclass(frozen=True)
class RoadScene:
    """Road polygons (each `(N, 2)`, N >= 3, metres) and marking polylines of one town."""

    road_polygons: tuple[np.ndarray, ...]
    markings: tuple[MarkingLine, ...] = ()
    marking_width_m: float = 0.15
    dash_length_m: float = 3.0
    dash_gap_m: float = 6.0
    name: str = ""

    def __post_init__(self) -> None:
        polys = tuple(_as_points(p, f"road polygon {i}", 3) for i, p in enumerate(self.road_polygons))
        if not polys:
            raise ConfigError("a RoadScene needs at least one road polygon")
        object.__setattr__(self, "road_polygons", polys)
        marks = tuple(self.markings)
        for i, m in enumerate(marks):
            if not isinstance(m, MarkingLine):
                raise ConfigError(f"marking {i} is a {type(m).__name__}, expected MarkingLine")
        object.__setattr__(self, "markings", marks)
        for name, lo, hi in (("marking_width_m", 0.01, 2.0), ("dash_length_m", 0.1, 100.0),
                             ("dash_gap_m", 0.1, 100.0)):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not math.isfinite(value) or not lo <= value <= hi:
                raise ConfigError(f"RoadScene {name}={value!r} must be in {lo}..{hi}")

    @property
    def dash_period_m(self) -> float:
        return self.dash_length_m + self.dash_gap_m

    def bounds_m(self) -> tuple[float, float, float, float]:
        """`(xmin, ymin, xmax, ymax)` over polygons and markings."""
        pts = np.concatenate([*self.road_polygons, *(m.points_m for m in self.markings)])
        return (float(pts[:, 0].min()), float(pts[:, 1].min()),
                float(pts[:, 0].max()), float(pts[:, 1].max()))

    def mirrored(self) -> RoadScene:
        """The scene reflected across the x axis (y -> -y)."""
        flip = np.array([1.0, -1.0])
        return RoadScene(tuple(p * flip for p in self.road_polygons),
                         tuple(m.mirrored() for m in self.markings),
                         self.marking_width_m, self.dash_length_m, self.dash_gap_m,
                         f"{self.name}-mirrored" if self.name else "")

    def dash_intervals_m(self, line: MarkingLine) -> np.ndarray:
        """Painted arc-length intervals `(K, 2)` of one line (the whole line when solid)."""
        seg = np.linalg.norm(np.diff(line.points_m, axis=0), axis=1)
        length = float(seg.sum())
        if line.kind == "solid":
            return np.array([[0.0, length]])
        starts = np.arange(0.0, length, self.dash_period_m)
        ends = np.minimum(starts + self.dash_length_m, length)
        return np.stack([starts, ends], axis=1)


@dataclass(frozen=True)
class GreyLevels:
    """uint8 grey level per class.

    Road-only (the paper's observation): off-road 0, road 255. With markings the road drops to 160
    so markings (255) stand out; vehicles are 80 (see `GreyLevels.for_classes`).
    """

    off_road: int = 0
    road: int = 255
    marking: int = 255
    vehicle: int = 80

    def __post_init__(self) -> None:
        for name in ("off_road", "road", "marking", "vehicle"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not 0 <= value <= 255:
                raise ConfigError(f"grey level {name}={value!r} must be an integer in 0..255")

    @classmethod
    def for_classes(cls, classes: Iterable[str]) -> GreyLevels:
        """Default levels: road 255 unless markings are drawn, then road 160 and markings 255."""
        return cls(road=160) if "markings" in set(classes) else cls()


def scene_from_arrays(road_polygons: Sequence[np.ndarray],
                      markings: Sequence[tuple[np.ndarray, str]] = (), **kwargs) -> RoadScene:
    """Convenience: build a `RoadScene` from polygon arrays and `(points, kind)` pairs."""
    return RoadScene(tuple(road_polygons), tuple(MarkingLine(p, k) for p, k in markings), **kwargs)
