"""The registered PML agents: the factories (`make_pml`, `make_camera_pml`, `make_oracle`,
`make_camera_oracle`), the planner presets they are registered with (`CAMERA_PLANNER`,
`FAST_PLANNER`, ...; `CAMERA_MODEL`) and the one table of registrations."""
from __future__ import annotations

import inspect
from pathlib import Path
from typing import Any, Callable

from pml_sumo.agents.base import config_from_kwargs, register_agent
from pml_sumo.agents.camera_preferences import CameraPreferences
from pml_sumo.agents.pml.config import COMMAND_LEAD_M, ROUTE_VIEW_HOLD_M, PlannerConfig
from pml_sumo.agents.pml.imaginers import ExactImaginer, Imaginer, LearnedImaginer
from pml_sumo.agents.pml.planner import CovertActionPlanner
from pml_sumo.errors import ConfigError
from pml_sumo.models.checkpoint import read_card
from pml_sumo.models.loading import checkpoint_dir, load_forward_model, shipped_model_dir
from pml_sumo.towns.town import Town, load_town
from pml_sumo.views.ego_view import EgoView, camera_from_card, ego_view_from_description
from pml_sumo.views.preferences import (
    CrossSectionPreferences,
    command_preferences,
    lane_plans,
    lane_preferences,
    load_preference_png,
    route_views,
)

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
                              turn_lead_m=config.turn_lead_m, right_turn_curvature_1pm=config.right_turn_curvature_1pm,
                              lane_centre=config.camera_lane_centre, junction_hold_m=config.junction_hold_m,
                              straight_through_m=config.straight_through_m,
                              kerb_lookahead_m=config.kerb_lookahead_m,
                              kerb_bends_above_1pm=config.kerb_bends_above_1pm,
                              left_turn_lookahead_m=config.left_turn_lookahead_m,
                              kerb_memory_s=config.kerb_memory_s, kerb_lane_keeping=config.kerb_lane_keeping)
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
# fine candidates, the preference on the centre of the lane next to the kept edge (settings chosen
# on the validation networks: 31 of 99 against 28 from where the edge was first seen;
# docs/generalisation.md); the heading held for the last 20 m before a commanded junction and its
# turns on quarter circles of 16 m (left) and 7 m (right) radius (chosen there too: 44 of 99
# against 31, seed 1: 46 against 28); on 'straight' the heading held 10 m on across the junction
# (49 of 99 against 44, seed 1: 49 against 46); right turns, and bends sharper than 50 m radius,
# along the right kerb seen near (pure pursuit 4.5 m ahead), left turns toward the far side of the
# road ahead-left (12 m): 61 of 99 against 49, seed 1: 63 against 49; the kerb remembered for 2 s
# (dead reckoning) and the lane kept along it wherever it is known: 81 against 61, seed 1: 79 against 63
CAMERA_PLANNER = dict(imagined_preference=True, candidates="fine", camera_lane_centre="lane_centre",
                      junction_hold_m=20.0, straight_through_m=10.0, turn_curvature_1pm=0.0625,
                      right_turn_curvature_1pm=0.143, kerb_lookahead_m=4.5, kerb_bends_above_1pm=0.02,
                      left_turn_lookahead_m=12.0, kerb_memory_s=2.0, kerb_lane_keeping=True)
# the default `pml`'s forward model: the generalist distilled into a quarter of the decoder's
# multiply-adds (docs/models.md); `model_dir="forward"` gives the full one
CAMERA_MODEL = {"model_dir": "forward-small"}
# and its search: the 13 of the 21 candidates nearest each ego's previous choice, one pass (chosen on
# the validation networks: 28 of 99 against 27 with every candidate, 24 with a window of 9;
# docs/generalisation.md); `search="all"` imagines every candidate
WINDOW_SEARCH = dict(search="window", search_window=6)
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
        ("pml", make_camera_pml, {**CAMERA_PLANNER, **WINDOW_SEARCH, **CAMERA_MODEL}, None,
         "PML planner (camera: mask + speed + command): the generalist forward model distilled (forward-small), covert actions "
         "(the 13 of 21 nearest its last choice) scored by 1 - SSIM against a synthetic road of the cross-section and bend "
         "the mask shows, turned by the navigator's command at junctions, as the model imagines it"),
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
