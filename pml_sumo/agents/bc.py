"""`bc`: the behavioural-cloning baseline, steering straight from the ego-view mask.

The network is trained on `mp` demonstrations in the highway town only (`pml-sumo collect-demos`,
`pml-sumo train-bc`); it sees the same masks as `pml`, rendered with the camera recorded in its
card, which `.ego_view` exposes for the driver. It is stateless and has no route commands.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F

from pml_sumo.agents.base import AgentBase, Observation, register_agent
from pml_sumo.errors import ConfigError
from pml_sumo.models.loading import load_bc_model, shipped_model_dir
from pml_sumo.towns.town import Town, load_town
from pml_sumo.views.ego_view import EgoView, ego_view_from_description


class BCAgent(AgentBase):
    """Steering `(B,)` = clip(net(mask), -1, 1); masks of another size are area-resampled first."""

    inputs = frozenset({"mask"})

    def __init__(self, model: Any, ego_view: Any | None = None, card: dict[str, Any] | None = None) -> None:
        self.model = model.eval()
        self.ego_view = ego_view  # the EgoView whose masks this agent expects (camera of its training data)
        self.card = card or {}
        self.image_size_px = int(model.config.image_size_px)
        self.mask_size_px = self.image_size_px

    def reset(self, n_egos: int) -> None:
        """Nothing to forget: the policy is a function of the current mask."""

    def act(self, obs: Observation) -> np.ndarray:
        if obs.masks is None:
            raise ConfigError("the bc agent needs ego-view masks in the observation")
        masks = np.asarray(obs.masks)
        if masks.ndim != 3 or masks.shape[0] != obs.n_egos:
            raise ConfigError(f"masks must be (B={obs.n_egos}, H, W), got {masks.shape}")
        with torch.inference_mode():
            x = torch.from_numpy(np.ascontiguousarray(masks)).float().div_(255.0)[:, None]   # (B, 1, H, W)
            size = self.image_size_px
            if x.shape[-2:] != (size, size):
                x = F.interpolate(x, size=(size, size), mode="area")
            out = self.model(x).float().numpy()                                            # (B,)
        return np.clip(out.astype(float), -1.0, 1.0)


def make_bc(town: Town | str | None = None, model_dir: str | Path | None = None, model: Any = None) -> BCAgent:
    """The BC agent with a checkpoint (default: shipped); `town` (name or Town) sets its ego view."""
    card: dict[str, Any] = {}
    if model is None:
        model, card = load_bc_model(model_dir or shipped_model_dir("bc"))
    view = None
    if town is not None:
        town = town if isinstance(town, Town) else load_town(town)
        camera = (card.get("data") or {}).get("camera")
        view = (ego_view_from_description(town, camera) if camera
                else EgoView(town, image_size_px=model.config.image_size_px))
    return BCAgent(model, view, card)


def make_bc_paper(town: Town | str | None = None, model_dir: str | Path | None = None, model: Any = None) -> BCAgent:
    """The BC agent trained in highway alone, as the paper does (`model_dir` overrides it)."""
    return make_bc(town, model_dir or shipped_model_dir("bc-highway"), model)


register_agent("bc", make_bc, "behavioural cloning of mp demonstrations (the paper's CNN), the generalist trained "
               "on procedural networks and highway", contract_kwargs=lambda: {"town": "village"})
register_agent("bc-paper", make_bc_paper, "behavioural cloning trained in highway alone, as the paper does",
               contract_kwargs=lambda: {"town": "village"})
