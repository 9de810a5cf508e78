"""Forward transition model f_s(o_t, a) -> o_{t+H}: an action-conditioned Xception-style U-Net.

Follows the paper (and the Keras "U-Net-like Xception" example it builds on): an entry conv with
stride 2; down blocks of ReLU-SeparableConv-BN twice, max-pool 3/2, 1x1 stride-2 residual; the
steering enters through Dense+ELU layers and is concatenated to the encoder output; up blocks of
ReLU-ConvTranspose-BN twice, upsample x2, residual upsample + 1x1 conv; one sigmoid channel.
The encoder does not depend on the action, so `encode` runs once per ego and `decode` once per
candidate steering.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from numbers import Integral, Real
from typing import Any

import torch
from torch import nn

from pml_sumo.errors import ConfigError

MAX_IMAGE_SIZE_PX = 1024   # the paper's masks are 160 px; far larger ones do not fit in memory


@dataclass(frozen=True)
class ForwardModelConfig:
    """Architecture of the forward model; `width` scales every filter count."""

    image_size_px: int = 64
    width: float = 0.5
    down_filters: tuple[int, ...] = (64, 128, 256)
    up_filters: tuple[int, ...] = (256, 128, 64, 32)
    entry_filters: int = 32
    action_hidden: tuple[int, ...] = (32, 64)
    action_channels: int = 16

    def __post_init__(self) -> None:
        factor = 2 ** (1 + len(self.down_filters))
        size = self.image_size_px
        if isinstance(size, bool) or not isinstance(size, Integral) or not 0 < size <= MAX_IMAGE_SIZE_PX or size % factor:
            raise ConfigError(f"image_size_px={size!r} must be an integer multiple of {factor} in "
                              f"{factor}..{MAX_IMAGE_SIZE_PX}")
        object.__setattr__(self, "image_size_px", int(size))
        if not isinstance(self.width, Real) or isinstance(self.width, bool):
            raise ConfigError(f"width={self.width!r} must be a number in [0.05, 4]")
        if len(self.up_filters) != len(self.down_filters) + 1:
            raise ConfigError(f"up_filters {self.up_filters} needs len(down_filters)+1 = "
                              f"{len(self.down_filters) + 1} entries")
        if not 0.05 <= self.width <= 4.0:
            raise ConfigError(f"width={self.width} must lie in [0.05, 4]")
        object.__setattr__(self, "down_filters", tuple(int(v) for v in self.down_filters))
        object.__setattr__(self, "up_filters", tuple(int(v) for v in self.up_filters))
        object.__setattr__(self, "action_hidden", tuple(int(v) for v in self.action_hidden))

    def scaled(self, filters: int) -> int:
        return max(4, int(round(filters * self.width)))

    @property
    def bottleneck_px(self) -> int:
        return self.image_size_px // 2 ** (1 + len(self.down_filters))

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        return {k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> ForwardModelConfig:
        unknown = set(d) - set(cls.__dataclass_fields__)
        if unknown:
            raise ConfigError(f"unknown forward-model config keys {sorted(unknown)} "
                              f"(valid: {sorted(cls.__dataclass_fields__)})")
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in d.items()})


PRESETS = {
    "cpu": ForwardModelConfig(image_size_px=64, width=0.5),
    "paper": ForwardModelConfig(image_size_px=160, width=1.0),
}


class SeparableConv2d(nn.Module):
    """Depthwise 3x3 followed by pointwise 1x1 (Keras SeparableConv2D)."""

    def __init__(self, c_in: int, c_out: int) -> None:
        super().__init__()
        self.depthwise = nn.Conv2d(c_in, c_in, 3, padding=1, groups=c_in, bias=False)
        self.pointwise = nn.Conv2d(c_in, c_out, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.pointwise(self.depthwise(x))


class DownBlock(nn.Module):
    def __init__(self, c_in: int, c_out: int) -> None:
        super().__init__()
        self.body = nn.Sequential(
            nn.ReLU(), SeparableConv2d(c_in, c_out), nn.BatchNorm2d(c_out),
            nn.ReLU(), SeparableConv2d(c_out, c_out), nn.BatchNorm2d(c_out),
            nn.MaxPool2d(3, stride=2, padding=1))
        self.residual = nn.Conv2d(c_in, c_out, 1, stride=2)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.body(x) + self.residual(x)


class UpBlock(nn.Module):
    def __init__(self, c_in: int, c_out: int) -> None:
        super().__init__()
        self.body = nn.Sequential(
            nn.ReLU(), nn.ConvTranspose2d(c_in, c_out, 3, padding=1), nn.BatchNorm2d(c_out),
            nn.ReLU(), nn.ConvTranspose2d(c_out, c_out, 3, padding=1), nn.BatchNorm2d(c_out),
            nn.Upsample(scale_factor=2, mode="nearest"))
        self.residual = nn.Sequential(nn.Upsample(scale_factor=2, mode="nearest"), nn.Conv2d(c_in, c_out, 1))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.body(x) + self.residual(x)


class ForwardModel(nn.Module):
    """f_s(o_t, a): masks `(B, 1, H, W)` in [0, 1] and steering `(B,)` in [-1, 1] -> `(B, 1, H, W)`."""

    def __init__(self, config: ForwardModelConfig = ForwardModelConfig()) -> None:
        super().__init__()
        self.config = config
        s = config.scaled
        entry = s(config.entry_filters)
        self.entry = nn.Sequential(nn.Conv2d(1, entry, 3, stride=2, padding=1), nn.BatchNorm2d(entry), nn.ReLU())
        downs, c = [], entry
        for f in config.down_filters:
            downs.append(DownBlock(c, s(f)))
            c = s(f)
        self.down = nn.Sequential(*downs)
        layers: list[nn.Module] = []
        a_in = 1
        for h in config.action_hidden:
            layers += [nn.Linear(a_in, h), nn.ELU()]
            a_in = h
        self.action_channels = config.action_channels
        b = config.bottleneck_px
        layers += [nn.Linear(a_in, config.action_channels * b * b), nn.ELU()]
        self.action_mlp = nn.Sequential(*layers)
        ups, c = [], c + config.action_channels
        for f in config.up_filters:
            ups.append(UpBlock(c, s(f)))
            c = s(f)
        self.up = nn.Sequential(*ups)
        self.head = nn.Conv2d(c, 1, 3, padding=1)

    def encode(self, obs: torch.Tensor) -> torch.Tensor:
        """Action-independent features `(B, C, b, b)` of masks `(B, 1, H, W)`."""
        return self.down(self.entry(obs))

    def decode(self, features: torch.Tensor, steering: torch.Tensor) -> torch.Tensor:
        """Predicted future masks `(B, 1, H, W)` from features `(B, C, b, b)` and steering `(B,)`."""
        b = self.config.bottleneck_px
        a = self.action_mlp(steering.reshape(-1, 1).to(features.dtype))
        a = a.reshape(-1, self.action_channels, b, b)
        return torch.sigmoid(self.head(self.up(torch.cat([features, a], dim=1))))

    def forward(self, obs: torch.Tensor, steering: torch.Tensor) -> torch.Tensor:
        return self.decode(self.encode(obs), steering)

    def imagine(self, obs: torch.Tensor, candidates: torch.Tensor) -> torch.Tensor:
        """Futures for every ego and candidate: obs `(B, 1, H, W)`, candidates `(K,)` -> `(B, K, H, W)`."""
        feats = self.encode(obs)                                   # (B, C, b, b)
        B, K = feats.shape[0], candidates.shape[0]
        feats_k = feats.repeat_interleave(K, dim=0)                # (B*K, C, b, b)
        steer_k = candidates.repeat(B)                             # (B*K,)
        out = self.decode(feats_k, steer_k)                        # (B*K, 1, H, W)
        return out.reshape(B, K, *out.shape[-2:])


def count_parameters(model: nn.Module) -> int:
    return sum(p.numel() for p in model.parameters())
