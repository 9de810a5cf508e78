"""Write the plain-XML sources (nodes, edges, polygons) of the four built-in towns into networks/.

A developer tool: the committed XML files are the sources of truth; `pml-sumo build-networks`
turns them into .net.xml with netconvert. Rerun this only to change a layout:

    python tools/generate_town_sources.py && pml-sumo build-networks
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

NETWORKS = Path(__file__).resolve().parents[1] / "networks"
ARC_STEP_M = 2.0
# Edges are written as pieces of at most this length, with shapes thinned to this tolerance.
# SUMO's moveToXY scans every shape point of each lane whose bounding box lies near the pose,
# so long, densely sampled edges make each override slow (benchmarks/bench_bridge.py).
MAX_EDGE_M = 50.0
SHAPE_TOLERANCE_M = 0.01


def path_points(start_xy: tuple[float, float], heading_deg: float, commands: list[tuple]) -> np.ndarray:
    """Dense (N, 2) polyline from a start pose and commands ('S', length) / ('L'|'R', radius, angle_deg)."""
    x, y = start_xy
    h = math.radians(heading_deg)
    pts = [(x, y)]
    for cmd in commands:
        if cmd[0] == "S":
            n = max(int(math.ceil(cmd[1] / 50.0)), 1)
            for i in range(1, n + 1):
                d = cmd[1] * i / n
                pts.append((x + d * math.cos(h), y + d * math.sin(h)))
            x, y = pts[-1]
        else:
            side = 1.0 if cmd[0] == "L" else -1.0
            radius, angle = cmd[1], math.radians(cmd[2])
            cx, cy = x - side * radius * math.sin(h), y + side * radius * math.cos(h)
            n = max(int(math.ceil(radius * angle / ARC_STEP_M)), 2)
            a0 = h - side * math.pi / 2
            for i in range(1, n + 1):
                a = a0 + side * angle * i / n
                pts.append((cx + radius * math.cos(a), cy + radius * math.sin(a)))
            h += side * angle
            x, y = pts[-1]
    return np.array(pts)


def simplified_indices(points: np.ndarray, tolerance_m: float) -> np.ndarray:
    """Indices of the points Douglas-Peucker keeps (any dimension; both ends always kept)."""
    keep = np.zeros(len(points), dtype=bool)
    keep[[0, -1]] = True
    stack = [(0, len(points) - 1)]
    while stack:
        i, j = stack.pop()
        if j <= i + 1:
            continue
        a, b = points[i], points[j]
        ab = b - a
        t = np.clip((points[i + 1:j] - a) @ ab / max(float(ab @ ab), 1e-12), 0.0, 1.0)
        dist = np.linalg.norm(points[i + 1:j] - (a + t[:, None] * ab), axis=1)
        k = int(np.argmax(dist))
        if dist[k] > tolerance_m:
            keep[i + 1 + k] = True
            stack += [(i, i + 1 + k), (i + 1 + k, j)]
    return np.flatnonzero(keep)


def offset_polyline(points: np.ndarray, offset_left_m: float) -> np.ndarray:
    """Offset a dense polyline sideways (positive = to the left of its direction)."""
    d = np.gradient(points, axis=0)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    normal = np.stack([-d[:, 1], d[:, 0]], axis=1)
    return points + offset_left_m * normal


def cut(points: np.ndarray, s_from: float, s_to: float) -> np.ndarray:
    """Sub-polyline between two arc lengths (interpolated ends)."""
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    inner = points[(s > s_from) & (s < s_to)]
    p0 = np.array([np.interp(s_from, s, points[:, k]) for k in range(points.shape[1])])
    p1 = np.array([np.interp(s_to, s, points[:, k]) for k in range(points.shape[1])])
    return np.vstack([p0, inner, p1])


def at(points: np.ndarray, s_m: float) -> tuple[float, float]:
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    return float(np.interp(s_m, s, points[:, 0])), float(np.interp(s_m, s, points[:, 1]))


def smooth_link(p0: tuple[float, float], p1: tuple[float, float], n: int = 24) -> np.ndarray:
    """S-shaped link from p0 to p1, tangent to the x axis at both ends (smoothstep in y)."""
    t = np.linspace(0.0, 1.0, n)
    x = p0[0] + (p1[0] - p0[0]) * t
    u = t * t * (3 - 2 * t)
    y = p0[1] + (p1[1] - p0[1]) * u
    return np.stack([x, y], axis=1)


@dataclass
class Sources:
    """Nodes and edges of one town in netconvert's plain-XML format."""

    name: str
    nodes: dict[str, tuple[float, float, float]] = field(default_factory=dict)
    edges: list[dict] = field(default_factory=list)
    polys: list[tuple[str, str, np.ndarray]] = field(default_factory=list)

    def node(self, nid: str, x: float, y: float, z: float = 0.0) -> str:
        self.nodes[nid] = (x, y, z)
        return nid

    def edge(self, eid: str, src: str, dst: str, shape: np.ndarray, lanes: int, width: float,
             speed: float, priority: int, two_way: bool = False, spread: str = "right") -> None:
        shape = np.asarray(shape, dtype=float)
        if shape.shape[1] == 2:
            shape = np.hstack([shape, np.zeros((len(shape), 1))])
        sx, sy, sz = self.nodes[src]
        dx, dy, dz = self.nodes[dst]
        shape[0] = (sx, sy, sz)
        shape[-1] = (dx, dy, dz)
        self.edges.append(dict(id=eid, src=src, dst=dst, shape=shape, lanes=lanes, width=width,
                               speed=speed, priority=priority, spread=spread))
        if two_way:
            self.edges.append(dict(id="-" + eid, src=dst, dst=src, shape=shape[::-1].copy(), lanes=lanes,
                                   width=width, speed=speed, priority=priority, spread=spread))

    def split_long_edges(self, max_m: float = MAX_EDGE_M) -> None:
        """Cut every edge longer than `max_m` into equal pieces `E`, `E.<pos>`, ... (netconvert's
        naming for split edges); an edge and its reverse twin share the nodes between pieces."""
        out, cuts = [], {}
        for e in self.edges:
            shape = e["shape"]
            s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(shape, axis=0), axis=1))])
            length = float(s[-1])
            twin = e["id"][1:] if e["id"].startswith("-") else None
            n = max(int(math.ceil(length / max_m - 1e-9)), 1)
            positions = [length * k / n for k in range(1, n)]
            if twin is not None and twin in cuts:  # reuse the twin's nodes, in reverse order
                node_ids = [nid for _, nid in reversed(cuts[twin])]
                positions = [length - p for p, _ in reversed(cuts[twin])]
            else:
                node_ids = []
                for p in positions:
                    x, y, z = (float(np.interp(p, s, shape[:, d])) for d in range(3))
                    node_ids.append(self.node(f"{e['id']}.{p:.0f}", x, y, z))
                cuts[e["id"]] = list(zip(positions, node_ids))
            bounds = [0.0, *positions, length]
            ends = [e["src"], *node_ids, e["dst"]]
            for k in range(len(bounds) - 1):
                piece = cut(shape, bounds[k], bounds[k + 1])
                piece[0], piece[-1] = self.nodes[ends[k]], self.nodes[ends[k + 1]]
                eid = e["id"] if k == 0 else f"{e['id']}.{bounds[k]:.0f}"
                out.append(dict(e, id=eid, src=ends[k], dst=ends[k + 1], shape=piece))
        self.edges = out

    def write(self, folder: Path) -> None:
        folder.mkdir(parents=True, exist_ok=True)
        with open(folder / f"{self.name}.nod.xml", "w") as f:
            f.write('<?xml version="1.0" encoding="UTF-8"?>\n<nodes>\n')
            for nid, (x, y, z) in self.nodes.items():
                f.write(f'    <node id="{nid}" x="{x:.3f}" y="{y:.3f}" z="{z:.3f}" type="priority"/>\n')
            f.write("</nodes>\n")
        with open(folder / f"{self.name}.edg.xml", "w") as f:
            f.write('<?xml version="1.0" encoding="UTF-8"?>\n<edges>\n')
            for e in self.edges:
                points = e["shape"][simplified_indices(e["shape"], SHAPE_TOLERANCE_M)]
                shape = " ".join(f"{x:.3f},{y:.3f},{z:.3f}" for x, y, z in points)
                f.write(f'    <edge id={quoteattr(e["id"])} from="{e["src"]}" to="{e["dst"]}" '
                        f'priority="{e["priority"]}" numLanes="{e["lanes"]}" speed="{e["speed"]:.2f}" '
                        f'width="{e["width"]:.2f}" spreadType="{e["spread"]}" allow="passenger" '
                        f'shape="{shape}"/>\n')
            f.write("</edges>\n")
        with open(folder / f"{self.name}.poly.xml", "w") as f:
            f.write('<?xml version="1.0" encoding="UTF-8"?>\n<additional>\n')
            for pid, ptype, pts in self.polys:
                shape = " ".join(f"{x:.2f},{y:.2f}" for x, y in pts)
                f.write(f'    <poly id="{pid}" type="{ptype}" color="0.2,0.45,0.8" fill="1" layer="-1" '
                        f'shape="{shape}"/>\n')
            f.write("</additional>\n")


