"""`pml` and `oracle-pml` (and their `-road`, `-paper`, `-straight` and `-tuned` variants):
covert-action selection against preference images.

Per decision and ego: imagine the mask H control steps ahead for each of K covert steering values,
score each by 1 - SSIM (scikit-image's definition, optionally on the bottom rows only) against
the ego's preference, and apply the argmin. `pml` imagines with the learned forward model (its
encoder runs once per ego, its decoder once per candidate, all egos batched); `oracle-pml`
imagines with the exact simulator (bicycle model + renderer), the ceiling that separates planner
limits from model limits. The last decision's scores and imagined masks are kept for inspection.
Lane preferences come from the road's cross-section at the ego (`CrossSectionPreferences`: valid
on any lane of any network, following the route's lanes), or from hand-picked PNG images chosen by
the ego's lane position.
On junction tracks, route commands switch the preference near each junction (`PlannerConfig`).
The registered agents are the same planner with settings: `pml` with `CAMERA_PLANNER` on the
`forward-small` model (preferences from what the ego's mask shows, imagined; fine candidates;
`pml-fast` the same with a ladder search over the candidates), `pml-straight` and `pml-paper` with
`STRAIGHT_PLANNER` (the paper's rule from the camera), and, reading the map, `pml-map` with
`ROUTE_PLANNER` (the road's own view along the route, imagined; fine candidates), `pml-road` with
`ROAD_PLANNER` (cross-section preferences bent as the lane bends) and `pml-tuned` with
`TUNED_PLANNER` (imagined lane preferences, fine candidates, near-field SSIM).
"""
from __future__ import annotations

import inspect
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Callable, NamedTuple, Protocol, runtime_checkable

import cv2
import numpy as np
import torch

from pml_sumo.agents.base import AgentBase, Observation, config_from_kwargs, register_agent
from pml_sumo.agents.camera_preferences import CameraPreferences
from pml_sumo.agents.candidate_search import SEARCHES, check_stride, check_window, ladder_scores, ladder_size, window_scores
from pml_sumo.driving.dynamics import BicycleConfig, step
from pml_sumo.driving.interface import CAMERA_INPUTS
from pml_sumo.errors import CheckpointError, ConfigError, ImageError
from pml_sumo.models.checkpoint import read_card
from pml_sumo.models.inference import InferenceForwardModel
from pml_sumo.models.loading import checkpoint_dir, load_forward_model, shipped_model_dir
from pml_sumo.models.precision import resolve_precision, torch_dtype
from pml_sumo.towns.town import Town, load_town
from pml_sumo.utils.allocator import keep_freed_memory
from pml_sumo.utils.ssim import references, ssim_to_references
from pml_sumo.views.cross_section import CrossSection
from pml_sumo.views.ego_view import EgoView, camera_from_card, ego_view_from_description
from pml_sumo.views.preferences import (
    Bends,
    CrossSectionPreferences,
    as_bends,
    command_preferences,
    lane_index_of,
    lane_plans,
    lane_preferences,
    load_preference_png,
    quantise_curvature_1pm,
    route_curvature_1_m,
    route_poses,
    route_views,
    route_window_curvatures_1_m,
)

SYMMETRIC_CANDIDATES = tuple(float(v) for v in np.round(np.linspace(-1.0, 1.0, 21), 2))
# 21 values, dense near zero: gentle curves need |steering| of a few hundredths (a 450 m radius
# takes 0.01 with a 35 degree wheel), which the 0.1 grid can only approximate by switching
FINE_CANDIDATES = (-1.0, -0.6, -0.4, -0.25, -0.15, -0.1, -0.07, -0.04, -0.02, -0.01, 0.0,
                   0.01, 0.02, 0.04, 0.07, 0.1, 0.15, 0.25, 0.4, 0.6, 1.0)
CANDIDATE_SETS = {"paper": SYMMETRIC_CANDIDATES, "fine": FINE_CANDIDATES}
PREFERENCE_MODES = ("lane", "route", "camera")
COMMAND_LEAD_M = 12.0   # switch to the turn preference this far before a commanded junction
COMMAND_HOLD_M = 25.0   # and keep it this far past the junction's start
ROUTE_VIEW_HOLD_M = 35.0  # route views: follow them this far past the junction lane's start


COMMAND_MODES = ("route_views", "turn_view")


