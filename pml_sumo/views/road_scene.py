"""Build the renderer's `RoadScene` from a SUMO network (the only renderer input that knows SUMO).

Road surface: every lane that allows `vclass` (normal and internal junction lanes), buffered by half
its width with flat ends, plus the junction shapes. Markings (normal edges only, none inside
junctions): dashed between neighbouring lanes of one edge; solid at the outer road edge (the right
in right-hand traffic); solid on the inner side of the innermost lane, which is the centre line
when an opposite-direction edge runs alongside (drawn once for the pair) and the road edge
otherwise. Left-hand networks (`netconvert --lefthand`) are recognised from their geometry. Road-edge lines are drawn
`edge_line_inset_m` inside the edge so the paint lies on the road.

Elevation is dropped: the scene is the 2-D map (see `pml_sumo.renderers.camera`).
"""
from __future__ import annotations

import os
from typing import Any

import numpy as np
import shapely
import sumolib

from pml_sumo.errors import NetworkFileError
from pml_sumo.renderers.scene import MarkingLine, RoadScene

_SKIP_FUNCTIONS = ("crossing", "walkingarea")


def _read_net(net_or_path: Any):
    if isinstance(net_or_path, (str, os.PathLike)):
        path = str(net_or_path)
        if not os.path.exists(path):
            raise NetworkFileError(f"network file {path} does not exist")
        try:
            return sumolib.net.readNet(path, withInternal=True)
        except Exception as exc:   # sumolib raises plain SAX / value errors
            raise NetworkFileError(f"cannot read SUMO network {path}: {exc}") from exc
    if not hasattr(net_or_path, "getEdges"):
        raise NetworkFileError(f"expected a .net.xml path or a sumolib net, got {type(net_or_path).__name__}")
    return net_or_path


def _offset(points: np.ndarray, distance_m: float) -> np.ndarray | None:
    """The polyline offset by `distance_m` to its left (negative: right); None if degenerate."""
    if abs(distance_m) < 1e-9:
        return points
    line = shapely.LineString(points)
    off = shapely.offset_curve(line, distance_m, join_style="mitre", mitre_limit=5.0)
    parts = [p for p in shapely.get_parts(off) if not p.is_empty and p.length > 0.0]
    if not parts:
        return None
    best = max(parts, key=lambda p: p.length)
    return np.asarray(best.coords)[:, :2]


def _mean_distance_m(a: np.ndarray, b: np.ndarray) -> float:
    lb = shapely.LineString(b)
    pts = shapely.points(a)
    return float(np.mean(shapely.distance(pts, lb)))


def _side_of(points: np.ndarray, other: np.ndarray) -> float:
    """Votes (+1 left, -1 right, at three probes) for the side of polyline `other` seen from `points`."""
    line, target = shapely.LineString(points), shapely.LineString(other)
    frac = np.array([0.25, 0.5, 0.75])
    probe = shapely.get_coordinates(shapely.line_interpolate_point(line, frac, normalized=True))
    ahead = shapely.get_coordinates(shapely.line_interpolate_point(line, frac + 0.01, normalized=True))
    near = shapely.get_coordinates(shapely.line_interpolate_point(
        target, shapely.line_locate_point(target, shapely.points(probe))))
    d, v = ahead - probe, near - probe
    return float(np.sign(d[:, 0] * v[:, 1] - d[:, 1] * v[:, 0]).sum())


def _inner_side(net, car_lanes: dict[str, list]) -> float:
    """+1 where lane indices grow to the left (right-hand traffic), -1 in a left-hand network.

    Decided from the geometry (sumolib does not expose netconvert's `lefthand` flag): on multi-lane
    edges lane 1 lies on the inner side of lane 0, and an opposite-direction edge lies inside too.
    """
    votes = 0.0
    for eid, lanes in car_lanes.items():
        e = net.getEdge(eid)
        shape0 = np.asarray(lanes[0].getShape(), dtype=float)[:, :2]
        if len(lanes) >= 2:
            votes += _side_of(shape0, np.asarray(lanes[1].getShape(), dtype=float)[:, :2])
        else:
            for o in e.getToNode().getOutgoing():
                if o.getToNode() == e.getFromNode() and o.getID() in car_lanes:
                    votes += _side_of(shape0, np.asarray(car_lanes[o.getID()][0].getShape(), dtype=float)[:, :2])
        if abs(votes) >= 9:
            break
    return -1.0 if votes < 0 else 1.0


