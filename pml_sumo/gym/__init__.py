"""Gymnasium environments of the toolkit; importing this package registers them:

- `pml_sumo/LaneKeeping-v0` (`pml_sumo.gym.env.LaneKeepingEnv`): one ego, `gymnasium.make`;
  `gymnasium.make_vec(..., vectorization_mode="vector_entry_point")` gives the native vector env.
- `pml_sumo/LaneKeepingVector-v0` (`pml_sumo.gym.vector_env.LaneKeepingVectorEnv`): `num_envs`
  egos in one SUMO session, `gymnasium.make_vec("pml_sumo/LaneKeepingVector-v0", num_envs=64)`.

See docs/gym.md for spaces, reward, options and the agent adapter.
"""
from __future__ import annotations

import gymnasium

from pml_sumo.gym.adapter import AgentController
from pml_sumo.gym.config import LaneKeepingConfig, RewardConfig, config_from
from pml_sumo.gym.env import LaneKeepingEnv
from pml_sumo.gym.vector_env import LaneKeepingVectorEnv

__all__ = ["ENV_ID", "VECTOR_ENV_ID", "AgentController", "LaneKeepingConfig", "LaneKeepingEnv",
           "LaneKeepingVectorEnv", "RewardConfig", "config_from", "register_envs"]

ENV_ID = "pml_sumo/LaneKeeping-v0"
VECTOR_ENV_ID = "pml_sumo/LaneKeepingVector-v0"
_VECTOR = "pml_sumo.gym.vector_env:LaneKeepingVectorEnv"


def register_envs() -> None:
    """Register both environment ids with Gymnasium (idempotent)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="pml_sumo.gym.env:LaneKeepingEnv",
                           vector_entry_point=_VECTOR)
    if VECTOR_ENV_ID not in gymnasium.registry:
        gymnasium.register(id=VECTOR_ENV_ID, entry_point=None, vector_entry_point=_VECTOR)


register_envs()
