"""The exact render path: clip the road geometry to the camera's view, project it through the
ground-to-image homography and fill it, sampling every pixel at its centre.

`fill_even_odd` is an exact scanline filler: pixel `(i, j)` is set when its centre
`(j + 0.5, i + 0.5)` lies inside the rings (even-odd rule, half-open edges, so polygons that share
an edge tile without gaps or double cover). `cv2.fillPoly` is not used for the road because it
marks every pixel within half a pixel of a polygon, which grows the road by half a pixel on every
side and turns far, sub-pixel road slivers near the horizon into whole pixels.

Vehicles (both paths use this module) are boxes `length x width x vehicle_height_m` standing on the
ground; in the perspective camera their faces, clipped to the view frustum, are projected and
filled, so they occlude the road behind them; in BEV their footprint is drawn.
"""
from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.ops import substring

from pml_sumo.errors import ConfigError

from .camera import Camera, clip_convex
from .scene import RoadScene
from .world_raster import road_union


def world_to_ego_matrix(pose: np.ndarray) -> np.ndarray:
    """3x3 homogeneous transform world `(x, y, 1)` -> ego frame for pose `(x, y, yaw)`."""
    x, y, yaw = (float(v) for v in pose)
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, s, -(c * x + s * y)],
                     [-s, c, s * x - c * y],
                     [0.0, 0.0, 1.0]])