def rounded_rectangle(x0: float, y0: float, x1: float, y1: float, r: float) -> np.ndarray:
    """Closed counter-clockwise loop starting at the bottom middle, heading east."""
    w, h = x1 - x0, y1 - y0
    return path_points(((x0 + x1) / 2, y0), 0.0, [
        ("S", w / 2 - r), ("L", r, 90), ("S", h - 2 * r), ("L", r, 90), ("S", w - 2 * r), ("L", r, 90),
        ("S", h - 2 * r), ("L", r, 90), ("S", w / 2 - r)])


def highway() -> Sources:
    """Training town: 4+4 lane dual carriageway (~3.6 km, two 90 deg curves of R 450 m) with ramps."""
    src = Sources("highway")
    median = path_points((0.0, 0.0), 0.0, [("S", 900), ("L", 450, 90), ("S", 400), ("R", 450, 90), ("S", 900)])
    eb = offset_polyline(median, -9.0)          # eastbound carriageway centre (right of the median)
    wb = offset_polyline(median, 9.0)[::-1]     # westbound, travelling the other way
    s_eb = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(eb, axis=0), axis=1))])
    s_wb = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(wb, axis=0), axis=1))])
    L_eb, L_wb = s_eb[-1], s_wb[-1]
    hw = dict(lanes=4, width=3.5, speed=27.78, priority=10, spread="center")
    # eastbound: start, off-ramp diverge at s=250, on-ramp merge at s=700, end
    for nid, s in [("eb0", 0.0), ("eb_off", 250.0), ("eb_on", 700.0), ("eb1", L_eb)]:
        src.node(nid, *at(eb, s))
    src.edge("eb_a", "eb0", "eb_off", cut(eb, 0, 250), **hw)
    src.edge("eb_b", "eb_off", "eb_on", cut(eb, 250, 700), **hw)
    src.edge("eb_c", "eb_on", "eb1", cut(eb, 700, L_eb), **hw)
    # westbound: off-ramp at x=2500 (s = 200 from its start at x=2700), on-ramp at x=2050
    for nid, s in [("wb0", 0.0), ("wb_off", 200.0), ("wb_on", 650.0), ("wb1", L_wb)]:
        src.node(nid, *at(wb, s))
    src.edge("wb_a", "wb0", "wb_off", cut(wb, 0, 200), **hw)
    src.edge("wb_b", "wb_off", "wb_on", cut(wb, 200, 650), **hw)
    src.edge("wb_c", "wb_on", "wb1", cut(wb, 650, L_wb), **hw)
    local = dict(lanes=1, width=3.5, speed=13.89, priority=3, two_way=True)
    ramp = dict(lanes=1, width=3.5, speed=16.67, priority=5, spread="center")
    # south local block served by the eastbound ramps
    src.node("s1", 420.0, -70.0); src.node("s2", 540.0, -70.0)
    src.node("s3", 420.0, -220.0); src.node("s4", 540.0, -220.0)
    src.edge("eb_exit", "eb_off", "s1", smooth_link(src.nodes["eb_off"][:2], (420.0, -70.0)), **ramp)
    src.edge("eb_entry", "s2", "eb_on", smooth_link((540.0, -70.0), src.nodes["eb_on"][:2]), **ramp)
    src.edge("s12", "s1", "s2", [(420, -70), (540, -70)], **local)
    src.edge("s13", "s1", "s3", [(420, -70), (420, -220)], **local)
    src.edge("s24", "s2", "s4", [(540, -70), (540, -220)], **local)
    src.edge("s34", "s3", "s4", [(420, -220), (540, -220)], **local)
    # north local block served by the westbound ramps (westbound's right is north)
    y_wb = src.nodes["wb_off"][1]
    src.node("n1", 2330.0, y_wb + 61.0); src.node("n2", 2210.0, y_wb + 61.0)
    src.node("n3", 2330.0, y_wb + 211.0); src.node("n4", 2210.0, y_wb + 211.0)
    yn = y_wb + 61.0
    src.edge("wb_exit", "wb_off", "n1", smooth_link(src.nodes["wb_off"][:2], (2330.0, yn)), **ramp)
    src.edge("wb_entry", "n2", "wb_on", smooth_link((2210.0, yn), src.nodes["wb_on"][:2]), **ramp)
    src.edge("n12", "n1", "n2", [(2330, yn), (2210, yn)], **local)
    src.edge("n13", "n1", "n3", [(2330, yn), (2330, yn + 150)], **local)
    src.edge("n24", "n2", "n4", [(2210, yn), (2210, yn + 150)], **local)
    src.edge("n34", "n3", "n4", [(2330, yn + 150), (2210, yn + 150)], **local)
    return src


