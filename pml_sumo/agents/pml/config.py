"""The planner's settings: the candidate sets, `PlannerConfig` and the constants of route commands."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pml_sumo.agents.candidate_search import SEARCHES, check_stride, check_window
from pml_sumo.errors import ConfigError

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
    # within this distance before a commanded junction (dead-reckoned), hold the heading (the
    # model's future under zero steering) instead of keeping the lane the mask shows; 0: off
    junction_hold_m: float = 0.0
    # on 'straight', hold the heading also this far past the junction's start (across it); 0: off
    straight_through_m: float = 0.0
    # through right turns, and in bends sharper than kerb_bends_above_1pm (1/m) on 'follow', the
    # curvature of pure pursuit toward the point this far ahead on the kept line from the right kerb;
    # 0: off (turns on fixed arcs, bends by the synthetic view)
    kerb_lookahead_m: float = 0.0
    kerb_bends_above_1pm: float = 0.0
    # through left turns, pure pursuit this far toward the line inside the far edge of the road
    # ahead-left (never wider than the fixed arc); 0: off (the fixed arc)
    left_turn_lookahead_m: float = 0.0
    # the kerb rule fits the right kerb its masks showed over this many seconds, carried along by
    # dead reckoning (speedometer, its own steering and bicycle), instead of the current mask's rows; 0: off
    kerb_memory_s: float = 0.0
    # keep the lane by that pursuit, not only in sharp bends, where the near rows miss the kerb
    # (inner lanes) and on every command but 'follow' (outside the junction holds and turns)
    kerb_lane_keeping: bool = False
    # where the camera preference puts the lane centre: 'where_seen' (where the ego first saw the
    # kept edge) or 'lane_centre' (the centre of the lane it is in, lanes from the road's width)
    camera_lane_centre: str = "where_seen"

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

