"""Test tracks: lane sequences through a network, validated, with their reference centreline.

A tracks file (YAML, next to the town's net) lists tracks by id; each has a `kind` and lane
`variants`. A variant names its normal edges in driving order, the lane index on the first edge
(optionally one index per edge), and world start/end points that are projected onto the lane
sequence. Loading validates edges, connections and the measured heading changes of the kind.

Long edges of the built-in towns are split by netconvert into pieces `E`, `E.<pos>`, ... (see
`tools/generate_town_sources.py`); a tracks file may name just `E` and means the whole chain. A
variant's `edges` and `lane_ids` keep only the pieces between its start and end points.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from pml_sumo.errors import TrackFileError
from pml_sumo.towns.pieces import base_edge_of, is_piece_of
from pml_sumo.utils.data_yaml import load_yaml_data
from pml_sumo.utils.geometry import (
    cumulative_length_m,
    polyline_headings_rad,
    project_to_polyline,
    resample_polyline,
    spike_free_indices,
    unwrapped_headings_rad,
)

TRACK_KINDS = ("straight", "one_turn", "two_turns", "junction")
KIND_TURNS = {"straight": 0, "one_turn": 1, "two_turns": 2}
TURN_MIN_DEG = 60.0
STRAIGHT_MAX_TOTAL_DEG = 15.0
MIN_STRAIGHT_LENGTH_M = 150.0
CENTRELINE_STEP_M = 0.5
COMMAND_OF_DIRECTION = {"s": "straight", "l": "left", "L": "left", "r": "right", "R": "right", "t": "left"}
VARIANT_KEYS = {"edges", "lane", "lanes", "start", "end"}
TRACK_KEYS = {"kind", "description", "variants"}


@dataclass(frozen=True)
class JunctionCommand:
    """A route command at a junction where the lane has other exits: where it applies and which way."""

    junction_id: str
    s_m: float            # arc length along the centreline where the junction lane begins
    command: str          # 'left' | 'right' | 'straight'


@dataclass(frozen=True)
class TrackVariant:
    """One lane variant of a track, with its reference centreline (world frame, metres)."""

    track_id: str
    index: int
    edges: tuple[str, ...]
    lane_ids: tuple[str, ...]            # SUMO lane ids in order, internal junction lanes included
    centreline_xyz: np.ndarray = field(repr=False)   # (N, 3), every 0.5 m
    s_m: np.ndarray = field(repr=False)              # (N,) arc length
    heading_rad: np.ndarray = field(repr=False)      # (N,)
    turns_deg: tuple[float, ...] = ()                # signed heading change of each turn (+ = left)
    junction_commands: tuple[JunctionCommand, ...] = ()

    @property
    def length_m(self) -> float:
        return float(self.s_m[-1])

    @property
    def start_xy_yaw(self) -> tuple[float, float, float]:
        return float(self.centreline_xyz[0, 0]), float(self.centreline_xyz[0, 1]), float(self.heading_rad[0])

    @property
    def route_command(self) -> str | None:
        """The first turning command at a junction with other exits, if any."""
        for c in self.junction_commands:
            if c.command != "straight":
                return c.command
        return None

    @property
    def name(self) -> str:
        return f"{self.track_id}{self.index}"


@dataclass(frozen=True)
class Track:
    """A test track: kind and its lane variants."""

    id: str
    kind: str
    description: str
    variants: tuple[TrackVariant, ...]

    @property
    def needs_route_command(self) -> bool:
        return self.kind == "junction"


def measure_turns_deg(centreline_xy: np.ndarray, curvature_min_per_m: float = 1.0 / 800.0,
                      merge_gap_m: float = 10.0, smooth_m: float = 4.0) -> tuple[list[float], float]:
    """Signed heading changes (degrees, + = left) of the turns along a centreline, and the total.

    A turn is a run of curvature of one sign above `curvature_min_per_m` (runs closer than
    `merge_gap_m` are merged); the total is the absolute heading change end to start.
    """
    pts = resample_polyline(np.asarray(centreline_xy)[:, :2], 1.0)
    if len(pts) < 3:
        return [], 0.0
    h = unwrapped_headings_rad(pts)
    k = max(int(smooth_m), 1)
    h_s = np.convolve(np.pad(h, (k, k), mode="edge"), np.ones(2 * k + 1) / (2 * k + 1), mode="valid")
    curv = np.gradient(h_s)  # per metre (1 m resampling)
    sign = np.where(curv > curvature_min_per_m, 1, np.where(curv < -curvature_min_per_m, -1, 0))
    runs: list[list[int]] = []  # [sign, start, end]
    for i, sg in enumerate(sign):
        if sg == 0:
            continue
        if runs and runs[-1][0] == sg and i - runs[-1][2] <= merge_gap_m:
            runs[-1][2] = i
        else:
            runs.append([int(sg), i, i])
    turns = [float(np.degrees(h_s[min(e + 1, len(h_s) - 1)] - h_s[max(s - 1, 0)])) for _, s, e in runs]
    total = float(abs(np.degrees(h[-1] - h[0])))
    return turns, total


def _normal_edges_of(net: Any, lane_ids: Any) -> tuple[str, ...]:
    """The normal edges of a lane sequence, in order, each once."""
    return tuple(dict.fromkeys(net.getLane(lid).getEdge().getID() for lid in lane_ids
                               if not lid.startswith(":")))


def expand_split_edges(net: Any, edges: list[str], where: str) -> tuple[list[str], list[int]]:
    """Each listed edge followed by the pieces netconvert split off it, in driving order.

    Also returns, for every edge of the result, the index of the listed edge it comes from.
    """
    out: list[str] = []
    source: list[int] = []
    for k, eid in enumerate(edges):
        if not net.hasEdge(eid):
            raise TrackFileError(f"{where}: edge {eid!r} does not exist in the network")
        out.append(eid)
        source.append(k)
        base = base_edge_of(eid)
        following = edges[k + 1] if k + 1 < len(edges) else None
        if following is not None and is_piece_of(following, base):
            continue  # the file lists the pieces itself
        current = net.getEdge(eid)
        while True:
            pieces = [e for e in current.getOutgoing() if is_piece_of(e.getID(), base)]
            if len(pieces) != 1 or pieces[0].getID() in out:
                break
            current = pieces[0]
            out.append(current.getID())
            source.append(k)
    return out, source


def split_chain(net: Any, edge_id: str) -> list:
    """The sumolib edges of `edge_id` and of the pieces netconvert split off it, in order."""
    ids, _ = expand_split_edges(net, [edge_id], f"edge {edge_id!r}")
    return [net.getEdge(e) for e in ids]


def _lane_sequence(net: Any, edges: list[str], lanes: list[int] | None, first_lane: int,
                   where: str) -> tuple[list[str], list[tuple[str, Any]]]:
    """Lane ids (with internal lanes) along `edges`; also the connections taken at each junction."""
    for eid in edges:
        if not net.hasEdge(eid):
            raise TrackFileError(f"{where}: edge {eid!r} does not exist in the network")
    edge0 = net.getEdge(edges[0])
    lane_idx = lanes[0] if lanes else first_lane
    if not 0 <= lane_idx < edge0.getLaneNumber():
        raise TrackFileError(f"{where}: lane {lane_idx} does not exist on edge {edges[0]!r} "
                             f"(valid: 0..{edge0.getLaneNumber() - 1})")
    lane = edge0.getLane(lane_idx)
    ids = [lane.getID()]
    taken = []
    for k, eid in enumerate(edges[1:], start=1):
        conns = [c for c in lane.getOutgoing() if c.getToLane().getEdge().getID() == eid]
        if not conns:
            raise TrackFileError(f"{where}: lane sequence disconnected: no connection from lane "
                                 f"{lane.getID()!r} to edge {eid!r}")
        wanted = lanes[k] if lanes and k < len(lanes) else lane.getIndex()
        chosen = [c for c in conns if c.getToLane().getIndex() == wanted]
        if lanes and not chosen:
            raise TrackFileError(f"{where}: no connection from lane {lane.getID()!r} to lane {wanted} "
                                 f"of edge {eid!r}")
        conn = chosen[0] if chosen else conns[0]
        via = conn.getViaLaneID()
        while via:  # a turn may pass several internal lanes (internal junctions)
            ids.append(via)
            onward = [c for c in net.getLane(via).getOutgoing() if c.getToLane().getEdge().getID() == eid]
            via = onward[0].getViaLaneID() if onward else ""
        taken.append((lane.getEdge().getToNode().getID(), conn))
        lane = conn.getToLane()
        ids.append(lane.getID())
    return ids, taken


def _junction_commands(net: Any, taken: list[tuple[str, Any]], lane_ids: list[str],
                       s_of_lane_start: dict[str, float]) -> list[JunctionCommand]:
    """Commands at junctions where the incoming lane's edge offers other exits."""
    out = []
    for node_id, conn in taken:
        command = junction_command_of(conn)
        if command is None:
            continue
        via = conn.getViaLaneID() or conn.getToLane().getID()
        out.append(JunctionCommand(node_id, float(s_of_lane_start.get(via, 0.0)), command))
    return out


