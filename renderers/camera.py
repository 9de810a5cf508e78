"""Cameras that look at the ground plane of the ego: a pinhole front camera and a top-down (BEV) one.

Frames and conventions
- Ego frame: origin at the ego reference point on the ground, x forward, y left, z up (metres).
- Image: continuous pixel coordinates `(u, v)` with `u` to the right and `v` down; pixel
  `(row i, column j)` covers `[j, j+1) x [i, i+1)`, so its centre is `(j + 0.5, i + 0.5)`. Row 0 is
  the top of the image (far away), column 0 the left.
- Both modes map the ground plane to the image by a homography (`Camera.ground_to_image`, 3x3,
  acting on `(x_m, y_m, 1)` of the ego frame). For the perspective camera it is exact: the camera
  is a pinhole at `height_m` above the ground, `forward_offset_m` ahead of the ego reference point,
  pitched `pitch_deg` down, with square pixels and a horizontal field of view `fov_deg`.
- Elevation is ignored on purpose: the ground plane is the road plane under the car, so a straight
  road on a steady grade renders exactly like a straight road on flat ground.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Any, Mapping

import numpy as np

from pml_sumo.errors import ConfigError

CAMERA_MODES = ("perspective", "bev")


@dataclass(frozen=True)
class CameraConfig:
    """Camera parameters (user-facing angles in degrees); validated on construction.

    `max_range_m` limits the perspective camera to ground points at most that far ahead of the
    camera (further ground, up to the horizon, renders as off-road). The `bev_*` fields set the
    top-down window around the ego reference point: `bev_ahead_m` forward, `bev_behind_m` back and
    `bev_half_width_m` to each side.
    """

    mode: str = "perspective"
    width_px: int = 64
    height_px: int = 64
    height_m: float = 1.5
    pitch_deg: float = 12.0
    fov_deg: float = 90.0
    forward_offset_m: float = 0.0
    max_range_m: float = 1000.0
    bev_ahead_m: float = 40.0
    bev_behind_m: float = 0.0
    bev_half_width_m: float = 20.0

    def __post_init__(self) -> None:
        if self.mode not in CAMERA_MODES:
            raise ConfigError(f"camera mode {self.mode!r} is not one of {CAMERA_MODES}")
        for name in ("width_px", "height_px"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not 4 <= value <= 4096:
                raise ConfigError(f"camera {name}={value!r} must be an integer in 4..4096")
        for name in ("height_m", "pitch_deg", "fov_deg", "forward_offset_m", "max_range_m",
                     "bev_ahead_m", "bev_behind_m", "bev_half_width_m"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)) \
                    or not math.isfinite(value):
                raise ConfigError(f"camera {name}={value!r} must be a finite number")
        if not 0.05 <= self.height_m <= 50.0:
            raise ConfigError(f"camera height_m={self.height_m} must be in 0.05..50 m")
        if not 1.0 <= self.fov_deg <= 170.0:
            raise ConfigError(f"camera fov_deg={self.fov_deg} must be in 1..170 degrees")
        if not -89.0 <= self.pitch_deg <= 89.0:
            raise ConfigError(f"camera pitch_deg={self.pitch_deg} must be in -89..89 degrees (down positive)")
        half_vfov_deg = math.degrees(math.atan(math.tan(math.radians(self.fov_deg) / 2.0)
                                               * self.height_px / self.width_px))
        if self.mode == "perspective" and self.pitch_deg + half_vfov_deg <= 0.5:
            raise ConfigError(f"camera pitch_deg={self.pitch_deg} sees no ground: pitch plus half the "
                              f"vertical field of view ({half_vfov_deg:.1f} deg) must exceed 0.5 deg")
        if not 1.0 <= self.max_range_m <= 10_000.0:
            raise ConfigError(f"camera max_range_m={self.max_range_m} must be in 1..10000 m")
        if self.bev_ahead_m + self.bev_behind_m <= 0.0 or self.bev_half_width_m <= 0.0:
            raise ConfigError(f"BEV window is empty: bev_ahead_m + bev_behind_m = "
                              f"{self.bev_ahead_m + self.bev_behind_m} and bev_half_width_m = "
                              f"{self.bev_half_width_m} must be positive")

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any]) -> CameraConfig:
        """Build from a dict (e.g. a YAML section); unknown keys are an error."""
        valid = {f.name for f in fields(cls)}
        unknown = sorted(set(values) - valid)
        if unknown:
            raise ConfigError(f"unknown camera config keys {unknown}; valid keys: {sorted(valid)}")
        return cls(**dict(values))

    @classmethod
    def paper(cls, **overrides: Any) -> CameraConfig:
        """The paper's observation size, 160 x 160, with the default front-camera mounting."""
        return cls(**{"width_px": 160, "height_px": 160, **overrides})


