"""The fast render path: a tiled, sparse signed-distance raster of the town plus per-pixel lookups.

Road surface. The raster stores, at the nodes of a grid of spacing `res_m`, the signed distance to
the boundary of the union of the road polygons (positive on the road), clamped to `+-clamp` and
quantised to int8. A ground point is road where the bilinear interpolation of its cell's four
nodes is positive. Bilinear interpolation of a signed distance reproduces a straight edge exactly
(the field is linear there), so edges are placed to within the int8 quantisation (a few mm) even
with a coarse grid; only corners sharper than a cell get rounded.

Markings. Painted lines are kept as vectors: each tile that holds road and that some paint can
reach lists the marking segments near it (CSR arrays), and a road pixel in such a tile is paint
when it lies within `width/2` of a segment, between its ends and, for dashed lines, on a dash.
This is exact (flat ends; the outer corner of a bend misses a sliver of width^2 * angle / 8).

Sparsity. Nodes are grouped in square tiles of `tile_cells` cells (with a shared border row and
column, so a lookup touches one tile). A tile whose nodes all have the same road sign is uniform
(bilinear interpolation cannot change sign inside it) and is stored only as a code in the tile
directory: -1 off-road, -2 road. Only the tiles the road edge crosses carry distance data.

Lookups. A camera's per-pixel ground points (ego frame, computed once) are transformed by each
pose and looked up in a numba-compiled loop (`WorldRaster.render`) that writes uint8 grey levels.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
import shapely
from shapely.geometry.polygon import orient

from pml_sumo.errors import ConfigError

from .scene import RoadScene

_OFF = -1   # uniform off-road tile (or a tile without paint in the marking directory)
_ON = -2    # uniform road tile


def _kernels():
    """The numba kernels module (compiled on first use, cached on disk)."""
    from . import _kernels as kernels

    return kernels


# ---------------------------------------------------------------------------------------------
# geometry preparation (shapely / cv2)
# ---------------------------------------------------------------------------------------------
CLOSE_GAPS_M = 0.05   # seal slits narrower than twice this between road polygons
MIN_HOLE_M2 = 1.0     # holes in the road surface smaller than this are numerical slivers


def road_union(scene: RoadScene):
    """Union of the scene's road polygons (shapely), rings oriented with the road on the left.

    Lanes cut into short pieces leave hairline wedges between consecutive pieces on curves; as
    holes of the union they would be the nearest boundary to much of the road around them and
    flip the signed distance there, so slits are closed (a 5 cm morphological closing) and holes
    under 1 m^2 dropped.
    """
    polys = shapely.make_valid(np.array([shapely.Polygon(p) for p in scene.road_polygons], dtype=object))
    union = shapely.union_all(polys)
    union = shapely.buffer(shapely.buffer(union, CLOSE_GAPS_M, join_style="mitre"), -CLOSE_GAPS_M,
                           join_style="mitre")
    union = shapely.union_all([
        shapely.Polygon(p.exterior, [r for r in p.interiors if shapely.Polygon(r).area >= MIN_HOLE_M2])
        for p in shapely.get_parts(union) if p.geom_type == "Polygon"])
    if hasattr(shapely, "orient_polygons"):          # shapely >= 2.1
        return shapely.orient_polygons(union)

    parts = [orient(p, 1.0) for p in shapely.get_parts(union) if p.geom_type == "Polygon"]
    return shapely.multipolygons(parts) if parts else union


def union_rings(union) -> list[np.ndarray]:
    """All rings (exteriors and holes) of a (multi)polygon as closed `(N, 2)` arrays."""
    polys = shapely.get_parts(union)
    rings: list[np.ndarray] = []
    for p in polys:
        if p.geom_type != "Polygon" or p.is_empty:
            continue
        rings.append(np.asarray(p.exterior.coords)[:, :2])
        rings.extend(np.asarray(r.coords)[:, :2] for r in p.interiors)
    return [r for r in rings if len(r) >= 4]


def _ring_segments(rings: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Segments `(S, 4)` of closed rings with the index of each one's previous and next segment."""
    segs, prev, nxt = [], [], []
    base = 0
    for r in rings:
        keep = np.concatenate([[True], np.linalg.norm(np.diff(r, axis=0), axis=1) > 1e-9])
        r = r[keep]
        if len(r) < 4:
            continue
        m = len(r) - 1
        segs.append(np.column_stack([r[:-1], r[1:]]))
        idx = np.arange(m)
        prev.append(base + (idx - 1) % m)
        nxt.append(base + (idx + 1) % m)
        base += m
    if not segs:
        return np.zeros((0, 4)), np.zeros(0, np.int32), np.zeros(0, np.int32)
    return (np.ascontiguousarray(np.concatenate(segs)), np.concatenate(prev).astype(np.int32),
            np.concatenate(nxt).astype(np.int32))


