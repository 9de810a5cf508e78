"""The fast render path: a tiled, sparse signed-distance raster of the town plus per-pixel lookups.

Road surface. The raster stores, at the nodes of a grid of spacing `res_m`, the signed distance to
the boundary of the union of the road polygons (positive on the road), clamped to `+-clamp` and
quantised to int8. A ground point is road where the bilinear interpolation of its cell's four
nodes is positive. Bilinear interpolation of a signed distance reproduces a straight edge exactly
(the field is linear there), so edges are placed to within the int8 quantisation (a few mm) even
with a coarse grid; only corners sharper than a cell get rounded.

Markings. A second, optional pair of int8 fields holds, per node, the signed distance
perpendicular to the nearest marking line (`perp`, left positive) and the signed distance along it
to the nearest end of a painted dash (`along`, positive on paint). A point is painted where the
interpolated `|perp| < width/2` and `along > 0`: exact for straight lines and dashes.

Sparsity. Nodes are grouped in square tiles of `tile_cells` cells (with a shared border row and
column, so a lookup touches one tile). A tile whose nodes all have the same road sign is uniform
(bilinear interpolation cannot change sign inside it) and is stored only as a code in the tile
directory: -1 off-road, -2 road; likewise a marking tile that cannot hold paint is -1. Only the
tiles the road edge (or a marking) crosses carry data.

Lookups. A camera's per-pixel ground points (ego frame, computed once) are transformed by each
pose and looked up in numba-compiled loops; `render_masks` writes uint8 grey levels.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pml_sumo.errors import ConfigError

from .scene import RoadScene

_OFF = -1   # uniform off-road tile / marking tile without paint
_ON = -2    # uniform road tile

_numba_cache: dict[str, object] = {}


def _nb():
    """numba, imported lazily (it is slow to import)."""
    import numba

    return numba


# ---------------------------------------------------------------------------------------------
# numba kernels, compiled on first use and cached on disk
# ---------------------------------------------------------------------------------------------
def _kernels() -> dict[str, object]:
    if _numba_cache:
        return _numba_cache
    nb = _nb()
    njit = nb.njit(cache=True, nogil=True, boundscheck=False)

    @njit
    def _bucket_pass(seg, x0, y0, tile_m, tx_n, ty_n, radius_m, counts, items, fill, write):
        for k in range(seg.shape[0]):
            ax, ay, bx, by = seg[k, 0], seg[k, 1], seg[k, 2], seg[k, 3]
            lo_x = max(int(math.floor((min(ax, bx) - radius_m - x0) / tile_m)), 0)
            hi_x = min(int(math.floor((max(ax, bx) + radius_m - x0) / tile_m)), tx_n - 1)
            lo_y = max(int(math.floor((min(ay, by) - radius_m - y0) / tile_m)), 0)
            hi_y = min(int(math.floor((max(ay, by) + radius_m - y0) / tile_m)), ty_n - 1)
            dx, dy = bx - ax, by - ay
            ll = dx * dx + dy * dy
            for ty in range(lo_y, hi_y + 1):
                cy = y0 + (ty + 0.5) * tile_m
                for tx in range(lo_x, hi_x + 1):
                    cx = x0 + (tx + 0.5) * tile_m
                    t = 0.0
                    if ll > 0.0:
                        t = min(max(((cx - ax) * dx + (cy - ay) * dy) / ll, 0.0), 1.0)
                    ex, ey = ax + t * dx - cx, ay + t * dy - cy
                    if ex * ex + ey * ey <= radius_m * radius_m:
                        ti = ty * tx_n + tx
                        if write:
                            items[fill[ti]] = k
                            fill[ti] += 1
                        else:
                            counts[ti] += 1

    @njit
    def bucket_segments(seg, x0, y0, tile_m, tx_n, ty_n, radius_m):
        """CSR lists of segments within `radius_m` of each tile centre -> (start (T+1,), items)."""
        counts = np.zeros(tx_n * ty_n, np.int64)
        dummy = np.zeros(1, np.int32)
        dummy_fill = np.zeros(1, np.int64)
        _bucket_pass(seg, x0, y0, tile_m, tx_n, ty_n, radius_m, counts, dummy, dummy_fill, False)
        start = np.zeros(tx_n * ty_n + 1, np.int64)
        start[1:] = np.cumsum(counts)
        items = np.empty(start[-1], np.int32)
        fill = start[:-1].copy()
        _bucket_pass(seg, x0, y0, tile_m, tx_n, ty_n, radius_m, counts, items, fill, True)
        return start, items

    @njit
    def road_block(sign_block, tile_y0, tile_x0, tiles_y, tiles_x, n, x0, y0, res_m, clamp_m,
                   seg, seg_prev, seg_next, b_start, b_items, tx_n):
        """Signed distances for the tiles of one block -> (codes (ty, tx), data (K, n+1, n+1))."""
        codes = np.full((tiles_y, tiles_x), _OFF, np.int32)
        data = np.empty((tiles_y * tiles_x, n + 1, n + 1), np.int8)
        k_out = 0
        scale = 127.0 / clamp_m
        node = np.empty((n + 1, n + 1), np.float64)
        for by in range(tiles_y):
            for bx in range(tiles_x):
                ti = (tile_y0 + by) * tx_n + (tile_x0 + bx)
                s0, s1 = b_start[ti], b_start[ti + 1]
                if s1 == s0:    # far from every edge: the fill raster is right for all nodes
                    codes[by, bx] = _ON if sign_block[by * n, bx * n] else _OFF
                    continue
                n_pos = 0
                for a in range(n + 1):
                    for b in range(n + 1):
                        gy = (tile_y0 + by) * n + a
                        gx = (tile_x0 + bx) * n + b
                        px = x0 + gx * res_m
                        py = y0 + gy * res_m
                        best = 1e30
                        best_k = -1
                        best_t = 0.0
                        for q in range(s0, s1):
                            k = b_items[q]
                            ax, ay = seg[k, 0], seg[k, 1]
                            dx, dy = seg[k, 2] - ax, seg[k, 3] - ay
                            ll = dx * dx + dy * dy
                            t = 0.0
                            if ll > 0.0:
                                t = ((px - ax) * dx + (py - ay) * dy) / ll
                                t = min(max(t, 0.0), 1.0)
                            ex, ey = ax + t * dx - px, ay + t * dy - py
                            d2 = ex * ex + ey * ey
                            if d2 < best:
                                best, best_k, best_t = d2, k, t
                        dist = math.sqrt(best)
                        if dist > clamp_m or best_k < 0:
                            # far from every edge: the (half-cell accurate) fill is right
                            inside = sign_block[by * n + a, bx * n + b] != 0
                        else:
                            # exact side: a segment's interior -> its side; a vertex -> the sum of
                            # the unit left (inward) normals of the two segments meeting there
                            k = best_k
                            if best_t <= 0.0:
                                ka, kb = seg_prev[k], k
                                vx, vy = seg[k, 0], seg[k, 1]
                            elif best_t >= 1.0:
                                ka, kb = k, seg_next[k]
                                vx, vy = seg[k, 2], seg[k, 3]
                            else:
                                ka, kb = k, k
                                vx, vy = seg[k, 0], seg[k, 1]
                            side = 0.0
                            for j in range(2):
                                kk = ka if j == 0 else kb
                                dx, dy = seg[kk, 2] - seg[kk, 0], seg[kk, 3] - seg[kk, 1]
                                ll = math.sqrt(dx * dx + dy * dy)
                                if ll > 0.0:
                                    side += ((px - vx) * -dy + (py - vy) * dx) / ll
                            inside = side > 0.0
                        dq = min(dist, clamp_m) * scale
                        node[a, b] = dq if inside else -dq
                        if inside:
                            n_pos += 1
                if n_pos == 0:
                    codes[by, bx] = _OFF
                elif n_pos == (n + 1) * (n + 1):
                    codes[by, bx] = _ON
                else:
                    for a in range(n + 1):
                        for b in range(n + 1):
                            v = node[a, b]
                            iv = int(round(v))
                            if iv == 0:
                                iv = 1 if v > 0.0 else -1
                            iv = min(max(iv, -127), 127)
                            data[k_out, a, b] = iv
                    codes[by, bx] = k_out
                    k_out += 1
        return codes, data[:k_out].copy()

    @njit
    def marking_tiles(road_dir, n, x0, y0, res_m, clamp_m, half_width_m, seg, seg_s0, seg_line,
                      seg_first, seg_last, line_len, line_dashed, dash_m, period_m, b_start, b_items):
        """Marking fields for tiles near lines -> (codes (TY, TX), data (K, 2, n+1, n+1))."""
        ty_n, tx_n = road_dir.shape
        codes = np.full((ty_n, tx_n), _OFF, np.int32)
        n_tiles = 0
        for ti in range(ty_n * tx_n):
            if b_start[ti + 1] > b_start[ti] and road_dir[ti // tx_n, ti % tx_n] != _OFF:
                n_tiles += 1
        data = np.empty((n_tiles, 2, n + 1, n + 1), np.int8)
        scale = 127.0 / clamp_m
        hw_q = half_width_m * scale
        k_out = 0
        perp = np.empty((n + 1, n + 1), np.float64)
        along = np.empty((n + 1, n + 1), np.float64)
        for ty in range(ty_n):
            for tx in range(tx_n):
                ti = ty * tx_n + tx
                s0, s1 = b_start[ti], b_start[ti + 1]
                if s1 == s0 or road_dir[ty, tx] == _OFF:
                    continue
                all_left = True
                all_right = True
                all_gap = True
                for a in range(n + 1):
                    for b in range(n + 1):
                        px = x0 + (tx * n + b) * res_m
                        py = y0 + (ty * n + a) * res_m
                        best = 1e30
                        best_k = -1
                        best_t = 0.0
                        for q in range(s0, s1):
                            k = b_items[q]
                            ax, ay = seg[k, 0], seg[k, 1]
                            dx, dy = seg[k, 2] - ax, seg[k, 3] - ay
                            ll = dx * dx + dy * dy
                            t = 0.0
                            if ll > 0.0:
                                t = ((px - ax) * dx + (py - ay) * dy) / ll
                            tc = min(max(t, 0.0), 1.0)
                            ex, ey = ax + tc * dx - px, ay + tc * dy - py
                            d2 = ex * ex + ey * ey
                            if d2 < best:
                                best, best_k, best_t = d2, k, t
                        k = best_k
                        ax, ay = seg[k, 0], seg[k, 1]
                        dx, dy = seg[k, 2] - ax, seg[k, 3] - ay
                        ll = math.sqrt(dx * dx + dy * dy)
                        pv = ((px - ax) * -dy + (py - ay) * dx) / ll if ll > 0.0 else 0.0
                        av = -clamp_m
                        if math.sqrt(best) > clamp_m:
                            # far from paint: keep the side (so perp stays monotone), no paint
                            pv = clamp_m if pv >= 0.0 else -clamp_m
                        else:
                            t = best_t
                            if not seg_first[k]:
                                t = max(t, 0.0)
                            if not seg_last[k]:
                                t = min(t, 1.0)
                            s = seg_s0[k] + t * ll
                            length = line_len[seg_line[k]]
                            if s < 0.0:
                                av = s
                            elif not line_dashed[seg_line[k]]:
                                av = min(s, length - s)
                            else:
                                kd = math.floor(s / period_m)
                                a0 = kd * period_m
                                a1 = min(a0 + dash_m, length)
                                if s <= a1:
                                    av = min(s - a0, a1 - s)
                                else:
                                    nxt = a0 + period_m
                                    av = -(s - a1)
                                    if nxt < length:
                                        av = max(av, -(nxt - s))
                        pv = min(max(pv, -clamp_m), clamp_m) * scale
                        av = min(max(av, -clamp_m), clamp_m) * scale
                        perp[a, b] = pv
                        along[a, b] = av
                        if pv < hw_q:
                            all_left = False
                        if pv > -hw_q:
                            all_right = False
                        if av > 0.0:
                            all_gap = False
                if all_left or all_right or all_gap:
                    continue
                for a in range(n + 1):
                    for b in range(n + 1):
                        data[k_out, 0, a, b] = min(max(int(round(perp[a, b])), -127), 127)
                        data[k_out, 1, a, b] = min(max(int(round(along[a, b])), -127), 127)
                codes[ty, tx] = k_out
                k_out += 1
        return codes, data[:k_out].copy()

    @njit
    def render(poses, gx, gy, pix, x0, y0, inv_res, shift, mask, road_dir, road_tiles,
               mark_dir, mark_tiles, hw_q, use_marks, g_road, g_mark, out):
        """Per-pose, per-pixel lookups. poses (B, 3) float64; gx, gy (K,) float32 metres."""
        n_pose = poses.shape[0]
        n_pix = gx.shape[0]
        ty_n, tx_n = road_dir.shape
        for bi in range(n_pose):
            c = math.cos(poses[bi, 2])
            s = math.sin(poses[bi, 2])
            ox = np.float32((poses[bi, 0] - x0) * inv_res)
            oy = np.float32((poses[bi, 1] - y0) * inv_res)
            cr = np.float32(c * inv_res)
            sr = np.float32(s * inv_res)
            row = out[bi]
            for k in range(n_pix):
                u = ox + cr * gx[k] - sr * gy[k]
                v = oy + sr * gx[k] + cr * gy[k]
                if u < 0 or v < 0:
                    continue
                iu = np.int32(u)
                iv = np.int32(v)
                tx = iu >> shift
                ty = iv >> shift
                if tx >= tx_n or ty >= ty_n:
                    continue
                code = road_dir[ty, tx]
                if code == _OFF:
                    continue
                lu = iu & mask
                lv = iv & mask
                fu = u - np.float32(iu)
                fv = v - np.float32(iv)
                if code >= 0:
                    t00 = np.float32(road_tiles[code, lv, lu])
                    t01 = np.float32(road_tiles[code, lv, lu + 1])
                    t10 = np.float32(road_tiles[code, lv + 1, lu])
                    t11 = np.float32(road_tiles[code, lv + 1, lu + 1])
                    a0 = t00 + fu * (t01 - t00)
                    a1 = t10 + fu * (t11 - t10)
                    if a0 + fv * (a1 - a0) <= 0:
                        continue
                value = g_road
                if use_marks:
                    mc = mark_dir[ty, tx]
                    if mc >= 0:
                        p00 = np.float32(mark_tiles[mc, 0, lv, lu])
                        p01 = np.float32(mark_tiles[mc, 0, lv, lu + 1])
                        p10 = np.float32(mark_tiles[mc, 0, lv + 1, lu])
                        p11 = np.float32(mark_tiles[mc, 0, lv + 1, lu + 1])
                        b0 = p00 + fu * (p01 - p00)
                        b1 = p10 + fu * (p11 - p10)
                        pv = b0 + fv * (b1 - b0)
                        if -hw_q < pv < hw_q:
                            q00 = np.float32(mark_tiles[mc, 1, lv, lu])
                            q01 = np.float32(mark_tiles[mc, 1, lv, lu + 1])
                            q10 = np.float32(mark_tiles[mc, 1, lv + 1, lu])
                            q11 = np.float32(mark_tiles[mc, 1, lv + 1, lu + 1])
                            c0 = q00 + fu * (q01 - q00)
                            c1 = q10 + fu * (q11 - q10)
                            if c0 + fv * (c1 - c0) > 0:
                                value = g_mark
                row[pix[k]] = value

    _numba_cache.update(bucket_segments=bucket_segments, road_block=road_block,
                        marking_tiles=marking_tiles, render=render)
    return _numba_cache


# ---------------------------------------------------------------------------------------------
# geometry preparation (shapely / cv2)
# ---------------------------------------------------------------------------------------------
def road_union(scene: RoadScene):
    """Union of the scene's road polygons (shapely), rings oriented with the road on the left."""
    import shapely

    polys = shapely.make_valid(np.array([shapely.Polygon(p) for p in scene.road_polygons], dtype=object))
    union = shapely.union_all(polys)
    return shapely.orient_polygons(union)


