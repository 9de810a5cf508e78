"""Lane graph of a town: normal lanes, their successors through junctions, random lane routes."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from pml_sumo.geometry import cumulative_length_m, dedupe_polyline


@dataclass(frozen=True)
class LaneRoute:
    """A connected lane sequence with its centreline and where each lane starts along it."""

    lane_ids: tuple[str, ...]        # normal and internal lanes in driving order
    lane_start_s_m: np.ndarray       # (L,) arc length at which each lane begins
    centreline_xyz: np.ndarray       # (N, 3)

    def lane_at(self, s_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Index into `lane_ids` and position along that lane for arc lengths `s_m` `(B,)`."""
        idx = np.clip(np.searchsorted(self.lane_start_s_m, s_m, side="right") - 1, 0, len(self.lane_ids) - 1)
        return idx, np.asarray(s_m) - self.lane_start_s_m[idx]


class LaneGraph:
    """Successors of every normal lane (with the internal lanes between), for random drives."""

    def __init__(self, net: Any, allowed: str = "passenger") -> None:
        self.net = net
        self.lanes = [lane for e in net.getEdges(withInternal=False) for lane in e.getLanes()
                      if lane.allows(allowed)]
        self.lengths_m = np.array([lane.getLength() for lane in self.lanes])
        self._succ: dict[str, list[tuple[list[str], str]]] = {}
        for lane in self.lanes:
            out = []
            for conn in lane.getOutgoing():
                target = conn.getToLane()
                if target.getEdge().getFunction() == "internal":
                    continue
                chain, via = [], conn.getViaLaneID()
                while via:
                    chain.append(via)
                    onward = [c for c in net.getLane(via).getOutgoing()
                              if c.getToLane().getEdge() == target.getEdge()]
                    via = onward[0].getViaLaneID() if onward else ""
                out.append((chain, target.getID()))
            self._succ[lane.getID()] = out

    def successors(self, lane_id: str) -> list[tuple[list[str], str]]:
        return self._succ.get(lane_id, [])

    def random_route(self, rng: np.random.Generator, min_length_m: float,
                     start_lane: str | None = None) -> LaneRoute:
        """A random walk from a lane (drawn by length if None) until `min_length_m` or a dead end."""
        if start_lane is None:
            start_lane = self.lanes[rng.choice(len(self.lanes), p=self.lengths_m / self.lengths_m.sum())].getID()
        ids, total, current = [start_lane], self.net.getLane(start_lane).getLength(), start_lane
        while total < min_length_m:
            succ = self.successors(current)
            if not succ:
                break
            chain, nxt = succ[rng.integers(len(succ))]
            ids += chain + [nxt]
            total += sum(self.net.getLane(v).getLength() for v in chain) + self.net.getLane(nxt).getLength()
            current = nxt
        return route_from_lanes(self.net, ids)


def route_from_lanes(net: Any, lane_ids: list[str]) -> LaneRoute:
    """Concatenate lane shapes into a route centreline."""
    pieces, starts, s = [], [], 0.0
    for lid in lane_ids:
        shape = np.asarray(net.getLane(lid).getShape3D(), dtype=float)
        starts.append(s)
        s += float(cumulative_length_m(shape)[-1])
        pieces.append(shape)
    return LaneRoute(tuple(lane_ids), np.array(starts), dedupe_polyline(np.vstack(pieces)))
