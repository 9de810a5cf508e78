"""Agents for the evaluation: which are available, and how one is built for a town with its
mask renderer (for agents that need masks).

The renderer is an `EgoView` of the town at the agent's mask size (its `render` takes the
rear-axle states the episode driver holds); the oracle's own view is reused.
"""
from __future__ import annotations

import inspect
import warnings
from dataclasses import replace
from importlib import import_module
from typing import Any, Callable, Sequence

from pml_sumo.agents.base import agent_entry, known_agents, make_agent
from pml_sumo.driving.interface import AGENT_INPUTS, PRIVILEGED_INPUTS, Agent, agent_inputs
from pml_sumo.errors import ConfigError
from pml_sumo.towns.town import Town
from pml_sumo.views.ego_view import EgoView, agent_view_in, episode_renderer

# Agent modules not (yet) in pml_sumo.agents.base.BUILTIN_AGENT_MODULES; imported if present.
OPTIONAL_AGENT_MODULES = ("pml_sumo.agents.pml", "pml_sumo.agents.bc")

_BUILT: dict[tuple[Any, ...], tuple[Any, Callable | None]] = {}


def import_agent_modules(extra: Sequence[str] = ()) -> None:
    """Import the optional built-in agent modules that exist, and every module in `extra`."""
    for name in OPTIONAL_AGENT_MODULES:
        try:
            import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:
                raise
    for name in extra:
        try:
            import_module(name)
        except ImportError as exc:
            raise ConfigError(f"cannot import agent module {name!r}: {exc}") from exc


def available_agents(requested: Sequence[str], town: Town, explicit: bool,
                     options: dict[str, dict[str, Any]] | None = None) -> list[str]:
    """The requested agents that are registered and can be built for `town`.

    explicit: the user named these agents, so an unknown or unbuildable one is a ConfigError;
    otherwise (the default set) it is skipped with a warning.
    """
    known = known_agents()
    out = []
    for name in requested:
        if name not in known:
            if explicit:
                raise ConfigError(f"unknown agent {name!r}; registered agents: {', '.join(known)}")
            warnings.warn(f"agent {name!r} is not registered yet; skipping it "
                          f"(registered: {', '.join(known)})", stacklevel=2)
            continue
        try:
            build_agent(name, town, (options or {}).get(name, {}))
        except Exception as exc:  # any failure to build means the agent cannot run here
            if explicit:
                raise ConfigError(f"agent {name!r} cannot be built for town {town.name!r}: "
                                  f"{type(exc).__name__}: {exc}") from exc
            warnings.warn(f"agent {name!r} cannot be built ({type(exc).__name__}: {exc}); "
                          "skipping it", stacklevel=2)
            continue
        out.append(name)
    return out


def build_agent(name: str, town: Town, options: dict[str, Any] | None = None
                ) -> tuple[Any, Callable | None]:
    """`(agent, renderer)` for `town`, cached per process; renderer is None without masks."""
    options = dict(options or {})
    key = (name, str(town.net_path), tuple(sorted(options.items())))
    if key not in _BUILT:
        factory = agent_entry(name).factory
        kwargs = dict(options)
        if _accepts(factory, "town") and "town" not in kwargs:
            kwargs["town"] = town
        agent = make_agent(name, **kwargs)
        _BUILT[key] = (agent, mask_renderer_for(agent, town) if agent.needs_masks else None)
    return _BUILT[key]


def agent_inputs_of(name: str, town: Town | None = None) -> frozenset[str]:
    """The inputs agent `name` declares (built once for `town`, default `village`, to ask it)."""
    from pml_sumo.towns.town import load_town

    agent, _ = build_agent(name, town if town is not None else load_town("village"), {})
    return agent_inputs(agent)


def inputs_label(inputs: frozenset[str]) -> str:
    """'mask + speed + command', privileged inputs last and marked: 'speed + map (privileged)'."""
    names = [i for i in AGENT_INPUTS if i in inputs]
    privileged = [i for i in names if i in PRIVILEGED_INPUTS]
    return " + ".join(names) + (f" (privileged: {', '.join(privileged)})" if privileged else "")


def mask_renderer_for(agent: Agent, town: Town) -> Callable:
    """The episode-driver renderer an agent's masks come from: the agent's own camera
    (`ego_view`, its training camera) in this town if it keeps one, else a default ego view of
    the agent's `mask_size_px` (and `markings`)."""
    return episode_renderer(agent_view_in(agent, town))


def camera_moved_renderer(agent: Agent, town: Town, height_delta_m: float = 0.0, pitch_delta_deg: float = 0.0,
                          vehicles: bool = False) -> Callable:
    """The agent's renderer with its camera raised by `height_delta_m` and pitched further down by
    `pitch_delta_deg` (the agent itself keeps its training camera: a camera-mismatch perturbation);
    vehicles: it also draws the traffic boxes it is given (`EgoView(vehicles=True)`)."""
    view = agent_view_in(agent, town)
    cam = view.camera_config
    moved = replace(cam, height_m=cam.height_m + height_delta_m, pitch_deg=cam.pitch_deg + pitch_delta_deg)
    return episode_renderer(EgoView(town, image_size_px=cam.width_px, camera=moved, markings=view.markings,
                                    vehicles=vehicles, mount_forward_m=cam.forward_offset_m))


def agent_takes(name: str, param: str) -> bool:
    """Whether the registered agent `name`'s factory takes the keyword `param` (e.g. 'device')."""
    return _accepts(agent_entry(name).factory, param)


def _accepts(factory: Callable, param: str) -> bool:
    try:
        return param in inspect.signature(factory).parameters
    except (TypeError, ValueError):
        return False


def clear_cache() -> None:
    _BUILT.clear()