def road_scene_from_net(net_or_path: Any, *, vclass: str = "passenger", markings: bool = True,
                        marking_width_m: float = 0.15, edge_line_inset_m: float = 0.1,
                        dash_length_m: float = 3.0, dash_gap_m: float = 6.0, name: str = "") -> RoadScene:
    """A `RoadScene` from a `.net.xml` path or a sumolib net (read with internal lanes)."""
    net = _read_net(net_or_path)
    polygons: list[np.ndarray] = []
    car_lanes: dict[str, list] = {}
    for edge in net.getEdges(withInternal=True):
        if edge.getFunction() in _SKIP_FUNCTIONS:
            continue
        lanes = [ln for ln in edge.getLanes() if ln.allows(vclass)]
        if not lanes:
            continue
        if edge.getFunction() != "internal":
            car_lanes[edge.getID()] = sorted(lanes, key=lambda ln: ln.getIndex())
        for lane in lanes:
            shape = np.asarray(lane.getShape(), dtype=float)[:, :2]
            if len(shape) < 2:
                continue
            poly = shapely.LineString(shape).buffer(lane.getWidth() / 2.0, cap_style="flat",
                                                    join_style="mitre", mitre_limit=5.0)
            for part in shapely.get_parts(poly):
                if part.geom_type == "Polygon" and part.area > 1e-6:
                    polygons.append(np.asarray(part.exterior.coords)[:-1, :2])
    for node in net.getNodes():
        shape = np.asarray(node.getShape() or [], dtype=float)
        if shape.ndim == 2 and len(shape) >= 3:
            poly = shapely.make_valid(shapely.Polygon(shape[:, :2]))
            for part in shapely.get_parts(poly):
                if part.geom_type == "Polygon" and part.area > 1e-6:
                    polygons.append(np.asarray(part.exterior.coords)[:-1, :2])
    if not polygons:
        raise NetworkFileError(f"network has no lanes that allow {vclass!r}")

    lines: list[MarkingLine] = []
    if markings:
        inset = marking_width_m / 2.0 + edge_line_inset_m
        inner = _inner_side(net, car_lanes)     # offsets below: positive = towards the road's inside
        by_nodes: dict[tuple[str, str], list[str]] = {}
        for eid in car_lanes:
            e = net.getEdge(eid)
            by_nodes.setdefault((e.getFromNode().getID(), e.getToNode().getID()), []).append(eid)
        for eid, lanes in car_lanes.items():
            e = net.getEdge(eid)
            shapes = [np.asarray(ln.getShape(), dtype=float)[:, :2] for ln in lanes]
            widths = [ln.getWidth() for ln in lanes]
            right = _offset(shapes[0], -inner * (widths[0] / 2.0 - inset))
            if right is not None:
                lines.append(MarkingLine(right, "solid"))
            for i in range(len(lanes) - 1):
                border = _offset(shapes[i], inner * widths[i] / 2.0)
                if border is not None:
                    lines.append(MarkingLine(border, "dashed"))
            left_border = _offset(shapes[-1], inner * widths[-1] / 2.0)
            if left_border is None:
                continue
            # An opposite edge whose leftmost border runs along ours: a shared centre line.
            centre = False
            for oid in by_nodes.get((e.getToNode().getID(), e.getFromNode().getID()), []):
                olanes = car_lanes[oid]
                oborder = _offset(np.asarray(olanes[-1].getShape(), dtype=float)[:, :2],
                                  inner * olanes[-1].getWidth() / 2.0)
                if oborder is not None and _mean_distance_m(left_border, oborder) < 0.5:
                    centre = True
                    if oid < eid:          # the pair's centre line comes from the smaller id
                        left_border = None
                    break
            if left_border is None:
                continue
            line = left_border if centre else _offset(shapes[-1], inner * (widths[-1] / 2.0 - inset))
            if line is not None:
                lines.append(MarkingLine(line, "solid"))
    return RoadScene(tuple(polygons), tuple(lines), marking_width_m=marking_width_m,
                     dash_length_m=dash_length_m, dash_gap_m=dash_gap_m, name=name)
