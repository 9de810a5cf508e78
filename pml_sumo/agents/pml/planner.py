"""`CovertActionPlanner`: the PML decision rule over any imaginer, with its preferences per ego.

Per decision and ego: imagine the mask H control steps ahead for each covert steering value, score
each by 1 - SSIM against the ego's preference (its lane position, a route-command view, the route's
own view or, from the camera, `CameraPreferences`), and apply the argmin.
"""
from __future__ import annotations

import time
from dataclasses import replace
from typing import Any, Callable

import cv2
import numpy as np

from pml_sumo.agents.base import AgentBase, Observation
from pml_sumo.agents.camera_preferences import CameraPreferences
from pml_sumo.agents.candidate_search import ladder_scores, ladder_size, window_scores
from pml_sumo.agents.pml.config import COMMAND_HOLD_M, COMMAND_LEAD_M, PlannerConfig
from pml_sumo.agents.pml.decision import Decision, refine_minimum
from pml_sumo.agents.pml.imaginers import Imaginer
from pml_sumo.driving.interface import CAMERA_INPUTS
from pml_sumo.errors import CheckpointError, ConfigError, ImageError
from pml_sumo.utils.ssim import references, ssim_to_references
from pml_sumo.views.cross_section import CrossSection
from pml_sumo.views.ego_view import EgoView
from pml_sumo.views.preferences import (
    Bends,
    CrossSectionPreferences,
    as_bends,
    lane_index_of,
    quantise_curvature_1pm,
    route_curvature_1_m,
    route_poses,
    route_window_curvatures_1_m,
)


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
        self._last_steering: np.ndarray | None = None   # (n_egos,) each ego's last decision (the camera's dead reckoning)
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
        self._last_steering = None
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
        keys = self.camera_prefs.keys(obs, rows, self._last_steering_of(rows))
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
        views = follow = None
        if self._imagines_preference_with_candidates:   # rendered now, imagined in each chunk's first round
            views, _, follow = self._route_views_to_imagine(obs, np.arange(B))
            prefs = np.empty(views.shape, np.float32)
        else:
            prefs = self.preference_for(obs)                               # (B, H, W)
        t1 = time.perf_counter()
        t_score = 0.0
        previous = self._previous_choices(rows, n_egos if n_egos is not None else B)
        top = int(round(self.config.crop_top_frac * prefs.shape[-2]))
        chunk = max(1, self.config.chunk_images // self._futures_per_ego)
        scores = np.empty((B, K), np.float32)
        chunks = []
        all_encoded, view_encoded = self._encode_batch(obs, views)
        t_encode = time.perf_counter() - t1
        for lo in range(0, B, chunk):
            part = slice(lo, min(lo + chunk, B))
            whole = chunk >= B
            if all_encoded is None:
                part_obs, encoded = (obs if whole else obs.select(part)), None
            else:
                part_obs, encoded = None, (all_encoded if whole else all_encoded.select(part))
            score = _ChunkScorer(self.imaginer, self.candidates, part_obs, encoded, prefs, part, top, view_encoded, follow)
            scores[part] = self._search(score, previous[part], part.stop - part.start)
            t_score += score.t_score
            chunks.append(score.parts)
        t2 = time.perf_counter()
        self.timings["preferences_s"] += t1 - t0
        self.timings["encode_s"] += t_encode
        self.timings["imagine_s"] += t2 - t1 - t_encode - t_score
        self.timings["score_s"] += t_score
        return self._choose(scores, chunks, prefs, rows, n_egos)

    def _last_steering_of(self, rows: np.ndarray) -> np.ndarray | None:
        """The steering these egos (batch `rows`) were given at the last decision; None in a new batch."""
        last = self._last_steering
        return last[rows] if last is not None and len(last) > int(rows.max(initial=-1)) else None

    def _previous_choices(self, rows: np.ndarray | None, whole_batch: int) -> np.ndarray:
        """The candidate index each of these egos chose last (`search='window'`); in a new batch,
        the candidate nearest zero."""
        if self._previous_best is None or len(self._previous_best) != whole_batch:
            self._previous_best = np.full(whole_batch, int(np.argmin(np.abs(self.candidates))), np.int64)
        return self._previous_best if rows is None else self._previous_best[rows]

    def _encode_batch(self, obs: Observation, views: np.ndarray | None) -> tuple[Any, Any]:
        """Every ego encoded at once (the encoder runs faster on the whole batch than chunk by chunk)
        where the imaginer can (else None), and the route views `views` imagined with the candidates
        in the same encoder pass (else None); a chunk's encoding is `.select(part)` of it."""
        if self._imagines_preference_with_candidates:   # the egos' masks and their route views at once
            B = obs.n_egos
            both = self.imaginer.encode_masks(np.concatenate([obs.masks, views]))
            return both.select(slice(0, B)), both.select(slice(B, 2 * B))
        return (self.imaginer.encode(obs) if self._encodes else None), None

    def _search(self, score: Callable[[np.ndarray | None], np.ndarray], previous: np.ndarray, n: int) -> np.ndarray:
        """Scores `(n, K)` of one chunk's `n` egos as the configured search finds them (+inf where
        a candidate was not imagined); `previous`: their last choices (`search='window'`)."""
        cfg, K = self.config, len(self.candidates)
        if cfg.search == "all":
            return score(None)
        if cfg.search == "window":
            return window_scores(score, previous, K, cfg.search_window)
        return ladder_scores(score, n, K, cfg.search_stride, cfg.search_ends)

    def _choose(self, scores: np.ndarray, chunks: list, prefs: np.ndarray, rows: np.ndarray | None,
                n_egos: int | None) -> np.ndarray:
        """Each ego's best candidate (refined where configured), remembered and kept in the decision."""
        if np.isnan(scores).any():   # argmin would pick the first NaN: a broken model must not drive silently
            raise CheckpointError(f"the planner's scores hold NaN ({int(np.isnan(scores).sum())} of {scores.size}): "
                                  "its forward model imagines NaN masks (weights of 1e38?); retrain or restore it")
        best = scores.argmin(axis=1)
        self._previous_best[np.arange(len(scores)) if rows is None else rows] = best
        chosen = self.candidates[best].astype(float)
        if self.config.refine:
            chosen = refine_minimum(self.candidates.astype(float), scores, best)
        whole = n_egos if n_egos is not None else len(chosen)
        if self._last_steering is None or len(self._last_steering) != whole:
            self._last_steering = np.zeros(whole)
        self._last_steering[np.arange(len(chosen)) if rows is None else rows] = chosen
        self.last = Decision(self.candidates, scores, chosen, chunks, prefs, rows, n_egos)
        return chosen


class _ChunkScorer:
    """The searches' `score(index)` for one chunk `part` of the egos: 1 - SSIM of the futures of
    every candidate (index None) or of `index (C, M)` against the chunk's preferences (below row
    `top`). It keeps what it imagined (`parts`: candidate indices or None, futures) and the seconds
    it spent scoring (`t_score`). With `view_encoded` (route views imagined with the candidates),
    the first round imagines the chunk's preferences in the same pass and writes them to `prefs`."""

    def __init__(self, imaginer: Imaginer, candidates: np.ndarray, obs: Observation | None, encoded: Any,
                 prefs: np.ndarray, part: slice, top: int, view_encoded: Any = None,
                 follow: np.ndarray | None = None) -> None:
        self.imaginer, self.candidates, self.obs, self.encoded = imaginer, candidates, obs, encoded
        self.prefs, self.part, self.top = prefs, part, top
        self.view_encoded, self.follow = view_encoded, follow
        self.parts: list[tuple[np.ndarray | None, np.ndarray]] = []
        self.t_score = 0.0
        self.refs = None
        if view_encoded is None:
            t_s = time.perf_counter()
            self.refs = references(prefs[part, top:, :])
            self.t_score += time.perf_counter() - t_s

    def __call__(self, index: np.ndarray | None) -> np.ndarray:
        part, top = self.part, self.top
        if self.refs is None:   # the first round: the chunk's preferences imagined in the same pass
            futures, self.prefs[part] = self.imaginer.imagine_encoded_with(
                self.encoded, self.candidates, index, self.view_encoded.select(part), self.follow[part])
            t_s = time.perf_counter()
            self.refs = references(self.prefs[part, top:, :])             # once for every round
            self.t_score += time.perf_counter() - t_s
        else:
            futures = (self.imaginer(self.obs, self.candidates) if self.encoded is None
                       else self.imaginer.imagine_encoded(self.encoded, self.candidates, index))
        self.parts.append((index, futures))
        t_s = time.perf_counter()
        out = 1.0 - ssim_to_references(futures[..., top:, :], self.refs)
        self.t_score += time.perf_counter() - t_s
        return out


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


def _as_float_stack(masks: np.ndarray) -> np.ndarray:
    """Masks as float32 in [0, 1] (uint8 scaled by 1/255, floats kept)."""
    m = np.asarray(masks)
    return (m.astype(np.float32) / 255.0) if m.dtype == np.uint8 else m.astype(np.float32)


def _as_float(mask: np.ndarray) -> np.ndarray:
    m = np.asarray(mask)
    if m.ndim != 2:
        raise ImageError(f"a preference is a (H, W) mask, got shape {m.shape}")
    return _as_float_stack(m)

