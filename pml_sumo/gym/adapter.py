"""The shipped agents (`mp`, `pml`, `bc`, ...) acting in the environments.

`AgentController(agent)(env) -> action`: the agent acts on the environment's privileged driver
`Observation` (states, reference paths, progress), with masks from the agent's own ego view (its
training camera, e.g. the shipped forward model's 64 px view) when it needs them. The action has
the env's action shape: `(1,)` for `LaneKeeping-v0`, `(num_envs, 1)` for the vector env.

    controller = AgentController(make_agent("mp"))
    obs, info = env.reset(seed=0)
    controller.reset(env)
    while not done:
        obs, reward, terminated, truncated, info = env.step(controller(env))
"""
from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from pml_sumo.driving.interface import Agent, agent_inputs, check_steering, restricted
from pml_sumo.errors import ConfigError
from pml_sumo.gym.env import LaneKeepingEnv
from pml_sumo.views.ego_view import EgoView, agent_view_in


class AgentController:
    """Steers an environment's egos with a `pml_sumo` agent."""

    def __init__(self, agent: Agent) -> None:
        if not isinstance(agent, Agent):
            raise ConfigError(f"{type(agent).__name__} is not an agent (needs_masks / reset / act)")
        self.agent = agent
        self._views: dict[str, EgoView] = {}

    def reset(self, env: Any) -> None:
        """Call after the env's `reset`: the agent forgets its memory."""
        self.agent.reset(_core(env).n)

    def _view(self, core: Any) -> EgoView:
        town = core.town
        if town not in self._views:
            self._views[town] = agent_view_in(self.agent, core.sampler.towns[town])
        return self._views[town]

    def observation(self, env: Any):
        """The agent's `Observation` of the env now (masks from the agent's view if it needs them)."""
        core = _core(env)
        obs = core.agent_observation()
        if self.agent.needs_masks:
            rows = np.flatnonzero(obs.active)
            view = self._view(core)
            masks = np.zeros((obs.n_egos,) + view.shape, dtype=np.uint8)
            if len(rows):
                masks[rows] = view.render(obs.states[rows])
            obs = replace(obs, masks=masks)
        return obs

    def __call__(self, env: Any) -> np.ndarray:
        core = _core(env)
        obs = restricted(self.observation(env), agent_inputs(self.agent))
        steering = check_steering(self.agent.act(obs), core.n, type(self.agent).__name__)
        action = steering.astype(np.float32)[:, None]  # (B, 1)
        return action[0] if _is_single(env) else action


def _core(env: Any) -> Any:
    core = getattr(getattr(env, "unwrapped", env), "core", None)
    if core is None:
        raise ConfigError(f"{type(env).__name__} is not a pml_sumo environment (it has no driving core)")
    return core


def _is_single(env: Any) -> bool:
    return isinstance(getattr(env, "unwrapped", env), LaneKeepingEnv)