def clip_convex(poly: np.ndarray, plane: np.ndarray) -> np.ndarray:
    """Sutherland-Hodgman: keep the part of polygon `(N, D)` where `plane[:D] @ p + plane[D] >= 0`."""
    if len(poly) == 0:
        return poly
    d = poly @ plane[:-1] + plane[-1]
    out = []
    n = len(poly)
    for i in range(n):
        j = (i + 1) % n
        if d[i] >= 0.0:
            out.append(poly[i])
        if (d[i] >= 0.0) != (d[j] >= 0.0):
            t = d[i] / (d[i] - d[j])
            out.append(poly[i] + t * (poly[j] - poly[i]))
    return np.array(out, dtype=float).reshape(-1, poly.shape[1])


class Camera:
    """A camera built from a `CameraConfig`: homographies, per-pixel ground points, view polygon."""

    #: Points closer than this to the camera plane are clipped (perspective), metres.
    near_m: float = 0.05

    def __init__(self, config: CameraConfig | None = None) -> None:
        self.config = config if config is not None else CameraConfig()
        c = self.config
        self.width_px = int(c.width_px)
        self.height_px = int(c.height_px)
        if c.mode == "perspective":
            self._setup_perspective()
        else:
            self._setup_bev()
        self.image_to_ground = np.linalg.inv(self.ground_to_image)
        self._setup_ground_points()

    # ----------------------------------------------------------------------------------------
    def _setup_perspective(self) -> None:
        c = self.config
        w, h = self.width_px, self.height_px
        self.focal_px = (w / 2.0) / math.tan(math.radians(c.fov_deg) / 2.0)
        self.intrinsics = np.array([[self.focal_px, 0.0, w / 2.0],
                                    [0.0, self.focal_px, h / 2.0],
                                    [0.0, 0.0, 1.0]])
        p = math.radians(c.pitch_deg)
        # Rows: camera axes (right, down, forward) expressed in the ego frame.
        self.rotation = np.array([[0.0, -1.0, 0.0],
                                  [-math.sin(p), 0.0, -math.cos(p)],
                                  [math.cos(p), 0.0, -math.sin(p)]])
        self.position_m = np.array([c.forward_offset_m, 0.0, c.height_m])
        t = -self.rotation @ self.position_m
        self.ground_to_image = self.intrinsics @ np.column_stack([self.rotation[:, 0], self.rotation[:, 1], t])
        #: Image row coordinate `v` of the horizon (may lie outside the image).
        self.horizon_v = h / 2.0 - self.focal_px * math.tan(p)
        g = self.ground_to_image
        depth = np.array([self.rotation[2, 0], self.rotation[2, 1], t[2]])
        planes = [g[0], w * g[2] - g[0], g[1], h * g[2] - g[1],          # inside the image
                  depth - np.array([0.0, 0.0, self.near_m]),             # in front of the camera
                  np.array([-1.0, 0.0, c.forward_offset_m + c.max_range_m])]  # within range
        big = c.max_range_m * 4.0 + 100.0
        poly = np.array([[-big, -big], [big, -big], [big, big], [-big, big]])
        for plane in planes:
            norm = float(np.linalg.norm(plane[:2]))
            if norm < 1e-12:   # a constant constraint: all or nothing
                poly = poly if plane[2] >= 0.0 else poly[:0]
                continue
            poly = clip_convex(poly, plane / norm)
        #: Convex polygon `(M, 2)` (ego frame, metres, CCW) of the ground the camera sees.
        self.view_polygon_m = poly

    def _setup_bev(self) -> None:
        c = self.config
        w, h = self.width_px, self.height_px
        sx = w / (2.0 * c.bev_half_width_m)                # px per metre, lateral
        sy = h / (c.bev_ahead_m + c.bev_behind_m)          # px per metre, longitudinal
        self.focal_px = float("nan")
        self.horizon_v = float("nan")
        # u = w/2 - y * sx ; v = (ahead - x) * sy
        self.ground_to_image = np.array([[0.0, -sx, w / 2.0],
                                         [-sy, 0.0, c.bev_ahead_m * sy],
                                         [0.0, 0.0, 1.0]])
        self.view_polygon_m = np.array([[-c.bev_behind_m, -c.bev_half_width_m],
                                        [c.bev_ahead_m, -c.bev_half_width_m],
                                        [c.bev_ahead_m, c.bev_half_width_m],
                                        [-c.bev_behind_m, c.bev_half_width_m]])

    def _setup_ground_points(self) -> None:
        h, w = self.height_px, self.width_px
        vv, uu = np.mgrid[0:h, 0:w]
        uv1 = np.stack([uu.ravel() + 0.5, vv.ravel() + 0.5, np.ones(h * w)], axis=1)
        ground = uv1 @ self.image_to_ground.T                   # (H*W, 3) homogeneous
        valid = np.ones(h * w, dtype=bool)
        if self.config.mode == "perspective":
            # The homography's inverse also maps sky pixels to the ground "behind" the camera:
            # keep pixels whose ray really points down, and ground within range.
            rays = uv1 @ np.linalg.inv(self.intrinsics).T @ self.rotation   # ego-frame ray directions
            valid = rays[:, 2] < -1e-12
            with np.errstate(divide="ignore", invalid="ignore"):
                xy = ground[:, :2] / ground[:, 2:3]
            valid &= np.isfinite(xy).all(axis=1)
            valid &= xy[:, 0] - self.config.forward_offset_m <= self.config.max_range_m
        else:
            xy = ground[:, :2] / ground[:, 2:3]
        idx = np.flatnonzero(valid)
        #: Flat pixel indices `(K,)` (row-major) of pixels that see ground within range.
        self.ground_pixel_index = idx.astype(np.int32)
        #: Ego-frame ground points `(K, 2)` (metres) seen by those pixels' centres.
        self.ground_points_m = np.ascontiguousarray(xy[idx])

    # ----------------------------------------------------------------------------------------
    @property
    def shape(self) -> tuple[int, int]:
        """Image shape `(H, W)`."""
        return self.height_px, self.width_px

    def project_ground(self, points_m: np.ndarray) -> np.ndarray:
        """Ego-frame ground points `(N, 2)` -> continuous pixel coordinates `(N, 2)` as `(u, v)`.

        Only meaningful for points inside `view_polygon_m` (in front of the camera).
        """
        p = np.asarray(points_m, dtype=float).reshape(-1, 2)
        q = p @ self.ground_to_image[:, :2].T + self.ground_to_image[:, 2]
        return q[:, :2] / q[:, 2:3]

    def image_to_ground_points(self, uv_px: np.ndarray) -> np.ndarray:
        """Continuous pixel coordinates `(N, 2)` -> ego-frame ground points `(N, 2)` (metres).

        For the perspective camera only pixels below the horizon map to real ground points.
        """
        q = np.asarray(uv_px, dtype=float).reshape(-1, 2) @ self.image_to_ground[:, :2].T \
            + self.image_to_ground[:, 2]
        return q[:, :2] / q[:, 2:3]

    def project_points_3d(self, points_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Ego-frame 3-D points `(N, 3)` -> pixel coordinates `(N, 2)` and depth `(N,)` in metres.

        Perspective: depth along the optical axis (only points with depth >= `near_m` are valid).
        BEV: the points' ground footprint; depth is their height above ground.
        """
        p = np.asarray(points_m, dtype=float).reshape(-1, 3)
        if self.config.mode == "bev":
            return self.project_ground(p[:, :2]), p[:, 2].copy()
        cam = (p - self.position_m) @ self.rotation.T
        depth = cam[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            uv = cam[:, :2] / depth[:, None] * self.focal_px + np.array([self.width_px, self.height_px]) / 2.0
        return uv, depth

    def to_camera_frame(self, points_m: np.ndarray) -> np.ndarray:
        """Ego-frame 3-D points `(N, 3)` -> camera frame `(N, 3)` (right, down, forward)."""
        return (np.asarray(points_m, dtype=float).reshape(-1, 3) - self.position_m) @ self.rotation.T
