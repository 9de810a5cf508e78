"""Ego views of a town: the renderer built once per town, fed with bicycle states.

The camera sits `mount_forward_m` ahead of the rear axle (the bicycle state's reference point),
at the camera config's height and pitch, looking along the heading. The 2-D map is the ground
plane in the car's frame, so grades and bridge decks look like flat road (the camera follows the
road's slope).
"""
from __future__ import annotations

from dataclasses import asdict, replace
from typing import Any, Callable

import numpy as np

from pml_sumo.errors import ConfigError
from pml_sumo.renderers import mask_renderer
from pml_sumo.renderers.camera import Camera, CameraConfig
from pml_sumo.towns.town import Town
from pml_sumo.views.road_scene import road_scene_from_net

DEFAULT_MOUNT_FORWARD_M = 1.4   # rear axle to windscreen camera of a mid-size sedan
DEFAULT_MAX_RANGE_M = 150.0     # ground further ahead renders as off-road (the shipped model's camera)


class EgoView:
    """Batched ego-view masks `(B, H, W)` uint8 of a town for bicycle states `(B, 4)`.

    town None: the camera alone (what a camera agent knows in advance, without a map): it renders
    synthetic scenes (`render_scene`) but no town; `in_town(town)` is the same camera in a town.
    """

    def __init__(self, town: Town | None, image_size_px: int = 64, camera: Any | None = None, markings: bool = False,
                 vehicles: bool = False, mount_forward_m: float = DEFAULT_MOUNT_FORWARD_M) -> None:
        if not 8 <= image_size_px <= 1024:
            raise ConfigError(f"image_size_px={image_size_px} must be in 8..1024")
        cfg = camera or CameraConfig(width_px=image_size_px, height_px=image_size_px,
                                     max_range_m=DEFAULT_MAX_RANGE_M)
        self.camera_config = replace(cfg, forward_offset_m=mount_forward_m)
        self.town = town
        self.markings = markings
        self.vehicles = vehicles
        self.mount_forward_m = mount_forward_m
        self.classes = _classes(markings, vehicles)
        self.scene = None if town is None else _scene_cache(town, road_scene_from_net)
        self.renderer = None if town is None else _make_renderer(self.scene, self.camera_config, markings, vehicles)
        self._camera: Any = None

    @property
    def shape(self) -> tuple[int, int]:
        return self.camera_config.height_px, self.camera_config.width_px

    def in_town(self, town: Town) -> EgoView:
        """This camera (size, pose, range, markings) in `town` (itself if it is already there)."""
        if self.town is not None and str(self.town.net_path) == str(town.net_path):
            return self
        return EgoView(town, image_size_px=self.camera_config.width_px, camera=self.camera_config,
                       markings=self.markings, vehicles=self.vehicles, mount_forward_m=self.mount_forward_m)

    def render(self, states: np.ndarray, vehicles: Any = None) -> np.ndarray:
        if self.renderer is None:
            raise ConfigError("this ego view is a camera without a town: render a town through view.in_town(town)")
        states = np.atleast_2d(np.asarray(states, dtype=float))
        return self.renderer.render(states[:, :3], vehicles=vehicles) if vehicles is not None \
            else self.renderer.render(states[:, :3])

    def render_scene(self, scene: Any, states: np.ndarray) -> np.ndarray:
        """Masks `(B, H, W)` uint8 of another `RoadScene` (a synthetic road) seen with this view's
        camera and classes, for rear-axle states `(B, 3 or 4)` in that scene's frame."""
        states = np.atleast_2d(np.asarray(states, dtype=float))
        classes = tuple(c for c in self.classes if c != "vehicles")
        if self._camera is None:   # its per-pixel ground points are computed once, not per scene
            self._camera = self.renderer.camera if self.renderer is not None else Camera(self.camera_config)
        return mask_renderer.MaskRenderer(scene, self._camera, classes=classes).render(states[:, :3])

    def describe(self) -> dict[str, Any]:
        return {**asdict(self.camera_config), "markings": self.markings,
                "town": getattr(self.town, "name", "") if self.town is not None else ""}


def agent_view_in(agent: Any, town: Town) -> EgoView:
    """The view an agent's masks come from in `town`: its own camera (`agent.ego_view`, its
    training camera) there, or a default one of its `mask_size_px` and `markings`."""
    view = getattr(agent, "ego_view", None)
    if view is None:
        return EgoView(town, image_size_px=agent.mask_size_px, markings=agent.markings)
    return view.in_town(town)


def camera_from_card(card: dict[str, Any], image_size_px: int) -> EgoView:
    """The camera (a town-less `EgoView`) a model card's training data records, or the default
    camera of `image_size_px` where it records none."""
    camera = (card.get("data") or {}).get("camera")
    return ego_view_from_description(None, camera) if camera else EgoView(None, image_size_px=image_size_px)


def ego_view_from_description(town: Town | None, description: dict[str, Any]) -> EgoView:
    """The ego view a dataset or model card describes (`EgoView.describe()` output)."""
    d = dict(description)
    markings = bool(d.pop("markings", False))
    d.pop("town", None)
    mount = float(d.pop("forward_offset_m", DEFAULT_MOUNT_FORWARD_M))
    camera = CameraConfig.from_mapping(d)
    return EgoView(town, image_size_px=camera.width_px, camera=camera, markings=markings, mount_forward_m=mount)


_SCENES: dict[str, Any] = {}


def _scene_cache(town: Town, build: Any) -> Any:
    key = str(town.net_path)
    if key not in _SCENES:
        _SCENES[key] = build(town.net)
    return _SCENES[key]


def _classes(markings: bool, vehicles: bool = False) -> tuple[str, ...]:
    return ("road",) + (("markings",) if markings else ()) + (("vehicles",) if vehicles else ())


def _make_renderer(scene: Any, camera_config: Any, markings: bool, vehicles: bool = False) -> Any:
    return mask_renderer.MaskRenderer(scene, camera_config, classes=_classes(markings, vehicles))


def episode_renderer(view: EgoView) -> Callable[[np.ndarray], np.ndarray]:
    """The episode driver's renderer: rear-axle bicycle states `(K, 4)` -> masks `(K, H, W)`."""
    return view.render
