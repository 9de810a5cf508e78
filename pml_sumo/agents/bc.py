"""`bc` and `bc-paper`: the behavioural-cloning baselines, steering straight from the ego-view mask.

The networks are trained on `mp` demonstrations (`pml-sumo collect-demos`, `pml-sumo train-bc`);
they see the same masks as `pml`, rendered with the camera recorded in their card, which
`.ego_view` exposes for the driver. `bc` is command-conditioned (one output branch per navigator
command, as conditional imitation learning; inputs mask and command, as `pml`'s); `bc-paper` the
paper's, mask only. Stateless.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch

from pml_sumo.agents.base import AgentBase, Observation, register_agent
from pml_sumo.agents.mask_input import mask_batch
from pml_sumo.driving.interface import command_index
from pml_sumo.models.loading import load_bc_model, shipped_model_dir
from pml_sumo.views.ego_view import camera_from_card


class BCAgent(AgentBase):
    """Steering `(B,)` = clip(net(mask), -1, 1); masks of another size are area-resampled first."""

    def __init__(self, model: Any, ego_view: Any | None = None, card: dict[str, Any] | None = None) -> None:
        self.model = model.eval()
        self.branched = int(getattr(model.config, "commands", 0)) > 0
        self.inputs = frozenset({"mask", "speed", "command"} if self.branched else {"mask"})
        self.ego_view = ego_view  # the EgoView whose masks this agent expects (camera of its training data)
        self.card = card or {}
        self.image_size_px = int(model.config.image_size_px)
        self.mask_size_px = self.image_size_px

    def reset(self, n_egos: int) -> None:
        """Nothing to forget: the policy is a function of the current mask."""

    def act(self, obs: Observation) -> np.ndarray:
        with torch.inference_mode():
            x = mask_batch(obs, self.image_size_px, "bc")
            command = (torch.tensor([command_index(c) for c in obs.commands], dtype=torch.int64)
                       if self.branched else None)
            out = self.model(x, command).float().numpy()                                   # (B,)
        return np.clip(out.astype(float), -1.0, 1.0)


def make_bc(model_dir: str | Path | None = None, model: Any = None) -> BCAgent:
    """The BC agent with a checkpoint (default: shipped), built without a town: its camera is the
    one its card records (the driver renders that camera in whatever town it drives)."""
    card: dict[str, Any] = {}
    if model is None:
        model, card = load_bc_model(model_dir or shipped_model_dir("bc"))
    view = camera_from_card(card, model.config.image_size_px)
    return BCAgent(model, view, card)


def make_bc_paper(model_dir: str | Path | None = None, model: Any = None) -> BCAgent:
    """The BC agent trained in highway alone, as the paper does (`model_dir` overrides it)."""
    return make_bc(model_dir or shipped_model_dir("bc-highway"), model)


register_agent("bc", make_bc, "behavioural cloning of mp demonstrations (the paper's CNN with one output branch "
               "per navigator command), the generalist trained on procedural networks and highway")
register_agent("bc-paper", make_bc_paper, "behavioural cloning trained in highway alone, as the paper does (mask only)")
