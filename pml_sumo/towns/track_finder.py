"""Find test tracks in any SUMO network from the heading changes along connected lane sequences.

Walks follow lanes through junctions as a tracks file would (the connection to the same lane
index, else the first one). A walk is *strict* while it only turns where the road itself does:
inside an edge, or at a junction whose incoming edge has a single exit, or straight on at a
junction with several exits. Strict walks give the tracks the paper uses:

- `A` straight: at least 150 m (200 m wanted), heading change small;
- `B` one turn: one heading change of >= 60 deg, with straight lead-in and lead-out;
- `C` two turns: two separate heading changes of >= 60 deg.

Walks that turn off at a junction with other exits (a choice, which needs a route command) give
kind `junction` tracks: `JB` with one such turn, `JC` with two turns of which at least one is a
choice. Each track gets up to four variants on distinct lane sequences, spread over the town.
Every variant is checked with the same validation `load_tracks` applies, so the written file loads,
and must be drivable (`tracks.drivability_problems`: no kink, no curvature above what the ego's
bicycle can follow at the evaluation speed with margin); the tracks file says why a kind has fewer
variants. Variants of one track lie at distinct places: no two share more than half of a lane
sequence's length (other lanes of the same road are distinct places, as in the paper).
"""
from __future__ import annotations

import json
import math
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import sumolib

from pml_sumo.errors import ConfigError, NetworkFileError, PmlSumoError, TrackFileError
from pml_sumo.towns.lane_walks import (  # noqa: F401  (STRAIGHT_COMMAND_DIRECTIONS: re-exported)
    STRAIGHT_COMMAND_DIRECTIONS,
    LaneGraph,
    Walk,
    build_walk,
    edges_until,
    point_at,
    street_names,
    walks_from,
)
from pml_sumo.towns.net_file import check_net_file
from pml_sumo.towns.tracks import (
    MIN_STRAIGHT_LENGTH_M,
    TURN_MIN_DEG,
    DrivableLimits,
    Track,
    TrackVariant,
    build_variant,
    check_kind,
    drivability_problems,
    load_tracks,
)
from pml_sumo.utils.geometry import cumulative_length_m, unwrapped_headings_rad
from pml_sumo.utils.numbers import check_seed

TRACK_IDS = ("A", "B", "C", "JB", "JC")
KIND_OF_TRACK = {"A": "straight", "B": "one_turn", "C": "two_turns", "JB": "junction", "JC": "junction"}
TURNS_OF_TRACK = {"A": 0, "B": 1, "C": 2, "JB": 1, "JC": 2}


