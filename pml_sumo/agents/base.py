"""The registry of agents by name; the agent interface (from `pml_sumo.driving.interface`).

An agent steers a batch of `B` egos: `reset(n_egos)` at the start of a session, then
`act(observation) -> (B,)` steering in [-1, 1] (negative = left) every step. Agents declare
`needs_masks`; the driver then renders ego-view road masks for them. Rows whose `active` flag is
False belong to egos whose episode is over: their steering is ignored.

Built-in agents are listed in `BUILTIN_AGENT_MODULES` (imported on first use, so heavy packages
load only when needed); each module calls `register_agent` for its agents.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass, fields
from importlib import import_module
from typing import Any, Callable

from pml_sumo.driving.interface import (  # re-exported: the agent contract lives with the driver
    Agent,
    AgentBase,
    Observation,
    TrackInfo,
    check_steering,
)
from pml_sumo.errors import ConfigError

__all__ = ["Agent", "AgentBase", "AgentEntry", "Observation", "TrackInfo", "agent_entry",
           "check_steering", "config_from_kwargs", "known_agents", "make_agent", "register_agent"]

BUILTIN_AGENT_MODULES = [
    "pml_sumo.agents.mp",
    "pml_sumo.agents.pml",
    "pml_sumo.agents.bc",
    "pml_sumo.agents.ppo",
    "pml_sumo.agents.policy",
]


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
# names an agent had before it was renamed (CHANGELOG.md, "Agent names over time") -> its name now;
# a name that now means another agent (such as `pml`) cannot be listed here
RENAMED_AGENTS = {"pml-route": "pml-map", "oracle-pml-route": "oracle-pml-map"}
_warned_renames: set[str] = set()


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
    if name not in _REGISTRY and name in RENAMED_AGENTS:
        new = RENAMED_AGENTS[name]
        if name not in _warned_renames:
            _warned_renames.add(name)
            warnings.warn(f"agent {name!r} is now called {new!r}; the old name will go", FutureWarning, stacklevel=3)
        name = new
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


def config_from_kwargs(config_cls: type, kwargs: dict[str, Any]) -> Any:
    """Build a dataclass config from keyword arguments; unknown keys are a ConfigError."""
    valid = {f.name for f in fields(config_cls)}
    unknown = sorted(set(kwargs) - valid)
    if unknown:
        raise ConfigError(f"unknown {config_cls.__name__} option(s) {unknown}; "
                          f"valid: {sorted(valid)}")
    return config_cls(**kwargs)
