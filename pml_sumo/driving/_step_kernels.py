"""numba kernels of the per-step ego arithmetic (imported on first use: numba is slow to load).

`integrate`: the kinematic bicycle's exact arc step (`pml_sumo.driving.dynamics`); `outcome_codes`:
the outcome rules (`pml_sumo.driving.outcomes`). Each does the same operations, in the same order,
as the numpy formulation it replaced (numpy.sinc's steps, the yaw wrapped with a floor modulo),
one loop per vehicle instead of a dozen array operations: for the few egos of an environment step
the array overhead was most of the cost. The tangent of the wheel angle is taken by the caller with
numpy (numba's `math.tan` rounds differently from numpy's).
"""
from __future__ import annotations

import math

import numba
import numpy as np

_EPS = float(np.finfo(np.float64).eps)


@numba.njit(cache=True, nogil=True)
def integrate(state, tan_angle, wheelbase_m, dt_s):  # pragma: no cover
    n = state.shape[0]
    out = np.empty((n, 4))
    for b in range(n):
        x, y, yaw, v = state[b, 0], state[b, 1], state[b, 2], state[b, 3]
        curvature = tan_angle[b] / wheelbase_m       # 1/m, counter-clockwise positive
        dist = v * dt_s
        dyaw = curvature * dist
        # chord of the arc: length dist * sinc(dyaw / 2), direction yaw + dyaw / 2
        z = math.pi * (dyaw / (2.0 * math.pi))
        if z == 0.0:
            z = _EPS
        chord = dist * (math.sin(z) / z)
        mid_yaw = yaw + 0.5 * dyaw
        out[b, 0] = x + chord * math.cos(mid_yaw)
        out[b, 1] = y + chord * math.sin(mid_yaw)
        out[b, 2] = (yaw + dyaw + math.pi) % (2.0 * math.pi) - math.pi
        out[b, 3] = v
    return out


@numba.njit(cache=True, nogil=True)
def outcome_codes(dist_to_end_m, progress_m, length_m, deviation_m, collided, dropped, elapsed_s,
                  goal_radius_m, max_deviation_m, budget_speed_m_s, budget_margin_s):  # pragma: no cover
    """Codes of `pml_sumo.driving.outcomes.OUTCOME_BY_CODE`: the highest-precedence rule that holds."""
    n = progress_m.shape[0]
    out = np.zeros(n, np.int8)
    for b in range(n):
        code = 0
        if elapsed_s[b] > length_m[b] / budget_speed_m_s + budget_margin_s:
            code = 1   # timeout
        if dropped[b]:
            code = 2   # dropped
        if dist_to_end_m[b] <= goal_radius_m and progress_m[b] >= length_m[b] - goal_radius_m - max_deviation_m:
            code = 3   # success
        if deviation_m[b] > max_deviation_m:
            code = 4   # off track
        if collided[b]:
            code = 5   # collision
        out[b] = code
    return out


@numba.njit(cache=True, nogil=True)
def judge_rows(rows, centre, progress_m, deviation_m, end_xy, length_m, collided, dropped, start_step, step_index,
               dt_s, deviation_sum_m, deviation_max_m, steps_done, goal_radius_m, max_deviation_m, budget_speed_m_s,
               budget_margin_s):  # pragma: no cover
    """The stepper's per-step bookkeeping and `outcome_codes` of `rows` `(K,)` (fleet row indices;
    centre, progress and deviation per sensed row): adds to the rows' deviation sum, maximum
    (as numpy.maximum) and step count; returns the codes `(K,)` and elapsed times `(K,)`."""
    n = rows.shape[0]
    ends = np.empty(n)
    lengths = np.empty(n)
    flags = np.empty((n, 2), np.bool_)
    elapsed = np.empty(n)
    for k in range(n):
        i = rows[k]
        d = deviation_m[k]
        deviation_sum_m[i] += d
        cur = deviation_max_m[i]
        deviation_max_m[i] = cur if (cur > d or cur != cur) else d   # numpy.maximum(cur, d): NaN, else d on ties
        steps_done[i] += 1
        elapsed[k] = (step_index - start_step[i]) * dt_s
        ends[k] = math.hypot(centre[k, 0] - end_xy[i, 0], centre[k, 1] - end_xy[i, 1])
        lengths[k] = length_m[i]
        flags[k, 0] = collided[i]
        flags[k, 1] = dropped[i]
    codes = outcome_codes(ends, progress_m, lengths, deviation_m, flags[:, 0], flags[:, 1], elapsed, goal_radius_m,
                          max_deviation_m, budget_speed_m_s, budget_margin_s)
    return codes, elapsed