def mountain() -> Sources:
    """Closed 2+2 lane loop (~2.5 km, corners R 150 m) over a 40 m elevation range, inner town."""
    src = Sources("mountain")

    def z_of(x: np.ndarray) -> np.ndarray:
        """45 m in the west, 5 m in the east, level at the junctions (x = 450 m); grades <= 6.7 %."""
        t = (np.asarray(x, dtype=float) - 450.0) / 450.0
        a = np.clip(np.abs(t), 0.0, 1.0)
        return 25.0 - 20.0 * np.sign(t) * (3 * a ** 2 - 2 * a ** 3)

    loop = densify(rounded_rectangle(0, 0, 900, 500, 150), 5.0)
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(loop, axis=0), axis=1))])
    total = s[-1]
    # the loop starts at S=(450, 0) heading east; N=(450, 500) lies half-way round
    s_north = total / 2
    src.node("S", 450.0, 0.0, float(z_of(450.0)))
    src.node("N", 450.0, 500.0, float(z_of(450.0)))
    east = cut(loop, 0, s_north)
    west = cut(loop, s_north, total)
    hw = dict(lanes=2, width=3.5, speed=22.22, priority=10, two_way=True)
    src.edge("loop_e", "S", "N", np.hstack([east, z_of(east[:, 0])[:, None]]), **hw)
    src.edge("loop_w", "N", "S", np.hstack([west, z_of(west[:, 0])[:, None]]), **hw)
    # inner two-lane town at z = 25 m, joined to the loop by two connector roads
    z = 25.0
    src.node("T1", 450.0, 150.0, z); src.node("T2", 450.0, 350.0, z)
    local = dict(lanes=1, width=3.5, speed=13.89, priority=3, two_way=True)
    src.edge("ramp_s", "S", "T1", [(450, 0, z), (450, 150, z)], **local)
    src.edge("ramp_n", "T2", "N", [(450, 350, z), (450, 500, z)], **local)
    block_w = path_points((450, 150), 180.0, [("S", 140), ("R", 10, 90), ("S", 180), ("R", 10, 90), ("S", 140)])
    block_e = path_points((450, 150), 0.0, [("S", 140), ("L", 10, 90), ("S", 180), ("L", 10, 90), ("S", 140)])
    src.edge("town_w", "T1", "T2", np.hstack([block_w, np.full((len(block_w), 1), z)]), **local)
    src.edge("town_e", "T1", "T2", np.hstack([block_e, np.full((len(block_e), 1), z)]), **local)
    return src


