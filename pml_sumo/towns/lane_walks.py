"""Lane walks through a SUMO network, as a tracks file follows lanes: the connection to the same lane
index at each junction, else the first one (`LaneGraph`), walked from a start lane (`walks_from`)
and joined into one centreline (`build_walk`). `track_finder` looks for tracks along them."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from pml_sumo.errors import NetworkFileError
from pml_sumo.utils.geometry import cumulative_length_m

STRAIGHT_COMMAND_DIRECTIONS = ("s",)


class WalkLimits(Protocol):
    """How far walks reach (`track_finder.FinderConfig` has these)."""

    max_lead_m: float
    max_gap_m: float
    max_walks_per_lane: int


@dataclass(frozen=True)
class Step:
    """Entering normal lane `lane_id` through internal lanes `via` from the previous lane."""

    via: tuple[str, ...]
    lane_id: str
    choice_turn: str | None   # the command where the turn is a choice at a junction, else None
    at_choice_junction: bool  # the junction offers other exits (also when going straight)


@dataclass
class Walk:
    lane_ids: list[str]
    lane_start_s: np.ndarray
    normal_index: list[int]             # positions in lane_ids of the normal lanes
    centre: np.ndarray                  # (N, 3)
    s: np.ndarray                       # (N,)
    choice_turns_s: list[tuple[float, str]]   # arc length where the junction lane starts, command
    choice_junctions_s: list[float]     # every junction with other exits passed


class LaneGraph:
    """Successor steps of normal lanes, following the lane rule of tracks files."""

    def __init__(self, net: Any, vclass: str) -> None:
        self.net = net
        self.vclass = vclass
        self._steps: dict[str, list[Step]] = {}
        self._shape: dict[str, np.ndarray] = {}
        self._length: dict[str, float] = {}

    def lanes(self) -> list[Any]:
        return [lane for e in self.net.getEdges(withInternal=False) for lane in e.getLanes()
                if lane.allows(self.vclass)]

    def shape(self, lane_id: str) -> np.ndarray:
        if lane_id not in self._shape:
            self._shape[lane_id] = np.asarray(self.lane(lane_id).getShape3D(), dtype=float)
        return self._shape[lane_id]

    def shape_length_m(self, lane_id: str) -> float:
        """Length of the lane's shape in the plane (what tracks files measure)."""
        if lane_id not in self._length:
            self._length[lane_id] = float(cumulative_length_m(self.shape(lane_id))[-1])
        return self._length[lane_id]

    def lane(self, lane_id: str) -> Any:
        try:
            return self.net.getLane(lane_id)
        except KeyError:
            raise NetworkFileError(f"lane {lane_id!r} is missing: read the network with internal "
                                   "lanes (sumolib.net.readNet(..., withInternal=True))") from None

    def steps(self, lane_id: str) -> list[Step]:
        if lane_id in self._steps:
            return self._steps[lane_id]
        lane = self.net.getLane(lane_id)
        edge = lane.getEdge()
        exits = {e.getID() for e in edge.getOutgoing()}
        by_edge: dict[str, list[Any]] = {}
        for conn in lane.getOutgoing():
            target = conn.getToLane().getEdge()
            if target.getFunction() == "internal":
                continue
            by_edge.setdefault(target.getID(), []).append(conn)
        out = []
        for eid, conns in by_edge.items():
            same = [c for c in conns if c.getToLane().getIndex() == lane.getIndex()]
            conn = same[0] if same else conns[0]
            direction = conn.getDirection()
            to_lane = conn.getToLane()
            if direction == "t" or not to_lane.allows(self.vclass):
                continue
            via, v = [], conn.getViaLaneID()
            while v:
                via.append(v)
                onward = [c for c in self.lane(v).getOutgoing() if c.getToLane().getEdge().getID() == eid]
                v = onward[0].getViaLaneID() if onward else ""
            choice = len(exits) > 1
            turn = None
            if choice and direction not in STRAIGHT_COMMAND_DIRECTIONS:
                turn = "left" if direction in ("l", "L") else "right"
            out.append(Step(tuple(via), to_lane.getID(), turn, choice))
        self._steps[lane_id] = out
        return out


