"""The masks of an observation as a network input: checked, scaled to [0, 1], resampled to size."""
from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F

from pml_sumo.driving.interface import Observation
from pml_sumo.errors import ConfigError


def mask_batch(obs: Observation, size_px: int, agent: str) -> torch.Tensor:
    """`(B, 1, size_px, size_px)` float in [0, 1] from `obs.masks (B, H, W)` uint8 (area-resampled
    where the size differs); ConfigError naming `agent` when the masks are missing or misshapen."""
    if obs.masks is None:
        raise ConfigError(f"the {agent} agent needs ego-view masks in the observation")
    masks = np.asarray(obs.masks)
    if masks.ndim != 3 or masks.shape[0] != obs.n_egos:
        raise ConfigError(f"masks must be (B={obs.n_egos}, H, W), got {masks.shape}")
    x = torch.from_numpy(np.ascontiguousarray(masks)).float().div_(255.0)[:, None]   # (B, 1, H, W)
    if x.shape[-2:] != (size_px, size_px):
        x = F.interpolate(x, size=(size_px, size_px), mode="area")
    return x