def bridge_profile(y: np.ndarray, river_y: float = 150.0, deck_z: float = 3.0) -> np.ndarray:
    """Raised bridge deck: flat 3 m deck within 15 m of the river axis, 40 m ramps either side."""
    d = np.abs(np.asarray(y) - river_y)
    t = np.clip((55.0 - d) / 40.0, 0.0, 1.0)
    return deck_z * t * t * (3 - 2 * t)


def densify(points: np.ndarray, step_m: float = 2.0) -> np.ndarray:
    out = [points[0]]
    for a, b in zip(points[:-1], points[1:]):
        n = max(int(math.ceil(np.linalg.norm(b - a) / step_m)), 1)
        for i in range(1, n + 1):
            out.append(a + (b - a) * i / n)
    return np.array(out)


def bridges() -> Sources:
    """Town01-like: 400 x 300 m of two-lane streets (4.0 m lanes), a river crossed by three bridges."""
    src = Sources("bridges")
    src.node("Tb", 200.0, 0.0); src.node("Tt", 200.0, 300.0)
    street = dict(lanes=1, width=4.0, speed=13.89, priority=5, two_way=True)
    r = 15.0

    def with_bridges(pts: np.ndarray) -> np.ndarray:
        pts = densify(pts)
        z = np.where(np.abs(pts[:, 0] - np.round(pts[:, 0] / 200) * 200) < 1e-6, bridge_profile(pts[:, 1]), 0.0)
        return np.hstack([pts, z[:, None]])

    west = path_points((200, 0), 180.0, [("S", 200 - r), ("R", r, 90), ("S", 300 - 2 * r), ("R", r, 90), ("S", 200 - r)])
    east = path_points((200, 0), 0.0, [("S", 200 - r), ("L", r, 90), ("S", 300 - 2 * r), ("L", r, 90), ("S", 200 - r)])
    src.edge("west", "Tb", "Tt", with_bridges(west), **street)
    src.edge("east", "Tb", "Tt", with_bridges(east), **street)
    src.edge("mid", "Tb", "Tt", with_bridges(np.array([(200.0, 0.0), (200.0, 300.0)])), **street)
    river = [(-80, 138), (120, 141), (300, 137), (480, 140), (480, 162), (300, 160), (120, 163), (-80, 161)]
    src.polys.append(("river", "water", np.array(river, dtype=float)))
    return src


