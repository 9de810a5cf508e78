"""The contract between the driver and an agent: the observation batch, the track knowledge it
carries, the inputs an agent may declare, and the `Agent` protocol with every attribute a driver or
evaluation uses.

An agent steers a batch of `B` egos: `reset(n_egos)` at the start of a session, then
`act(observation) -> (B,)` steering in [-1, 1] (negative = left) every step. Rows whose `active`
flag is False belong to egos whose episode is over: their steering is ignored.

Every agent declares its `inputs` from `AGENT_INPUTS`; the driver hands it `restricted(obs,
inputs)`: what it did not declare is `Withheld` (any use raises `UndeclaredInputError`). `mask`
(its ego view), `speed` (its speedometer) and `command` (a navigator's follow / left / straight /
right, `navigator_commands`) are what a camera agent sees; `map` (route, exact pose, progress,
deviation, lane ids) and `simulator` (exact imagination) are privileged.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

from pml_sumo.driving.dynamics import BicycleConfig
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.errors import ConfigError, UndeclaredInputError

if TYPE_CHECKING:
    from pml_sumo.views.ego_view import EgoView

DEFAULT_MASK_SIZE_PX = 64

AGENT_INPUTS = ("mask", "speed", "command", "map", "simulator")
PRIVILEGED_INPUTS = frozenset({"map", "simulator"})
CAMERA_INPUTS = frozenset({"mask", "speed", "command"})
COMMANDS = ("follow", "left", "right", "straight")   # their index is the command's integer code
# the navigator issues a junction's command this far before the junction lane begins, and holds it
# this far past that point (CARLA's CoRL2017 planner issues its commands some 20-30 m ahead)
COMMAND_ISSUE_M = 25.0
COMMAND_HOLD_M = 25.0
# observation fields that only the privileged `map` input reveals
MAP_FIELDS = ("states", "z_m", "progress_m", "deviation_m", "tracks")


def command_index(command: str | None) -> int:
    """The integer code of a navigator's command (None or 'follow': 0, follow the lane)."""
    if command is None:
        return 0
    try:
        return COMMANDS.index(command)
    except ValueError:
        raise ConfigError(f"command {command!r} is not one of {list(COMMANDS)}") from None


def check_inputs(inputs: object, who: str = "agent") -> frozenset[str]:
    """`inputs` as a frozenset of names from `AGENT_INPUTS`; ConfigError naming the bad ones."""
    if isinstance(inputs, str) or not hasattr(inputs, "__iter__"):
        raise ConfigError(f"{who} inputs must be a set of names from {list(AGENT_INPUTS)}, got {inputs!r}")
    out = frozenset(inputs)
    unknown = sorted(str(i) for i in out - set(AGENT_INPUTS))
    if unknown:
        raise ConfigError(f"{who} declares unknown input(s) {unknown}; valid: {list(AGENT_INPUTS)}")
    return out


class Withheld:
    """Stands in for an observation field the agent did not declare: any use of it raises
    `UndeclaredInputError` naming the field, the input it belongs to and what the agent declared."""

    __slots__ = ("field", "input", "declared")

    def __init__(self, field: str, input_name: str, declared: frozenset[str]) -> None:
        object.__setattr__(self, "field", field)
        object.__setattr__(self, "input", input_name)
        object.__setattr__(self, "declared", declared)

    def _refuse(self, *args: object, **kwargs: object) -> None:
        raise UndeclaredInputError(
            f"observation.{self.field} belongs to input {self.input!r}, which this agent does not declare "
            f"(it declares {sorted(self.declared)}; add {self.input!r} to its `inputs` if it may read it)")

    def __getattr__(self, name: str) -> None:
        self._refuse()

    __getitem__ = __len__ = __iter__ = __array__ = __float__ = __int__ = __bool__ = _refuse

    def __repr__(self) -> str:
        return f"Withheld({self.field!r}, input {self.input!r})"


def _rows_of(value: object, rows: slice | np.ndarray) -> object:
    return value if isinstance(value, Withheld) else value[rows]  # type: ignore[index]


@dataclass(frozen=True, eq=False)
class TrackInfo:
    """Privileged knowledge of one ego's track (for MP, oracles and data collection)."""

    path: ReferencePath
    track_id: str = ""
    variant_index: int = 0
    route_command: str | None = None
    lane_ids: tuple[str, ...] = ()
    junction_commands: tuple[tuple[float, str], ...] = ()   # (arc length m, 'left' | 'straight' | 'right')


