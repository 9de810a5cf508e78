"""`MaskRenderer`: ego poses -> road masks `(B, H, W)` uint8, through one of two render paths.

- 'fast' (default): per-pixel ground points of the camera (computed once), transformed by each
  pose and looked up in the town's sparse signed-distance raster (`world_raster.WorldRaster`).
- 'exact': the road geometry clipped to the view, projected through the camera's homography and
  scan-filled at pixel centres (`vector.VectorRasteriser`); the reference the fast path is tested against.

Both sample each pixel at its centre. Classes: 'road' always; 'markings' (lane paint, drawn only on
the road) and 'vehicles' (boxes of other vehicles, passed to `render`) are optional. Grey levels
come from `GreyLevels` (road-only: off-road 0, road 255; with markings: road 160, paint 255;
vehicles 80). The geometry of each path is prepared on first use and kept.
"""
from __future__ import annotations

from typing import Iterable

import numpy as np

from pml_sumo.errors import ConfigError

from .camera import Camera, CameraConfig
from .scene import GreyLevels, RoadScene
from .vector import VectorRasteriser, draw_vehicles, normalise_vehicles
from .world_raster import WorldRaster, WorldRasterConfig

RENDER_CLASSES = ("road", "markings", "vehicles")
RENDER_PATHS = ("fast", "exact")


def _check_poses(poses: np.ndarray) -> np.ndarray:
    arr = np.asarray(poses, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ConfigError(f"poses must be a (B, 3) array of [x_m, y_m, yaw_rad], got shape {arr.shape}")
    if not np.isfinite(arr).all():
        bad = np.argwhere(~np.isfinite(arr))[0]
        raise ConfigError(f"poses[{bad[0]}] = {arr[bad[0]].tolist()} is not finite")
    return np.ascontiguousarray(arr)


class MaskRenderer:
    """Renders ego-view masks of one town's `RoadScene` with one camera."""

    def __init__(self, scene: RoadScene, camera: CameraConfig | Camera | None = None, *,
                 classes: Iterable[str] = ("road",), grey: GreyLevels | None = None,
                 path: str = "fast", raster: WorldRasterConfig | None = None,
                 vehicle_height_m: float = 1.5) -> None:
        if not isinstance(scene, RoadScene):
            raise ConfigError(f"scene must be a RoadScene, got {type(scene).__name__}")
        self.scene = scene
        self.camera = camera if isinstance(camera, Camera) else Camera(camera)
        classes = tuple(dict.fromkeys(classes))
        unknown = [c for c in classes if c not in RENDER_CLASSES]
        if unknown:
            raise ConfigError(f"unknown render classes {unknown}; valid: {RENDER_CLASSES}")
        self.classes = tuple(c for c in RENDER_CLASSES if c in classes or c == "road")
        self.grey = grey if grey is not None else GreyLevels.for_classes(self.classes)
        if path not in RENDER_PATHS:
            raise ConfigError(f"render path {path!r} is not one of {RENDER_PATHS}")
        self.path = path
        self.raster_config = raster or WorldRasterConfig()
        if not 0.1 <= vehicle_height_m <= 10.0:
            raise ConfigError(f"vehicle_height_m={vehicle_height_m} must be in 0.1..10 m")
        self.vehicle_height_m = float(vehicle_height_m)
        self._raster: WorldRaster | None = None
        self._vector: VectorRasteriser | None = None

    # ------------------------------------------------------------------------------------------
    @property
    def shape(self) -> tuple[int, int]:
        """Mask shape `(H, W)`."""
        return self.camera.shape

    @property
    def markings(self) -> bool:
        return "markings" in self.classes

    @property
    def raster(self) -> WorldRaster:
        """The fast path's prepared geometry (built on first use)."""
        if self._raster is None:
            self._raster = WorldRaster(self.scene, self.raster_config, markings=self.markings)
        return self._raster

    @property
    def vector(self) -> VectorRasteriser:
        """The exact path's prepared geometry (built on first use)."""
        if self._vector is None:
            self._vector = VectorRasteriser(self.scene, markings=self.markings)
        return self._vector

    def prepare(self) -> MaskRenderer:
        """Build the geometry of this renderer's default path now (otherwise done on first render)."""
        _ = self.raster if self.path == "fast" else self.vector
        return self

    @property
    def nbytes(self) -> int:
        """Bytes of the fast path's prepared geometry (0 until it is built)."""
        return self._raster.nbytes if self._raster is not None else 0

    def with_camera(self, camera: CameraConfig | Camera) -> MaskRenderer:
        """A renderer for another camera sharing this one's prepared geometry."""
        other = MaskRenderer(self.scene, camera, classes=self.classes, grey=self.grey, path=self.path,
                             raster=self.raster_config, vehicle_height_m=self.vehicle_height_m)
        other._raster, other._vector = self._raster, self._vector
        return other

    # ------------------------------------------------------------------------------------------
    def render(self, poses: np.ndarray, vehicles=None, path: str | None = None) -> np.ndarray:
        """Masks `(B, H, W)` uint8 for ego poses `(B, 3)` [x_m, y_m, yaw_rad] (world frame).

        `vehicles`: `None`, one `(V, 5)` array [x, y, yaw, length, width] (vehicle centres, world
        frame) shared by all poses, or a sequence of B such arrays; drawn only when the renderer's
        classes include 'vehicles' (the ego itself must not be among them).
        `path`: 'fast' or 'exact' (default: the renderer's path).
        """
        poses = _check_poses(poses)
        path = self.path if path is None else path
        if path not in RENDER_PATHS:
            raise ConfigError(f"render path {path!r} is not one of {RENDER_PATHS}")
        h, w = self.shape
        g = self.grey
        if path == "fast":
            out = np.full((len(poses), h * w), g.off_road, np.uint8)
            cam = self.camera
            self.raster.render(poses, cam.ground_points_m, cam.ground_pixel_index, out,
                               g.road, g.marking, self.markings)
            out = out.reshape(len(poses), h, w)
        else:
            out = np.full((len(poses), h, w), g.off_road, np.uint8)
            for i, pose in enumerate(poses):
                road, paint = self.vector.render_classes(pose, self.camera, self.markings)
                out[i][road] = g.road
                if self.markings:
                    out[i][road & paint] = g.marking
        per_pose = normalise_vehicles(vehicles, len(poses)) if "vehicles" in self.classes else None
        if per_pose is not None:
            for i, pose in enumerate(poses):
                draw_vehicles(out[i], pose, per_pose[i], self.camera, g.vehicle, self.vehicle_height_m)
        return out

    def render_one(self, pose: np.ndarray, vehicles=None, path: str | None = None) -> np.ndarray:
        """Mask `(H, W)` for a single pose `(3,)`."""
        v = None if vehicles is None else [np.asarray(vehicles, dtype=float).reshape(-1, 5)]
        return self.render(np.asarray(pose, dtype=float).reshape(1, 3), v, path)[0]