class _RingSet:
    """Rings with their bounding boxes, for filling blocks of the node grid."""

    def __init__(self, rings: list[np.ndarray]) -> None:
        self.rings = rings
        self.bbox = (np.array([[r[:, 0].min(), r[:, 1].min(), r[:, 0].max(), r[:, 1].max()] for r in rings])
                     if rings else np.zeros((0, 4)))

    def fill(self, shape: tuple[int, int], origin_xy: tuple[float, float], res_m: float) -> np.ndarray:
        """Even-odd fill on a node grid (node (i, j) at origin + (j, i) * res), within half a cell."""
        shift = 8
        img = np.zeros(shape, np.uint8)
        ox, oy = origin_xy
        h, w = shape
        b = self.bbox
        sel = np.flatnonzero((b[:, 2] >= ox - res_m) & (b[:, 0] <= ox + (w + 1) * res_m)
                             & (b[:, 3] >= oy - res_m) & (b[:, 1] <= oy + (h + 1) * res_m))
        if len(sel):
            pts = [np.round((self.rings[i] - (ox, oy)) * ((1 << shift) / res_m)).astype(np.int32) for i in sel]
            cv2.fillPoly(img, pts, 1, lineType=cv2.LINE_8, shift=shift)
        return img


def _marking_segments(scene: RoadScene) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """Segments of all marking polylines: end points `(S, 4)`, table `(S, 6)` [ax, ay, ux, uy,
    length, arc length at start] (world metres) and dashed flags `(S,)`."""
    ends, table, dashed = [], [], []
    for line in scene.markings:
        p = line.points_m
        step = np.linalg.norm(np.diff(p, axis=0), axis=1)
        p = p[np.concatenate([[True], step > 1e-9])]
        if len(p) < 2:
            continue
        d = np.diff(p, axis=0)
        length = np.linalg.norm(d, axis=1)
        s0 = np.concatenate([[0.0], np.cumsum(length)[:-1]])
        ends.append(np.column_stack([p[:-1], p[1:]]))
        table.append(np.column_stack([p[:-1], d / length[:, None], length, s0]))
        dashed.append(np.full(len(d), line.kind == "dashed"))
    if not ends:
        return None
    return (np.ascontiguousarray(np.concatenate(ends)), np.concatenate(table),
            np.concatenate(dashed).astype(np.uint8))


# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class WorldRasterConfig:
    """Resolution of the fast path's world raster.

    `res_m`: node spacing (straight edges stay exact at any spacing; corners round off at about
    this scale). `tile_cells`: cells per tile side (4, 8, 16 or 32). `clamp_m`: distance clamp,
    at least `res_m * sqrt(2)` (the farthest node of a cell an edge crosses).
    """

    res_m: float = 0.5
    tile_cells: int = 8
    clamp_m: float = 1.0

    def __post_init__(self) -> None:
        if not isinstance(self.res_m, (int, float)) or not 0.01 <= self.res_m <= 5.0:
            raise ConfigError(f"world raster res_m={self.res_m!r} must be in 0.01..5 m")
        if self.tile_cells not in (4, 8, 16, 32):
            raise ConfigError(f"world raster tile_cells={self.tile_cells!r} must be one of 4, 8, 16, 32")
        if not isinstance(self.clamp_m, (int, float)) or not self.res_m * math.sqrt(2.0) <= self.clamp_m <= 50.0:
            raise ConfigError(f"world raster clamp_m={self.clamp_m!r} must be in "
                              f"{self.res_m * math.sqrt(2.0):.3f}..50 m (res_m * sqrt(2) at least)")


