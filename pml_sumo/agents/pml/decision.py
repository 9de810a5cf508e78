"""The planner's last decision (`Decision`) and the parabola refinement of its minimum (`refine_minimum`)."""
from __future__ import annotations

import numpy as np


class Decision:
    """The last decision: candidates `(K,)`, scores `(B, K)` (1 - SSIM; +inf for candidates a
    ladder search did not imagine), chosen `(B,)`, and, built only when read, imagined
    `(B, K, H, W)` (zero where not imagined) and preferences `(B, H, W)` as uint8. `rows`: the egos
    decided for among `n_egos` (None: all); the others read as nan scores and zero images."""

    def __init__(self, candidates: np.ndarray, scores: np.ndarray, chosen: np.ndarray,
                 imagined_chunks: list[np.ndarray], preferences: np.ndarray,
                 rows: np.ndarray | None = None, n_egos: int | None = None) -> None:
        self.candidates, self._scores, self._chosen = candidates, scores, chosen
        self._chunks, self._prefs = imagined_chunks, preferences
        self._imagined: np.ndarray | None = None
        self.rows, self.n_egos = rows, len(scores) if n_egos is None else n_egos

    def _full(self, decided: np.ndarray, fill: float) -> np.ndarray:
        if self.rows is None:
            return decided
        out = np.full((self.n_egos,) + decided.shape[1:], fill, dtype=decided.dtype)
        out[self.rows] = decided
        return out

    @property
    def scores(self) -> np.ndarray:
        return self._full(self._scores, np.nan)

    @property
    def chosen(self) -> np.ndarray:
        return self._full(self._chosen, 0.0)

    @property
    def imagined(self) -> np.ndarray:
        if self._imagined is None:
            full = [_assembled(parts, len(self.candidates)) for parts in self._chunks]
            self._imagined = full[0] if len(full) == 1 else np.concatenate(full)
            self._chunks = []
        return self._full(self._imagined, 0)

    @property
    def preferences(self) -> np.ndarray:
        return self._full(_to_uint8(self._prefs), 0)


def _assembled(parts: list[tuple[np.ndarray | None, np.ndarray]], n_candidates: int) -> np.ndarray:
    """One chunk's futures `(C, K, H, W)` uint8 from what was imagined: all candidates (index None),
    or per-ego candidate indices `(C, M)` with their futures `(C, M, H, W)` (zero where none was)."""
    if len(parts) == 1 and parts[0][0] is None:
        return _to_uint8(parts[0][1])
    first = parts[0][1]
    out = np.zeros((first.shape[0], n_candidates, *first.shape[2:]), np.uint8)
    rows = np.arange(first.shape[0])[:, None]
    for index, futures in parts:
        out[rows, index] = _to_uint8(futures)
    return out


def _to_uint8(images: np.ndarray) -> np.ndarray:
    return (np.clip(images, 0.0, 1.0) * 255).astype(np.uint8)



def refine_minimum(candidates: np.ndarray, scores: np.ndarray, best: np.ndarray) -> np.ndarray:
    """Steering at the vertex of the parabola through the best score and its two neighbours.

    candidates `(K,)` sorted, scores `(B, K)`, best `(B,)` argmin. Where the best lies at an end of
    the set, a neighbour was not imagined (+inf, a ladder search) or the three scores are not
    convex, the best candidate itself.
    """
    out = candidates[best].copy()
    inner = (best > 0) & (best < len(candidates) - 1)
    rows = np.flatnonzero(inner)
    if rows.size == 0:
        return out
    k = best[rows]
    x0, x1, x2 = candidates[k - 1], candidates[k], candidates[k + 1]
    y0, y1, y2 = scores[rows, k - 1], scores[rows, k], scores[rows, k + 1]
    # vertex of the parabola through three points with uneven spacing
    known = np.isfinite(y0) & np.isfinite(y2)
    y0, y2 = np.where(known, y0, y1), np.where(known, y2, y1)
    num = (x1 - x0) ** 2 * (y1 - y2) - (x1 - x2) ** 2 * (y1 - y0)
    den = (x1 - x0) * (y1 - y2) - (x1 - x2) * (y1 - y0)
    ok = known & (np.abs(den) > 1e-12)
    vertex = np.where(ok, x1 - 0.5 * num / np.where(ok, den, 1.0), x1)
    out[rows] = np.clip(vertex, x0, x2)
    return out

