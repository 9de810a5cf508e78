"""Tiny SUMO networks for tests and benchmarks, built with netconvert from plain XML.

`build_test_net(directory)` writes `test.net.xml`: a 200 m straight two-lane road (`ab`), a
quarter circle of radius 100 m (`bc`), a ramp up to 8 m (`cd`), and a descent (`de`) that crosses
as a bridge over an unconnected road at ground level (`fg`, at y = 400). Lanes are 3.5 m wide.
`lane_route_centreline` chains the lane shapes of a route, junction-internal lanes included.
"""
from __future__ import annotations

import math
import subprocess
from pathlib import Path

import numpy as np

from pml_sumo.errors import NetworkBuildError

TEST_ROUTE = ("ab", "bc", "cd", "de")
LANE_WIDTH_M = 3.5


def _arc_shape(cx: float, cy: float, r: float, a0_deg: float, a1_deg: float, n: int) -> str:
    pts = []
    for a in np.linspace(math.radians(a0_deg), math.radians(a1_deg), n):
        pts.append(f"{cx + r * math.cos(a):.3f},{cy + r * math.sin(a):.3f},0")
    return " ".join(pts)


def build_test_net(directory: str | Path) -> Path:
    """Build the test network in `directory`; returns the .net.xml path (reused if present)."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    net = d / "test.net.xml"
    if net.is_file():
        return net
    (d / "test.nod.xml").write_text("""<nodes>
  <node id="a" x="0" y="0" z="0"/>
  <node id="b" x="200" y="0" z="0"/>
  <node id="c" x="300" y="100" z="0"/>
  <node id="d" x="300" y="300" z="8"/>
  <node id="e" x="300" y="500" z="0"/>
  <node id="f" x="200" y="400" z="0"/>
  <node id="g" x="400" y="400" z="0"/>
</nodes>
""")
    (d / "test.edg.xml").write_text(f"""<edges>
  <edge id="ab" from="a" to="b" numLanes="2" speed="13.9" width="{LANE_WIDTH_M}"/>
  <edge id="bc" from="b" to="c" numLanes="2" speed="13.9" width="{LANE_WIDTH_M}"
        shape="{_arc_shape(200, 100, 100, -90, 0, 31)}"/>
  <edge id="cd" from="c" to="d" numLanes="2" speed="13.9" width="{LANE_WIDTH_M}"/>
  <edge id="de" from="d" to="e" numLanes="2" speed="13.9" width="{LANE_WIDTH_M}"
        shape="300,300,8 300,400,6 300,500,0"/>
  <edge id="fg" from="f" to="g" numLanes="1" speed="13.9" width="{LANE_WIDTH_M}"/>
</edges>
""")
    from pml_sumo.towns.build import find_sumo_binary

    cmd = [find_sumo_binary("netconvert"), "--node-files", str(d / "test.nod.xml"),
           "--edge-files", str(d / "test.edg.xml"), "--output-file", str(net),
           "--no-turnarounds", "true", "--offset.disable-normalization", "true"]
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if proc.returncode != 0 or not net.is_file():
        raise NetworkBuildError(f"netconvert failed ({proc.returncode}): {proc.stderr.strip()}")
    return net


def lane_route_centreline(net_path: str | Path, edges: tuple[str, ...] | list[str],
                          lane_index: int) -> tuple[np.ndarray, list[str]]:
    """Centreline `(N, 3)` and lane ids of lane `lane_index` along `edges` (internal lanes too)."""
    import sumolib

    net = sumolib.net.readNet(str(net_path), withInternal=True)
    lane_ids: list[str] = []
    for k, e in enumerate(edges):
        lane = net.getEdge(e).getLane(lane_index)
        lane_ids.append(lane.getID())
        if k + 1 < len(edges):
            conns = [c for c in lane.getOutgoing() if c.getTo().getID() == edges[k + 1]]
            if not conns:
                raise NetworkBuildError(f"lane {lane.getID()} has no connection to {edges[k + 1]}")
            via = conns[0].getViaLaneID()
            while via:
                lane_ids.append(via)
                vlane = net.getLane(via)
                nxt = vlane.getOutgoing()
                via = nxt[0].getViaLaneID() if nxt and nxt[0].getViaLaneID() else ""
    points: list[np.ndarray] = []
    for lid in lane_ids:
        shape = np.asarray(net.getLane(lid).getShape3D(), dtype=float)
        if points and np.linalg.norm(points[-1][-1, :2] - shape[0, :2]) < 1e-3:
            shape = shape[1:]
        points.append(shape)
    return np.concatenate(points), lane_ids
