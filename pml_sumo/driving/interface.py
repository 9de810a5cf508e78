"""The contract between the driver and an agent: the observation batch, the track knowledge it
carries, and the `Agent` protocol with every attribute a driver or evaluation uses.

An agent steers a batch of `B` egos: `reset(n_egos)` at the start of a session, then
`act(observation) -> (B,)` steering in [-1, 1] (negative = left) every step. Rows whose `active`
flag is False belong to egos whose episode is over: their steering is ignored.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

from pml_sumo.driving.dynamics import BicycleConfig
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.errors import ConfigError

if TYPE_CHECKING:
    from pml_sumo.views.ego_view import EgoView

DEFAULT_MASK_SIZE_PX = 64


@dataclass(frozen=True, eq=False)
class TrackInfo:
    """Privileged knowledge of one ego's track (for MP, oracles and data collection)."""

    path: ReferencePath
    track_id: str = ""
    variant_index: int = 0
    route_command: str | None = None
    lane_ids: tuple[str, ...] = ()


@dataclass(frozen=True, eq=False)
class Observation:
    """What every agent sees at one step, batched over `B` egos.

    states: `(B, 4)` bicycle states (x_m, y_m of the rear axle, yaw_rad, speed_m_s).
    z_m: `(B,)` elevation reported by SUMO. progress_m, deviation_m: `(B,)` of the vehicle centre
    along / from its track's reference (privileged). active: `(B,)` bool.
    masks: `(B, H, W)` uint8 ego-view road masks (0..255), only for agents that need them.
    """

    time_s: float
    dt_s: float
    states: np.ndarray
    z_m: np.ndarray
    progress_m: np.ndarray
    deviation_m: np.ndarray
    active: np.ndarray
    tracks: tuple[TrackInfo, ...]
    bicycle: BicycleConfig
    masks: np.ndarray | None = None

    @property
    def n_egos(self) -> int:
        return int(self.states.shape[0])

    def select(self, rows: slice | np.ndarray) -> Observation:
        """The observation of egos `rows` alone (a slice keeps the arrays as views)."""
        tracks = self.tracks[rows] if isinstance(rows, slice) else tuple(self.tracks[i] for i in rows)
        return replace(self, states=self.states[rows], z_m=self.z_m[rows], progress_m=self.progress_m[rows],
                       deviation_m=self.deviation_m[rows], active=self.active[rows], tracks=tracks,
                       masks=None if self.masks is None else self.masks[rows])


@runtime_checkable
class Agent(Protocol):
    """A steering policy over a batch of egos.

    needs_masks: the driver renders ego-view road masks for it. ego_view: the `EgoView` its masks
    must come from (its training camera), or None for a default view of `mask_size_px` pixels,
    with lane markings drawn when `markings`. Subclass `AgentBase` for these defaults.
    """

    needs_masks: bool
    ego_view: EgoView | None
    mask_size_px: int
    markings: bool

    def reset(self, n_egos: int) -> None:
        """Forget all per-episode memory; the next observations hold `n_egos` rows."""

    def act(self, observation: Observation) -> np.ndarray:
        """Steering `(B,)` in [-1, 1] for every row (values for inactive rows are ignored)."""


class AgentBase:
    """Defaults of the `Agent` attributes: no masks, the default ego view, no memory."""

    needs_masks: bool = False
    ego_view: EgoView | None = None
    mask_size_px: int = DEFAULT_MASK_SIZE_PX
    markings: bool = False

    def reset(self, n_egos: int) -> None:
        """Nothing to forget."""


def check_steering(steering: np.ndarray, n_egos: int, agent_name: str = "agent") -> np.ndarray:
    """Validate an agent's output: `(n_egos,)` finite values in [-1, 1]; returns float64 copy."""
    out = np.asarray(steering, dtype=float)
    if out.shape != (n_egos,):
        raise ConfigError(f"{agent_name} returned steering of shape {out.shape}, "
                          f"expected ({n_egos},)")
    bad = ~np.isfinite(out) | (np.abs(out) > 1.0)
    if np.any(bad):
        raise ConfigError(f"{agent_name} returned steering outside [-1, 1] or non-finite: "
                          f"{out[bad][:5]}")
    return out.copy()