class WorldRaster:
    """Sparse tiled signed-distance raster of a `RoadScene` (see the module docstring)."""

    #: Tiles per block side when rasterising the fill that gives far nodes their sign.
    block_tiles: int = 64

    def __init__(self, scene: RoadScene, config: WorldRasterConfig | None = None,
                 markings: bool = False) -> None:
        self.config = config or WorldRasterConfig()
        self.scene = scene
        self._ground: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None   # (points, x, y float32) last rendered
        self._tables: tuple | None = None   # the kernel's raster arguments (`render`)
        k = _kernels()
        c = self.config
        n = c.tile_cells
        self.res_m = float(c.res_m)
        self.tile_m = n * self.res_m
        xmin, ymin, xmax, ymax = scene.bounds_m()
        margin = self.tile_m + c.clamp_m
        self.x0 = math.floor((xmin - margin) / self.tile_m) * self.tile_m
        self.y0 = math.floor((ymin - margin) / self.tile_m) * self.tile_m
        self.tiles_x = int(math.ceil((xmax + margin - self.x0) / self.tile_m))
        self.tiles_y = int(math.ceil((ymax + margin - self.y0) / self.tile_m))
        radius = self.tile_m * math.sqrt(0.5) + c.clamp_m + 1e-9

        rings = union_rings(road_union(scene))
        ring_set = _RingSet(rings)
        seg, seg_prev, seg_next = _ring_segments(rings)
        b_start, b_items = k.bucket_segments(seg, self.x0, self.y0, self.tile_m,
                                                self.tiles_x, self.tiles_y, radius)
        self.road_dir = np.full((self.tiles_y, self.tiles_x), _OFF, np.int32)
        chunks: list[np.ndarray] = []
        n_tiles = 0
        bt = self.block_tiles
        for ty0 in range(0, self.tiles_y, bt):
            for tx0 in range(0, self.tiles_x, bt):
                tyn = min(bt, self.tiles_y - ty0)
                txn = min(bt, self.tiles_x - tx0)
                sign = ring_set.fill((tyn * n + 1, txn * n + 1),
                                     (self.x0 + tx0 * self.tile_m, self.y0 + ty0 * self.tile_m), self.res_m)
                codes, data = k.road_block(sign, ty0, tx0, tyn, txn, n, self.x0, self.y0, self.res_m,
                                              float(c.clamp_m), seg, seg_prev, seg_next, b_start, b_items,
                                              self.tiles_x)
                codes = np.where(codes >= 0, codes + n_tiles, codes)
                self.road_dir[ty0:ty0 + tyn, tx0:tx0 + txn] = codes
                if len(data):
                    chunks.append(data)
                    n_tiles += len(data)
        self.road_tiles = (np.concatenate(chunks) if chunks else np.zeros((1, n + 1, n + 1), np.int8))
        self.road_segments = len(seg)

        self.has_markings = False
        self.mark_dir = np.full((1, 1), _OFF, np.int32)
        self.mark_cells = np.zeros(1, np.uint64)
        # sub-cells of a tile for the paint bit masks: at most 8 x 8 per tile
        self._cell_cells = max(n // 8, 1)
        self.mark_start = np.zeros(2, np.int32)
        self.mark_items = np.zeros(1, np.int32)
        self.mark_seg = np.zeros((1, 6), np.float32)
        self.mark_dashed = np.zeros(1, np.uint8)
        ms = _marking_segments(scene) if markings else None
        if ms is not None:
            ends, table, dashed = ms
            # segments whose paint can reach a tile; only tiles that hold road need them
            radius = self.tile_m * math.sqrt(0.5) + scene.marking_width_m / 2.0 + 1e-6
            mb_start, mb_items = k.bucket_segments(ends, self.x0, self.y0, self.tile_m,
                                                      self.tiles_x, self.tiles_y, radius)
            counts = np.diff(mb_start)
            tiles = np.flatnonzero((counts > 0) & (self.road_dir.ravel() != _OFF))
            lengths = counts[tiles]
            self.mark_dir = np.full(self.tiles_y * self.tiles_x, _OFF, np.int32)
            self.mark_dir[tiles] = np.arange(len(tiles), dtype=np.int32)
            self.mark_dir = self.mark_dir.reshape(self.tiles_y, self.tiles_x)
            self.mark_start = np.concatenate([[0], np.cumsum(lengths)]).astype(np.int32)
            first = np.repeat(mb_start[tiles], lengths)
            offset = np.arange(int(lengths.sum())) - np.repeat(self.mark_start[:-1], lengths)
            self.mark_items = mb_items[first + offset].astype(np.int32)
            self.mark_cells = k.marking_cell_masks(tiles.astype(np.int64), self.tiles_x, n, self._cell_cells,
                                                   self.x0, self.y0, self.res_m, scene.marking_width_m / 2.0 + 1e-6,
                                                   self.mark_start, self.mark_items, ends)
            table = table.copy()
            table[:, 0] -= self.x0
            table[:, 1] -= self.y0
            self.mark_seg = table.astype(np.float32)
            self.mark_dashed = dashed
            self.has_markings = True

    # ------------------------------------------------------------------------------------------
    @property
    def nbytes(self) -> int:
        """Bytes held by the prepared raster (directories and tiles)."""
        marks = (self.mark_dir.nbytes + self.mark_cells.nbytes + self.mark_start.nbytes + self.mark_items.nbytes
                 + self.mark_seg.nbytes + self.mark_dashed.nbytes)
        return int(self.road_dir.nbytes + self.road_tiles.nbytes + (marks if self.has_markings else 0))

    @property
    def n_road_tiles(self) -> int:
        return int((self.road_dir >= 0).sum())

    def render(self, poses: np.ndarray, ground_points_m: np.ndarray, pixel_index: np.ndarray,
               out: np.ndarray, road_level: int, marking_level: int, markings: bool) -> None:
        """Write grey levels into `out` `(B, H*W)` uint8 (pre-filled with the off-road level).

        poses `(B, 3)` world x, y (m), yaw (rad); ground_points_m `(K, 2)` ego frame; pixel_index (K,).
        """
        cached = self._ground
        if cached is not None and cached[0] is ground_points_m:   # a camera's points, converted once
            gx, gy = cached[1], cached[2]
        else:
            gx = np.ascontiguousarray(ground_points_m[:, 0], dtype=np.float32)
            gy = np.ascontiguousarray(ground_points_m[:, 1], dtype=np.float32)
            self._ground = (ground_points_m, gx, gy)
        if self._tables is None:   # the raster's own arguments of the kernel, gathered once
            n, sc = self.config.tile_cells, self.scene
            self._tables = (self.x0, self.y0, 1.0 / self.res_m, self.res_m, int(math.log2(n)), n - 1,
                            self.road_dir, self.road_tiles, self.mark_dir, self.mark_cells,
                            int(math.log2(self._cell_cells)), n // self._cell_cells, self.mark_start,
                            self.mark_items, self.mark_seg, self.mark_dashed, sc.marking_width_m / 2.0,
                            sc.dash_length_m, sc.dash_period_m)
        _kernels().render(np.ascontiguousarray(poses, dtype=np.float64), gx, gy, pixel_index, *self._tables,
                          bool(markings and self.has_markings), np.uint8(road_level), np.uint8(marking_level), out)

    def road_at(self, points_m: np.ndarray) -> np.ndarray:
        """Road test of world points `(N, 2)` -> bool `(N,)` (the same rule as the renderer)."""
        p = np.asarray(points_m, dtype=float).reshape(-1, 2)
        out = np.zeros((1, len(p)), np.uint8)
        self.render(np.zeros((1, 3)), p, np.arange(len(p), dtype=np.int32), out, 1, 1, False)
        return out[0] > 0
