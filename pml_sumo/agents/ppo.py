"""`ppo`: the reinforcement-learning baseline, a PPO policy trained on the toolkit's vector environment.

Trained by `pml-sumo train-ppo` (stable-baselines3) on `pml_sumo/LaneKeepingVector-v0` with the
inputs of `pml` and `bc`: the front-camera mask, the speedometer and the navigator's command. The
shipped actor is plain torch loaded from safetensors (stable-baselines3 is not needed to drive);
it steers with the policy's mean, clipped to [-1, 1]. Stateless.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch

from pml_sumo.agents.base import AgentBase, Observation, register_agent
from pml_sumo.agents.mask_input import mask_batch
from pml_sumo.driving.interface import command_index
from pml_sumo.errors import ConfigError
from pml_sumo.models.checkpoint import load_checkpoint
from pml_sumo.models.loading import checkpoint_dir
from pml_sumo.models.ppo_net import PPO_MODEL_TYPE, PpoActor, build_ppo_actor
from pml_sumo.views.ego_view import camera_from_card


class PPOAgent(AgentBase):
    """Steering `(B,)` = clip(actor(mask, speed, command), -1, 1)."""

    inputs = frozenset({"mask", "speed", "command"})

    def __init__(self, actor: PpoActor, card: dict[str, Any] | None = None) -> None:
        self.actor = actor.eval()
        self.card = card or {}
        self.image_size_px = int(actor.config.image_size_px)
        self.mask_size_px = self.image_size_px
        self.ego_view = camera_from_card(self.card, self.image_size_px)

    def act(self, obs: Observation) -> np.ndarray:
        if obs.speed_m_s is None:   # the driver's `restricted` fills the speedometer in
            raise ConfigError("the ppo agent needs the speedometer (obs.speed_m_s); pass the observation "
                              "through pml_sumo.driving.interface.restricted")
        speed = np.asarray(obs.speed_m_s, dtype=np.float32)
        with torch.inference_mode():
            x = mask_batch(obs, self.image_size_px, "ppo")
            command = torch.tensor([command_index(c) for c in obs.commands], dtype=torch.int64)
            out = self.actor(x, torch.from_numpy(speed.reshape(-1)), command).numpy()
        return np.clip(out.astype(float), -1.0, 1.0)


def load_ppo_actor(model_dir: str | Path) -> tuple[PpoActor, dict[str, Any]]:
    """The actor of a `train-ppo` run's OUT/model (or the shipped `ppo`), checked against its card."""
    model, card = load_checkpoint(checkpoint_dir(model_dir, "ppo:model_dir", kind_prefix="ppo"), PPO_MODEL_TYPE,
                                  build_ppo_actor)
    return model, card


def make_ppo(model_dir: str | Path = "ppo", actor: PpoActor | None = None) -> PPOAgent:
    """The PPO agent with a checkpoint (default: shipped), built without a town."""
    if actor is not None:
        return PPOAgent(actor)
    model, card = load_ppo_actor(model_dir)
    return PPOAgent(model, card)


register_agent("ppo", make_ppo, "PPO (stable-baselines3) trained on the vector Gym env over the procedural "
               "training networks and highway; mask + speed + command, as pml and bc")
