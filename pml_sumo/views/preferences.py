"""Preference images: the ego view from a lane centre heading along a straight stretch.

The default library (`CrossSectionPreferences`): per distinct road cross-section (lanes in the
ego's direction, its lane's position among them, lane widths, oncoming lanes, median, kerb; see
`pml_sumo.views.cross_section`), the view from the lane centre on a synthetic straight road of
that cross-section, rendered once and cached. It needs no straight track and holds for any lane
of any network; along a route the cross-section changes where the route enters a lane with
another one (a lane added or dropped, a turn into a narrower street). The older library
(`lane_preferences`) takes the view on the town's straight track `A`, keyed by SUMO lane index.
Route commands on junction tracks come two ways: route views (the default), the views along the track's route through each junction where the lane has other
exits, which the planner follows in step with its progress, like a taught route; or one turn view
per command (left / right / straight), the view a short way into a junction lane of the town's
`J` track turning that way. Beyond the paper, route preferences are the view from any route's
centreline at a given arc length (`route_poses`), rendered as the ego drives (a taught route).
Preferences load from and save to PNG files too.
"""
from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from pml_sumo.errors import ConfigError, ImageError, NetworkFileError
from pml_sumo.renderers.scene import MarkingLine, RoadScene
from pml_sumo.sim.pose import VehicleBody
from pml_sumo.towns.town import Town
from pml_sumo.towns.tracks import lane_starts_m
from pml_sumo.utils.geometry import project_to_polyline, wrap_angle_rad
from pml_sumo.views.cross_section import CrossSection, CrossSections
from pml_sumo.views.ego_view import EgoView

PREFERENCE_S_M = 20.0
SYNTHETIC_AHEAD_M = 400.0     # the synthetic road runs this far ahead of the camera (beyond its range)
SYNTHETIC_BEHIND_M = 60.0


BEND_MAX_TURN_RAD = 2.6       # a bent synthetic road turns at most this much, then runs straight on
BEND_STEP_M = 1.0             # vertex spacing along a bend (finer where it is sharp: BEND_STEP_RAD)
BEND_STEP_RAD = 0.03
BEND_INNER_MARGIN_M = 1.0     # a bend is never sharper than its innermost road border allows, less this

Bends = tuple[tuple[float, float], ...]   # (from_m, curvature_1pm) pieces along the road ahead


def as_bends(curvature_1pm: float | Bends) -> Bends:
    """A bend description: one curvature (1/m, left positive) from x = 0 on, or pieces
    `((from_m, curvature_1pm), ...)`, each holding until the next (straight before the first).
    Canonical, so that one road has one key: a piece that does not change the curvature (a
    leading straight one, or one equal to the piece before) is dropped."""
    if isinstance(curvature_1pm, (int, float, np.floating)):
        return ((0.0, float(curvature_1pm)),) if curvature_1pm else ()
    out: list[tuple[float, float]] = []
    for a, k in curvature_1pm:
        if float(k) != (out[-1][1] if out else 0.0):
            out.append((float(a), float(k)))
    return tuple(out)


def bend_limit_1pm(section: CrossSection) -> float:
    """The sharpest curvature a synthetic road of `section` can take: the ego lane's inner border
    stays `BEND_INNER_MARGIN_M` short of the bend's centre (lanes further in are cut there)."""
    return 1.0 / (section.widths_m[section.ego] / 2.0 + BEND_INNER_MARGIN_M)