@dataclass(frozen=True)
class FinderConfig:
    """Lengths in metres, angles in degrees; `max_start_lanes` bounds the work on large networks."""

    vclass: str = "passenger"
    max_variants: int = 4
    straight_length_m: float = 200.0
    lead_m: float = 60.0
    min_lead_m: float = 25.0
    max_lead_m: float = 150.0
    max_gap_m: float = 400.0
    min_gap_m: float = 15.0
    other_turn_max_deg: float = 40.0    # no other heading change this big inside a track
    straight_max_turn_deg: float = 20.0  # straight tracks: no single bend this big ...
    straight_max_total_deg: float = 10.0  # ... and this little change end to start
    max_start_lanes: int = 400
    max_walks_per_lane: int = 40
    enough_candidates: int = 40          # per track id: stop looking once every id has this many
    seed: int = 0
    limits: DrivableLimits = field(default_factory=DrivableLimits)  # what the ego can follow
    max_shared_fraction: float = 0.5     # variants share at most this fraction of a lane sequence's length

    def __post_init__(self) -> None:
        check_seed(self.seed)
        if not 1 <= self.max_variants <= 16:
            raise ConfigError(f"max_variants must be in 1..16, got {self.max_variants!r}")
        if self.straight_length_m < MIN_STRAIGHT_LENGTH_M:
            raise ConfigError(f"straight_length_m must be >= {MIN_STRAIGHT_LENGTH_M:g} m, "
                              f"got {self.straight_length_m!r}")
        for name in ("lead_m", "min_lead_m", "max_lead_m", "max_gap_m", "min_gap_m"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ConfigError(f"{name} must be positive and finite, got {value!r}")
        if not self.min_lead_m <= self.lead_m <= self.max_lead_m:
            raise ConfigError(f"need min_lead_m <= lead_m <= max_lead_m, got {self.min_lead_m}, "
                              f"{self.lead_m}, {self.max_lead_m}")
        for name in ("max_start_lanes", "max_walks_per_lane", "enough_candidates"):
            if getattr(self, name) < 1:
                raise ConfigError(f"{name} must be >= 1, got {getattr(self, name)!r}")


@dataclass(frozen=True)
class TurnRun:
    """A heading change along a centreline: where it starts and ends (arc length) and its size."""

    s_start_m: float
    s_end_m: float
    angle_deg: float  # + = left


def turn_runs(centreline_xy: np.ndarray, curvature_min_per_m: float = 1.0 / 800.0,
              merge_gap_m: float = 10.0, smooth_m: float = 4.0) -> list[TurnRun]:
    """Turns along a centreline with their positions; the detector of `measure_turns_deg`."""
    return _heading_profile(centreline_xy, curvature_min_per_m, merge_gap_m, smooth_m)[2]


def _resample_1m(xy: np.ndarray) -> np.ndarray:
    """`resample_polyline(xy, 1.0)` without its per-vertex loop (duplicates dropped at once)."""
    keep = np.concatenate([[True], np.linalg.norm(np.diff(xy, axis=0), axis=1) > 1e-3])
    xy = xy[keep]
    s = cumulative_length_m(xy)
    if len(xy) < 2 or s[-1] <= 0.0:
        return xy.copy()
    s_new = np.linspace(0.0, s[-1], max(int(np.ceil(s[-1])), 1) + 1)
    return np.stack([np.interp(s_new, s, xy[:, 0]), np.interp(s_new, s, xy[:, 1])], axis=1)


def _heading_profile(centreline_xy: np.ndarray, curvature_min_per_m: float = 1.0 / 800.0,
                     merge_gap_m: float = 10.0, smooth_m: float = 4.0
                     ) -> tuple[np.ndarray, np.ndarray, list[TurnRun]]:
    """Arc length `(M,)` every metre, smoothed unwrapped heading `(M,)` in radians, and the turns."""
    pts = _resample_1m(np.asarray(centreline_xy, dtype=float)[:, :2])
    s = cumulative_length_m(pts)
    if len(pts) < 3:
        return s, np.zeros(len(pts)), []
    h = unwrapped_headings_rad(pts)
    k = max(int(smooth_m), 1)
    h_s = np.convolve(np.pad(h, (k, k), mode="edge"), np.ones(2 * k + 1) / (2 * k + 1), mode="valid")
    curv = np.gradient(h_s)
    sign = np.where(curv > curvature_min_per_m, 1, np.where(curv < -curvature_min_per_m, -1, 0))
    runs: list[list[int]] = []
    for i in np.flatnonzero(sign):
        sg = sign[i]
        if runs and runs[-1][0] == sg and i - runs[-1][2] <= merge_gap_m:
            runs[-1][2] = int(i)
        else:
            runs.append([int(sg), int(i), int(i)])
    last = len(h_s) - 1
    return s, h_s, [TurnRun(float(s[a]), float(s[b]),
                            float(np.degrees(h_s[min(b + 1, last)] - h_s[max(a - 1, 0)])))
                    for _, a, b in runs]


@dataclass(frozen=True)
class _Candidate:
    track_id: str
    score: float
    edges: tuple[str, ...]
    lane_index: int
    start_xy: tuple[float, float]
    end_xy: tuple[float, float]
    length_m: float
    normal_lanes: frozenset[str]
    normal_edges: frozenset[str]
    description: str


@dataclass
class TrackSearch:
    """What the finder found: YAML-ready specs and validated tracks by id, and what is missing."""

    specs: dict[str, dict[str, Any]] = field(default_factory=dict)
    tracks: dict[str, Track] = field(default_factory=dict)
    missing: dict[str, str] = field(default_factory=dict)   # track id -> why none was found
    rejected: dict[str, dict[str, int]] = field(default_factory=dict)  # track id -> reason -> count
    config: FinderConfig | None = None
    n_walks: int = 0
    n_start_lanes: int = 0

    def summary_lines(self) -> list[str]:
        lines = []
        for tid in TRACK_IDS:
            if tid in self.tracks:
                t = self.tracks[tid]
                lengths = ", ".join(f"{v.length_m:.0f}" for v in t.variants)
                turns = "; ".join(",".join(f"{x:+.0f}" for x in v.turns_deg if abs(x) >= TURN_MIN_DEG) or "-"
                                  for v in t.variants)
                lines.append(f"{tid} ({t.kind}): {len(t.variants)} variants, lengths {lengths} m, "
                             f"turns [{turns}] deg")
            else:
                lines.append(f"{tid} ({KIND_OF_TRACK[tid]}): none - {self.missing.get(tid, 'not found')}")
        return lines


def _windows(graph: LaneGraph, walk: Walk, cfg: FinderConfig, seen: set[tuple]) -> list[_Candidate]:
    """Candidate tracks on one walk, each starting on the walk's first lane.

    Windows are judged on the walk's own heading profile (cheap); the chosen ones are validated
    exactly later. `seen` holds the windows judged already (walks share their beginnings).
    """
    end_s = float(walk.s[-1]) - 1.0
    len0 = float(walk.lane_start_s[1]) if len(walk.lane_ids) > 1 else float(walk.s[-1])
    lo0, hi0 = min(2.0, 0.25 * len0), max(len0 - 1.0, min(2.0, 0.25 * len0))
    prof_s, prof_h, all_runs = _heading_profile(walk.centre)
    runs = [r for r in all_runs if abs(r.angle_deg) >= cfg.other_turn_max_deg]
    out: list[_Candidate] = []

    def add(track_id: str, s0: float, s1: float, score: float, what: str) -> None:
        if s1 > end_s or s0 < 0.0 or s1 - s0 < 20.0:
            return
        choices = [(s, c) for s, c in walk.choice_turns_s if s0 <= s <= s1]
        if (track_id in ("A", "B", "C")) == bool(choices):
            return
        n_lanes = int(np.searchsorted(walk.lane_start_s, s1, side="right"))
        key = (track_id, tuple(walk.lane_ids[:n_lanes]), round(s0, 1), round(s1, 1))
        if key in seen:
            return
        seen.add(key)
        inside = [r for r in all_runs if r.s_end_m > s0 and r.s_start_m < s1]
        big = [r for r in inside if abs(r.angle_deg) >= TURN_MIN_DEG]
        if track_id == "A":
            total = abs(math.degrees(float(np.interp(s1, prof_s, prof_h) - np.interp(s0, prof_s, prof_h))))
            if max((abs(r.angle_deg) for r in inside), default=0.0) >= cfg.straight_max_turn_deg \
                    or total > cfg.straight_max_total_deg:
                return
            score += total / 5.0
        else:
            if any(abs(r.angle_deg) >= cfg.other_turn_max_deg and (r.s_start_m < s0 or r.s_end_m > s1)
                   for r in inside):
                return
            if len(big) != TURNS_OF_TRACK[track_id] or any(
                    cfg.other_turn_max_deg <= abs(r.angle_deg) < TURN_MIN_DEG for r in inside):
                return
            near = 15.0  # a choice turn must be one of the big heading changes
            if any(not any(r.s_start_m - near <= s <= r.s_end_m + near for r in big) for s, _ in choices):
                return
        junctions = sum(1 for s in walk.choice_junctions_s if s0 <= s <= s1)
        edges = edges_until(graph, walk, s1)
        lane0 = graph.net.getLane(walk.lane_ids[0])
        names = street_names(graph, edges)
        where = " -> ".join(names) if names else f"edges {edges[0]} .. {edges[-1]}"
        turn_text = ", ".join(f"{'left' if r.angle_deg > 0 else 'right'} {abs(r.angle_deg):.0f} deg"
                              for r in big)
        cmd_text = ", ".join(c for _, c in choices)
        desc = f"{where}: {what}" + (f" ({turn_text})" if turn_text else "") + \
            (f", route command {cmd_text}" if cmd_text else "")
        p0, p1 = point_at(walk, s0), point_at(walk, s1)
        out.append(_Candidate(track_id, score + 0.3 * junctions, edges, lane0.getIndex(),
                              (round(float(p0[0]), 2), round(float(p0[1]), 2)),
                              (round(float(p1[0]), 2), round(float(p1[1]), 2)), s1 - s0,
                              frozenset(walk.lane_ids[p] for p in walk.normal_index
                                        if walk.lane_start_s[p] <= s1), frozenset(edges), desc))

    # A: straight windows starting on the first lane, at its start or just after a bend on it
    bends = [r for r in all_runs if abs(r.angle_deg) >= 3.0]
    starts = [lo0] + [r.s_end_m + 3.0 for r in bends if lo0 < r.s_end_m + 3.0 <= hi0]
    target = cfg.straight_length_m
    for s0 in starts:
        ahead = [r.s_start_m - 3.0 for r in bends if r.s_start_m - 3.0 > s0]
        for s1 in (s0 + target, min(ahead, default=end_s)):
            s1 = min(s1, end_s)
            if s1 - s0 >= MIN_STRAIGHT_LENGTH_M + 5.0:
                add("A", float(s0), float(s1), abs(target - (s1 - s0)) / 50.0, f"{s1 - s0:.0f} m straight")

    def s_start_for(i: int) -> tuple[float, float] | None:
        r = runs[i]
        floor = runs[i - 1].s_end_m + 10.0 if i > 0 else lo0
        s0 = max(lo0, floor, r.s_start_m - cfg.lead_m)
        if s0 > hi0:
            s0 = hi0
        lead = r.s_start_m - s0
        if s0 < floor or not cfg.min_lead_m <= lead <= cfg.max_lead_m:
            return None
        return s0, abs(lead - cfg.lead_m) / cfg.lead_m

    def s_end_for(j: int) -> tuple[float, float] | None:
        r = runs[j]
        ceiling = runs[j + 1].s_start_m - 10.0 if j + 1 < len(runs) else end_s
        s1 = min(r.s_end_m + cfg.lead_m, ceiling, end_s)
        lead = s1 - r.s_end_m
        if lead < cfg.min_lead_m:
            return None
        return s1, abs(lead - cfg.lead_m) / cfg.lead_m

    for i, r in enumerate(runs):
        if abs(r.angle_deg) < TURN_MIN_DEG:
            continue
        a, b = s_start_for(i), s_end_for(i)
        if a and b:
            score = abs(abs(r.angle_deg) - 90.0) / 30.0 + a[1] + b[1]
            add("B", a[0], b[0], score, "one turn")
            add("JB", a[0], b[0], score, "one turn at a junction")
        if i + 1 < len(runs) and abs(runs[i + 1].angle_deg) >= TURN_MIN_DEG:
            gap = runs[i + 1].s_start_m - r.s_end_m
            c = s_end_for(i + 1)
            if a and c and cfg.min_gap_m <= gap <= cfg.max_gap_m:
                score = (abs(abs(r.angle_deg) - 90.0) + abs(abs(runs[i + 1].angle_deg) - 90.0)) / 30.0 \
                    + a[1] + c[1] + gap / cfg.max_gap_m
                add("C", a[0], c[0], score, "two turns")
                add("JC", a[0], c[0], score, "two turns, at least one at a junction")
    return out


def _validated(net: Any, cand: _Candidate, index: int, limits: DrivableLimits) -> TrackVariant | str:
    """The candidate's validated variant, or why it was rejected (a short reason)."""
    spec = _variant_spec(cand)
    try:
        variant = build_variant(net, cand.track_id, index, spec, f"candidate {cand.track_id}{index}")
        check_kind(cand.track_id, KIND_OF_TRACK[cand.track_id], variant, "candidate")
    except TrackFileError:
        return "failed validation"
    if abs(variant.length_m - cand.length_m) > 2.0:  # the start or end snapped elsewhere
        return "failed validation"
    problems = drivability_problems(variant.centreline_xyz, limits)
    if problems:
        return "heading jump (kink)" if problems[0].startswith("heading jump") else "too tight to follow"
    return variant


def _variant_spec(cand: _Candidate) -> dict[str, Any]:
    return {"edges": list(cand.edges), "lane": cand.lane_index, "start": list(cand.start_xy),
            "end": list(cand.end_xy)}


def _select(net: Any, cands: list[_Candidate], cfg: FinderConfig,
            reasons: dict[str, int] | None = None) -> list[tuple[_Candidate, TrackVariant]]:
    """Best-scoring drivable candidates at distinct places, spread out (little overlap first).

    `reasons` counts why candidates were rejected."""
    chosen: list[tuple[_Candidate, TrackVariant]] = []
    rejected: set[int] = set()
    reasons = {} if reasons is None else reasons
    length: dict[str, float] = {}

    def lane_length(lid: str) -> float:
        if lid not in length:
            length[lid] = float(net.getLane(lid).getLength())
        return length[lid]

    def overlap(a: frozenset[str], b: frozenset[str]) -> float:
        return len(a & b) / len(a | b)

    def shared(a: frozenset[str], b: frozenset[str]) -> float:
        """The fraction of the shorter lane sequence's length that both drive."""
        both = sum(lane_length(x) for x in a & b)
        return both / max(min(sum(lane_length(x) for x in a), sum(lane_length(x) for x in b)), 1e-6)

    # first other streets, then other lanes of the same streets, then anything at another place
    for by_edges, max_overlap in ((True, 0.34), (False, 0.34), (False, 0.67), (False, 0.999)):
        for k, cand in enumerate(cands):
            if len(chosen) >= cfg.max_variants:
                return chosen
            if k in rejected:
                continue
            if any(cand.normal_lanes == c.normal_lanes
                   or (overlap(cand.normal_edges, c.normal_edges) if by_edges
                       else overlap(cand.normal_lanes, c.normal_lanes)) > max_overlap
                   or shared(cand.normal_lanes, c.normal_lanes) > cfg.max_shared_fraction
                   for c, _ in chosen):
                continue
            variant = _validated(net, cand, len(chosen), cfg.limits)
            if isinstance(variant, str):
                rejected.add(k)
                reasons[variant] = reasons.get(variant, 0) + 1
                continue
            if any(v.lane_ids == variant.lane_ids for _, v in chosen):
                rejected.add(k)
                continue
            chosen.append((cand, variant))
    return chosen


def find_tracks(net: Any, config: FinderConfig | None = None) -> TrackSearch:
    """Search a sumolib network (read with internal lanes) for A/B/C and junction tracks."""
    cfg = config or FinderConfig()
    graph = LaneGraph(net, cfg.vclass)
    lanes = graph.lanes()
    search = TrackSearch(config=cfg)
    if not lanes:
        search.missing = {tid: f"the network has no lane allowing {cfg.vclass!r}" for tid in TRACK_IDS}
        return search
    rng = np.random.default_rng(cfg.seed)
    order = rng.permutation(len(lanes))[:cfg.max_start_lanes]
    by_id: dict[str, dict[tuple, _Candidate]] = {tid: {} for tid in TRACK_IDS}
    seen: set[tuple] = set()
    for idx in order:
        start = lanes[int(idx)].getID()
        search.n_start_lanes += 1
        for steps in walks_from(graph, start, cfg):
            walk = build_walk(graph, start, steps)
            search.n_walks += 1
            for cand in _windows(graph, walk, cfg, seen):
                key = (cand.edges, cand.lane_index, cand.start_xy, cand.end_xy)
                best = by_id[cand.track_id].get(key)
                if best is None or cand.score < best.score:
                    by_id[cand.track_id][key] = cand
        if all(len(by_id[t]) >= cfg.enough_candidates for t in TRACK_IDS):
            break
    for tid in TRACK_IDS:
        cands = sorted(by_id[tid].values(), key=lambda c: (c.score, c.edges, c.start_xy))
        reasons: dict[str, int] = {}
        chosen = _select(net, cands, cfg, reasons)
        if reasons:
            search.rejected[tid] = reasons
        if not chosen:
            search.missing[tid] = ("no lane sequence with this geometry" if not cands
                                   else f"{len(cands)} candidates, none drivable and valid ({_reason_text(reasons)})")
            continue
        variants = tuple(v for _, v in chosen)
        description = chosen[0][0].description if len(chosen) == 1 else _track_description(tid)
        search.specs[tid] = {"kind": KIND_OF_TRACK[tid], "description": description,
                             "variants": [_variant_spec(c) for c, _ in chosen],
                             "_notes": [c.description for c, _ in chosen]}
        search.tracks[tid] = Track(tid, KIND_OF_TRACK[tid], description, variants)
    return search


def _reason_text(reasons: dict[str, int]) -> str:
    return ", ".join(f"{n} {why}" for why, n in sorted(reasons.items(), key=lambda kv: -kv[1])) or "none rejected"


def fewer_variants_note(search: TrackSearch, tid: str) -> str | None:
    """Why track `tid` has fewer than the wanted variants (None if it has them all)."""
    cfg = search.config or FinderConfig()
    have = len(search.tracks[tid].variants) if tid in search.tracks else 0
    if have >= cfg.max_variants:
        return None
    lim = cfg.limits
    why = _reason_text(search.rejected.get(tid, {}))
    return (f"{tid}: {have} of {cfg.max_variants} variants; candidates rejected: {why}; the rest share most "
            f"of their road with a chosen variant or do not exist (limits: curvature <= "
            f"{lim.curvature_max_1_m:.3f} 1/m, radius >= {1 / lim.curvature_max_1_m:.1f} m, at {lim.speed_kmh:g} km/h; "
            f"no heading jump of {lim.kink_max_deg:g} deg within {lim.kink_window_m:g} m)")


def _track_description(tid: str) -> str:
    return {"A": "straight, found automatically",
            "B": "one turn the road makes, found automatically",
            "C": "two separate turns the road makes, found automatically",
            "JB": "one turn at a junction with other exits (needs a route command)",
            "JC": "two turns, at least one at a junction with other exits (needs route commands)"}[tid]


def yaml_comment(text: str) -> str:
    """`text` as one YAML comment line: line breaks and other control characters become spaces."""
    return "# " + "".join(" " if (ord(c) < 32 or c in "\x7f\x85\u2028\u2029") else c for c in str(text))


def tracks_yaml(search: TrackSearch, town_name: str, header: list[str] | None = None) -> str:
    """The tracks file text: one flow-style line per variant, with a comment naming its streets.
    Every value is a JSON scalar (valid YAML); every comment one line (`yaml_comment`), so a street
    name or header holding a line break cannot add YAML of its own."""
    lines = [yaml_comment(h) for h in (header or [])]
    lines += ["# Tracks found automatically by pml_sumo.towns.track_finder; edit freely (the file is",
              "# validated on load). Kinds: A straight, B one turn, C two turns (turns the road makes);",
              "# JB / JC turn at junctions with other exits (kind 'junction', needs route commands).",
              "# Only drivable candidates are kept (no kink, curvature the ego's bicycle can follow)."]
    lines += [yaml_comment(note) for tid in TRACK_IDS if (note := fewer_variants_note(search, tid)) is not None]
    lines += [f"town: {json.dumps(town_name, ensure_ascii=False)}"]
    if not search.specs:
        lines.append("tracks: {}")
        return "\n".join(lines) + "\n"
    lines.append("tracks:")
    for tid in TRACK_IDS:
        if tid not in search.specs:
            continue
        spec = search.specs[tid]
        lines += [f"  {tid}:", f"    kind: {spec['kind']}",
                  f"    description: {json.dumps(spec['description'], ensure_ascii=False)}", "    variants:"]
        for v, note in zip(spec["variants"], spec["_notes"]):
            edges = ", ".join(json.dumps(e, ensure_ascii=False) for e in v["edges"])
            lines.append("      " + yaml_comment(note))
            lines.append(f"      - {{edges: [{edges}], lane: {v['lane']}, "
                         f"start: [{v['start'][0]:.2f}, {v['start'][1]:.2f}], "
                         f"end: [{v['end'][0]:.2f}, {v['end'][1]:.2f}]}}")
    return "\n".join(lines) + "\n"


def write_tracks_file(net: Any, search: TrackSearch, path: Path, town_name: str,
                      header: list[str] | None = None) -> Path:
    """Write the tracks file atomically after checking that it loads with `load_tracks`."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
    tmp = Path(tmp_name)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(tracks_yaml(search, town_name, header))
        loaded = load_tracks(net, tmp)
        if set(loaded) != set(search.tracks):
            raise PmlSumoError(f"internal error: written tracks {sorted(loaded)} differ from found "
                               f"{sorted(search.tracks)}")
        tmp.chmod(0o644)
        tmp.replace(path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


def read_net(net_path: Path) -> Any:
    """A sumolib network with internal lanes, or NetworkFileError naming the file."""
    net_path = Path(net_path)
    check_net_file(net_path)
    try:
        return sumolib.net.readNet(str(net_path), withInternal=True)
    except Exception as exc:  # sumolib raises plain SAX / value errors
        raise NetworkFileError(f"cannot read SUMO network {net_path}: {exc}") from exc
