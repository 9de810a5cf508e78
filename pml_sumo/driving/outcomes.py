"""What an episode is and how it ends: the task of one ego, the outcome rules (pure), its result.

Outcome of an ego, checked every step in this order:
1. `collision`: SUMO reports the ego in a collision;
2. `off_track`: deviation from the reference centreline above `max_deviation_m` (2.0 m);
3. `success`: vehicle centre within `goal_radius_m` (5 m) of the track's end, with progress
   within `goal_radius_m + max_deviation_m` of the end (so a loop passing near its end early
   does not count);
4. `dropped`: SUMO no longer has the vehicle (e.g. it arrived off its route) or refused a move;
5. `timeout`: elapsed time above the budget = length at 10 km/h + 10 s.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

import numpy as np

from pml_sumo.driving.reference import ReferencePath
from pml_sumo.errors import ConfigError

DEFAULT_SPEED_M_S = 30.0 / 3.6


class Outcome(str, Enum):
    ONGOING = ""
    SUCCESS = "success"
    COLLISION = "collision"
    OFF_TRACK = "off_track"
    DROPPED = "dropped"
    TIMEOUT = "timeout"


@dataclass(frozen=True)
class OutcomeRules:
    """Thresholds of the outcome rules; the time budget is length / budget_speed + margin."""

    goal_radius_m: float = 5.0
    max_deviation_m: float = 2.0
    budget_speed_m_s: float = 10.0 / 3.6
    budget_margin_s: float = 10.0

    def __post_init__(self) -> None:
        for name in ("goal_radius_m", "max_deviation_m", "budget_speed_m_s"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0.0):
                raise ConfigError(f"{name} must be positive and finite, got {v!r}")
        if not (math.isfinite(self.budget_margin_s) and self.budget_margin_s >= 0.0):
            raise ConfigError(f"budget_margin_s must be >= 0, got {self.budget_margin_s!r}")

    def time_budget_s(self, length_m: np.ndarray | float) -> np.ndarray:
        return np.asarray(length_m, dtype=float) / self.budget_speed_m_s + self.budget_margin_s


def judge_outcomes(*, dist_to_end_m: np.ndarray, progress_m: np.ndarray, length_m: np.ndarray,
                   deviation_m: np.ndarray, collided: np.ndarray, dropped: np.ndarray,
                   elapsed_s: np.ndarray, rules: OutcomeRules) -> np.ndarray:
    """Outcome of each ego `(B,)` (object array of `Outcome`; ONGOING where none applies)."""
    return outcomes_of_codes(outcome_codes(
        dist_to_end_m=dist_to_end_m, progress_m=progress_m, length_m=length_m, deviation_m=deviation_m,
        collided=collided, dropped=dropped, elapsed_s=elapsed_s, rules=rules))


# `outcome_codes` values: 0 ongoing, then the rules from the lowest precedence up
OUTCOME_BY_CODE = (Outcome.ONGOING, Outcome.TIMEOUT, Outcome.DROPPED, Outcome.SUCCESS, Outcome.OFF_TRACK,
                   Outcome.COLLISION)
_OUTCOME_BY_CODE = np.empty(len(OUTCOME_BY_CODE), dtype=object)
_OUTCOME_BY_CODE[:] = OUTCOME_BY_CODE


def outcome_codes(*, dist_to_end_m: np.ndarray, progress_m: np.ndarray, length_m: np.ndarray,
                  deviation_m: np.ndarray, collided: np.ndarray, dropped: np.ndarray,
                  elapsed_s: np.ndarray, rules: OutcomeRules) -> np.ndarray:
    """`judge_outcomes` as int8 codes `(B,)`: index into `OUTCOME_BY_CODE` (0 = ongoing). (The
    stepper judges its egos with the same rules in `_step_kernels.outcome_codes`.)"""
    out = np.zeros(np.shape(progress_m), dtype=np.int8)
    at_goal = ((np.asarray(dist_to_end_m) <= rules.goal_radius_m)
               & (np.asarray(progress_m) >= np.asarray(length_m) - rules.goal_radius_m
                  - rules.max_deviation_m))
    conditions = (np.asarray(elapsed_s) > rules.time_budget_s(length_m), np.asarray(dropped, dtype=bool), at_goal,
                  np.asarray(deviation_m) > rules.max_deviation_m, np.asarray(collided, dtype=bool))
    for code, cond in enumerate(conditions, start=1):  # lowest precedence first; later ones overwrite
        out[cond] = code
    return out


def outcomes_of_codes(codes: np.ndarray) -> np.ndarray:
    """Object array of `Outcome` for `outcome_codes` values."""
    return _OUTCOME_BY_CODE[np.asarray(codes, dtype=np.intp)]


@dataclass(frozen=True, eq=False)
class EgoTask:
    """One episode for one ego: its reference path, route, start lane and speed.

    The vehicle centre starts at the path's first point, heading along it (or `start_yaw_rad`),
    then moved `start_lateral_offset_m` to the left (negative: right) and turned by
    `start_heading_error_rad` (counter-clockwise): an imperfect start. speed_limits_m_s: the
    requested speed `(N,)` at each path vertex (a speed profile); None: `speed_m_s` throughout.
    """

    ego_id: str
    path: ReferencePath
    route_edges: tuple[str, ...]
    start_lane_id: str
    speed_m_s: float = DEFAULT_SPEED_M_S
    track_id: str = ""
    variant_index: int = 0
    route_command: str | None = None
    lane_ids: tuple[str, ...] = ()
    start_yaw_rad: float | None = None
    start_lateral_offset_m: float = 0.0
    start_heading_error_rad: float = 0.0
    speed_limits_m_s: np.ndarray | None = None
    junction_commands: tuple[tuple[float, str], ...] = ()   # (arc length m, command) for the navigator

    def __post_init__(self) -> None:
        if not (math.isfinite(self.speed_m_s) and 0.0 < self.speed_m_s <= 70.0):
            raise ConfigError(f"ego {self.ego_id!r}: speed_m_s must be in (0, 70], "
                              f"got {self.speed_m_s!r}")
        if not (math.isfinite(self.start_lateral_offset_m) and abs(self.start_lateral_offset_m) <= 5.0):
            raise ConfigError(f"ego {self.ego_id!r}: start_lateral_offset_m must be within +-5 m, "
                              f"got {self.start_lateral_offset_m!r}")
        if not (math.isfinite(self.start_heading_error_rad) and abs(self.start_heading_error_rad) <= 0.5):
            raise ConfigError(f"ego {self.ego_id!r}: start_heading_error_rad must be within "
                              f"+-0.5 rad, got {self.start_heading_error_rad!r}")
        lim = self.speed_limits_m_s
        if lim is not None and (np.shape(lim) != self.path.s_m.shape or not np.all(np.isfinite(lim))
                                or np.any(np.asarray(lim) <= 0.0)):
            raise ConfigError(f"ego {self.ego_id!r}: speed_limits_m_s must be positive, one per "
                              f"path vertex {self.path.s_m.shape}, got shape {np.shape(lim)}")

    def start_pose(self) -> tuple[np.ndarray, float]:
        """Vehicle centre `(2,)` and yaw at the start, with the start errors applied."""
        yaw = float(self.path.heading_rad[0] if self.start_yaw_rad is None else self.start_yaw_rad)
        left = np.array([-math.sin(yaw), math.cos(yaw)])
        centre = self.path.xyz_m[0, :2] + self.start_lateral_offset_m * left
        return centre, yaw + self.start_heading_error_rad

    def speed_at(self, progress_m: float) -> float:
        """The requested speed at arc length `progress_m`."""
        if self.speed_limits_m_s is None:
            return self.speed_m_s
        return float(np.interp(progress_m, self.path.s_m, self.speed_limits_m_s))


@dataclass(frozen=True)
class EpisodeResult:
    """How one ego's episode ended; deviations are over all its recorded steps."""

    ego_id: str
    track_id: str
    variant_index: int
    outcome: str
    reason: str
    duration_s: float
    n_steps: int
    progress_m: float
    length_m: float
    mean_deviation_m: float
    max_deviation_m: float
    speed_m_s: float

    @property
    def success(self) -> bool:
        return self.outcome == Outcome.SUCCESS.value


def outcome_array(shape: tuple[int, ...]) -> np.ndarray:
    out = np.empty(shape, dtype=object)
    out.fill(Outcome.ONGOING)  # np.full would split the str-enum into characters
    return out



def outcome_reason(outcome: Outcome, deviation_m: float, elapsed_s: float, length_m: float,
            rules: OutcomeRules) -> str:
    if outcome is Outcome.SUCCESS:
        return f"reached the end of the track at t={elapsed_s:.1f} s"
    if outcome is Outcome.OFF_TRACK:
        return (f"deviation {deviation_m:.2f} m exceeded {rules.max_deviation_m} m "
                f"at t={elapsed_s:.1f} s")
    if outcome is Outcome.COLLISION:
        return f"collision reported by SUMO at t={elapsed_s:.1f} s"
    if outcome is Outcome.DROPPED:
        return f"SUMO dropped the vehicle (or refused to move it) at t={elapsed_s:.1f} s"
    return f"time budget {float(rules.time_budget_s(length_m)):.1f} s used up at t={elapsed_s:.1f} s"
