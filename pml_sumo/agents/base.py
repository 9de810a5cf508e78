"""The agent interface, the observation batch it receives, and the registry of agents by name.

An agent steers a batch of `B` egos: `reset(n_egos)` at the start of a session, then
`act(observation) -> (B,)` steering in [-1, 1] (negative = left) every step. Agents declare
`needs_masks`; the driver then renders ego-view road masks for them. Rows whose `active` flag is
False belong to egos whose episode is over: their steering is ignored.

Built-in agents are listed in `BUILTIN_AGENT_MODULES` (imported on first use, so heavy packages
load only when needed); each module calls `register_agent` for its agents.
"""
from __future__ import annotations

from dataclasses import dataclass
from importlib import import_module
from typing import Any, Callable, Protocol, runtime_checkable

import numpy as np

from pml_sumo.dynamics import BicycleConfig
from pml_sumo.errors import ConfigError
from pml_sumo.reference import ReferencePath

BUILTIN_AGENT_MODULES = [
    "pml_sumo.agents.mp",
    "pml_sumo.agents.pml",
    "pml_sumo.agents.bc",
]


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


@runtime_checkable
class Agent(Protocol):
    """A steering policy over a batch of egos."""

    needs_masks: bool

    def reset(self, n_egos: int) -> None:
        """Forget all per-episode memory; the next observations hold `n_egos` rows."""

    def act(self, observation: Observation) -> np.ndarray:
        """Steering `(B,)` in [-1, 1] for every row (values for inactive rows are ignored)."""


AgentFactory = Callable[..., Agent]


@dataclass(frozen=True)
class AgentEntry:
    """A registered agent: its factory and how the contract test builds a cheap instance."""

    name: str
    factory: AgentFactory
    description: str
    contract_kwargs: Callable[[], dict[str, Any]] | None = None


_REGISTRY: dict[str, AgentEntry] = {}
_builtins_loaded = False


def register_agent(name: str, factory: AgentFactory, description: str = "", *,
                   contract_kwargs: Callable[[], dict[str, Any]] | None = None,
                   replace: bool = False) -> None:
    """Register `factory(**kwargs) -> Agent` under `name`.

    contract_kwargs: returns keyword arguments for a small, fast instance used by the contract test
    (e.g. a tiny untrained model); None means the factory's defaults.
    """
    if not name or not name.replace("-", "").replace("_", "").isalnum():
        raise ConfigError(f"agent names are non-empty letters, digits, '-' or '_', got {name!r}")
    if name in _REGISTRY and not replace and _REGISTRY[name].factory is not factory:
        raise ConfigError(f"agent {name!r} is already registered")
    _REGISTRY[name] = AgentEntry(name, factory, description, contract_kwargs)


def _load_builtins() -> None:
    global _builtins_loaded
    if not _builtins_loaded:
        _builtins_loaded = True
        for module in BUILTIN_AGENT_MODULES:
            import_module(module)


def known_agents() -> list[str]:
    """Names of all registered agents, sorted."""
    _load_builtins()
    return sorted(_REGISTRY)


def agent_entry(name: str) -> AgentEntry:
    """The registry entry for `name`; ConfigError listing the known names otherwise."""
    _load_builtins()
    try:
        return _REGISTRY[name]
    except KeyError:
        raise ConfigError(
            f"unknown agent {name!r}; known agents: {', '.join(sorted(_REGISTRY)) or 'none'}"
        ) from None


def make_agent(name: str, **kwargs: Any) -> Agent:
    """Build the agent registered as `name` with `kwargs`."""
    agent = agent_entry(name).factory(**kwargs)
    if not isinstance(agent, Agent):
        raise ConfigError(f"the factory for agent {name!r} returned {type(agent).__name__}, "
                          "which lacks needs_masks / reset / act")
    return agent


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


def config_from_kwargs(config_cls: type, kwargs: dict[str, Any]) -> Any:
    """Build a dataclass config from keyword arguments; unknown keys are a ConfigError."""
    from dataclasses import fields

    valid = {f.name for f in fields(config_cls)}
    unknown = sorted(set(kwargs) - valid)
    if unknown:
        raise ConfigError(f"unknown {config_cls.__name__} option(s) {unknown}; "
                          f"valid: {sorted(valid)}")
    return config_cls(**kwargs)
