"""The PPO baseline's networks: a small CNN on the mask, joined by speed and the navigator's command.

`PpoTrunk` turns `(mask (B, 1, H, W) in [0, 1], speed_m_s (B, 1), command one-hot (B, 4))` into
features; `PpoActor` adds the policy head and gives the mean steering (B,), the deterministic
action. Training (`pml_sumo.rl`) wraps the trunk as stable-baselines3's features extractor; the
shipped agent loads `PpoActor` from safetensors without stable-baselines3.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import torch
from torch import nn

PPO_MODEL_TYPE = "pml_ppo"   # the checkpoints' model_type
SPEED_SCALE_M_S = 10.0   # speed enters the network as speed_m_s / 10


@dataclass(frozen=True)
class PpoNetConfig:
    """Sizes of the PPO networks (the trunk is Nature-DQN-like, sized for 64 px masks)."""

    image_size_px: int = 64
    conv_filters: tuple[int, ...] = (32, 64, 64)
    conv_kernels: tuple[int, ...] = (8, 4, 3)
    conv_strides: tuple[int, ...] = (4, 2, 1)
    image_features: int = 256
    commands: int = 4
    policy_hidden: tuple[int, ...] = field(default=(64, 64))

    def __post_init__(self) -> None:
        if not (len(self.conv_filters) == len(self.conv_kernels) == len(self.conv_strides) >= 1):
            raise ValueError("conv_filters, conv_kernels and conv_strides must have one entry per layer")
        if self.image_size_px < 16:
            raise ValueError(f"image_size_px must be >= 16, got {self.image_size_px}")

    @property
    def features(self) -> int:
        return self.image_features + 1 + self.commands

    def to_dict(self) -> dict[str, Any]:
        return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> PpoNetConfig:
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in d.items()})


class PpoTrunk(nn.Module):
    """Features `(B, image_features + 1 + commands)` of mask, speed and command one-hot."""

    def __init__(self, config: PpoNetConfig) -> None:
        super().__init__()
        self.config = config
        layers: list[nn.Module] = []
        c_in = 1
        for c, k, s in zip(config.conv_filters, config.conv_kernels, config.conv_strides):
            layers += [nn.Conv2d(c_in, c, k, stride=s), nn.ReLU()]
            c_in = c
        self.conv = nn.Sequential(*layers, nn.Flatten())
        with torch.no_grad():
            n = self.conv(torch.zeros(1, 1, config.image_size_px, config.image_size_px)).shape[1]
        self.image = nn.Sequential(nn.Linear(n, config.image_features), nn.ReLU())

    def forward(self, mask: torch.Tensor, speed_m_s: torch.Tensor, command_one_hot: torch.Tensor) -> torch.Tensor:
        img = self.image(self.conv(mask))
        return torch.cat([img, speed_m_s.reshape(-1, 1) / SPEED_SCALE_M_S, command_one_hot], dim=1)


def policy_head(config: PpoNetConfig) -> nn.Sequential:
    """The policy's hidden layers (tanh, as stable-baselines3's default MLP)."""
    layers: list[nn.Module] = []
    n = config.features
    for h in config.policy_hidden:
        layers += [nn.Linear(n, h), nn.Tanh()]
        n = h
    return nn.Sequential(*layers)


class PpoActor(nn.Module):
    """The deterministic PPO policy: mean steering `(B,)` (the Gaussian's mean; the agent clips it)."""

    def __init__(self, config: PpoNetConfig) -> None:
        super().__init__()
        self.config = config
        self.trunk = PpoTrunk(config)
        self.pi = policy_head(config)
        self.action = nn.Linear(config.policy_hidden[-1] if config.policy_hidden else config.features, 1)

    def forward(self, mask: torch.Tensor, speed_m_s: torch.Tensor, command: torch.Tensor) -> torch.Tensor:
        """mask `(B, 1, H, W)` in [0, 1]; speed_m_s `(B,)`; command `(B,)` int64 indices."""
        one_hot = nn.functional.one_hot(command, self.config.commands).to(mask.dtype)
        return self.action(self.pi(self.trunk(mask, speed_m_s, one_hot))).reshape(-1)


def build_ppo_actor(config: dict[str, Any]) -> PpoActor:
    return PpoActor(PpoNetConfig.from_dict(config))