def village() -> Sources:
    """Town02-like: a smaller two-lane town with a slanted north street and a bowed middle street."""
    src = Sources("village")
    src.node("Tw", 0.0, 90.0); src.node("Te", 260.0, 80.0)
    street = dict(lanes=1, width=3.5, speed=13.89, priority=5, two_way=True)
    r = 12.0
    south = path_points((0, 90), 270.0, [("S", 90 - r), ("L", r, 90), ("S", 260 - 2 * r), ("L", r, 90), ("S", 80 - r)])
    top_heading = math.degrees(math.atan2(140 - 180, 260))  # the north street falls towards the east
    n_len = math.hypot(260, 40)
    north = path_points((0, 90), 90.0, [("S", 90 - r), ("R", r, 90 - top_heading)])
    north = np.vstack([north, path_points(tuple(north[-1]), top_heading, [("S", n_len - 2 * r - 2.0),
                      ("R", r, 90 + top_heading)])[1:]])
    north = np.vstack([north, np.array([[260.0, 80.0]])])
    src.edge("south", "Tw", "Te", densify(south), **street)
    src.edge("north", "Tw", "Te", densify(north), **street)
    mid_x = np.linspace(0, 260, 53)
    mid = np.stack([mid_x, 90 - 10 * mid_x / 260 + 8 * np.sin(np.pi * mid_x / 260)], axis=1)
    src.edge("mid", "Tw", "Te", mid, **street)
    return src


def main() -> None:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-edge-m", type=float, default=MAX_EDGE_M,
                        help=f"split edges into pieces of at most this length (default {MAX_EDGE_M:g})")
    args = parser.parse_args()
    for build in (highway, mountain, bridges, village):
        sources = build()
        sources.split_long_edges(args.max_edge_m)
        sources.write(NETWORKS / sources.name)
        print(f"wrote {sources.name}: {len(sources.nodes)} nodes, {len(sources.edges)} edges")


if __name__ == "__main__":
    main()
