"""Plane geometry of polylines: lengths, resampling, headings, windowed nearest-point search.

Pure numpy; knows nothing of SUMO, rendering or agents. Units: metres and radians, headings
counter-clockwise from +x.
"""
from __future__ import annotations

import numpy as np


def wrap_angle_rad(angle_rad: np.ndarray | float) -> np.ndarray | float:
    """Wrap angles to [-pi, pi)."""
    return (np.asarray(angle_rad) + np.pi) % (2.0 * np.pi) - np.pi


def cumulative_length_m(points: np.ndarray) -> np.ndarray:
    """Arc length at each vertex of a polyline `(N, D)`; first value 0."""
    points = np.asarray(points, dtype=float)
    if len(points) == 0:
        return np.zeros(0)
    seg = np.linalg.norm(np.diff(points[:, :2], axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(seg)])


def dedupe_polyline(points: np.ndarray, min_step_m: float = 1e-3) -> np.ndarray:
    """Drop vertices closer than `min_step_m` (in x, y) to the last vertex kept before them."""
    points = np.asarray(points, dtype=float)
    return points[_dedupe_keep(points, min_step_m)]


def _dedupe_keep(points: np.ndarray, min_step_m: float) -> np.ndarray:
    """The keep mask `(N,)` of `dedupe_polyline`."""
    n = len(points)
    if n < 2:
        return np.ones(n, dtype=bool)
    step = np.linalg.norm(np.diff(points[:, :2], axis=0), axis=1)  # step[i - 1] = |p_i - p_(i-1)|
    keep = np.ones(n, dtype=bool)
    resume_at = 0
    # only runs that start with a short step need the sequential rule; elsewhere every vertex stays
    for first in np.flatnonzero(step < min_step_m) + 1:
        if first < resume_at:
            continue
        last, j = first - 1, first
        while j < n:
            if np.linalg.norm(points[j, :2] - points[last, :2]) >= min_step_m:
                last = j
                if j + 1 >= n or step[j] >= min_step_m:
                    break
            else:
                keep[j] = False
            j += 1
        resume_at = j + 1
    return keep


def spike_free_indices(points: np.ndarray, max_turn_deg: float = 150.0) -> np.ndarray:
    """Indices of the vertices kept when near-duplicates are dropped (as `dedupe_polyline`) and
    then every interior vertex where the polyline turns back by more than `max_turn_deg` (in x, y),
    repeatedly until none is left: where concatenated lane shapes overlap (a lane that starts
    inside a junction behind the previous lane's end) the centreline would step backwards."""
    pts = np.asarray(points, dtype=float)
    idx = np.flatnonzero(_dedupe_keep(pts, 1e-3))
    limit = np.radians(max_turn_deg)
    while len(idx) >= 3:
        d = np.diff(pts[idx, :2], axis=0)
        turn = np.abs(wrap_angle_rad(np.diff(np.arctan2(d[:, 1], d[:, 0]))))
        spikes = np.flatnonzero(turn > limit)
        if spikes.size == 0:
            break
        idx = np.delete(idx, spikes[0] + 1)  # the first spike's vertex; its neighbours are re-examined
    return idx


def remove_spikes(points: np.ndarray, max_turn_deg: float = 150.0) -> np.ndarray:
    """The polyline without near-duplicates and backward spikes (see `spike_free_indices`)."""
    points = np.asarray(points, dtype=float)
    return points[spike_free_indices(points, max_turn_deg)]


def resample_polyline(points: np.ndarray, step_m: float) -> np.ndarray:
    """Resample a polyline `(N, D)` at equal arc-length steps (the last vertex is kept)."""
    points = dedupe_polyline(points)
    s = cumulative_length_m(points)
    if len(points) < 2 or s[-1] <= 0.0:
        return points.copy()
    n = max(int(np.ceil(s[-1] / step_m)), 1)
    s_new = np.linspace(0.0, s[-1], n + 1)
    return np.stack([np.interp(s_new, s, points[:, d]) for d in range(points.shape[1])], axis=1)


def polyline_headings_rad(points: np.ndarray) -> np.ndarray:
    """Heading at each vertex (central differences; one-sided at the ends)."""
    points = np.asarray(points, dtype=float)
    d = np.gradient(points[:, :2], axis=0) if len(points) > 1 else np.zeros((len(points), 2))
    return np.arctan2(d[:, 1], d[:, 0])


def unwrapped_headings_rad(points: np.ndarray) -> np.ndarray:
    """Continuous (unwrapped) headings along the polyline."""
    seg = np.diff(np.asarray(points, dtype=float)[:, :2], axis=0)
    h = np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))
    return np.concatenate([h, h[-1:]]) if len(h) else np.zeros(len(points))


def project_to_polyline(
    xy: np.ndarray, polyline_xy: np.ndarray, s_vertices_m: np.ndarray | None = None,
    s_hint_m: np.ndarray | None = None, window_m: float = np.inf,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Nearest point on a polyline for each query point, searched near a progress hint.

    xy: `(B, 2)` query points; polyline_xy: `(N, 2)`; s_hint_m: `(B,)` arc length near which to
    search (segments whose span lies within `window_m` of the hint); None searches everywhere.
    Returns `(distance_m, s_m, signed_offset_m)` each `(B,)`; the offset is positive to the left
    of the polyline's direction.
    """
    xy = np.atleast_2d(np.asarray(xy, dtype=float))
    line = np.asarray(polyline_xy, dtype=float)[:, :2]
    s_v = cumulative_length_m(line) if s_vertices_m is None else np.asarray(s_vertices_m)
    a, b = line[:-1], line[1:]  # (M, 2)
    ab = b - a
    len2 = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-12)
    out_d = np.empty(len(xy))
    out_s = np.empty(len(xy))
    out_off = np.empty(len(xy))
    for k, p in enumerate(xy):
        if s_hint_m is None or not np.isfinite(window_m):
            idx = np.arange(len(a))
        else:
            lo = np.searchsorted(s_v, s_hint_m[k] - window_m, side="right") - 1
            hi = np.searchsorted(s_v, s_hint_m[k] + window_m, side="left")
            idx = np.arange(max(lo, 0), min(max(hi, lo + 1), len(a)))
        ap = p - a[idx]
        t = np.clip(np.einsum("ij,ij->i", ap, ab[idx]) / len2[idx], 0.0, 1.0)
        foot = a[idx] + t[:, None] * ab[idx]
        dist = np.linalg.norm(p - foot, axis=1)
        j = int(np.argmin(dist))
        i = idx[j]
        out_d[k] = dist[j]
        out_s[k] = s_v[i] + t[j] * np.sqrt(len2[i])
        cross = ab[i, 0] * ap[j, 1] - ab[i, 1] * ap[j, 0]
        out_off[k] = np.sign(cross) * dist[j]
    return out_d, out_s, out_off