@dataclass(frozen=True, eq=False)
class Observation:
    """What the driver knows at one step, batched over `B` egos; an agent gets `restricted` to its inputs.

    states: `(B, 4)` bicycle states (x_m, y_m of the rear axle, yaw_rad, speed_m_s). z_m: `(B,)`
    elevation reported by SUMO. progress_m, deviation_m: `(B,)` of the vehicle centre along / from
    its track's reference. tracks: each ego's `TrackInfo`. (These five are the privileged `map`.)
    active: `(B,)` bool. masks: `(B, H, W)` uint8 ego-view road masks (input `mask`).
    speed_m_s: `(B,)` the speedometer (input `speed`; default: the states' speed). commands: `(B,)`
    the navigator's command per ego (input `command`; default: `navigator_commands`). bicycle: the
    ego's own vehicle, known to every agent.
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
    speed_m_s: np.ndarray | None = None
    commands: tuple[str, ...] | None = None

    @property
    def n_egos(self) -> int:
        return int(np.asarray(self.active).shape[0])

    def select(self, rows: slice | np.ndarray) -> Observation:
        """The observation of egos `rows` alone (a slice keeps the arrays as views)."""
        if isinstance(self.tracks, Withheld):
            tracks: object = self.tracks
        else:
            tracks = self.tracks[rows] if isinstance(rows, slice) else tuple(self.tracks[i] for i in rows)
        commands = None if self.commands is None else (
            self.commands[rows] if isinstance(rows, slice) else tuple(self.commands[i] for i in rows))
        return replace(self, states=_rows_of(self.states, rows), z_m=_rows_of(self.z_m, rows),
                       progress_m=_rows_of(self.progress_m, rows), deviation_m=_rows_of(self.deviation_m, rows),
                       active=self.active[rows], tracks=tracks,
                       masks=None if self.masks is None else _rows_of(self.masks, rows),
                       speed_m_s=None if self.speed_m_s is None else _rows_of(self.speed_m_s, rows),
                       commands=commands)


def navigator_commands(tracks: tuple[TrackInfo, ...], progress_m: np.ndarray) -> tuple[str, ...]:
    """The navigator's command per ego: a junction's command from `COMMAND_ISSUE_M` before the
    junction lane begins to `COMMAND_HOLD_M` past it (every junction with other exits, 'straight'
    included), 'follow' elsewhere (follow the lane)."""
    out = []
    for info, s in zip(tracks, np.asarray(progress_m, dtype=float)):
        command = "follow"
        for s_c, c in info.junction_commands:
            if s_c - COMMAND_ISSUE_M <= s <= s_c + COMMAND_HOLD_M:
                command = c
                break
        out.append(command)
    return tuple(out)


def restricted(obs: Observation, inputs: frozenset[str]) -> Observation:
    """What an agent with `inputs` may see of `obs`: the speedometer and the navigator's commands
    filled in from the driver's state, every undeclared field `Withheld` (an agent declaring `map`
    sees everything)."""
    speed = obs.speed_m_s if obs.speed_m_s is not None else np.asarray(obs.states)[:, 3].copy()
    commands = obs.commands if obs.commands is not None else navigator_commands(obs.tracks, obs.progress_m)
    full = replace(obs, speed_m_s=speed, commands=commands)
    if "map" in inputs:
        return full if "mask" in inputs or obs.masks is None else replace(full, masks=Withheld("masks", "mask", inputs))
    hidden: dict[str, object] = {f: Withheld(f, "map", inputs) for f in MAP_FIELDS}
    if "mask" not in inputs and obs.masks is not None:
        hidden["masks"] = Withheld("masks", "mask", inputs)
    if "speed" not in inputs:
        hidden["speed_m_s"] = Withheld("speed_m_s", "speed", inputs)
    if "command" not in inputs:
        hidden["commands"] = Withheld("commands", "command", inputs)
    return replace(full, **hidden)


@runtime_checkable
class Agent(Protocol):
    """A steering policy over a batch of egos.

    inputs: what it reads, names from `AGENT_INPUTS` (the driver withholds the rest). needs_masks:
    the driver renders ego-view road masks for it ('mask' in inputs). ego_view: the `EgoView` its
    masks must come from (its training camera), or None for a default view of `mask_size_px`
    pixels, with lane markings drawn when `markings`. Subclass `AgentBase` for these defaults.
    """

    inputs: frozenset[str]
    needs_masks: bool
    ego_view: EgoView | None
    mask_size_px: int
    markings: bool

    def reset(self, n_egos: int) -> None:
        """Forget all per-episode memory; the next observations hold `n_egos` rows."""

    def act(self, observation: Observation) -> np.ndarray:
        """Steering `(B,)` in [-1, 1] for every row (values for inactive rows are ignored)."""


class AgentBase:
    """Defaults of the `Agent` attributes: the default ego view, no memory; `inputs` None reads as
    the older contract (speed and command, and masks where `needs_masks` is set True): set
    `inputs` to declare what the agent reads."""

    inputs: frozenset[str] | None = None
    ego_view: EgoView | None = None
    mask_size_px: int = DEFAULT_MASK_SIZE_PX
    markings: bool = False

    @property
    def needs_masks(self) -> bool:
        return "mask" in agent_inputs(self)

    def reset(self, n_egos: int) -> None:
        """Nothing to forget."""


def agent_inputs(agent: object) -> frozenset[str]:
    """The inputs `agent` declares (checked); an agent of the older contract without `inputs`
    reads its masks (if it needs them), speed and command, never the map."""
    inputs = getattr(agent, "inputs", None)
    if inputs is None:
        declared = getattr(type(agent), "needs_masks", False)   # AgentBase's own is derived from inputs
        needs = False if isinstance(declared, property) else bool(getattr(agent, "needs_masks", False))
        inputs = {"speed", "command"} | ({"mask"} if needs else set())
    return check_inputs(inputs, type(agent).__name__)


def is_privileged(agent: object) -> bool:
    """Whether the agent reads the map or the simulator."""
    return bool(agent_inputs(agent) & PRIVILEGED_INPUTS)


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