def _centreline(bends: Bends, limit_1pm: float, x0: float, x1: float
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vertices `(N, 2)`, headings `(N,)` and curvatures `(N,)` of a road centreline from arc
    length x0 (straight behind 0) to x1, bending as `bends` say, for at most `BEND_MAX_TURN_RAD`."""
    sharpest = max([abs(k) for _, k in bends] + [1e-9])
    ds = min(BEND_STEP_M, BEND_STEP_RAD / min(sharpest, limit_1pm))
    s = np.arange(0.0, x1 + ds / 2.0, ds)
    kappa = np.zeros_like(s)
    for start, k in bends:
        kappa[s >= start] = float(np.clip(k, -limit_1pm, limit_1pm))
    theta = np.concatenate([[0.0], np.cumsum(kappa[:-1] * ds)])
    over = np.abs(theta) >= BEND_MAX_TURN_RAD
    if over.any():      # stop turning there, straight on
        first = int(np.argmax(over))
        theta[first:], kappa[first:] = theta[first], 0.0
    mid = theta[:-1] + 0.5 * np.diff(theta)
    xy = np.vstack([[0.0, 0.0], np.cumsum(np.column_stack([np.cos(mid), np.sin(mid)]) * ds, axis=0)])
    keep = np.ones(len(s), bool)    # drop the vertices inside straight runs
    keep[1:-1] = (kappa[1:-1] != 0) | (kappa[:-2] != 0) | (kappa[2:] != 0)
    xy, theta, kappa = xy[keep], theta[keep], kappa[keep]
    return (np.vstack([[x0, 0.0], xy]), np.concatenate([[0.0], theta]), np.concatenate([[0.0], kappa]))


def cross_section_scene(section: CrossSection, marking_width_m: float = 0.15,
                        edge_line_inset_m: float = 0.1, curvature_1pm: float | Bends = 0.0) -> RoadScene:
    """A road along +x with `section`'s lanes, the ego lane's centre on y = 0 at x = 0.

    Straight by default; with `curvature_1pm` (one curvature from x = 0 on, or `Bends` pieces,
    1/m, left positive) it bends as a lane ahead of the ego bends (for at most
    `BEND_MAX_TURN_RAD`, then straight on), never sharper than `bend_limit_1pm(section)`; lanes
    inside a bend end short of its centre. Markings as `road_scene_from_net` paints them: dashed
    between touching lanes of one direction, a solid centre line between touching lanes of
    opposite directions, and a solid line `edge_line_inset_m` inside every outer edge (kerb or
    median side)."""
    xy, theta, kappa = _centreline(as_bends(curvature_1pm), bend_limit_1pm(section),
                                   -SYNTHETIC_BEHIND_M, SYNTHETIC_AHEAD_M)
    normal = np.column_stack([-np.sin(theta), np.cos(theta)])
    radius = np.divide(1.0, kappa, out=np.full_like(kappa, np.inf), where=kappa != 0)
    inner = radius - np.sign(kappa) * BEND_INNER_MARGIN_M   # lanes inside a bend end here
    centres = section.centre_offsets_m()
    polys, lines = [], []
    inset = marking_width_m / 2.0 + edge_line_inset_m

    def along(y: float) -> np.ndarray:
        offset = np.where(kappa > 0, np.minimum(y, inner), np.where(kappa < 0, np.maximum(y, inner), y))
        return xy + offset[:, None] * normal

    def line(y: float, kind: str) -> None:
        lines.append(MarkingLine(along(y), kind))

    n = len(section.widths_m)
    for i in range(n):
        lo, hi = centres[i] - section.widths_m[i] / 2.0, centres[i] + section.widths_m[i] / 2.0
        polys.append(np.concatenate([along(lo), along(hi)[::-1]]))
        touches_right = i > 0 and section.gaps_m[i] == 0.0
        if not touches_right:
            line(lo + inset, "solid")
        else:
            line(lo, "dashed" if section.directions[i] == section.directions[i - 1] else "solid")
        if i == n - 1 or section.gaps_m[i + 1] > 0.0:
            line(hi - inset, "solid")
    return RoadScene(tuple(polys), tuple(lines), marking_width_m=marking_width_m, name="cross-section")


_SECTION_VIEWS: dict[tuple, np.ndarray] = {}

CURVATURE_STRAIGHT_1PM = 0.002   # a lane bending less than this (radius over 500 m) counts as straight
CURVATURE_STEP = 0.1             # bends are keyed by radius in steps of about 10 %


def quantise_curvature_1pm(curvature_1pm: float) -> float:
    """The key of a bend: 0 below `CURVATURE_STRAIGHT_1PM`, else the curvature rounded on a
    logarithmic grid (steps of `CURVATURE_STEP` in log radius), sign kept."""
    k = float(curvature_1pm)
    if abs(k) < CURVATURE_STRAIGHT_1PM:
        return 0.0
    step = np.log1p(CURVATURE_STEP)
    q = np.exp(np.round(np.log(abs(k) / CURVATURE_STRAIGHT_1PM) / step) * step) * CURVATURE_STRAIGHT_1PM
    return float(np.copysign(round(float(q), 6), k))


def cross_section_view(view: Any, section: CrossSection, curvature_1pm: float | Bends = 0.0) -> np.ndarray:
    """The preference `(H, W)` uint8 of a cross-section: `view`'s camera at the ego lane's centre
    on the synthetic road, straight or bent with `curvature_1pm` (see `cross_section_scene`;
    cached per camera, classes, cross-section and bends)."""
    key = (tuple(sorted((k, str(v)) for k, v in view.describe().items() if k != "town")), section,
           as_bends(curvature_1pm))
    if key not in _SECTION_VIEWS:
        scene = cross_section_scene(section, curvature_1pm=curvature_1pm)
        _SECTION_VIEWS[key] = view.render_scene(scene, np.zeros((1, 3)))[0]
    return _SECTION_VIEWS[key]


class CrossSectionPreferences:
    """The preference library of one network and ego view, keyed by cross-section.

    `section_for(info, progress_m, state)`: the cross-section an ego is in (from its track's lanes
    at its progress, or, with no lanes known, from the car lane under it); `image(section)`: the
    preference. Sections are measured once per lane and images rendered once per section.
    """

    def __init__(self, net: Any, view: Any, vclass: str = "passenger") -> None:
        self.sections = CrossSections(net, vclass)
        self.view = view
        self._plans: dict[tuple, tuple[np.ndarray, list[CrossSection]]] = {}
        self.off_road: CrossSection | None = None   # for egos on no lane (set by `library`)
        self._warned_off_road = False

    def image(self, section: CrossSection, curvature_1pm: float | Bends = 0.0) -> np.ndarray:
        return cross_section_view(self.view, section, curvature_1pm)

    def of_lane(self, lane_id: str) -> CrossSection:
        return self.sections.of_lane(lane_id)

    def plan(self, lane_ids: tuple[str, ...], path: Any) -> tuple[np.ndarray, list[CrossSection]]:
        """Where along `path` (a `ReferencePath`) each normal lane of `lane_ids` begins `(L,)`, and
        its cross-section (a junction's internal lanes keep the lane before them)."""
        key = (lane_ids, float(path.length_m), float(path.xyz_m[0, 0]), float(path.xyz_m[0, 1]))
        if key not in self._plans:
            normal = [lid for lid in lane_ids if not lid.startswith(":")]
            if not normal:
                raise ConfigError(f"track lanes {list(lane_ids)[:4]} hold no normal lane")
            net = self.sections.net
            firsts = np.array([net.getLane(lid).getShape()[0][:2] for lid in normal], dtype=float)
            _, s, _ = project_to_polyline(firsts, path.xyz_m[:, :2], path.s_m)
            s = np.maximum.accumulate(np.clip(s, 0.0, None))
            s[0] = 0.0
            self._plans[key] = (s, [self.of_lane(lid) for lid in normal])
        return self._plans[key]

    def section_for(self, info: Any, progress_m: float, state: np.ndarray) -> CrossSection:
        if info.lane_ids:
            starts, sections = self.plan(tuple(info.lane_ids), info.path)
            return sections[max(int(np.searchsorted(starts, progress_m, side="right")) - 1, 0)]
        x, y, yaw = (float(v) for v in np.asarray(state)[:3])
        try:
            return self.of_lane(self.sections.lane_at(x, y, yaw))
        except NetworkFileError:
            if self.off_road is None:
                raise
            if not self._warned_off_road:   # said once per library, never silent
                self._warned_off_road = True
                warnings.warn(f"an ego at ({x:.1f}, {y:.1f}) is on no car lane and its track names none; "
                              f"it gets the town's most common cross-section ({self.off_road.label()})",
                              stacklevel=2)
            return self.off_road

    def library(self, tracks: dict[str, Any]) -> dict[CrossSection, list[str]]:
        """The cross-sections the tracks' variants drive through, each with the variants (names); the
        most common one becomes the section of egos on no lane (`off_road`, with a warning)."""
        out: dict[CrossSection, list[str]] = {}
        for t in tracks.values():
            for v in t.variants:
                for lid in v.lane_ids:
                    if not lid.startswith(":"):
                        names = out.setdefault(self.of_lane(lid), [])
                        if v.name not in names:
                            names.append(v.name)
        if out:
            self.off_road = max(out, key=lambda sec: len(out[sec]))
        return out


def lane_index_of(lane_id: str) -> int:
    """SUMO lane index from a lane id ('edge_2' -> 2)."""
    return int(lane_id.rsplit("_", 1)[1])


def lane_preferences(town: Town, view: EgoView, track_id: str = "A") -> dict[int, np.ndarray]:
    """Preference mask `(H, W)` uint8 per lane index, from the variants of a straight track."""
    out: dict[int, np.ndarray] = {}
    for v in town.track(track_id).variants:
        k = lane_index_of(v.lane_ids[0])
        if k in out:
            continue
        i = min(int(PREFERENCE_S_M / 0.5), len(v.s_m) - 1)
        state = np.array([[v.centreline_xyz[i, 0], v.centreline_xyz[i, 1], v.heading_rad[i], 0.0]])
        # place the rear axle so that the camera looks along the lane from its centre
        out[k] = view.render(state)[0]
    return out


def command_preferences(town: Town, view: EgoView, into_m: float = 6.0) -> dict[str, np.ndarray]:
    """Preference per route command from the town's junction tracks: the view `into_m` into the turn."""
    out: dict[str, np.ndarray] = {}
    for track in town.tracks.values():
        if track.kind != "junction":
            continue
        for v in track.variants:
            for c in v.junction_commands:
                if c.command in out:
                    continue
                i = min(int((c.s_m + into_m) / 0.5), len(v.s_m) - 1)
                state = np.array([[v.centreline_xyz[i, 0], v.centreline_xyz[i, 1], v.heading_rad[i], 0.0]])
                out[c.command] = view.render(state)[0]
    return out


ROUTE_VIEW_STEP_M = 0.5


def lane_plans(town: Town) -> dict[tuple[str, int], tuple[np.ndarray, np.ndarray]]:
    """Which lane position each track variant drives where: arc lengths `(L,)` at which its normal
    lanes begin (the first at 0) and their SUMO lane indices `(L,)`. A route that turns from a
    two-lane carriageway into a one-lane street changes lane position (and preference) there."""
    out = {}
    for track in town.tracks.values():
        for v in track.variants:
            normal, s_start = lane_starts_m(town.net, v)
            out[(v.track_id, v.index)] = (s_start, np.array([lane_index_of(lid) for lid in normal]))
    return out


def centreline_poses(s_m: np.ndarray, xyz_m: np.ndarray, heading_rad: np.ndarray, centre_s_m: np.ndarray,
                     body: Any = None) -> np.ndarray:
    """Rear-axle states `(N, 4)` (speed 0) on a centreline (`s_m (M,)`, `xyz_m (M, 3)`,
    `heading_rad (M,)`) with the vehicle centre at arc lengths `centre_s_m (N,)`: the rear axle
    `body.rear_axle_to_centre_m` behind on the centreline, heading along it there."""
    rear = _rear_axle_s_m(centre_s_m, body, float(s_m[-1]))
    return _poses_at(xyz_m[:, :2], heading_rad, *_segment_weights(s_m, rear))


def _rear_axle_s_m(centre_s_m: np.ndarray, body: Any, end_s_m: float | np.ndarray) -> np.ndarray:
    """Arc lengths of the rear axles of vehicles centred at `centre_s_m`, within 0 .. end_s_m."""
    return np.clip(np.asarray(centre_s_m, dtype=float) - (body or VehicleBody()).rear_axle_to_centre_m,
                   0.0, end_s_m)


def _poses_at(xy_m: np.ndarray, heading_rad: np.ndarray, i: np.ndarray, w: np.ndarray) -> np.ndarray:
    """States `(N, 4)` (speed 0) between vertices i - 1 and i of a centreline, by weights w."""
    xy = xy_m[i - 1] + w[:, None] * (xy_m[i] - xy_m[i - 1])
    return np.column_stack([xy, _heading_at(heading_rad, i, w), np.zeros(len(i))])


def _segment_weights(s_m: np.ndarray, at_s_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For arc lengths `at_s_m`, the index i of the vertex after each (>= 1) and the weight of
    vertex i against vertex i - 1."""
    i = np.clip(np.searchsorted(s_m, at_s_m), 1, len(s_m) - 1)
    return i, (at_s_m - s_m[i - 1]) / np.maximum(s_m[i] - s_m[i - 1], 1e-9)


def _heading_at(heading_rad: np.ndarray, i: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Headings interpolated between vertices i - 1 and i by weight w, the short way round."""
    turn = wrap_angle_rad(heading_rad[i] - heading_rad[i - 1])
    return heading_rad[i - 1] + w * turn


class StackedPaths:
    """Several routes' centrelines end to end, so that every ego's own route is looked up at once:
    one `searchsorted` on arc lengths shifted per route (each route's block 1 m past the last)."""

    def __init__(self, paths: tuple[Any, ...]) -> None:
        self.paths = paths
        self.count = np.array([len(p.s_m) for p in paths])
        self.first = np.concatenate([[0], np.cumsum(self.count)[:-1]])
        self.end_s_m = np.array([float(p.s_m[-1]) for p in paths])   # = each path's length_m
        self.offset_m = np.concatenate([[0.0], np.cumsum(self.end_s_m + 1.0)[:-1]])
        self.key_m = np.concatenate([p.s_m + o for p, o in zip(paths, self.offset_m)])
        self.s_m = np.concatenate([p.s_m for p in paths])
        self.xy_m = np.concatenate([p.xyz_m[:, :2] for p in paths])
        self.heading_rad = np.concatenate([p.heading_rad for p in paths])

    def segment_weights(self, at_s_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """`_segment_weights` of each ego's route: at arc lengths `(B,)` or `(B, E)` (within its
        route), stacked vertex indices i and weights w."""
        rows = (slice(None),) + (None,) * (at_s_m.ndim - 1)
        first = self.first[rows]
        local = np.searchsorted(self.key_m, at_s_m + self.offset_m[rows]) - first
        i = first + np.clip(local, 1, self.count[rows] - 1)
        return i, (at_s_m - self.s_m[i - 1]) / np.maximum(self.s_m[i] - self.s_m[i - 1], 1e-9)


_last_stack: list[StackedPaths] = []


def _stacked(paths: list[Any]) -> StackedPaths:
    """The stack of these routes (the last one is kept: a planner asks for the same egos' routes
    every step until one of them finishes)."""
    if _last_stack and len(_last_stack[0].paths) == len(paths) and all(
            a is b for a, b in zip(_last_stack[0].paths, paths)):
        return _last_stack[0]
    _last_stack[:] = [StackedPaths(tuple(paths))]
    return _last_stack[0]


def route_poses(paths: list[Any], centre_s_m: np.ndarray, body: Any = None) -> np.ndarray:
    """Per ego, the rear-axle state `(B, 4)` on its route's centreline (`paths[b]`, a
    `ReferencePath`) with the vehicle centre at `centre_s_m[b]` (as `centreline_poses` of each)."""
    stack = _stacked(paths)
    rear = _rear_axle_s_m(centre_s_m, body, stack.end_s_m)
    return _poses_at(stack.xy_m, stack.heading_rad, *stack.segment_weights(rear))


def route_curvature_1_m(paths: list[Any], from_s_m: np.ndarray, to_s_m: np.ndarray) -> np.ndarray:
    """Per ego, the mean curvature `(B,)` (1/m, counter-clockwise positive) of its route between
    two arc lengths: the heading change over the distance."""
    return route_window_curvatures_1_m(paths, np.column_stack([from_s_m, to_s_m]))[:, 0]


def route_window_curvatures_1_m(paths: list[Any], edges_s_m: np.ndarray) -> np.ndarray:
    """Per ego, the mean curvature `(B, E - 1)` (1/m, counter-clockwise positive) of its route in
    each window between consecutive arc lengths of `edges_s_m[b]` `(B, E)` ascending: the heading
    change over the distance (0 for a window the route's end leaves empty)."""
    stack = _stacked(paths)
    ends = np.clip(np.asarray(edges_s_m, dtype=float), 0.0, stack.end_s_m[:, None])       # (B, E)
    length = np.diff(ends, axis=1)
    h = _heading_at(stack.heading_rad, *stack.segment_weights(ends))
    ok = length >= 1e-6
    turn = wrap_angle_rad(np.diff(h, axis=1))              # a look-ahead never turns half round
    return np.where(ok, turn / np.where(ok, length, 1.0), 0.0)


def route_views(town: Town, view: EgoView, lead_m: float, hold_m: float, lookahead_max_m: float = 10.0,
                body: Any = None) -> dict[tuple[str, int], tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Views along the route through the junctions of every junction-track variant.

    Per variant `(track_id, index)`: the command windows `(C, 2)` (arc length from, to), the arc
    lengths `(N,)` of the vehicle centre for each view (every 0.5 m from each window's start to
    its end plus `lookahead_max_m`) and the views `(N, H, W)` uint8, seen with the rear axle on the
    track's centreline (as the lane preferences) and the centre `body.rear_axle_to_centre_m` ahead.
    """
    out = {}
    for track in town.tracks.values():
        if track.kind != "junction":
            continue
        for v in track.variants:
            if not v.junction_commands:
                continue
            windows = np.array([[c.s_m - lead_m, c.s_m + hold_m] for c in v.junction_commands])
            grid = np.unique(np.concatenate([
                np.arange(max(a, 0.0), min(b + lookahead_max_m, v.length_m), ROUTE_VIEW_STEP_M)
                for a, b in windows]))
            poses = centreline_poses(v.s_m, v.centreline_xyz, v.heading_rad, grid, body)
            out[(v.track_id, v.index)] = (windows, grid, view.render(poses))
    return out


def load_preference_png(path: str | Path, shape: tuple[int, int] | None = None) -> np.ndarray:
    """A preference mask from a grey PNG; resized (nearest) to `shape` if given."""
    img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise ImageError(f"cannot read preference image {path} (expected a grey PNG)")
    if img.ndim != 2:
        raise ImageError(f"preference image {path} has {img.shape[2]} colour channels; expected a single-channel "
                         "grey PNG (road 255, elsewhere 0), e.g. one written by save_preference_png")
    if img.dtype != np.uint8:
        raise ImageError(f"preference image {path} has {img.dtype} pixels; expected an 8-bit grey PNG")
    if shape is not None and img.shape != tuple(shape):
        img = cv2.resize(img, (shape[1], shape[0]), interpolation=cv2.INTER_NEAREST)
    return img.astype(np.uint8)


def save_preference_png(mask: np.ndarray, path: str | Path) -> Path:
    mask = np.asarray(mask)
    if mask.ndim != 2 or mask.dtype != np.uint8:
        raise ImageError(f"a preference is a (H, W) uint8 mask, got {mask.dtype} {mask.shape}")
    cv2.imwrite(str(path), mask)
    return Path(path)
