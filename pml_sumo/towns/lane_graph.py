"""Lane graph of a town: normal lanes, their successors through junctions, random lane routes."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from pml_sumo.towns.pieces import base_edge_of
from pml_sumo.towns.tracks import junction_command_of
from pml_sumo.utils.geometry import cumulative_length_m, remove_spikes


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
        roads = [base_edge_of(lane.getEdge().getID()) for lane in self.lanes]
        self.road_ids = sorted(set(roads))
        self._lanes_of_road = {r: np.array([i for i, x in enumerate(roads) if x == r]) for r in self.road_ids}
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

    def random_start_lane(self, rng: np.random.Generator, road_share: float = 0.0) -> str:
        """A lane drawn by length; with probability `road_share` a road (an edge with all its
        pieces) is drawn uniformly first, so short streets and ramps weigh as much as long roads."""
        pool = np.arange(len(self.lanes))
        if road_share > 0.0 and rng.uniform() < road_share:
            pool = self._lanes_of_road[self.road_ids[rng.integers(len(self.road_ids))]]
        weights = self.lengths_m[pool]
        return self.lanes[int(pool[rng.choice(len(pool), p=weights / weights.sum())])].getID()

    def random_route(self, rng: np.random.Generator, min_length_m: float,
                     start_lane: str | None = None, road_share: float = 0.0) -> LaneRoute:
        """A random walk from a lane (`random_start_lane` if None) until `min_length_m` or a dead end."""
        if start_lane is None:
            start_lane = self.random_start_lane(rng, road_share)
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


def route_junction_commands(net: Any, route: LaneRoute) -> tuple[tuple[float, str], ...]:
    """The navigator's commands along a lane route: `(arc length where the junction lane begins,
    'left' | 'straight' | 'right')` at every junction whose incoming edge offers other exits (as a
    track's `junction_commands`)."""
    out = []
    ids = route.lane_ids
    for i in range(1, len(ids)):
        prev, lid = ids[i - 1], ids[i]
        if prev.startswith(":"):
            continue   # the second internal lane of one junction crossing
        from_lane = net.getLane(prev)
        if lid.startswith(":"):
            conns = [c for c in from_lane.getOutgoing() if c.getViaLaneID() == lid]
        else:
            conns = [c for c in from_lane.getOutgoing() if c.getToLane().getID() == lid]
        command = junction_command_of(conns[0]) if conns else None
        if command is not None:
            out.append((float(route.lane_start_s_m[i]), command))
    return tuple(out)


def route_from_lanes(net: Any, lane_ids: list[str]) -> LaneRoute:
    """Concatenate lane shapes into a route centreline."""
    pieces, starts, s = [], [], 0.0
    for lid in lane_ids:
        shape = np.asarray(net.getLane(lid).getShape3D(), dtype=float)
        starts.append(s)
        s += float(cumulative_length_m(shape)[-1])
        pieces.append(shape)
    return LaneRoute(tuple(lane_ids), np.array(starts), remove_spikes(np.vstack(pieces)))