@dataclass(frozen=True)
class PlannerConfig:
    """Covert actions and scoring; `crop_top_frac` keeps the bottom rows (authors: 82/160).

    candidates: steering values, or the name of a set in `CANDIDATE_SETS` ('paper': -1 .. 1 in
    steps of 0.1, the default; 'fine': 21 values dense near zero).
    preference: 'lane' (the paper's: one straight-road view per lane position, with route
    commands near junctions) or 'route' (a taught route: the view from the route's centreline one
    look-ahead ahead of the ego, rendered every decision; needs the track, as the oracle does).
    imagined_preference: score against the preference as the imaginer itself would predict it, so
    that a forward model's systematic errors (a learned model pulls inner lanes towards the middle
    of the carriageway) cancel: 'lane' takes the model's future of each preference image under zero
    steering; 'route' (and route views near junctions in 'lane' mode) the imagined future of the
    view from the route's centreline at the ego's progress under the steering that follows the
    route's curvature. The exact imaginer's futures are exact, so in 'lane' mode its lane
    preferences stay as they are.
    median_filter_px: odd aperture (3, 5, ...) of a median filter applied to every rendered mask
    the planner compares: the observed masks before imagining (removes isolated pixel flips) and
    the views its preferences come from, so that structures the filter erases (thin slivers of
    road far ahead) are missing on both sides; 0 = off.

    command_mode: how route commands on junction tracks become preferences: 'route_views' (the
    views along the route through the junction, followed in step with the ego's progress, looking
    `lookahead_s` ahead: the time the imagined future lies ahead) or 'turn_view' (one view per
    command). lookahead_s <= 0 takes it from the forward model's horizon. refine: apply the
    vertex of the parabola through the best score and its neighbours instead of the best
    candidate (needs ascending candidates; `studies/curve_bias.py` finds it drives worse).
    bend_ahead_m: with a cross-section library, the lane preference is the view on a road of the
    ego's cross-section that bends as its lane does: the mean curvature of its track from one
    look-ahead ahead of it over this distance (keyed on a 10 % radius grid; a lane bending less than
    1/500 m is straight); 0 = the paper's straight road everywhere.
    search: 'all' imagines every candidate; 'ladder' a coarse-to-fine subset (every
    `search_stride`-th, then halving strides around the best; `candidate_search`): 11 of 21
    with stride 4 (`pml-fast`), 9 without the ends in the first rung (`search_ends=False`);
    'window' the `2 * search_window + 1` candidates around each ego's previous choice, in one pass
    (the first decision of an episode centres on the candidate nearest zero). The others' scores
    are +inf in the decision.
    bend_windows_m: instead, the road bends piece by piece: between each two edges (metres from
    the look-ahead point) as the track does there on average, the last piece's bend holding on.
    """

    candidates: tuple[float, ...] | str = SYMMETRIC_CANDIDATES
    preference: str = "lane"   # or "route" (privileged: the map) or "camera" (from the mask and the command)
    imagined_preference: bool = False
    median_filter_px: int = 0
    crop_top_frac: float = 0.0
    use_route_commands: bool = True
    preference_lane: int = -1  # >= 0: every ego uses that lane position's preference (one for all lanes)
    command_mode: str = "route_views"
    lookahead_s: float = 0.0
    refine: bool = False
    chunk_images: int = 256   # futures imagined and scored together (egos per chunk: chunk_images // futures per ego)
    bend_ahead_m: float = 0.0  # > 0: lane preferences bend as the ego's lane does over this distance
    bend_windows_m: tuple[float, ...] = ()   # or piece by piece: edges of windows ahead (e.g. 0, 5, 10, 20)
    search: str = "all"      # or "ladder" (`pml_sumo.agents.candidate_search`; ascending candidates)
    search_stride: int = 4   # the ladder's first stride (a power of two)
    search_ends: bool = True  # the ladder's first rung holds both end candidates too
    search_window: int = 4    # search='window': the candidates within this many of each ego's last choice
    # preference='camera': bends estimated from the mask (False: the paper's straight road); through
    # a commanded turn, from `turn_lead_m` before the junction (dead-reckoned from the command's onset
    # and the speedometer) for a quarter circle, the model's future under the steering of this curvature
    camera_bends: bool = True
    turn_curvature_1pm: float = 1.0 / 12.0
    right_turn_curvature_1pm: float = 1.0 / 12.0
    turn_lead_m: float = 0.0

    def __post_init__(self) -> None:
        if isinstance(self.candidates, str):
            if self.candidates not in CANDIDATE_SETS:
                raise ConfigError(f"candidate set {self.candidates!r} is not one of {sorted(CANDIDATE_SETS)}")
            object.__setattr__(self, "candidates", CANDIDATE_SETS[self.candidates])
        if self.preference not in PREFERENCE_MODES:
            raise ConfigError(f"preference {self.preference!r} is not one of {list(PREFERENCE_MODES)}")
        c = np.asarray(self.candidates, dtype=float)
        if c.ndim != 1 or len(c) < 2 or np.any(np.abs(c) > 1.0) or not np.all(np.isfinite(c)):
            raise ConfigError(f"candidates must be >= 2 finite values in [-1, 1], got {self.candidates}")
        if not 0.0 <= self.crop_top_frac < 0.9:
            raise ConfigError(f"crop_top_frac={self.crop_top_frac} must lie in [0, 0.9)")
        if self.refine and np.any(np.diff(c) <= 0):
            raise ConfigError("refine=True needs candidates in ascending order")
        if self.search not in SEARCHES:
            raise ConfigError(f"search {self.search!r} is not one of {list(SEARCHES)}")
        if self.search == "ladder":
            check_stride(self.search_stride)
        if self.search == "window":
            check_window(self.search_window, len(c))
        if self.search != "all" and np.any(np.diff(c) <= 0):
            raise ConfigError(f"search={self.search!r} needs candidates in ascending order")
        if self.median_filter_px and (self.median_filter_px < 3 or self.median_filter_px % 2 == 0):
            raise ConfigError(f"median_filter_px={self.median_filter_px} must be 0 (off) or an odd size >= 3")
        if self.chunk_images < 1:
            raise ConfigError(f"chunk_images={self.chunk_images} must be a positive number of futures")
        if self.command_mode not in COMMAND_MODES:
            raise ConfigError(f"command_mode {self.command_mode!r} is not one of {list(COMMAND_MODES)}")
        if not 0.0 <= self.bend_ahead_m <= 200.0:
            raise ConfigError(f"bend_ahead_m={self.bend_ahead_m} must lie in 0..200 m (0 = straight preferences)")
        edges = np.asarray(self.bend_windows_m, dtype=float)
        if len(edges) and (len(edges) < 2 or edges[0] < 0 or np.any(np.diff(edges) <= 0) or edges[-1] > 200):
            raise ConfigError(f"bend_windows_m={self.bend_windows_m} must be >= 2 ascending edges in 0..200 m "
                              "(or empty)")
        object.__setattr__(self, "bend_windows_m", tuple(float(e) for e in edges))


class Decision:
    """The last decision: candidates `(K,)`, scores `(B, K)` (1 - SSIM; +inf for candidates a
    ladder search did not imagine), chosen `(B,)`, and, built only when read, imagined
    `(B, K, H, W)` (zero where not imagined) and preferences `(B, H, W)` as uint8. `rows`: the egos
    decided for among `n_egos` (None: all); the others read as nan scores and zero images."""

    def __init__(self, candidates: np.ndarray, scores: np.ndarray, chosen: np.ndarray,
                 imagined_chunks: list[np.ndarray], preferences: np.ndarray,
                 rows: np.ndarray | None = None, n_egos: int | None = None) -> None:
        self.candidates, self._scores, self._chosen = candidates, scores, chosen
        self._chunks, self._prefs = imagined_chunks, preferences
        self._imagined: np.ndarray | None = None
        self.rows, self.n_egos = rows, len(scores) if n_egos is None else n_egos

    def _full(self, decided: np.ndarray, fill: float) -> np.ndarray:
        if self.rows is None:
            return decided
        out = np.full((self.n_egos,) + decided.shape[1:], fill, dtype=decided.dtype)
        out[self.rows] = decided
        return out

    @property
    def scores(self) -> np.ndarray:
        return self._full(self._scores, np.nan)

    @property
    def chosen(self) -> np.ndarray:
        return self._full(self._chosen, 0.0)

    @property
    def imagined(self) -> np.ndarray:
        if self._imagined is None:
            full = [_assembled(parts, len(self.candidates)) for parts in self._chunks]
            self._imagined = full[0] if len(full) == 1 else np.concatenate(full)
            self._chunks = []
        return self._full(self._imagined, 0)

    @property
    def preferences(self) -> np.ndarray:
        return self._full(_to_uint8(self._prefs), 0)


def _assembled(parts: list[tuple[np.ndarray | None, np.ndarray]], n_candidates: int) -> np.ndarray:
    """One chunk's futures `(C, K, H, W)` uint8 from what was imagined: all candidates (index None),
    or per-ego candidate indices `(C, M)` with their futures `(C, M, H, W)` (zero where none was)."""
    if len(parts) == 1 and parts[0][0] is None:
        return _to_uint8(parts[0][1])
    first = parts[0][1]
    out = np.zeros((first.shape[0], n_candidates, *first.shape[2:]), np.uint8)
    rows = np.arange(first.shape[0])[:, None]
    for index, futures in parts:
        out[rows, index] = _to_uint8(futures)
    return out


def _to_uint8(images: np.ndarray) -> np.ndarray:
    return (np.clip(images, 0.0, 1.0) * 255).astype(np.uint8)


@runtime_checkable
class Imaginer(Protocol):
    """Imagines the view H steps ahead under each covert steering value.

    exact: its futures are the simulator's own (an oracle); the planner then keeps preferences as
    rendered instead of imagining them too. The planner's ladder search also needs
    `encode(obs)` (something with `.select(rows)`, the encoding of those egos alone) and
    `imagine_encoded(encoded, candidates, index)`; both imaginers here have them, and the planner
    then encodes every ego at once.
    """

    exact: bool

    def __call__(self, obs: Observation, candidates: np.ndarray) -> np.ndarray:
        """Futures `(B, K, H, W)` float in [0, 1] of every ego for candidates `(K,)`."""

    def future(self, masks: np.ndarray | None, states: np.ndarray | None, steering: np.ndarray,
               bicycle: BicycleConfig | None) -> np.ndarray:
        """One future `(N, H, W)` float per mask `(N, H, W)` uint8 and/or state `(N, 4)` and steering `(N,)`."""