def walks_from(graph: LaneGraph, start_lane: str, cfg: WalkLimits) -> list[list[Step]]:
    """Lane walks from a start lane: strict ones and ones with up to two choice turns.

    A first choice turn must lie within `max_lead_m` of the start lane's end, a second within
    `max_gap_m` (+ 60 m) of the first; a walk stops once longer than the start lane +
    2 `max_lead_m` + `max_gap_m` + 200 m, at a dead end, or before revisiting a lane.
    """
    len0 = graph.shape_length_m(start_lane)
    budget_m = len0 + 2 * cfg.max_lead_m + cfg.max_gap_m + 200.0
    out: list[list[Step]] = []
    stack: list[tuple[list[Step], float, set[str], list[float]]] = [([], len0, {start_lane}, [])]
    while stack and len(out) < cfg.max_walks_per_lane:
        steps, length, seen, choice_at = stack.pop()
        lane_id = steps[-1].lane_id if steps else start_lane
        nexts = []
        if length < budget_m:
            for st in graph.steps(lane_id):
                if st.lane_id in seen:
                    continue
                if st.choice_turn is not None:
                    if len(choice_at) >= 2:
                        continue
                    if not choice_at and length > len0 + cfg.max_lead_m:
                        continue
                    if choice_at and length - choice_at[-1] > cfg.max_gap_m + 60.0:
                        continue
                nexts.append(st)
        if not nexts:
            out.append(steps)
            continue
        for st in sorted(nexts, key=lambda x: x.choice_turn is not None, reverse=True):
            add = sum(graph.shape_length_m(v) for v in st.via) + graph.shape_length_m(st.lane_id)
            stack.append((steps + [st], length + add, seen | {st.lane_id},
                          choice_at + [length] if st.choice_turn else choice_at))
    return out


def build_walk(graph: LaneGraph, start_lane: str, steps: list[Step]) -> Walk:
    lane_ids, normal_index = [start_lane], [0]
    choice_lanes: list[tuple[str, str]] = []
    choice_junction_lanes: list[str] = []
    for st in steps:
        first = st.via[0] if st.via else st.lane_id
        if st.choice_turn:
            choice_lanes.append((first, st.choice_turn))
        if st.at_choice_junction:
            choice_junction_lanes.append(first)
        lane_ids.extend(st.via)
        normal_index.append(len(lane_ids))
        lane_ids.append(st.lane_id)
    pieces, starts, acc = [], [], 0.0
    for lid in lane_ids:
        starts.append(acc)
        acc += graph.shape_length_m(lid)
        pieces.append(graph.shape(lid))
    centre = np.vstack(pieces)
    keep = np.concatenate([[True], np.linalg.norm(np.diff(centre[:, :2], axis=0), axis=1) > 1e-3])
    centre = centre[keep]
    start_of = dict(zip(lane_ids, starts))
    return Walk(lane_ids, np.array(starts), normal_index, centre, cumulative_length_m(centre),
                 [(start_of[lid], cmd) for lid, cmd in choice_lanes],
                 [start_of[lid] for lid in choice_junction_lanes])


def point_at(walk: Walk, s_m: float) -> np.ndarray:
    return np.array([np.interp(s_m, walk.s, walk.centre[:, d]) for d in range(2)])


def edges_until(graph: LaneGraph, walk: Walk, s1: float) -> tuple[str, ...]:
    """Normal edges of the walk from its start up to the lane holding arc length `s1`."""
    edges = []
    for pos in walk.normal_index:
        if walk.lane_start_s[pos] > s1 and edges:
            break
        edges.append(graph.net.getLane(walk.lane_ids[pos]).getEdge().getID())
    return tuple(edges)


def street_names(graph: LaneGraph, edges: tuple[str, ...]) -> list[str]:
    names: list[str] = []
    for eid in edges:
        name = graph.net.getEdge(eid).getName() or ""
        if name and (not names or names[-1] != name):
            names.append(name)
    return names