def ego_to_world(points_m: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """Ego-frame points `(N, 2)` -> world `(N, 2)` for pose `(x, y, yaw)`."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    p = np.asarray(points_m, dtype=float)
    return np.column_stack([pose[0] + c * p[:, 0] - s * p[:, 1], pose[1] + s * p[:, 0] + c * p[:, 1]])


def _pieces(geometry, piece_m: float):
    """Cut a (multi)polygon into grid cells of `piece_m`, for cheap per-view clipping."""
    if geometry.is_empty:
        return np.array([], dtype=object)
    xmin, ymin, xmax, ymax = geometry.bounds
    xs = np.arange(math.floor(xmin / piece_m) * piece_m, xmax + piece_m, piece_m)
    ys = np.arange(math.floor(ymin / piece_m) * piece_m, ymax + piece_m, piece_m)
    boxes = shapely.box(*np.meshgrid(xs[:-1], ys[:-1]), *np.meshgrid(xs[1:], ys[1:]))
    boxes = boxes.ravel()
    tree = shapely.STRtree(shapely.get_parts(geometry))
    hit = np.unique(tree.query(boxes, predicate="intersects")[0])
    out = shapely.intersection(geometry, boxes[hit]) if len(hit) else np.array([], dtype=object)
    parts = shapely.get_parts(out)
    parts = parts[shapely.get_type_id(parts) == 3]      # polygons only
    return parts[~shapely.is_empty(parts)]


def _rings_of(geoms) -> list[np.ndarray]:
    polys = shapely.get_parts(geoms)
    polys = polys[shapely.get_type_id(polys) == 3]
    if len(polys) == 0:
        return []
    rings = shapely.get_rings(polys)
    coords, idx = shapely.get_coordinates(rings, return_index=True)
    if len(coords) == 0:
        return []
    cuts = np.flatnonzero(np.diff(idx)) + 1
    return [r for r in np.split(coords, cuts) if len(r) >= 3]


def fill_even_odd(rings_uv: list[np.ndarray], shape: tuple[int, int]) -> np.ndarray:
    """Centre-sampled even-odd fill of rings `(N_k, 2)` in pixel coordinates -> bool `(H, W)`."""
    h, w = shape
    out = np.zeros((h, w), bool)
    rings = [r for r in rings_uv if len(r) >= 3]
    if not rings:
        return out
    a = np.concatenate(rings)
    b = np.concatenate([np.roll(r, -1, axis=0) for r in rings])
    y0, y1 = a[:, 1], b[:, 1]
    lo, hi = np.minimum(y0, y1), np.maximum(y0, y1)
    # rows whose centre i + 0.5 lies in [lo, hi)
    r0 = np.clip(np.ceil(lo - 0.5), 0, h).astype(np.int64)
    r1 = np.clip(np.ceil(hi - 0.5), 0, h).astype(np.int64)
    cnt = np.maximum(r1 - r0, 0)
    total = int(cnt.sum())
    if total == 0:
        return out
    e = np.repeat(np.arange(len(a)), cnt)
    rows = r0[e] + (np.arange(total) - np.repeat(np.cumsum(cnt) - cnt, cnt))
    t = (rows + 0.5 - y0[e]) / (y1[e] - y0[e])
    xs = a[e, 0] + t * (b[e, 0] - a[e, 0])
    order = np.lexsort((xs, rows))
    rows, xs = rows[order], xs[order]
    # closed rings cross every row an even number of times: consecutive pairs are spans
    ca = np.clip(np.ceil(xs[0::2] - 0.5), 0, w).astype(np.int64)
    cb = np.clip(np.ceil(xs[1::2] - 0.5), 0, w).astype(np.int64)
    rr = rows[0::2]
    diff = np.zeros((h, w + 1), np.int32)
    np.add.at(diff, (rr, ca), 1)
    np.add.at(diff, (rr, cb), -1)
    return np.cumsum(diff[:, :w], axis=1) > 0


class VectorRasteriser:
    """Exact, per-pose polygon rasteriser of a `RoadScene` (road union, optional paint)."""

    def __init__(self, scene: RoadScene, markings: bool = False, piece_m: float = 64.0) -> None:
        self.scene = scene
        self.road_pieces = _pieces(road_union(scene), piece_m)
        self.road_tree = shapely.STRtree(self.road_pieces)
        self.mark_pieces = np.array([], dtype=object)
        self.mark_tree = None
        if markings and scene.markings:
            paint = paint_polygons(scene)
            if len(paint):
                self.mark_pieces = _pieces(shapely.union_all(paint), piece_m)
                self.mark_tree = shapely.STRtree(self.mark_pieces)

    def _fill(self, tree, pieces, view_world, image_from_world: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
        if tree is None:
            return np.zeros(shape, bool)
        hit = tree.query(view_world, predicate="intersects")
        if len(hit) == 0:
            return np.zeros(shape, bool)
        rings = _rings_of(shapely.intersection(pieces[hit], view_world))
        uv = []
        for r in rings:
            q = r @ image_from_world[:, :2].T + image_from_world[:, 2]
            uv.append(q[:, :2] / q[:, 2:3])
        return fill_even_odd(uv, shape)

    def render_classes(self, pose: np.ndarray, camera: Camera, markings: bool) -> tuple[np.ndarray, np.ndarray]:
        """Road and paint masks `(H, W)` bool for one pose `(x, y, yaw)`."""
        view_world = shapely.Polygon(ego_to_world(camera.view_polygon_m, pose))
        m = camera.ground_to_image @ world_to_ego_matrix(pose)
        road = self._fill(self.road_tree, self.road_pieces, view_world, m, camera.shape)
        if markings and self.mark_tree is not None:
            paint = self._fill(self.mark_tree, self.mark_pieces, view_world, m, camera.shape)
        else:
            paint = np.zeros(camera.shape, bool)
        return road, paint


def paint_polygons(scene: RoadScene):
    """Shapely polygons of all painted dashes and solid lines (flat ends, width `marking_width_m`)."""
    out = []
    hw = scene.marking_width_m / 2.0
    for line in scene.markings:
        ls = shapely.LineString(line.points_m)
        if ls.length <= 0.0:
            continue
        for a, b in scene.dash_intervals_m(line):
            if b - a <= 1e-6:
                continue
            piece = ls if (a <= 0.0 and b >= ls.length) else substring(ls, a, b)
            if piece.is_empty or piece.length <= 0.0:
                continue
            out.append(piece.buffer(hw, cap_style="flat", join_style="mitre", mitre_limit=3.0))
    return np.array(out, dtype=object)


# ---------------------------------------------------------------------------------------------
def normalise_vehicles(vehicles, n_poses: int) -> list[np.ndarray] | None:
    """Vehicles per pose: `None`; one `(V, 5)` array shared by all poses; or a sequence of
    `n_poses` arrays `(V_b, 5)`. Columns: x, y (vehicle centre, world m), yaw (rad), length, width (m).
    """
    if vehicles is None:
        return None
    if isinstance(vehicles, np.ndarray) and vehicles.ndim == 2:
        seq = [vehicles] * n_poses
    else:
        seq = list(vehicles)
        if len(seq) != n_poses:
            raise ConfigError(f"vehicles: got {len(seq)} per-pose arrays for {n_poses} poses "
                              "(pass one (V, 5) ndarray to share it across poses)")
    out = []
    for i, v in enumerate(seq):
        arr = np.asarray(v, dtype=float)
        if arr.size == 0:
            arr = np.zeros((0, 5))
        if arr.ndim != 2 or arr.shape[1] != 5 or not np.isfinite(arr).all():
            raise ConfigError(f"vehicles[{i}] must be a finite (V, 5) array [x, y, yaw, length, width], "
                              f"got shape {arr.shape}")
        out.append(arr)
    return out


_BOX_FACES = ((0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7))


def _clip_planes(face_cam: np.ndarray, planes: np.ndarray) -> np.ndarray:
    """Clip a convex face `(N, 3)` (camera frame) to the half-spaces `planes[:, :3] @ p + planes[:, 3] >= 0`."""
    poly = np.asarray(face_cam, dtype=float)
    for plane in planes:
        if len(poly) == 0:
            break
        poly = clip_convex(poly, plane)
    return poly


def _frustum_planes(camera: Camera, margin_px: float = 2.0) -> np.ndarray:
    """Camera-frame half-spaces `(5, 4)` of the view (image borders plus margin, near plane)."""
    f = camera.focal_px
    cx, cy = camera.width_px / 2.0, camera.height_px / 2.0
    return np.array([[1.0, 0.0, (cx + margin_px) / f, 0.0],
                     [-1.0, 0.0, (camera.width_px - cx + margin_px) / f, 0.0],
                     [0.0, 1.0, (cy + margin_px) / f, 0.0],
                     [0.0, -1.0, (camera.height_px - cy + margin_px) / f, 0.0],
                     [0.0, 0.0, 1.0, -camera.near_m]])


def draw_vehicles(image: np.ndarray, pose: np.ndarray, vehicles: np.ndarray, camera: Camera,
                  level: int, height_m: float) -> None:
    """Draw vehicle boxes `(V, 5)` into `image` `(H, W)` uint8 in place, for ego pose `(x, y, yaw)`."""
    if len(vehicles) == 0:
        return
    t = world_to_ego_matrix(pose)
    h, w = image.shape
    bev = camera.config.mode == "bev"
    planes = None if bev else _frustum_planes(camera)
    polys = []
    for x, y, yaw, length, width in vehicles:
        c, s = math.cos(yaw), math.sin(yaw)
        lx = np.array([1, 1, -1, -1]) * length / 2.0
        ly = np.array([1, -1, -1, 1]) * width / 2.0
        ego = np.column_stack([x + c * lx - s * ly, y + s * lx + c * ly, np.ones(4)]) @ t.T
        if bev:
            uv = camera.project_ground(ego[:, :2])
            if uv[:, 0].max() < 0 or uv[:, 1].max() < 0 or uv[:, 0].min() > w or uv[:, 1].min() > h:
                continue
            polys.append(uv)
            continue
        if ego[:, 0].min() > camera.config.forward_offset_m + camera.config.max_range_m:
            continue
        corners = np.vstack([np.column_stack([ego[:, :2], np.zeros(4)]),
                             np.column_stack([ego[:, :2], np.full(4, height_m)])])
        cam = camera.to_camera_frame(corners)
        for face in _BOX_FACES:
            f = _clip_planes(cam[list(face)], planes)
            if len(f) >= 3:
                polys.append(f[:, :2] / f[:, 2:3] * camera.focal_px + np.array([w, h]) / 2.0)
    if polys:
        # faces overlap and the fill is even-odd across rings: fill each face on its own
        covered = np.zeros((h, w), bool)
        for p in polys:
            covered |= fill_even_odd([p], (h, w))
        image[covered] = level
