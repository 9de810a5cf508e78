"""`render_mode="rgb_array"` frames: the ego view beside a top-down map crop around the ego.

Left: the observation mask (grey levels as observed), scaled to the frame height. Right: a
north-up-free, heading-up top-down crop of the town's road surface (`bev` camera of the same
renderer) with the reference path (green) and the ego's footprint (red).
"""
from __future__ import annotations

import cv2
import numpy as np

from pml_sumo.errors import ConfigError
from pml_sumo.renderers.camera import CameraConfig
from pml_sumo.renderers.vector import world_to_ego_matrix
from pml_sumo.sim.pose import VehicleBody
from pml_sumo.views.ego_view import EgoView

PATH_RGB = (40, 200, 60)
EGO_RGB = (230, 40, 40)
ROAD_RGB = np.array([150, 150, 150], dtype=np.uint8)
PAINT_RGB = np.array([250, 250, 250], dtype=np.uint8)
GROUND_RGB = np.array([30, 60, 30], dtype=np.uint8)


class FrameRenderer:
    """Frames `(S, 2 S, 3)` uint8 of one ego: its view beside a map crop `ahead_m` / `behind_m` /
    `half_width_m` around its rear axle, heading up."""

    def __init__(self, view: EgoView, size_px: int = 256, ahead_m: float = 45.0, behind_m: float = 15.0,
                 half_width_m: float = 30.0, body: VehicleBody | None = None) -> None:
        if not 32 <= size_px <= 2048:
            raise ConfigError(f"frame size_px={size_px} must be in 32..2048")
        self.size_px = size_px
        self.view = view
        cam = CameraConfig(mode="bev", width_px=size_px, height_px=size_px, bev_ahead_m=ahead_m,
                           bev_behind_m=behind_m, bev_half_width_m=half_width_m)
        self.map = view.renderer.with_camera(cam)
        self.body = body or VehicleBody()

    def _to_px(self, pose: np.ndarray, world_xy: np.ndarray) -> np.ndarray:
        ego = np.column_stack([world_xy, np.ones(len(world_xy))]) @ world_to_ego_matrix(pose).T
        uv = ego @ self.map.camera.ground_to_image.T
        return uv[:, :2] / uv[:, 2:3]

    def frame(self, state: np.ndarray, path_xy_m: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """One frame for a rear-axle state `(4,)`, its reference path `(N, 2)` and its mask `(H, W)`."""
        s = self.size_px
        pose = np.asarray(state[:3], dtype=float)
        grey = self.map.render(pose[None, :])[0]
        top = np.empty((s, s, 3), dtype=np.uint8)
        top[:] = GROUND_RGB
        top[grey > 0] = ROAD_RGB
        top[grey == 255] = PAINT_RGB if self.map.markings else ROAD_RGB
        px = self._to_px(pose, np.asarray(path_xy_m)[:, :2])
        inside = np.all(np.abs(px - s / 2) < 2 * s, axis=1)
        if inside.sum() >= 2:
            cv2.polylines(top, [np.round(px[inside] * 4).astype(np.int32)], False, PATH_RGB, 2,
                          cv2.LINE_AA, shift=2)
        b = self.body
        rear = b.rear_axle_to_centre_m - b.length_m / 2
        corners = np.array([[rear, -b.width_m / 2], [rear + b.length_m, -b.width_m / 2],
                            [rear + b.length_m, b.width_m / 2], [rear, b.width_m / 2]])
        c, si = np.cos(pose[2]), np.sin(pose[2])
        world = pose[:2] + corners @ np.array([[c, si], [-si, c]])
        cv2.fillPoly(top, [np.round(self._to_px(pose, world) * 4).astype(np.int32)], EGO_RGB,
                     cv2.LINE_AA, shift=2)
        ego = cv2.resize(np.asarray(mask, dtype=np.uint8), (s, s), interpolation=cv2.INTER_NEAREST)
        return np.concatenate([np.repeat(ego[:, :, None], 3, axis=2), top], axis=1)