def union_rings(union) -> list[np.ndarray]:
    """All rings (exteriors and holes) of a (multi)polygon as closed `(N, 2)` arrays."""
    import shapely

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
        import cv2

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


def _marking_segments(scene: RoadScene):
    """Flatten the scene's marking polylines into segment arrays with arc-length bookkeeping."""
    segs, s0, line_id, first, last = [], [], [], [], []
    lengths, dashed = [], []
    for li, line in enumerate(scene.markings):
        p = line.points_m
        step = np.linalg.norm(np.diff(p, axis=0), axis=1)
        keep = np.concatenate([[True], step > 1e-6])
        p = p[keep]
        if len(p) < 2:
            lengths.append(0.0)
            dashed.append(line.kind == "dashed")
            continue
        step = np.linalg.norm(np.diff(p, axis=0), axis=1)
        cum = np.concatenate([[0.0], np.cumsum(step)])
        m = len(p) - 1
        segs.append(np.column_stack([p[:-1], p[1:]]))
        s0.append(cum[:-1])
        line_id.append(np.full(m, li))
        f = np.zeros(m, bool)
        f[0] = True
        la = np.zeros(m, bool)
        la[-1] = True
        first.append(f)
        last.append(la)
        lengths.append(float(cum[-1]))
        dashed.append(line.kind == "dashed")
    if not segs:
        return None
    return (np.ascontiguousarray(np.concatenate(segs)), np.concatenate(s0), np.concatenate(line_id).astype(np.int32),
            np.concatenate(first), np.concatenate(last), np.array(lengths), np.array(dashed))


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
        b_start, b_items = k["bucket_segments"](seg, self.x0, self.y0, self.tile_m,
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
                codes, data = k["road_block"](sign, ty0, tx0, tyn, txn, n, self.x0, self.y0, self.res_m,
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
        self.mark_tiles = np.zeros((1, 2, n + 1, n + 1), np.int8)
        ms = _marking_segments(scene) if markings else None
        if ms is not None:
            mseg, ms0, mline, mfirst, mlast, mlen, mdashed = ms
            mb_start, mb_items = k["bucket_segments"](mseg, self.x0, self.y0, self.tile_m,
                                                      self.tiles_x, self.tiles_y, radius)
            self.mark_dir, mt = k["marking_tiles"](
                self.road_dir, n, self.x0, self.y0, self.res_m, float(c.clamp_m),
                scene.marking_width_m / 2.0, mseg, ms0, mline, mfirst, mlast, mlen, mdashed,
                scene.dash_length_m, scene.dash_period_m, mb_start, mb_items)
            if len(mt):
                self.mark_tiles = mt
            self.has_markings = True
        self._scale = 127.0 / c.clamp_m

    # ------------------------------------------------------------------------------------------
    @property
    def nbytes(self) -> int:
        """Bytes held by the prepared raster (directories and tiles)."""
        return int(self.road_dir.nbytes + self.road_tiles.nbytes
                   + (self.mark_dir.nbytes + self.mark_tiles.nbytes if self.has_markings else 0))

    @property
    def n_road_tiles(self) -> int:
        return int((self.road_dir >= 0).sum())

    def render(self, poses: np.ndarray, ground_points_m: np.ndarray, pixel_index: np.ndarray,
               out: np.ndarray, road_level: int, marking_level: int, markings: bool) -> None:
        """Write grey levels into `out` `(B, H*W)` uint8 (pre-filled with the off-road level).

        poses `(B, 3)` world x, y (m), yaw (rad); ground_points_m `(K, 2)` ego frame; pixel_index (K,).
        """
        k = _kernels()
        n = self.config.tile_cells
        gx = np.ascontiguousarray(ground_points_m[:, 0], dtype=np.float32)
        gy = np.ascontiguousarray(ground_points_m[:, 1], dtype=np.float32)
        use_marks = bool(markings and self.has_markings)
        k["render"](np.ascontiguousarray(poses, dtype=np.float64), gx, gy, pixel_index,
                    self.x0, self.y0, 1.0 / self.res_m, int(math.log2(n)), n - 1,
                    self.road_dir, self.road_tiles, self.mark_dir, self.mark_tiles,
                    np.float32(self.scene.marking_width_m / 2.0 * self._scale), use_marks,
                    np.uint8(road_level), np.uint8(marking_level), out)

    def road_at(self, points_m: np.ndarray) -> np.ndarray:
        """Road test of world points `(N, 2)` -> bool `(N,)` (the same rule as the renderer)."""
        p = np.asarray(points_m, dtype=float).reshape(-1, 2)
        out = np.zeros((1, len(p)), np.uint8)
        self.render(np.zeros((1, 3)), p, np.arange(len(p), dtype=np.int32), out, 1, 1, False)
        return out[0] > 0
