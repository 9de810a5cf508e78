"""Which covert actions the planner imagines: all of them, or a ladder search over their sorted list.

The ladder search scores every `stride`-th candidate (counted from the middle one, plus both ends),
then, halving the stride each time, the two candidates `stride` places either side of each ego's
best so far, down to the immediate neighbours. With 21 candidates and stride 4 it imagines 11
futures per ego instead of 21; it finds the same best candidate wherever the score falls and rises
once between coarse candidates, and is a different rule where it does not (which is why the
default is chosen by driving, `docs/generalisation.md`).

The window search imagines, in one pass, the `2 * half + 1` candidates nearest each ego's previous
choice (the window shifted inwards at the ends): 9 of 21 with `half=4`, a window that follows a
steering change of up to `half` candidates per decision.
"""
from __future__ import annotations

from collections.abc import Callable

import numpy as np

from pml_sumo.errors import ConfigError

SEARCHES = ("all", "ladder", "window")


def check_stride(stride: int) -> None:
    """A ladder stride is a power of two >= 2."""
    if isinstance(stride, bool) or not isinstance(stride, int) or stride < 2 or stride & (stride - 1):
        raise ConfigError(f"search_stride={stride!r} must be a power of two >= 2 (2, 4, 8, ...)")


def coarse_indices(n_candidates: int, stride: int, ends: bool = True) -> np.ndarray:
    """Indices of the first rung: every `stride`-th counted from the middle one, and both ends
    (`ends`; without them the ends are reached by the later rungs, when a coarse neighbour is best)."""
    mid = (n_candidates - 1) // 2
    return np.array(sorted(set(range(mid % stride, n_candidates, stride)) | ({0, n_candidates - 1} if ends else set())))


def ladder_size(n_candidates: int, stride: int, ends: bool = True) -> int:
    """Futures the ladder imagines per ego (at most; clipped rungs at the ends repeat some)."""
    return len(coarse_indices(n_candidates, stride, ends)) + 2 * (stride.bit_length() - 1)


def ladder_scores(score: Callable[[np.ndarray], np.ndarray], n_egos: int, n_candidates: int,
                  stride: int, ends: bool = True) -> np.ndarray:
    """Scores `(B, K)` (lower is better; +inf where not imagined) from `score(index (B, M)) -> (B, M)`,
    called once per rung with each ego's candidate indices."""
    check_stride(stride)
    rows = np.arange(n_egos)[:, None]
    scores = np.full((n_egos, n_candidates), np.inf, np.float32)
    index = np.tile(coarse_indices(n_candidates, stride, ends), (n_egos, 1))
    scores[rows, index] = score(index)
    step = stride
    while step > 1:
        step //= 2
        best = scores.argmin(axis=1)
        index = np.clip(np.stack([best - step, best + step], axis=1), 0, n_candidates - 1)
        scores[rows, index] = score(index)
    return scores


def check_window(half: int, n_candidates: int) -> None:
    """A window half-width is an int >= 1 whose window fits the candidates."""
    if isinstance(half, bool) or not isinstance(half, int) or half < 1 or 2 * half + 1 > n_candidates:
        raise ConfigError(f"search_window={half!r} must be an int >= 1 with 2 * search_window + 1 <= "
                          f"{n_candidates} (the number of candidates)")


def window_indices(previous: np.ndarray, n_candidates: int, half: int) -> np.ndarray:
    """Candidate indices `(B, 2 * half + 1)` centred on each ego's `previous (B,)` index, shifted to fit."""
    lo = np.clip(np.asarray(previous, dtype=np.int64) - half, 0, n_candidates - 2 * half - 1)
    return lo[:, None] + np.arange(2 * half + 1)[None, :]


def window_scores(score: Callable[[np.ndarray], np.ndarray], previous: np.ndarray, n_candidates: int,
                  half: int) -> np.ndarray:
    """Scores `(B, K)` (+inf outside each ego's window) from one `score(index (B, M))` call."""
    index = window_indices(previous, n_candidates, half)
    scores = np.full((len(index), n_candidates), np.inf, np.float32)
    scores[np.arange(len(index))[:, None], index] = score(index)
    return scores