class CovertActionPlanner(AgentBase):
    """The PML decision rule over any imaginer; preferences chosen per ego by lane and command.

    Its `inputs`: with `preference='camera'` and a learned imaginer, what a camera sees (mask,
    speed, command); a preference from the map ('lane', 'route') adds the privileged `map`, the
    exact imaginer the `simulator` (and the `map`: it imagines from the exact pose).
    """

    def __init__(self, imaginer: Imaginer, lane_prefs: dict[Any, np.ndarray] | None = None,
                 command_prefs: dict[str, np.ndarray] | None = None, config: PlannerConfig | None = None,
                 track_commands: dict[tuple[str, int], list[tuple[float, str]]] | None = None,
                 ego_view: EgoView | None = None,
                 route_views: dict[tuple[str, int], tuple[np.ndarray, np.ndarray, np.ndarray]] | None = None,
                 horizon_s: float = 0.4,
                 lane_plans: dict[tuple[str, int], tuple[np.ndarray, np.ndarray]] | None = None,
                 library: CrossSectionPreferences | None = None,
                 library_sections: list[CrossSection] | None = None,
                 camera_prefs: CameraPreferences | None = None) -> None:
        if not isinstance(imaginer, Imaginer):
            raise ConfigError(f"{type(imaginer).__name__} is not an Imaginer (needs exact, __call__ and future)")
        lane_prefs = lane_prefs or {}
        config = config or PlannerConfig()
        if (config.preference == "camera") != (camera_prefs is not None):
            raise ConfigError("preference='camera' goes with camera_prefs (a CameraPreferences), and only it")
        if not lane_prefs and library is None and camera_prefs is None:
            raise ImageError("the planner needs at least one preference image or a cross-section library")
        shapes = {p.shape for p in list(lane_prefs.values()) + list((command_prefs or {}).values())}
        if library is not None:
            shapes.add(tuple(library.view.shape))
        if camera_prefs is not None:
            shapes.add(tuple(camera_prefs.view.shape))
        if len(shapes) != 1:
            raise ImageError(f"preference images differ in shape: {sorted(shapes)}")
        self.camera_prefs = camera_prefs
        if imaginer.exact:
            self.inputs = frozenset({"mask", "speed", "command", "map", "simulator"})
        else:
            self.inputs = CAMERA_INPUTS if camera_prefs is not None else CAMERA_INPUTS | {"map"}
        self._rows = np.zeros(0, np.int64)   # the batch rows of the egos being decided for
        # an imaginer that encodes apart from decoding: every ego encoded once per decision
        self._encodes = callable(getattr(imaginer, "imagine_encoded", None))
        # the imagined route preference encoded with the egos' masks and decoded with their first
        # candidates (the same values; one ego's decision runs the model's operations once, not twice)
        self._imagines_preference_with_candidates = (
            config.preference == "route" and config.imagined_preference and ego_view is not None
            and callable(getattr(imaginer, "imagine_encoded_with", None)))
        if config.search != "all" and not self._encodes:
            raise ConfigError(f"search={config.search!r} needs an imaginer with encode() and imagine_encoded() "
                              f"({type(imaginer).__name__} has not; valid: search='all')")
        self.imaginer = imaginer
        # keys: cross-sections (a library's, rendered for every section met), lane positions
        # (hand-picked images, with a library) or SUMO lane indices (without a library)
        self.lane_prefs: dict[Any, np.ndarray] = {int(k): _as_float(v) for k, v in lane_prefs.items()}
        self.library = library
        self.hand_picked = bool(lane_prefs) and library is not None
        self.command_prefs = {k: _as_float(v) for k, v in (command_prefs or {}).items()}
        self.config = config
        self.candidates = np.asarray(self.config.candidates, dtype=np.float32)
        self.last: Decision | None = None
        self._previous_best: np.ndarray | None = None   # (n_egos,) index of each ego's last choice (search="window")
        # wall seconds by part, summed over decisions: preferences (rendered, and imagined where
        # configured; a learned imaginer's route preferences are imagined with the candidates, so
        # in encode and imagine), encoding the egos' masks, imagining their candidates, scoring (SSIM)
        self.timings = {"preferences_s": 0.0, "encode_s": 0.0, "imagine_s": 0.0, "score_s": 0.0}
        self.track_commands = track_commands or {}
        self.ego_view = ego_view  # the EgoView whose masks this agent expects (camera of its training data)
        self.route_views = {k: (w, g, _as_float_stack(m)) for k, (w, g, m) in (route_views or {}).items()}
        self.lookahead_s = self.config.lookahead_s if self.config.lookahead_s > 0 else float(horizon_s)
        self.lane_plans = lane_plans or {}  # (track, variant) -> (arc length where each lane begins, lane index)
        self.mask_size_px = int(next(iter(shapes))[0])
        self.markings = bool(ego_view.markings) if ego_view is not None else False
        if self.config.median_filter_px:
            self._median_filter_views()
        if self.config.imagined_preference and self.config.preference == "lane":
            self._imagined_lane_prefs()
        if library is not None and not self.hand_picked and library_sections:
            self._add_sections(library_sections)

    def reset(self, n_egos: int) -> None:
        self.last = None
        self._previous_best = None
        if self.camera_prefs is not None:
            self.camera_prefs.reset(n_egos)

    @property
    def _futures_per_ego(self) -> int:
        """Futures one decision imagines per ego: every candidate, or the ladder's rungs."""
        K = len(self.candidates)
        cfg = self.config
        if cfg.search == "window":
            return 2 * cfg.search_window + 1
        return K if cfg.search == "all" else min(K, ladder_size(K, cfg.search_stride, cfg.search_ends))

    def preference_for(self, obs: Observation) -> np.ndarray:
        """Preference `(B, H, W)` float for every ego: its lane position, or a route-command view;
        with `preference='route'` the view from its route one look-ahead ahead."""
        if self.config.preference == "route":
            return self._route_preference(obs)
        if self.config.preference == "camera":
            return self._camera_preference(obs)

        prefs, on_route_view = [], []
        bends = self._bends(obs)
        for b, info in enumerate(obs.tracks):
            key = (info.track_id, info.variant_index)
            pref = self._lane_preference(obs, b, bends[b])
            commands = self.track_commands.get(key, [])
            if self.config.use_route_commands and self.config.command_mode == "route_views":
                if key in self.route_views:
                    windows, grid, views = self.route_views[key]
                    s = float(obs.progress_m[b])
                    if np.any((windows[:, 0] <= s) & (s <= windows[:, 1])):
                        ahead = s + float(obs.states[b, 3]) * self.lookahead_s
                        pref = views[min(int(np.searchsorted(grid, ahead)), len(grid) - 1)]
                        on_route_view.append(b)
            elif self.config.use_route_commands and self.command_prefs and commands:
                s = float(obs.progress_m[b])
                for c_s, command in commands:
                    if c_s - COMMAND_LEAD_M <= s <= c_s + COMMAND_HOLD_M and command in self.command_prefs:
                        pref = self.command_prefs[command]
                        break
            prefs.append(pref)
        prefs = np.stack(prefs)
        if self.config.imagined_preference and on_route_view:  # route views as the imaginer sees them too
            rows = np.array(on_route_view)
            prefs[rows] = self._route_preference(obs, rows)
        return prefs

    def _camera_preference(self, obs: Observation) -> np.ndarray:
        """Preferences `(B, H, W)` float chosen from each ego's mask, speed and command
        (`CameraPreferences`), imagined by the model under zero steering where configured."""
        rows = self._rows if len(self._rows) == obs.n_egos else np.arange(obs.n_egos)
        keys = self.camera_prefs.keys(obs, rows)
        turning = [i for i, k in enumerate(keys) if k[0] == "turn"]
        self._add_sections([k for k in keys if k[0] != "turn"], self.camera_prefs.image)
        prefs = np.empty((len(keys), *self.camera_prefs.view.shape), np.float32)
        for i, k in enumerate(keys):
            if k[0] != "turn":
                prefs[i] = self.lane_prefs[k]
        if turning:   # the future of the current view under the steering that follows the turn
            rows_t = np.array(turning)
            follow = obs.bicycle.angle_to_steering(np.arctan(obs.bicycle.wheelbase_m * np.array([keys[i][1] for i in turning])))
            states = None if not self.imaginer.exact else obs.states[rows_t]
            prefs[rows_t] = self.imaginer.future(obs.masks[rows_t], states, np.clip(follow, -1.0, 1.0), obs.bicycle)
        return prefs

    def _bends(self, obs: Observation) -> list[Bends]:
        """Per ego, the bends of its lane preference: pieces `((from_m, curvature_1pm), ...)` on the
        grid of `quantise_curvature_1pm`, one per window of `bend_windows_m` (`bend_ahead_m`: the
        one window 0..bend_ahead_m); () (straight) without windows, without a cross-section
        library, with hand-picked images, or where the lane runs straight throughout."""
        cfg = self.config
        edges = cfg.bend_windows_m or ((0.0, cfg.bend_ahead_m) if cfg.bend_ahead_m > 0 else ())
        if not edges or self.library is None or self.hand_picked:
            return [()] * obs.n_egos
        start = obs.progress_m + obs.states[:, 3] * self.lookahead_s
        means = route_window_curvatures_1_m([t.path for t in obs.tracks], start[:, None] + np.asarray(edges))
        return [as_bends([(a, quantise_curvature_1pm(k)) for a, k in zip(edges, row)]) for row in means]

    def _lane_preference(self, obs: Observation, b: int, bends: Bends = ()) -> np.ndarray:
        """Ego b's lane preference: that of its cross-section (with a library: rendered for that
        section, bent by `bends`, or the hand-picked image of its lane position), else of its SUMO
        lane index. A preference that does not exist is an error, never another lane's."""
        info = obs.tracks[b]
        if self.library is not None:
            section = self.library.section_for(info, float(obs.progress_m[b]), obs.states[b])
            if self.config.preference_lane >= 0:
                section = _at_position(section, self.config.preference_lane)
            if self.hand_picked:
                return self._known(section.position, f"lane position {section.position} ({section.label()})")
            key = (section, bends) if bends else section
            if key not in self.lane_prefs:
                self._add_sections([key])
            return self.lane_prefs[key]
        key = (info.track_id, info.variant_index)
        if self.config.preference_lane >= 0:
            lane = self.config.preference_lane
        elif key in self.lane_plans:  # the lane the route is in at the ego's progress
            starts, indices = self.lane_plans[key]
            lane = int(indices[max(int(np.searchsorted(starts, obs.progress_m[b], side="right")) - 1, 0)])
        elif info.lane_ids:
            lane = lane_index_of(info.lane_ids[0])
        else:
            raise ConfigError("the planner needs the ego's lane (TrackInfo.lane_ids) or a cross-section library")
        return self._known(lane, f"lane index {lane}")

    def _known(self, key: int, what: str) -> np.ndarray:
        if key not in self.lane_prefs:
            raise ImageError(f"no preference image for {what}; the planner has {sorted(self.lane_prefs)}")
        return self.lane_prefs[key]

    def _add_sections(self, sections: list[CrossSection | tuple[CrossSection, Bends]],
                      render: Callable[[Any], np.ndarray] | None = None) -> None:
        """Render the preferences of `sections` (each a section, straight, or a pair of section and
        bends; with the library's images, or `render(key)`), through the median filter and the
        imagined future (as configured) as the given preferences are."""
        new = [s for s in dict.fromkeys(sections) if s not in self.lane_prefs]
        if not new:
            return
        if render is None:
            masks = np.stack([self.library.image(*(s if isinstance(s, tuple) else (s,))) for s in new])  # (N, H, W)
        else:
            masks = np.stack([render(s) for s in new])
        if self.config.median_filter_px:
            masks = median_filtered(masks, self.config.median_filter_px)
        out = _as_float_stack(masks)
        if (self.config.imagined_preference and self.config.preference in ("lane", "camera")
                and not self.imaginer.exact):
            out = self.imaginer.future(masks, None, np.zeros(len(new)), None)
        self.lane_prefs.update(zip(new, out))

    def _route_preference(self, obs: Observation, rows: np.ndarray | None = None) -> np.ndarray:
        """The taught-route preference `(R, H, W)` float of egos `rows` (default all; see
        `PlannerConfig.preference`)."""
        if self.ego_view is None:
            raise ConfigError("route preferences need the planner's ego view (make_pml / make_oracle set it)")
        rows = np.arange(obs.n_egos) if rows is None else rows
        if not self.config.imagined_preference:
            ahead_m = obs.progress_m[rows] + obs.states[rows, 3] * self.lookahead_s
            return _as_float_stack(self._render(route_poses([obs.tracks[b].path for b in rows], ahead_m)))
        views, here, follow = self._route_views_to_imagine(obs, rows)
        return self.imaginer.future(views, here, follow, obs.bicycle)

    def _route_views_to_imagine(self, obs: Observation, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """What the imagined route preference of egos `rows` is the future of: the view from the
        route at each ego's progress `(R, H, W)` uint8, that pose `(R, 4)` and the steering that
        follows the route's curvature up to one look-ahead ahead `(R,)`."""
        paths = [obs.tracks[b].path for b in rows]
        progress, speed = obs.progress_m[rows], obs.states[rows, 3]
        here = route_poses(paths, progress)
        here[:, 3] = speed
        curvature = route_curvature_1_m(paths, progress, progress + speed * self.lookahead_s)
        follow = obs.bicycle.angle_to_steering(np.arctan(obs.bicycle.wheelbase_m * curvature))
        return self._render(here), here, follow

    def _median_filter_views(self) -> None:
        """Pass the lane, command and route-view preferences through the planner's median filter."""
        k = self.config.median_filter_px

        def filtered(views: np.ndarray) -> np.ndarray:
            return _as_float_stack(median_filtered((np.asarray(views) * 255).round().astype(np.uint8), k))

        self.lane_prefs = {key: filtered(v[None])[0] for key, v in self.lane_prefs.items()}
        self.command_prefs = {key: filtered(v[None])[0] for key, v in self.command_prefs.items()}
        self.route_views = {key: (w, g, filtered(m)) for key, (w, g, m) in self.route_views.items()}

    def _render(self, states: np.ndarray) -> np.ndarray:
        """The planner's ego view of rear-axle states, through its median filter if it has one."""
        masks = self.ego_view.render(states)
        return median_filtered(masks, self.config.median_filter_px) if self.config.median_filter_px else masks

    def _imagined_lane_prefs(self) -> None:
        """Replace each lane preference by the imaginer's future of it under zero steering (an
        imaginer that is `exact` keeps them)."""
        if not self.lane_prefs or self.imaginer.exact:
            return
        keys = sorted(self.lane_prefs)
        masks = (np.stack([self.lane_prefs[k] for k in keys]) * 255).round().astype(np.uint8)
        futures = self.imaginer.future(masks, None, np.zeros(len(keys)), None)
        self.lane_prefs = dict(zip(keys, futures))

    def act(self, obs: Observation) -> np.ndarray:
        """Decide for the active egos (the others get 0 and cost nothing); see `_decide`."""
        if obs.masks is None:
            raise ConfigError("the PML planner needs ego-view masks in the observation")
        rows = np.flatnonzero(obs.active)
        self._rows = rows
        if len(rows) == obs.n_egos:
            return self._decide(obs)
        steering = np.zeros(obs.n_egos)
        if len(rows):
            steering[rows] = self._decide(obs.select(rows), rows, obs.n_egos)
        return steering

    def _decide(self, obs: Observation, rows: np.ndarray | None = None, n_egos: int | None = None) -> np.ndarray:
        """Imagine and score the candidates of `chunk_images // K` egos at a time (so that one
        chunk's futures stay in cache), against each ego's preference; apply the best. `rows`,
        `n_egos`: where these egos stand in the whole batch (kept in the decision)."""
        if self.config.median_filter_px:
            obs = replace(obs, masks=median_filtered(obs.masks, self.config.median_filter_px))
        t0 = time.perf_counter()
        B, K = obs.n_egos, len(self.candidates)
        if self._imagines_preference_with_candidates:   # rendered now, imagined in each chunk's first round
            views, _, follow = self._route_views_to_imagine(obs, np.arange(B))
            prefs = np.empty(views.shape, np.float32)
        else:
            prefs = self.preference_for(obs)                               # (B, H, W)
        t1 = time.perf_counter()
        t_score = 0.0
        whole_batch = n_egos if n_egos is not None else B
        if self._previous_best is None or len(self._previous_best) != whole_batch:
            self._previous_best = np.full(whole_batch, int(np.argmin(np.abs(self.candidates))), np.int64)
        previous = self._previous_best if rows is None else self._previous_best[rows]
        top = int(round(self.config.crop_top_frac * prefs.shape[-2]))
        chunk = max(1, self.config.chunk_images // self._futures_per_ego)
        scores = np.empty((B, K), np.float32)
        chunks = []
        # every ego encoded at once (the encoder runs faster on the whole batch than chunk by chunk)
        # where the imaginer can; its encoding of a chunk is `.select(part)` of it
        if self._imagines_preference_with_candidates:   # the egos' masks and their route views at once
            both = self.imaginer.encode_masks(np.concatenate([obs.masks, views]))
            all_encoded, view_encoded = both.select(slice(0, B)), both.select(slice(B, 2 * B))
        else:
            all_encoded = self.imaginer.encode(obs) if self._encodes else None
        t_encode = time.perf_counter() - t1
        for lo in range(0, B, chunk):
            part = slice(lo, min(lo + chunk, B))
            whole = chunk >= B
            if all_encoded is None:
                part_obs, encoded = (obs if whole else obs.select(part)), None
            else:
                encoded = all_encoded if whole else all_encoded.select(part)
            t_s = time.perf_counter()
            refs = None if self._imagines_preference_with_candidates else references(prefs[part, top:, :])
            t_score += time.perf_counter() - t_s
            parts: list[tuple[np.ndarray | None, np.ndarray]] = []   # (candidate indices or None: all, futures)

            def score(index: np.ndarray | None) -> np.ndarray:
                """1 - SSIM of the futures of every candidate (index None) or of `index (C, M)`."""
                nonlocal t_score, refs
                if refs is None:   # the first round: the chunk's preferences imagined in the same pass
                    futures, prefs[part] = self.imaginer.imagine_encoded_with(
                        encoded, self.candidates, index, view_encoded.select(part), follow[part])
                    t_s = time.perf_counter()
                    refs = references(prefs[part, top:, :])             # once for every round
                    t_score += time.perf_counter() - t_s
                else:
                    futures = (self.imaginer(part_obs, self.candidates) if encoded is None
                               else self.imaginer.imagine_encoded(encoded, self.candidates, index))
                parts.append((index, futures))
                t_s = time.perf_counter()
                out = 1.0 - ssim_to_references(futures[..., top:, :], refs)
                t_score += time.perf_counter() - t_s
                return out

            if self.config.search == "all":
                scores[part] = score(None)
            elif self.config.search == "window":
                scores[part] = window_scores(score, previous[part], K, self.config.search_window)
            else:
                scores[part] = ladder_scores(score, part.stop - part.start, K, self.config.search_stride,
                                             self.config.search_ends)
            chunks.append(parts)
        t2 = time.perf_counter()
        self.timings["preferences_s"] += t1 - t0
        self.timings["encode_s"] += t_encode
        self.timings["imagine_s"] += t2 - t1 - t_encode - t_score
        self.timings["score_s"] += t_score
        if np.isnan(scores).any():   # argmin would pick the first NaN: a broken model must not drive silently
            raise CheckpointError(f"the planner's scores hold NaN ({int(np.isnan(scores).sum())} of {scores.size}): "
                                  "its forward model imagines NaN masks (weights of 1e38?); retrain or restore it")
        best = scores.argmin(axis=1)
        self._previous_best[np.arange(B) if rows is None else rows] = best
        chosen = self.candidates[best].astype(float)
        if self.config.refine:
            chosen = refine_minimum(self.candidates.astype(float), scores, best)
        self.last = Decision(self.candidates, scores, chosen, chunks, prefs, rows, n_egos)
        return chosen


def _at_position(section: CrossSection, position: int) -> CrossSection:
    """The same road seen from lane `position` (0 = rightmost) of the ego's direction."""
    own = section.own_lanes
    if not 0 <= position < len(own):
        raise ConfigError(f"preference_lane={position} is not a lane position of {section.label()} "
                          f"(valid: 0..{len(own) - 1})")
    return replace(section, ego=own[position])


def median_filtered(masks: np.ndarray, aperture_px: int) -> np.ndarray:
    """Masks `(B, H, W)` uint8, each median-filtered with an odd square aperture."""
    return np.stack([cv2.medianBlur(np.ascontiguousarray(m), aperture_px) for m in masks])


def refine_minimum(candidates: np.ndarray, scores: np.ndarray, best: np.ndarray) -> np.ndarray:
    """Steering at the vertex of the parabola through the best score and its two neighbours.

    candidates `(K,)` sorted, scores `(B, K)`, best `(B,)` argmin. Where the best lies at an end of
    the set, a neighbour was not imagined (+inf, a ladder search) or the three scores are not
    convex, the best candidate itself.
    """
    out = candidates[best].copy()
    inner = (best > 0) & (best < len(candidates) - 1)
    rows = np.flatnonzero(inner)
    if rows.size == 0:
        return out
    k = best[rows]
    x0, x1, x2 = candidates[k - 1], candidates[k], candidates[k + 1]
    y0, y1, y2 = scores[rows, k - 1], scores[rows, k], scores[rows, k + 1]
    # vertex of the parabola through three points with uneven spacing
    known = np.isfinite(y0) & np.isfinite(y2)
    y0, y2 = np.where(known, y0, y1), np.where(known, y2, y1)
    num = (x1 - x0) ** 2 * (y1 - y2) - (x1 - x2) ** 2 * (y1 - y0)
    den = (x1 - x0) * (y1 - y2) - (x1 - x2) * (y1 - y0)
    ok = known & (np.abs(den) > 1e-12)
    vertex = np.where(ok, x1 - 0.5 * num / np.where(ok, den, 1.0), x1)
    out[rows] = np.clip(vertex, x0, x2)
    return out


def _as_float_stack(masks: np.ndarray) -> np.ndarray:
    """Masks as float32 in [0, 1] (uint8 scaled by 1/255, floats kept)."""
    m = np.asarray(masks)
    return (m.astype(np.float32) / 255.0) if m.dtype == np.uint8 else m.astype(np.float32)


def _as_float(mask: np.ndarray) -> np.ndarray:
    m = np.asarray(mask)
    if m.ndim != 2:
        raise ImageError(f"a preference is a (H, W) mask, got shape {m.shape}")
    return _as_float_stack(m)


class EncodedMasks(NamedTuple):
    """The learned imaginer's encoding of B egos' masks: the per-ego terms of the first up block
    `(B, C, b, b)` x 2 (`InferenceForwardModel.feature_terms`)."""

    body: torch.Tensor
    residual: torch.Tensor

    def select(self, rows: slice | np.ndarray) -> EncodedMasks:
        """The encoding of egos `rows` alone."""
        return EncodedMasks(self.body[rows], self.residual[rows])


class LearnedImaginer:
    """Futures from the forward model: encoder once per ego, decoder per candidate (all egos batched).

    The model runs as an `InferenceForwardModel` (batch norms folded, transposed convolutions as
    convolutions); precision 'bf16' gives it bfloat16 weights in channels-last layout (several
    times faster than fp32 on CPUs with AMX / AVX-512 BF16; `benchmarks/bench_planner.py`), 'fp32'
    keeps float32 (same outputs as the trained model up to rounding), 'auto' (the default) takes
    bf16 where this CPU runs it and fp32 elsewhere (`pml_sumo.models.precision`). Making one raises glibc's
    thresholds for the process (`keep_freed_memory`), as evaluation workers do: the feature maps of
    every decision then reuse freed memory instead of page-faulting fresh pages (part of session
    10's one-ego speed-up, `benchmarks/README.md`).
    """

    exact = False

    def __init__(self, model: Any, precision: str = "auto", device: str = "cpu") -> None:
        self.device = planner_device(device)
        self.precision = resolve_precision(precision, "inference", self.device)   # 'bf16' or 'fp32'
        keep_freed_memory()
        self.model = InferenceForwardModel(model, torch_dtype(self.precision))
        self.model.to(self.device)

    def __call__(self, obs: Observation, candidates: np.ndarray) -> np.ndarray:
        return self.imagine_encoded(self.encode(obs), candidates)

    def encode(self, obs: Observation) -> EncodedMasks:
        """What every candidate's future of these egos shares: the encoder's terms."""
        return self.encode_masks(obs.masks)

    def encode_masks(self, masks: np.ndarray) -> EncodedMasks:
        """The encoder's terms of masks `(B, H, W)` uint8."""
        with torch.inference_mode():
            return EncodedMasks(*self.model.feature_terms(self._masks_tensor(masks)))

    def _masks_tensor(self, masks: np.ndarray) -> torch.Tensor:
        """Masks `(B, H, W)` uint8 as the model's input `(B, 1, H, W)` in [0, 1] on its device."""
        return torch.from_numpy(np.ascontiguousarray(masks)).to(self.device).float().div_(255.0)[:, None]

    def _index_tensor(self, index: np.ndarray | None) -> torch.Tensor | None:
        return None if index is None else torch.from_numpy(np.asarray(index, dtype=np.int64)).to(self.device)

    def imagine_encoded(self, encoded: EncodedMasks, candidates: np.ndarray,
                        index: np.ndarray | None = None) -> np.ndarray:
        """Futures `(B, M, H, W)` of `encode`d egos: all candidates `(K,)`, or `index (B, M)` into them."""
        with torch.inference_mode():
            out = self.model.decode_candidates(encoded, torch.from_numpy(candidates).to(self.device),
                                               self._index_tensor(index))
        return out.float().cpu().numpy()

    def imagine_encoded_with(self, encoded: EncodedMasks, candidates: np.ndarray, index: np.ndarray | None,
                             other: EncodedMasks, other_steering: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """`imagine_encoded` and, in the same decoder pass, the futures `(E, H, W)` of `other`
        encoded masks under one steering each (what `future` gives for them)."""
        with torch.inference_mode():
            steering = torch.as_tensor(np.asarray(other_steering, dtype=np.float32), device=self.device)
            futures, others = self.model.decode_candidates_with(
                encoded, torch.from_numpy(candidates).to(self.device), self._index_tensor(index), other, steering)
        return futures.float().cpu().numpy(), others.float().cpu().numpy()

    def future(self, masks: np.ndarray, states: np.ndarray | None, steering: np.ndarray,
               bicycle: Any) -> np.ndarray:
        """The imagined future `(B, H, W)` float of masks `(B, H, W)` uint8, one steering per mask
        (`states` and `bicycle` are not needed: the model sees only the masks)."""
        with torch.inference_mode():
            out = self.model(self._masks_tensor(masks),
                             torch.as_tensor(np.asarray(steering, dtype=np.float32), device=self.device))
        return out.float().cpu().numpy()[:, 0]


def planner_device(name: str) -> torch.device:
    """The torch device the learned imaginer runs on: 'cpu' or an available 'cuda[:N]'."""
    try:
        device = torch.device(name)
    except (RuntimeError, TypeError) as exc:
        raise ConfigError(f"device {name!r} is not a torch device (valid: 'cpu', 'cuda', 'cuda:N')") from exc
    if device.type not in ("cpu", "cuda"):
        raise ConfigError(f"device {name!r} is not supported (valid: 'cpu', 'cuda', 'cuda:N')")
    if device.type == "cuda" and not torch.cuda.is_available():
        raise ConfigError(f"device {name!r} asked for, but torch sees no CUDA GPU here "
                          f"(torch {torch.__version__}; valid here: 'cpu')")
    if device.type == "cuda" and (device.index or 0) >= torch.cuda.device_count():
        raise ConfigError(f"device {name!r}: only {torch.cuda.device_count()} CUDA device(s) here")
    return device


class ExactImaginer:
    """Futures from the exact simulator: hold each candidate H steps with the bicycle, render."""

    exact = True

    def __init__(self, view: EgoView, horizon_steps: int, control_period_s: float) -> None:
        self.view = view
        self.horizon_steps = horizon_steps
        self.control_period_s = control_period_s

    def __call__(self, obs: Observation, candidates: np.ndarray) -> np.ndarray:
        return self.imagine_encoded(self.encode(obs), candidates)

    def encode(self, obs: Observation) -> Observation:
        """The exact simulator needs the egos' states: the observation itself."""
        return obs

    def imagine_encoded(self, obs: Observation, candidates: np.ndarray, index: np.ndarray | None = None) -> np.ndarray:
        """Futures `(B, M, H, W)`: all candidates `(K,)`, or `index (B, M)` into them."""
        B = obs.n_egos
        steering = (np.broadcast_to(candidates, (B, len(candidates))) if index is None
                    else np.asarray(candidates)[np.asarray(index)]).astype(float)
        M = steering.shape[1]
        futures = self.future(None, np.repeat(obs.states, M, axis=0), steering.reshape(-1), obs.bicycle)
        return futures.reshape(B, M, *futures.shape[1:])

    def future(self, masks: np.ndarray | None, states: np.ndarray, steering: np.ndarray, bicycle: Any) -> np.ndarray:
        """The exact future `(B, H, W)` float of poses `states (B, 4)` under one steering each."""
        state = np.asarray(states, dtype=float)
        for _ in range(self.horizon_steps):
            state, _ = step(state, np.asarray(steering, dtype=float), bicycle, self.control_period_s)
        return self.view.render(state).astype(np.float32) / 255.0


# -- factories ----------------------------------------------------------------------------------
LANE_PREFERENCE_SOURCES = ("cross_section", "track")


def _town_prefs(town: Town, view: EgoView, source: str = "cross_section",
                images: list[str | Path] | tuple[str | Path, ...] | None = None) -> dict[str, Any]:
    """The planner's preference arguments for a town.

    source 'cross_section' (default): the library of the road's cross-sections, valid on any lane
    of any network; with `images` (PNG files, one per lane position from the right, as the paper
    hand-picks them) those images, chosen by the lane position of the ego's cross-section.
    source 'track': the views on the town's straight track `A`, by SUMO lane index (the first
    implementation; needs an `A` track and knows only its lane indices).
    """
    if source not in LANE_PREFERENCE_SOURCES:
        raise ConfigError(f"preference source {source!r} is not one of {list(LANE_PREFERENCE_SOURCES)}")
    out: dict[str, Any] = {"command_prefs": command_preferences(town, view),
                           "route_views": route_views(town, view, COMMAND_LEAD_M, ROUTE_VIEW_HOLD_M)}
    if source == "track":
        if images:
            raise ConfigError("preference_images go with preference_source='cross_section'")
        return {**out, "lane_prefs": lane_preferences(town, view), "lane_plans": lane_plans(town)}
    library = CrossSectionPreferences(town.net, view)
    if images:
        if isinstance(images, (str, Path)):   # one path, or several comma-separated (--agent-option)
            images = [p for p in str(images).split(",") if p]
        lane_prefs = {k: load_preference_png(p, view.shape) for k, p in enumerate(images)}
        return {**out, "lane_prefs": lane_prefs, "library": library}
    return {**out, "library": library, "library_sections": list(library.library(town.tracks))}


def _horizon_of(data: dict[str, Any]) -> tuple[int, float]:
    """(horizon steps, control period s) a training-data description records (defaults 4, 0.1 s)."""
    return int(data.get("horizon_steps") or 4), float(data.get("control_period_s") or 0.1)


def track_commands_of(town: Town) -> dict[tuple[str, int], list[tuple[float, str]]]:
    """Turning route commands (arc length, command) of every track variant of a town."""
    return {(v.track_id, v.index): [(c.s_m, c.command) for c in v.junction_commands if c.command != "straight"]
            for t in town.tracks.values() for v in t.variants}


def make_pml(town: Town | str | None = None, model_dir: str | Path | None = None, model: Any = None,
             markings: bool = False, precision: str = "auto", preference_source: str = "cross_section",
             preference_images: list[str | Path] | None = None, device: str = "cpu",
             **planner_kwargs: Any) -> CovertActionPlanner:
    """The PML agent for `town` (name or Town) with a forward-model checkpoint (default: shipped),
    imagining on `device` ('cpu', or 'cuda' where torch sees a GPU; the same decisions up to rounding).

    Preferences: the road's cross-section library, or hand-picked `preference_images` (grey PNG
    files, one per lane position from the right), or `preference_source='track'` (see `_town_prefs`).
    """
    if town is None:
        raise ConfigError("agent 'pml' needs town=... (preferences are generated from the town)")
    town = town if isinstance(town, Town) else load_town(town)
    card: dict[str, Any] = {}
    if model is None:
        model, card = load_forward_model(checkpoint_dir(model_dir or "forward", "model_dir"))
    camera = (card.get("data") or {}).get("camera")
    view = (ego_view_from_description(town, camera) if camera
            else EgoView(town, image_size_px=model.config.image_size_px, markings=markings))
    prefs = _town_prefs(town, view, preference_source, preference_images)
    steps, period_s = _horizon_of(card.get("data") or {})
    return CovertActionPlanner(LearnedImaginer(model, precision, device),
                               config=config_from_kwargs(PlannerConfig, planner_kwargs),
                               track_commands=track_commands_of(town), ego_view=view,
                               horizon_s=steps * period_s, **prefs)


def make_camera_pml(model_dir: str | Path | None = None, model: Any = None, precision: str = "auto",
                    device: str = "cpu", **planner_kwargs: Any) -> CovertActionPlanner:
    """The camera PML agent: a forward-model checkpoint (default: shipped) and preferences chosen
    from what the ego sees (its mask, speedometer and the navigator's command; `CameraPreferences`).
    Built without a town: what it knows in advance is its camera (the model's training camera),
    its vehicle and its model; it drives any network."""
    if "town" in planner_kwargs:
        raise ConfigError("a camera PML agent reads no map: build it without town=... (it drives any network; "
                          "the map-reading planner is 'pml-map')")
    card: dict[str, Any] = {}
    if model is None:
        model, card = load_forward_model(checkpoint_dir(model_dir or "forward", "model_dir"))
    view = camera_from_card(card, model.config.image_size_px)
    steps, period_s = _horizon_of(card.get("data") or {})
    return _camera_planner(LearnedImaginer(model, precision, device), view, steps * period_s, planner_kwargs)


def make_camera_oracle(town: Town | str | None = None, horizon_steps: int | None = None,
                       control_period_s: float | None = None, **planner_kwargs: Any) -> CovertActionPlanner:
    """`make_camera_pml`'s rule imagining with the exact simulator (bicycle + this town's renderer):
    the ceiling of the camera agent's planner (privileged: simulator and map). Camera, horizon and
    control period default to those of the shipped model's training data."""
    if town is None:
        raise ConfigError("agent 'oracle-pml' needs town=... (it imagines with the town's renderer)")
    town = town if isinstance(town, Town) else load_town(town)
    data = read_card(shipped_model_dir("forward")).get("data") or {}
    default_steps, default_period_s = _horizon_of(data)
    steps, period_s = horizon_steps or default_steps, control_period_s or default_period_s
    view = (ego_view_from_description(town, data["camera"]) if data.get("camera") else EgoView(town, image_size_px=64))
    return _camera_planner(ExactImaginer(view, steps, period_s), view, steps * period_s, planner_kwargs)


def _camera_planner(imaginer: Imaginer, view: EgoView, horizon_s: float, planner_kwargs: dict[str, Any]
                    ) -> CovertActionPlanner:
    """The planner with preferences from the camera (`CameraPreferences`) over `imaginer`."""
    config = config_from_kwargs(PlannerConfig, {"preference": "camera", **planner_kwargs})
    prefs = CameraPreferences(view, bends=config.camera_bends, turn_curvature_1pm=config.turn_curvature_1pm,
                              turn_lead_m=config.turn_lead_m, right_turn_curvature_1pm=config.right_turn_curvature_1pm)
    return CovertActionPlanner(imaginer, config=config, ego_view=view, horizon_s=horizon_s, camera_prefs=prefs)


def make_oracle(town: Town | str | None = None, image_size_px: int | None = None, horizon_steps: int | None = None,
                control_period_s: float | None = None, markings: bool = False,
                preference_source: str = "cross_section", preference_images: list[str | Path] | None = None,
                **planner_kwargs: Any) -> CovertActionPlanner:
    """The oracle planner: the same decision rule, imagining with the exact simulator.

    Camera, horizon and control period default to those of the shipped model's training data, so
    the oracle is the ceiling of exactly the problem `pml` solves.
    """
    if town is None:
        raise ConfigError("agent 'oracle-pml' needs town=... (it imagines with the town's renderer)")
    town = town if isinstance(town, Town) else load_town(town)
    data: dict[str, Any] = {}
    if (shipped_model_dir("forward") / "card.json").exists():
        data = read_card(shipped_model_dir("forward")).get("data") or {}
    default_steps, default_period_s = _horizon_of(data)
    horizon_steps = horizon_steps or default_steps
    control_period_s = control_period_s or default_period_s
    if data.get("camera") and image_size_px is None and not markings:
        view = ego_view_from_description(town, data["camera"])
    else:
        view = EgoView(town, image_size_px=image_size_px or 64, markings=markings)
    prefs = _town_prefs(town, view, preference_source, preference_images)
    return CovertActionPlanner(ExactImaginer(view, horizon_steps, control_period_s),
                               config=config_from_kwargs(PlannerConfig, planner_kwargs),
                               track_commands=track_commands_of(town), ego_view=view,
                               horizon_s=horizon_steps * control_period_s, **prefs)


# `pml` (the default; mask + speed + command): the camera's preferences, imagined by the model,
# fine candidates (settings chosen on the validation networks: docs/generalisation.md)
CAMERA_PLANNER = dict(imagined_preference=True, candidates="fine")
# the default `pml`'s forward model: the generalist distilled into a quarter of the decoder's
# multiply-adds (docs/models.md); `model_dir="forward"` gives the full one
CAMERA_MODEL = {"model_dir": "forward-small"}
# `pml-straight` / `pml-paper`: the paper's rule from the camera: straight-road preferences of the
# cross-section the mask shows, candidates -1 .. 1 by 0.1
STRAIGHT_PLANNER = dict(camera_bends=False)
# `pml-fast`: `pml` imagining a ladder of 11 of the 21 candidates (`candidate_search`, stride 4)
FAST_PLANNER = dict(CAMERA_PLANNER, search="ladder", search_stride=4)
# privileged (the map): `pml-map`: the road's own view one look-ahead along the
# route, as the imaginer predicts it from the on-route pose, every fine candidate imagined
ROUTE_PLANNER = dict(preference="route", imagined_preference=True, candidates="fine")
# `pml-road`: preferences on a synthetic road of the ego's cross-section (from the map), bent as its
# lane bends ahead, piece by piece, and fine candidates (`studies/bend_variants.py`)
ROAD_PLANNER = dict(candidates="fine", bend_windows_m=(0.0, 3.0, 6.0, 10.0, 15.0, 25.0))
# `pml-tuned`: the map's lane preferences as the model predicts them, fine candidates, SSIM on the
# near field (the bottom 55 % of the image)
TUNED_PLANNER = dict(imagined_preference=True, candidates="fine", crop_top_frac=0.45)


def planner_variant(make: Callable[..., CovertActionPlanner], settings: dict[str, Any]) -> Callable[..., CovertActionPlanner]:
    """A factory: `make` (`make_pml`, `make_camera_pml`, ...) with `settings` as defaults that keyword
    arguments override (`pml` is `planner_variant(make_camera_pml, CAMERA_PLANNER)`)."""
    def factory(*args: Any, **kwargs: Any) -> CovertActionPlanner:
        return make(*args, **{**settings, **kwargs})
    factory.__signature__ = inspect.signature(make)  # type: ignore[attr-defined]  # its keywords, for callers that look
    return factory


def _village() -> dict[str, Any]:
    return {"town": "village"}


_HIGHWAY_MODEL = {"model_dir": shipped_model_dir("forward-highway")}
for _name, _make, _settings, _contract, _what in (
        ("pml", make_camera_pml, {**CAMERA_PLANNER, **CAMERA_MODEL}, None,
         "PML planner (camera: mask + speed + command): the generalist forward model distilled (forward-small), covert actions scored by "
         "1 - SSIM against a synthetic road of the cross-section and bend the mask shows, turned by the "
         "navigator's command at junctions, as the model imagines it"),
        ("pml-fast", make_camera_pml, {**FAST_PLANNER, **CAMERA_MODEL}, None, "pml imagining a ladder of 11 of its 21 candidates"),
        ("pml-straight", make_camera_pml, STRAIGHT_PLANNER, None,
         "the paper's rule from the camera: straight-road preferences of the cross-section the mask shows, "
         "candidates -1 .. 1 by 0.1 (generalist model)"),
        ("pml-paper", make_camera_pml, {**STRAIGHT_PLANNER, **_HIGHWAY_MODEL}, None,
         "the paper's PML: forward model trained in highway alone, pml-straight's rule"),
        ("oracle-pml", make_camera_oracle, CAMERA_PLANNER, _village,
         "pml's rule imagining with the exact simulator (its ceiling; privileged: simulator, map)"),
        ("pml-map", make_pml, ROUTE_PLANNER, _village,
         "privileged (map): PML against the road's own view one look-ahead along the ego's route, as the "
         "model imagines it (the upper bound of a PML that reads an HD map)"),
        ("pml-road", make_pml, ROAD_PLANNER, _village,
         "privileged (map): PML against a synthetic road of the map's cross-section, bending as the lane does ahead"),
        ("pml-tuned", make_pml, TUNED_PLANNER, _village,
         "privileged (map): the map's lane preferences imagined by the model, fine candidates, near-field SSIM"),
        ("oracle-pml-map", make_oracle, ROUTE_PLANNER, _village, "pml-map imagining with the exact simulator (ceiling)"),
        ("oracle-pml-road", make_oracle, ROAD_PLANNER, _village, "pml-road imagining with the exact simulator (ceiling)"),
        ("oracle-pml-tuned", make_oracle, TUNED_PLANNER, _village, "pml-tuned imagining with the exact simulator")):
    register_agent(_name, planner_variant(_make, _settings), _what, contract_kwargs=_contract)
