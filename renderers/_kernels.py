"""numba kernels of the fast render path (imported lazily by `world_raster`: numba is slow to load).

Tile codes: -1 uniform off-road (or no paint), -2 uniform road, >= 0 index of a stored tile.
"""
from __future__ import annotations

import math

import numba
import numpy as np

_OFF = -1
_ON = -2

njit = numba.njit(cache=True, nogil=True, boundscheck=False)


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
def render(poses, gx, gy, pix, x0, y0, inv_res, res_m, shift, mask, road_dir, road_tiles,
           mark_dir, mark_cells, cell_shift, cell_side, mark_start, mark_items, mark_seg, mark_dashed,
           half_width_m, dash_m, period_m, use_marks, g_road, g_mark, out):
    """Per-pose, per-pixel lookups. poses (B, 3) float64; gx, gy (K,) float32 metres (ego frame)."""
    n_pose = poses.shape[0]
    n_pix = gx.shape[0]
    ty_n, tx_n = road_dir.shape
    r32 = np.float32(res_m)
    hw = np.float32(half_width_m)
    dash = np.float32(dash_m)
    period = np.float32(period_m)
    inv_period = np.float32(1.0 / period_m)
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
            iu = np.uint32(u)          # unsigned indices: no negative-index wraparound code
            iv = np.uint32(v)
            tx = iu >> np.uint32(shift)
            ty = iv >> np.uint32(shift)
            if tx >= tx_n or ty >= ty_n:
                continue
            code = road_dir[ty, tx]
            if code == _OFF:
                continue
            lu = iu & np.uint32(mask)
            lv = iv & np.uint32(mask)
            if code >= 0:
                fu = u - np.float32(iu)
                fv = v - np.float32(iv)
                t00 = np.float32(road_tiles[np.uint32(code), lv, lu])
                t01 = np.float32(road_tiles[np.uint32(code), lv, lu + np.uint32(1)])
                t10 = np.float32(road_tiles[np.uint32(code), lv + np.uint32(1), lu])
                t11 = np.float32(road_tiles[np.uint32(code), lv + np.uint32(1), lu + np.uint32(1)])
                a0 = t00 + fu * (t01 - t00)
                a1 = t10 + fu * (t11 - t10)
                if a0 + fv * (a1 - a0) <= 0:
                    continue
            value = g_road
            if use_marks:
                mc = mark_dir[ty, tx]
                if mc >= 0 and (mark_cells[mc] >> np.uint64((lv >> cell_shift) * cell_side
                                                             + (lu >> cell_shift))) & np.uint64(1):
                    px = u * r32
                    py = v * r32
                    for q in range(mark_start[mc], mark_start[mc + 1]):
                        j = mark_items[q]
                        ex = px - mark_seg[j, 0]
                        ey = py - mark_seg[j, 1]
                        al = ex * mark_seg[j, 2] + ey * mark_seg[j, 3]
                        if al < 0 or al > mark_seg[j, 4]:
                            continue
                        pe = ey * mark_seg[j, 2] - ex * mark_seg[j, 3]
                        if pe >= hw or pe <= -hw:
                            continue
                        if mark_dashed[j]:
                            sa = mark_seg[j, 5] + al
                            if sa - math.floor(sa * inv_period) * period >= dash:
                                continue
                        value = g_mark
                        break
            row[pix[k]] = value


@njit
def marking_cell_masks(mark_tile_ids, tx_n, n, cell_cells, x0, y0, res_m, reach_m, mark_start, mark_items, ends):
    """Per marking tile, a bit per sub-cell (`cell_cells` cells wide, at most 8 x 8 per tile) that
    some listed segment's paint can reach -> uint64 (K,)."""
    k_n = mark_tile_ids.shape[0]
    side = n // cell_cells
    out = np.zeros(k_n, np.uint64)
    cell_m = cell_cells * res_m
    reach = cell_m * math.sqrt(0.5) + reach_m
    for m in range(k_n):
        ti = mark_tile_ids[m]
        ty, tx = ti // tx_n, ti % tx_n
        bits = np.uint64(0)
        for a in range(side):
            cy = y0 + ty * n * res_m + (a + 0.5) * cell_m
            for b in range(side):
                cx = x0 + tx * n * res_m + (b + 0.5) * cell_m
                for q in range(mark_start[m], mark_start[m + 1]):
                    j = mark_items[q]
                    ax, ay = ends[j, 0], ends[j, 1]
                    dx, dy = ends[j, 2] - ax, ends[j, 3] - ay
                    ll = dx * dx + dy * dy
                    t = 0.0
                    if ll > 0.0:
                        t = min(max(((cx - ax) * dx + (cy - ay) * dy) / ll, 0.0), 1.0)
                    ex, ey = ax + t * dx - cx, ay + t * dy - cy
                    if ex * ex + ey * ey <= reach * reach:
                        bits |= np.uint64(1) << np.uint64(a * side + b)
                        break
        out[m] = bits
    return out