def junction_command_of(conn: Any) -> str | None:
    """The route command of taking sumolib connection `conn`: 'left' / 'straight' / 'right' where
    its incoming edge offers other exits, None where it does not (no choice, no command)."""
    if len({e.getID() for e in conn.getFromLane().getEdge().getOutgoing()}) <= 1:
        return None
    return COMMAND_OF_DIRECTION.get(conn.getDirection(), "straight")


def _int_value(value: Any, key: str, where: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise TrackFileError(f"{where}: {key} {value!r} must be an integer lane index (0 = rightmost)")
    return value


def _int_list(value: Any, key: str, where: str) -> list[int]:
    if not isinstance(value, list):
        raise TrackFileError(f"{where}: {key!r} must be a list of lane indices, got {value!r}")
    return [_int_value(v, f"{key} entry", where) for v in value]


def _edge_list(value: Any, where: str) -> list[str]:
    """Edge ids from a YAML list (ids may be numbers, as in OSM imports); a bare string is an error."""
    if not isinstance(value, list):
        raise TrackFileError(f"{where}: 'edges' must be a list of edge ids, got {value!r} "
                             f"(write [{value!r}] for one edge)")
    for e in value:
        if isinstance(e, bool) or not isinstance(e, (str, int)) or str(e) == "":
            raise TrackFileError(f"{where}: edge id {e!r} must be a non-empty string or integer")
    return [str(e) for e in value]


def build_variant(net: Any, track_id: str, index: int, spec: dict, where: str) -> TrackVariant:
    """Validate one variant spec against the network and compute its centreline."""
    unknown = set(spec) - VARIANT_KEYS
    if unknown:
        raise TrackFileError(f"{where}: unknown keys {sorted(unknown)} (valid: {sorted(VARIANT_KEYS)})")
    for key in ("edges", "start", "end"):
        if key not in spec:
            raise TrackFileError(f"{where}: missing key {key!r}")
    edges = _edge_list(spec["edges"], where)
    if not edges:
        raise TrackFileError(f"{where}: 'edges' is empty")
    lanes = _int_list(spec["lanes"], "lanes", where) if "lanes" in spec else None
    if lanes and len(lanes) > len(edges):
        raise TrackFileError(f"{where}: 'lanes' has {len(lanes)} entries for {len(edges)} edges")
    edges, source = expand_split_edges(net, edges, where)
    if lanes:
        lanes = [lanes[k] for k in source if k < len(lanes)]
    lane_ids, taken = _lane_sequence(net, edges, lanes, _int_value(spec.get("lane", 0), "lane", where), where)
    pieces, first_vertex, n_vertices = [], {}, 0
    for lid in lane_ids:
        shape = np.asarray(net.getLane(lid).getShape3D(), dtype=float)
        if pieces and np.linalg.norm(shape[0, :2] - pieces[-1][-1, :2]) > 0.5:
            raise TrackFileError(f"{where}: lane {lid!r} does not start where the previous lane ends")
        first_vertex[lid] = n_vertices
        n_vertices += len(shape)
        pieces.append(shape)
    kept = spike_free_indices(np.vstack(pieces))
    full = np.vstack(pieces)[kept]
    s_full = cumulative_length_m(full)
    # each lane begins at the last kept vertex at or before its first one (a lane's first vertex
    # repeats the previous lane's last, and only one of the two is kept)
    starts = {lid: float(s_full[max(int(np.searchsorted(kept, v, side="right")) - 1, 0)])
              for lid, v in first_vertex.items()}
    try:
        start_xy = np.asarray(spec["start"], dtype=float).reshape(2)
        end_xy = np.asarray(spec["end"], dtype=float).reshape(2)
    except (TypeError, ValueError) as exc:
        raise TrackFileError(f"{where}: 'start' and 'end' must be [x, y] in metres") from exc
    for label, xy in (("start", start_xy), ("end", end_xy)):
        if not np.isfinite(xy).all():
            raise TrackFileError(f"{where}: {label} {spec[label]!r} is not a finite point; give [x, y] in metres")
    d0, s0, _ = project_to_polyline(start_xy[None], full[:, :2], s_full)
    d1, s1, _ = project_to_polyline(end_xy[None], full[:, :2], s_full)
    for label, d in (("start", d0[0]), ("end", d1[0])):
        if d > 10.0:
            raise TrackFileError(f"{where}: {label} point lies {d:.1f} m from the lane sequence (max 10 m)")
    if s1[0] <= s0[0] + 1.0:
        raise TrackFileError(f"{where}: end lies before start along the lanes ({s0[0]:.1f} m, {s1[0]:.1f} m)")
    inner = full[(s_full > s0[0]) & (s_full < s1[0])]
    p0 = np.array([np.interp(s0[0], s_full, full[:, d]) for d in range(3)])
    p1 = np.array([np.interp(s1[0], s_full, full[:, d]) for d in range(3)])
    centre = resample_polyline(np.vstack([p0, inner, p1]), CENTRELINE_STEP_M)
    s = cumulative_length_m(centre)
    commands = [JunctionCommand(c.junction_id, c.s_m - s0[0], c.command)
                for c in _junction_commands(net, taken, lane_ids, starts) if s0[0] <= c.s_m <= s1[0]]
    turns, _ = measure_turns_deg(centre)
    lane_ids = _lanes_between(lane_ids, starts, s0[0], s1[0])
    return TrackVariant(track_id, index, _normal_edges_of(net, lane_ids), tuple(lane_ids), centre, s,
                        polyline_headings_rad(centre), tuple(t for t in turns), tuple(commands))


def _lanes_between(lane_ids: list[str], starts: dict[str, float], s_from: float,
                   s_to: float) -> list[str]:
    """The lanes that the stretch `[s_from, s_to]` touches, starting on a normal lane."""
    first = 0
    for i, lid in enumerate(lane_ids):
        if starts[lid] <= s_from and not lid.startswith(":"):
            first = i
    last = max(i for i, lid in enumerate(lane_ids) if starts[lid] < s_to)
    return lane_ids[first:last + 1]


def lane_starts_m(net: Any, variant: TrackVariant) -> tuple[list[str], np.ndarray]:
    """The variant's normal lanes and the arc length along its centreline where each begins."""
    normal = [lid for lid in variant.lane_ids if not lid.startswith(":")]
    firsts = np.array([net.getLane(lid).getShape()[0][:2] for lid in normal], dtype=float)
    _, s, _ = project_to_polyline(firsts, variant.centreline_xyz[:, :2], variant.s_m)
    s = np.maximum.accumulate(np.clip(s, 0.0, None))
    s[0] = 0.0
    return normal, s


START_FRONT_M = 2.5  # a vehicle's front bumper lies about this far ahead of its centre


def trim_start(net: Any, variant: TrackVariant, offset_m: float,
               lane_starts: tuple[list[str], np.ndarray] | None = None) -> TrackVariant:
    """The same variant starting `offset_m` further along: centreline, lanes (from the one under
    the new start's front bumper, or the next one when that lies in a junction), edges and
    junction commands follow. lane_starts: `lane_starts_m(net, variant)`, if the caller has it."""
    if not 0.0 <= offset_m < variant.length_m - 5.0:
        raise TrackFileError(f"start offset {offset_m} m lies outside track {variant.name} "
                             f"({variant.length_m:.0f} m; at most {variant.length_m - 5.0:.0f} m)")
    if offset_m == 0.0:
        return variant
    i0 = int(np.searchsorted(variant.s_m, offset_m))
    centre = variant.centreline_xyz[i0:]
    s = cumulative_length_m(centre)
    shift = float(variant.s_m[i0])
    normal, starts = lane_starts if lane_starts is not None else lane_starts_m(net, variant)
    front = shift + START_FRONT_M
    k = int(np.searchsorted(starts, front, side="right")) - 1
    if k + 1 < len(normal) and front > starts[k] + net.getLane(normal[k]).getLength():
        k += 1  # the front bumper is inside the junction after lane k
    first = normal[k]
    lane_ids = variant.lane_ids[variant.lane_ids.index(first):]
    commands = tuple(replace(c, s_m=c.s_m - shift) for c in variant.junction_commands if c.s_m >= shift)
    turns, _ = measure_turns_deg(centre)
    return replace(variant, edges=_normal_edges_of(net, lane_ids), lane_ids=lane_ids, centreline_xyz=centre, s_m=s,
                   heading_rad=polyline_headings_rad(centre), turns_deg=tuple(turns), junction_commands=commands)


@dataclass(frozen=True)
class DrivableLimits:
    """What the ego's kinematic bicycle can follow at the evaluation speed, with margin.

    The bicycle's tightest curvature is tan(max_steer) / wheelbase (tan 35 deg / 2.8 m = 0.25 1/m,
    radius 4.0 m); a centreline may use `1 / curvature_margin` of it. At `speed_kmh` the lateral
    acceleration v^2 * curvature stays within `lateral_accel_max_m_s2` (15 m/s^2, so that at 30 km/h
    the steering limit decides: far looser than dry tyre friction, about 8 m/s^2, because the ego is
    a kinematic bicycle without tyre slip; lower it for a tyre model; it binds at higher speeds,
    radius >= 18.5 m at 60 km/h). A heading change of `kink_max_deg` or more within `kink_window_m` is a kink (a
    junction whose lane shapes meet at an angle), undrivable at any speed.
    """

    wheelbase_m: float = 2.8
    max_steer_deg: float = 35.0
    curvature_margin: float = 1.15
    speed_kmh: float = 30.0
    lateral_accel_max_m_s2: float = 15.0
    window_m: float = 4.0
    kink_max_deg: float = 60.0
    kink_window_m: float = 2.0

    def __post_init__(self) -> None:
        for name in ("wheelbase_m", "speed_kmh", "lateral_accel_max_m_s2", "window_m", "kink_window_m"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value > 0.0):
                raise TrackFileError(f"DrivableLimits {name} must be positive, got {value!r}")
        if not 1.0 <= self.curvature_margin <= 10.0 or not 1.0 <= self.max_steer_deg < 80.0:
            raise TrackFileError(f"DrivableLimits curvature_margin {self.curvature_margin!r} must be in 1..10 "
                                 f"and max_steer_deg {self.max_steer_deg!r} in 1..80")

    @property
    def curvature_max_1_m(self) -> float:
        """The largest curvature allowed (1/m): the tighter of the steering and friction limits."""
        steer = np.tan(np.radians(self.max_steer_deg)) / self.wheelbase_m / self.curvature_margin
        v = self.speed_kmh / 3.6
        return float(min(steer, self.lateral_accel_max_m_s2 / v ** 2))


def drivability_problems(centreline_xy: np.ndarray, limits: DrivableLimits | None = None) -> list[str]:
    """Why a centreline `(N, 2+)` cannot be driven (empty if it can): a kink, or a curvature
    (heading change over `limits.window_m`) above `limits.curvature_max_1_m`."""
    lim = limits or DrivableLimits()
    pts = resample_polyline(np.asarray(centreline_xy, dtype=float)[:, :2], CENTRELINE_STEP_M)
    if len(pts) < 3:
        return []
    h = unwrapped_headings_rad(pts)
    s = cumulative_length_m(pts)
    out = []
    for window, what in ((lim.kink_window_m, "kink"), (lim.window_m, "curvature")):
        j = np.searchsorted(s, s + window)
        ok = j < len(s)
        if not np.any(ok):
            continue
        i = np.flatnonzero(ok)
        turn = np.abs(h[j[ok]] - h[i])                                   # rad over `window`
        k = int(np.argmax(turn))
        if what == "kink" and np.degrees(turn[k]) >= lim.kink_max_deg:
            out.append(f"heading jump of {np.degrees(turn[k]):.0f} deg within {window:g} m at s = {s[i[k]]:.0f} m")
            break
        kappa = turn[k] / max(float(s[j[ok]][k] - s[i[k]]), window)
        if what == "curvature" and kappa > lim.curvature_max_1_m:
            out.append(f"curvature {kappa:.3f} 1/m (radius {1 / kappa:.1f} m) at s = {s[i[k]]:.0f} m above "
                       f"{lim.curvature_max_1_m:.3f} 1/m (radius {1 / lim.curvature_max_1_m:.1f} m) at "
                       f"{lim.speed_kmh:g} km/h")
    return out


def check_kind(track_id: str, kind: str, variant: TrackVariant, where: str) -> None:
    """Raise TrackFileError unless the measured geometry matches the track's kind."""
    turns, total = measure_turns_deg(variant.centreline_xyz)
    big = [t for t in turns if abs(t) >= TURN_MIN_DEG]
    if kind == "straight":
        if big or total > STRAIGHT_MAX_TOTAL_DEG:
            raise TrackFileError(f"{where}: kind 'straight' but heading changes by {total:.0f} deg")
        if variant.length_m < MIN_STRAIGHT_LENGTH_M:
            raise TrackFileError(f"{where}: straight track is {variant.length_m:.0f} m long "
                                 f"(at least {MIN_STRAIGHT_LENGTH_M:.0f} m)")
    elif kind in KIND_TURNS:
        if len(big) != KIND_TURNS[kind]:
            raise TrackFileError(f"{where}: kind {kind!r} needs {KIND_TURNS[kind]} turns of >= "
                                 f"{TURN_MIN_DEG:.0f} deg, measured {[round(t) for t in turns]}")
        if any(c.command != "straight" for c in variant.junction_commands):
            raise TrackFileError(f"{where}: kind {kind!r} must not turn at a junction with other exits; "
                                 "use kind 'junction'")
    elif kind == "junction":
        if variant.route_command is None:
            raise TrackFileError(f"{where}: kind 'junction' needs a turn at a junction with other exits")


TOP_LEVEL_KEYS = {"town", "tracks", "description"}


def _track_id(raw_id: Any, path: Path, seen: dict[str, Track]) -> str:
    """A track id of a tracks file as text: a non-empty string or an integer, not yet used."""
    if isinstance(raw_id, bool) or not isinstance(raw_id, (str, int)) or not str(raw_id).strip():
        raise TrackFileError(f"tracks file {path}: track id {raw_id!r} is not a name; "
                             "give each track a non-empty id such as A, B or C")
    track_id = str(raw_id)
    if track_id in seen:
        raise TrackFileError(f"tracks file {path}: track id {track_id!r} is given twice; keep one")
    return track_id


class UndrivableTrackWarning(UserWarning):
    """A hand-written track that the track finder would reject as undrivable."""


class ImplausibleTrackWarning(UserWarning):
    """A track on geometry no car road has: lanes far too narrow, or a grade far too steep."""


MIN_LANE_WIDTH_M = 2.0    # the narrowest lanes of real roads are about 2.5 m; a car is 1.8 m wide
MAX_GRADE = 0.30          # the steepest public streets reach about 35 %; roads rarely exceed 15 %
GRADE_WINDOW_M = 20.0


def implausible_geometry(net: Any, variant: TrackVariant) -> list[str]:
    """Why a variant's road is no car road (empty if it is one): a lane narrower than
    `MIN_LANE_WIDTH_M`, or a grade above `MAX_GRADE` over `GRADE_WINDOW_M`."""
    out = []
    widths = {lid: float(net.getLane(lid).getWidth()) for lid in variant.lane_ids if not lid.startswith(":")}
    if widths and min(widths.values()) < MIN_LANE_WIDTH_M:
        lane, width = min(widths.items(), key=lambda kv: kv[1])
        out.append(f"lane {lane} is {width:.2f} m wide (a car needs a lane of at least {MIN_LANE_WIDTH_M:g} m)")
    s, z = variant.s_m, variant.centreline_xyz[:, 2]
    j = np.searchsorted(s, s + GRADE_WINDOW_M)
    ok = np.flatnonzero(j < len(s))
    if len(ok):
        grade = np.abs(z[j[ok]] - z[ok]) / np.maximum(s[j[ok]] - s[ok], 1e-9)
        k = int(np.argmax(grade))
        if grade[k] > MAX_GRADE:
            out.append(f"a grade of {100 * grade[k]:.0f} % at s = {s[ok[k]]:.0f} m (roads stay below "
                       f"{100 * MAX_GRADE:.0f} %)")
    return out


def load_tracks(net: Any, path: Path, limits: DrivableLimits | None = None) -> dict[str, Track]:
    """Parse and validate a tracks file against a sumolib net (loaded with internal lanes).

    Variants that the bicycle cannot follow (`drivability_problems` under `limits`) load with an
    `UndrivableTrackWarning`: the file's author decides."""
    path = Path(path)
    data = load_yaml_data(path, TrackFileError, "tracks file")
    if not isinstance(data, dict) or not isinstance(data.get("tracks"), dict):
        raise TrackFileError(f"tracks file {path} must hold a mapping 'tracks: {{ID: {{...}}}}'")
    unknown_top = sorted(map(str, set(data) - TOP_LEVEL_KEYS))
    if unknown_top:
        raise TrackFileError(f"tracks file {path}: unknown top-level keys {unknown_top} "
                             f"(valid: {sorted(TOP_LEVEL_KEYS)}; tracks go under 'tracks:')")
    tracks = {}
    for raw_id, tspec in data["tracks"].items():
        track_id = _track_id(raw_id, path, tracks)
        where = f"{path.name}: track {track_id}"
        if not isinstance(tspec, dict):
            raise TrackFileError(f"{where}: must be a mapping with keys {sorted(TRACK_KEYS)}")
        unknown = set(tspec) - TRACK_KEYS
        if unknown:
            raise TrackFileError(f"{where}: unknown keys {sorted(unknown)} (valid: {sorted(TRACK_KEYS)})")
        kind = tspec.get("kind")
        if kind not in TRACK_KINDS:
            raise TrackFileError(f"{where}: kind {kind!r} is not one of {list(TRACK_KINDS)}")
        variants = []
        if not isinstance(tspec.get("variants") or [], list):
            raise TrackFileError(f"{where}: 'variants' must be a list of variant mappings, "
                                 f"got {tspec.get('variants')!r}")
        for i, vspec in enumerate(tspec.get("variants") or []):
            vwhere = f"{where}, variant {i}"
            if not isinstance(vspec, dict):
                raise TrackFileError(f"{vwhere}: must be a mapping with keys {sorted(VARIANT_KEYS)}")
            variant = build_variant(net, track_id, i, vspec, vwhere)
            check_kind(track_id, kind, variant, vwhere)
            for problem in drivability_problems(variant.centreline_xyz, limits):
                warnings.warn(f"{vwhere}: {problem} (the track finder would reject it)",
                              UndrivableTrackWarning, stacklevel=2)
            for problem in implausible_geometry(net, variant):
                warnings.warn(f"{vwhere}: {problem}; results on it say little about real roads",
                              ImplausibleTrackWarning, stacklevel=2)
            variants.append(variant)
        if not variants:
            raise TrackFileError(f"{where}: has no variants")
        tracks[track_id] = Track(track_id, kind, str(tspec.get("description", "")), tuple(variants))
    return tracks
