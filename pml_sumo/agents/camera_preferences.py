"""Preferences a camera agent chooses from what it sees: its mask, its speedometer and the navigator's command.

The paper's rule is one preference image: the view from the centre of the ego's lane. Without a
map the agent keeps the lane it is in: when it first sees a road edge (at the start, and again
after a turn) it takes its distance to that edge as the lane centre's (`lane_centre="where_seen"`),
or, in the lane next to that edge, that lane's centre from the road's width (`"lane_centre"`,
`lane_centre_section`); from then on its preference is the view on a synthetic road
(`cross_section_view`) whose edge lies that far from the camera,
bent as the mask's edges bend (`pml_sumo.views.mask_road`) and as wide as the mask shows it (lanes
of about `LANE_GUESS_M`; the road fills the view where its far edge is not seen). Where the mask
shows no edge (a junction's open area) the last preference holds. Through a turn
command ('left' / 'right'), from `turn_lead_m` before the junction for a quarter circle of
`turn_curvature_1pm` (left) or `right_turn_curvature_1pm`, the preference is the model's own future of the current view under the
steering that follows that curvature (the paper's rule with an imagined preference, as `pml-map`
imagines its route views); the junction's distance is dead-reckoned from the command's onset (the
navigator issues it `COMMAND_ISSUE_M` before the junction) with the speedometer; after the turn the
lane is taken anew. 'straight' and 'follow' keep the lane. Within `junction_hold_m` before a
commanded junction (its mouth in view, where the edge kept opens into the crossing road) the
preference is the model's future under zero steering: the heading is held, not the lane seen;
on 'straight' also for `straight_through_m` past the junction's start (across it the mask shows the
crossing road, whose edges are no lane to keep). With `kerb_lookahead_m` right turns (and,
above `kerb_bends_above_1pm`, sharp bends) follow pure pursuit toward the lane's line off the right
kerb; with `kerb_memory_s` that kerb is the one the masks showed over the last seconds, carried
along by dead reckoning (`pml_sumo.agents.kerb_memory`), and the pursuit heads for its parallel
curve; with `kerb_lane_keeping` that pursuit keeps the lane where the near rows miss the kerb
(inner lanes of wide roads) and on every command but 'follow' (the synthetic view, nearer the
lane's centre on straight roads, where the near rows see it), and a right turn whose kerb is lost
in an open junction turns on as the kerb last bent. No map, pose or progress is read.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pml_sumo.agents.kerb_memory import KerbMemory, parallel_point_m
from pml_sumo.driving.interface import CAMERA_INPUTS, COMMAND_HOLD_M, COMMAND_ISSUE_M, Observation, restricted
from pml_sumo.errors import ConfigError
from pml_sumo.views.cross_section import CrossSection
from pml_sumo.views.mask_road import MaskRoadConfig, MaskRoadEstimator, RoadEstimate
from pml_sumo.views.preferences import as_bends, cross_section_view, quantise_curvature_1pm

LANE_GUESS_M = 3.3           # lanes this wide are assumed between the edge and the ego's lane
UNSEEN_LANES = 4             # lanes added beyond the ego where the far edge is not seen
STRAIGHT_BELOW_1PM = 0.003   # estimated bends below this are straight (pixel quantisation bias)
KERB_ROWS_BEYOND_M = 2.0     # the kerb is fitted over the rows up to this far beyond the pursuit point
KERB_MAX_CURVATURE_1PM = 0.25
KERB_LOOKAHEAD_RANGE_M = (3.0, 15.0)
KERB_MEMORY_RANGE_S = (0.5, 10.0)
KERB_SEEN_UP_TO_M = 25.0     # the kerb memory takes the mask's rows up to this far ahead (beyond: two rows of 15 m)
KERB_BEHIND_M = 3.0          # remembered kerb points are kept until this far behind the rear axle
LEFT_TURN_LOOKAHEAD_RANGE_M = (3.0, 30.0)
EDGE_JUMP_M = 1.0            # the kept edge seen this much off where the lane keeps it: not that edge
# before anything was seen: the right lane of a two-lane street of 3.5 m lanes
DEFAULT_SECTION = CrossSection((3.5, 3.5), (1, 1), (0.0, 0.0), 0)

LANE_CENTRE_RULES = ("where_seen", "lane_centre")
PreferenceKey = tuple   # (CrossSection, Bends): a synthetic road; ("turn", curvature_1pm): a commanded turn


def section_from_edge(side: str, edge_m: float, width_m: float = float("nan")) -> CrossSection:
    """A synthetic cross-section whose `side` ('right' / 'left') edge lies `edge_m` from the ego
    lane's centre: equal lanes of about `LANE_GUESS_M` between them, the road `width_m` wide (or
    `UNSEEN_LANES` more lanes beyond the ego where it is not known)."""
    d = max(round(float(edge_m), 1), 1.2)
    k = max(0, int(round(d / LANE_GUESS_M - 0.5)))               # lanes between the edge and the ego's
    lane = float(np.clip(2.0 * d / (2 * k + 1), 2.4, 5.5))
    others = (max(0, int(round(width_m / lane)) - (k + 1)) if math.isfinite(width_m) else UNSEEN_LANES)
    n = k + 1 + others
    ego = k if side == "right" else others
    return CrossSection(tuple([round(lane, 3)] * n), tuple([1] * n), tuple([0.0] * n), ego)


def lane_centre_section(side: str, edge_m: float, width_m: float = float("nan")) -> tuple[CrossSection, float]:
    """The cross-section of the lane the ego is in, `edge_m` from the `side` edge, and the distance
    of that lane's centre from the edge: equal lanes of the road's `width_m` split into lanes of about
    `LANE_GUESS_M` (`LANE_GUESS_M` where the width is not known), so that the preference is the view
    from the lane's centre, not from where the ego happens to be (`section_from_edge`). Only for the
    lane next to the edge: further in, the ego's own position is kept (`section_from_edge`), since an
    error in the lane width would add up lane by lane."""
    d = max(float(edge_m), 0.0)
    if math.isfinite(width_m):
        n_road = max(1, int(round(width_m / LANE_GUESS_M)))
        lane = float(np.clip(width_m / n_road, 2.4, 5.5))
    else:
        n_road, lane = 0, LANE_GUESS_M
    if d >= lane and n_road != 1:   # further in, an error in the lane width adds up lane by lane: as seen
        return section_from_edge(side, edge_m, width_m), d
    others = n_road - 1 if n_road else UNSEEN_LANES   # lanes beyond the ego's
    n = 1 + others
    section = CrossSection(tuple([round(lane, 3)] * n), tuple([1] * n), tuple([0.0] * n),
                           0 if side == "right" else others)
    return section, 0.5 * lane


def _off_or_within(name: str, value: float, bounds_m: tuple[float, float], why: str = "") -> float:
    """`value` as a float where it is 0 (the rule off) or within `bounds_m`; a ConfigError naming both otherwise."""
    if value != 0.0 and not bounds_m[0] <= value <= bounds_m[1]:
        raise ConfigError(f"{name}={value!r} must be 0 (off) or lie in [{bounds_m[0]}, {bounds_m[1]}]{why}")
    return float(value)


def _pursuit_curvature_1pm(lateral_m: float, look_m: float, low_1pm: float) -> float:
    """Pure pursuit's curvature (1/m, left positive) toward a point `lateral_m` to the side at
    about `look_m` away, clipped to [`low_1pm`, `KERB_MAX_CURVATURE_1PM`]."""
    return float(np.clip(2.0 * lateral_m / look_m ** 2, low_1pm, KERB_MAX_CURVATURE_1PM))


@dataclass
class _EgoMemory:
    side: str = ""                      # the edge the lane is kept from ('' : not taken yet)
    edge_m: float = 0.0
    width_m: float = float("nan")
    key: PreferenceKey = (DEFAULT_SECTION, ())
    command: str = "follow"
    since_onset_m: float = 0.0
    curvature_1pm: float = 0.0          # the bend last seen
    kerb: KerbMemory | None = None      # the right kerb's remembered points (kerb_memory_s > 0)
    turn_1pm: float = float("nan")      # the last curvature the kerb gave in this right turn


class CameraPreferences:
    """Chooses every ego's preference key from its observation (inputs mask, speed, command)."""

    def __init__(self, view: object, bends: bool = True, turn_curvature_1pm: float = 1.0 / 15.0,
                 turn_lead_m: float = 0.0, road: MaskRoadConfig | None = None,
                 right_turn_curvature_1pm: float | None = None, lane_centre: str = "where_seen",
                 junction_hold_m: float = 0.0, straight_through_m: float = 0.0,
                 kerb_lookahead_m: float = 0.0, kerb_bends_above_1pm: float = 0.0,
                 left_turn_lookahead_m: float = 0.0, kerb_memory_s: float = 0.0, kerb_lane_keeping: bool = False) -> None:
        if lane_centre not in LANE_CENTRE_RULES:
            raise ConfigError(f"lane_centre {lane_centre!r} is not one of {LANE_CENTRE_RULES}")
        self.lane_centre = lane_centre
        self.view = view
        camera = view.renderer.camera if getattr(view, "renderer", None) is not None else None
        if camera is None:
            from pml_sumo.renderers.camera import Camera

            camera = Camera(view.camera_config)
        self.estimator = MaskRoadEstimator(camera, road)
        self.bends = bends
        self.turn_curvature_1pm = float(turn_curvature_1pm)       # left turns (across the oncoming lanes)
        self.right_turn_curvature_1pm = float(right_turn_curvature_1pm or turn_curvature_1pm)
        self.turn_lead_m = float(turn_lead_m)
        if not 0.0 <= junction_hold_m <= COMMAND_ISSUE_M:
            raise ConfigError(f"junction_hold_m={junction_hold_m!r} must lie in [0, {COMMAND_ISSUE_M}] "
                              "(the navigator's command comes that far before the junction)")
        self.junction_hold_m = float(junction_hold_m)
        if not 0.0 <= straight_through_m <= COMMAND_HOLD_M:
            raise ConfigError(f"straight_through_m={straight_through_m!r} must lie in [0, {COMMAND_HOLD_M}] "
                              "(the navigator holds its command that far past the junction's start)")
        self.straight_through_m = float(straight_through_m)
        self.kerb_lookahead_m = _off_or_within("kerb_lookahead_m", kerb_lookahead_m, KERB_LOOKAHEAD_RANGE_M,
                                               " (the near rows that see the kerb)")
        if not 0.0 <= kerb_bends_above_1pm <= KERB_MAX_CURVATURE_1PM or (kerb_bends_above_1pm and not kerb_lookahead_m):
            raise ConfigError(f"kerb_bends_above_1pm={kerb_bends_above_1pm!r} must be 0 (off) or lie in "
                              f"(0, {KERB_MAX_CURVATURE_1PM}] with kerb_lookahead_m > 0")
        self.kerb_bends_above_1pm = float(kerb_bends_above_1pm)
        # the mask rows the kerb is fitted over: up to KERB_ROWS_BEYOND_M beyond the pursuit point
        self._kerb_rows = self.estimator.x_m <= self.kerb_lookahead_m + KERB_ROWS_BEYOND_M
        self.left_turn_lookahead_m = _off_or_within("left_turn_lookahead_m", left_turn_lookahead_m,
                                                    LEFT_TURN_LOOKAHEAD_RANGE_M)
        self.kerb_memory_s = _off_or_within("kerb_memory_s", kerb_memory_s, KERB_MEMORY_RANGE_S)
        if kerb_memory_s and not kerb_lookahead_m:
            raise ConfigError(f"kerb_memory_s={kerb_memory_s!r} needs kerb_lookahead_m > 0 (the pursuit it serves)")
        if kerb_lane_keeping and not (kerb_lookahead_m and kerb_bends_above_1pm):
            raise ConfigError("kerb_lane_keeping needs kerb_lookahead_m > 0 and kerb_bends_above_1pm > 0")
        self.kerb_lane_keeping = bool(kerb_lane_keeping)
        self._memory: list[_EgoMemory] = []

    def reset(self, n_egos: int) -> None:
        self._memory = [_EgoMemory() for _ in range(n_egos)]

    def image(self, key: PreferenceKey) -> np.ndarray:
        """The preference `(H, W)` uint8 of a synthetic-road key: the view from its lane's centre."""
        section, bends = key
        return cross_section_view(self.view, section, bends)

    def keys(self, obs: Observation, rows: np.ndarray, steering: np.ndarray | None = None) -> list[PreferenceKey]:
        """The preference key of each ego of `obs`; `rows`: their indices in the whole batch (memory);
        `steering`: what each applied since its last observation (dead reckoning of the kerb memory;
        None: straight)."""
        n_total = int(rows.max()) + 1 if len(rows) else 0
        if len(self._memory) < n_total:
            self._memory += [_EgoMemory() for _ in range(n_total - len(self._memory))]
        if obs.speed_m_s is None or obs.commands is None:   # a full observation (a script's): as the driver fills it
            obs = restricted(obs, CAMERA_INPUTS)
        speed = np.asarray(obs.speed_m_s, dtype=float)
        out = []
        for i, b in enumerate(rows):
            mem = self._memory[int(b)]
            command = obs.commands[i]
            if command != mem.command:
                mem.command, mem.since_onset_m, mem.turn_1pm = command, 0.0, float("nan")
            else:
                mem.since_onset_m += speed[i] * obs.dt_s
            edges = self.estimator.edges_m(obs.masks[i])
            if self.kerb_memory_s > 0.0:
                self._remember_kerb(mem, obs, float(speed[i]) * obs.dt_s,
                                    0.0 if steering is None else float(steering[i]), obs.masks[i], edges[0])
            self._follow(mem, self.estimator.estimate(obs.masks[i], edges))
            out.append(self._key(mem, obs.masks[i], edges[0]))
        return out

    def _follow(self, mem: _EgoMemory, est: RoadEstimate) -> None:
        """Update the lane kept and the road's bend from one estimate."""
        if not est.seen:
            return
        if not mem.side:
            right_first = est.rows_right >= est.rows_left and math.isfinite(est.right_m)
            mem.side = "right" if right_first or not math.isfinite(est.left_m) else "left"
            mem.edge_m = abs(est.right_m if mem.side == "right" else est.left_m)
            mem.width_m = float("nan")
        edge = abs(est.right_m if mem.side == "right" else est.left_m)
        if not math.isfinite(edge) or abs(edge - mem.edge_m) > EDGE_JUMP_M:
            return   # the kept edge is out of sight or elsewhere (a junction's opening): hold the preference
        if math.isfinite(est.width_m) and (not math.isfinite(mem.width_m) or abs(est.width_m - mem.width_m) < 0.3 * mem.width_m):
            mem.width_m = round(est.width_m * 2.0) / 2.0
        k = est.curvature_1pm if abs(est.curvature_1pm) >= STRAIGHT_BELOW_1PM else 0.0
        bends = as_bends(quantise_curvature_1pm(k)) if self.bends else ()
        if self.lane_centre == "lane_centre":   # the lane's centre, from the road's width
            section, mem.edge_m = lane_centre_section(mem.side, mem.edge_m, mem.width_m)
        else:   # where the ego first saw the edge
            section = section_from_edge(mem.side, mem.edge_m, mem.width_m)
        mem.key = (section, bends)
        mem.curvature_1pm = k

    def _remember_kerb(self, mem: _EgoMemory, obs: Observation, distance_m: float, steering: float,
                       mask: np.ndarray, right_m: np.ndarray) -> None:
        """Carry the ego's remembered kerb along the arc its `steering` drove over `distance_m`
        (its own bicycle), then add the right edge its mask shows now on the rows up to
        `KERB_SEEN_UP_TO_M` ahead whose road holds the camera axis (the ego's own road) or whose
        edge lies right of it (turning, the axis may point off the road)."""
        if mem.kerb is None:
            mem.kerb = KerbMemory(max(1, int(round(self.kerb_memory_s / obs.dt_s))), KERB_BEHIND_M)
        else:
            mem.kerb.move(distance_m, float(obs.bicycle.steering_to_curvature_1pm(np.array([steering]))[0]))
        with np.errstate(invalid="ignore"):
            own = (((np.asarray(mask)[self.estimator.rows, self.estimator.centre_u] > 0) | (right_m < 0.0))
                   & (self.estimator.x_m <= KERB_SEEN_UP_TO_M))
        mem.kerb.add(self.estimator.x_m[own], right_m[own])

    def _kerb_seen_near(self, right_m: np.ndarray) -> np.ndarray | None:
        """The near rows (up to 2 m beyond the pursuit point) that see the right edge, or None
        where fewer than 4 do (an inner lane of a wide road)."""
        near = np.isfinite(right_m) & self._kerb_rows
        return near if near.sum() >= 4 else None

    def _kerb_curvature(self, mem: _EgoMemory, right_m: np.ndarray) -> float:
        """The curvature (1/m, left positive) that pure pursuit gives toward the point
        `kerb_lookahead_m` ahead lying as far left of the right edge (the kerb, a quadratic fitted
        over the rows up to 2 m beyond that point) as the lane kept it; nan where the lane is not
        kept from the right edge or fewer than 4 of those rows see it (an inner lane of a wide road).
        With the kerb memory, toward the point that far away on the remembered kerb's parallel
        curve at the lane's distance (`parallel_point_m`); nan where the kerb is not known beside
        the ego. `right_m`: the mask's right edge per read row (`MaskRoadEstimator.edges_m`)."""
        if mem.side != "right":
            return float("nan")
        if mem.kerb is not None:   # the kerb remembered: toward its parallel curve
            target = parallel_point_m(mem.kerb.points_m, mem.edge_m, self.kerb_lookahead_m)
            if target is None:
                return float("nan")
            return _pursuit_curvature_1pm(float(target[1]), self.kerb_lookahead_m, -KERB_MAX_CURVATURE_1PM)
        near = self._kerb_seen_near(right_m)
        if near is None:
            return float("nan")
        coef = np.polynomial.polynomial.polyfit(self.estimator.x_m[near], right_m[near], 2)
        target_m = float(np.polynomial.polynomial.polyval(self.kerb_lookahead_m, coef)) + mem.edge_m
        return _pursuit_curvature_1pm(target_m, self.kerb_lookahead_m, -KERB_MAX_CURVATURE_1PM)

    def _far_edge_curvature(self, mem: _EgoMemory, mask: np.ndarray) -> float:
        """In a left turn, the curvature (1/m) of pure pursuit toward the point
        `left_turn_lookahead_m` away on the line as far inside the far edge of the road ahead-left
        as the lane was kept from its kerb (the far edge: where each column's run of road from the
        image bottom ends, left of the ego; a line fitted through those ground points): the far
        side of the crossing road is the right kerb of the road turned into. nan where fewer than 4
        columns see it or the line lies beyond the look-ahead."""
        pts = self.estimator.far_edge_points_m(mask)
        if len(pts) < 4:
            return float("nan")
        centre = pts.mean(axis=0)
        direction = np.linalg.svd(pts - centre)[2][0]
        normal = np.array([-direction[1], direction[0]])
        if normal @ centre < 0.0:
            normal = -normal                                # away from the ego
        on = centre - normal * mem.edge_m                   # the target lane's line
        look = self.left_turn_lookahead_m
        b = on @ direction
        disc = b * b - (on @ on - look ** 2)
        if disc < 0.0:
            return float("nan")
        points = [on + (-b + sgn * math.sqrt(disc)) * direction for sgn in (1.0, -1.0)]
        target = max(points, key=lambda q: q[1])
        return _pursuit_curvature_1pm(float(target[1]), look, 0.0)

    def _turn_curvature(self, mem: _EgoMemory, arc_1pm: float, mask: np.ndarray | None,
                        right_m: np.ndarray | None) -> float:
        """Through a commanded turn: a right turn along the kerb, a left one toward the far side of
        the road ahead-left (never wider than the arc), where the mask shows them and the rule is
        on; else the fixed arc of curvature `arc_1pm` (signed by the turn)."""
        if mem.command == "right" and self.kerb_lookahead_m > 0.0 and right_m is not None:
            kerb = self._kerb_curvature(mem, right_m)
            if math.isfinite(kerb):
                mem.turn_1pm = kerb
                return kerb
        if mem.command == "left" and self.left_turn_lookahead_m > 0.0 and mask is not None:
            far = self._far_edge_curvature(mem, mask)
            if math.isfinite(far):
                return max(far, arc_1pm)
        return arc_1pm if mem.command == "left" else -arc_1pm

    def _key(self, mem: _EgoMemory, mask: np.ndarray | None = None,
             right_m: np.ndarray | None = None) -> PreferenceKey:
        """The preference: the lane kept; through a commanded turn (from `turn_lead_m` before the
        junction, its distance dead-reckoned, for a quarter circle of the turn's curvature)
        `("turn", curvature)`: the model's future of the current view under the steering that
        follows that curvature (`CovertActionPlanner._camera_preference`)."""
        to_junction_m = COMMAND_ISSUE_M - mem.since_onset_m
        if mem.command in ("left", "right"):
            k = self.turn_curvature_1pm if mem.command == "left" else self.right_turn_curvature_1pm
            quarter_m = 0.5 * math.pi / k
            if -quarter_m <= to_junction_m <= self.turn_lead_m:
                return ("turn", self._turn_curvature(mem, k, mask, right_m))
            if to_junction_m < -quarter_m and not (mem.command == "right" and mem.kerb is not None and self.kerb_lane_keeping):
                mem.side = ""        # the turn is done: take the lane of the new road (a remembered right kerb runs on)
        if mem.command in ("left", "right", "straight") and 0.0 < to_junction_m <= self.junction_hold_m:
            return ("turn", 0.0)     # the junction's mouth in view: hold the heading, not the lane seen
        if mem.command == "straight" and -self.straight_through_m <= to_junction_m <= 0.0:
            return ("turn", 0.0)     # across the junction: the crossing road is in view, hold the heading
        # lane keeping along the kerb: where the near rows miss it (inner lanes), on every command
        # but 'follow' (junction approaches and exits), and in sharp bends; else the synthetic view
        unseen_near = right_m is not None and self._kerb_seen_near(right_m) is None
        if self.kerb_bends_above_1pm > 0.0 and right_m is not None and (
                (self.kerb_lane_keeping and (unseen_near or mem.command != "follow"))
                or (mem.command == "follow" and abs(mem.curvature_1pm) >= self.kerb_bends_above_1pm)):
            kerb = self._kerb_curvature(mem, right_m)
            if mem.command == "straight" and to_junction_m <= 0.0 and not kerb >= -self.kerb_bends_above_1pm:
                return ("turn", 0.0)       # past the junction's start: no kerb, or one bending off into the crossing road
            if math.isfinite(kerb):
                if mem.command == "right" and to_junction_m < 0.0:
                    mem.turn_1pm = kerb
                return ("turn", kerb)      # a sharp bend: along the kerb
            if self.kerb_lane_keeping and mem.command == "right" and to_junction_m < 0.0 and math.isfinite(mem.turn_1pm):
                return ("turn", mem.turn_1pm)   # the kerb lost in the turn's open junction: turn on as it last bent
        return mem.key
