"""Packing episodes into batches: one SUMO session each, many egos where the scenario allows.

Episodes share a session when their `session_key` matches (same town, agent, rules, delay, and
no traffic) and their start points lie at least `MIN_START_GAP_M` apart (SUMO cannot insert two
vehicles on one spot). Batches are ordered by their summed simulated ego time, longest first,
so the slowest finish early.
"""
from __future__ import annotations

import math
from typing import Any, Sequence

import numpy as np
from pml_sumo.eval.scenario import Scenario
from pml_sumo.eval.worker import Batch, session_key

from pml_sumo.scenario.town_cache import get_town

MIN_START_GAP_M = 8.0   # > car length 4.6 m + SUMO's minGap 2.5 m


def start_xy(sc: Scenario) -> np.ndarray:
    """Where a scenario's ego starts (the original town's geometry)."""
    v = get_town(sc.town).variant(sc.track, sc.lane)
    i0 = int(np.searchsorted(v.s_m, sc.start_offset_m)) if sc.start_offset_m else 0
    return np.asarray(v.centreline_xyz[min(i0, len(v.s_m) - 1), :2], dtype=float)


def expected_sim_s(sc: Scenario) -> float:
    v = get_town(sc.town).variant(sc.track, sc.lane)
    return max(v.length_m - sc.start_offset_m, 1.0) / (sc.perturbation.speed_kmh / 3.6)


def plan_batches(work: Sequence[tuple[Scenario, int]], max_egos: int,
                 n_workers: int | None = 1, agent_modules: Sequence[str] = (),
                 prefix: str = "b", tracks_files: Sequence[tuple[str, str]] = ()) -> list[Batch]:
    """Batches for `(scenario, attempt)` pairs, at most `max_egos` egos each.

    n_workers: balance the load over this many workers: at least two batches per worker where
    possible, and no batch longer (in summed simulated ego time, which is what a batched agent's
    cost follows) than a `2 * n_workers`-th of the total. None: fill sessions up to `max_egos`.
    """
    if not work:
        return []
    if n_workers is None:
        target, budget_s = max_egos, math.inf
    else:
        target = max(1, min(max_egos, math.ceil(len(work) / max(2 * n_workers, 1))))
        budget_s = sum(expected_sim_s(s) for s, _ in work) / max(2 * n_workers, 1)
    groups: dict[tuple[Any, ...], list[tuple[Scenario, int]]] = {}
    for item in work:
        groups.setdefault(session_key(item[0]), []).append(item)
    batches: list[tuple[float, list[tuple[Scenario, int]]]] = []
    for key, items in groups.items():
        alone = items[0][0].perturbation.traffic_veh_h > 0
        cap = 1 if alone else target
        items = sorted(items, key=lambda it: (-expected_sim_s(it[0]), it[0].episode_id))
        open_: list[tuple[list[tuple[Scenario, int]], list[np.ndarray], list[float]]] = []
        for it in items:
            xy, cost = start_xy(it[0]), expected_sim_s(it[0])
            for members, starts, spent in open_:
                if (len(members) < cap and spent[0] + cost <= budget_s
                        and all(np.hypot(*(xy - p)) >= MIN_START_GAP_M for p in starts)):
                    members.append(it)
                    starts.append(xy)
                    spent[0] += cost
                    break
            else:
                open_.append(([it], [xy], [cost]))
        for members, _, _ in open_:
            batches.append((sum(expected_sim_s(s) for s, _a in members), members))
    batches.sort(key=lambda b: (-b[0], b[1][0][0].episode_id))
    return [Batch(f"{prefix}{i}", tuple(s for s, _ in members), tuple(a for _, a in members),
                  tuple(agent_modules), tuple(tracks_files)) for i, (_, members) in enumerate(batches)]
