"""The behavioural-cloning network of the paper's table: mask -> steering.

Four Conv2D + BN + ReLU blocks (32 5x5/2, 64 3x3/2, 128 3x3/2 then dropout 0.2, 256 3x3/2),
flatten, Dense 512 + ReLU + dropout 0.2, Dense 128 + ReLU + dropout 0.2, Dense 64 + ReLU,
Dense 1 (linear; the agent clips to [-1, 1]). The input is the one-channel road mask PML sees
(the paper's BC took a 3-channel 160 x 160 camera image). Padding is "same" (k // 2), a choice
the paper leaves open: at 64 px it keeps a 4 x 4 grid before the dense layers.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import torch
from torch import nn

from pml_sumo.errors import ConfigError


@dataclass(frozen=True)
class BCConfig:
    """Architecture of the BC network (defaults: the paper's table)."""

    image_size_px: int = 64
    conv_filters: tuple[int, ...] = (32, 64, 128, 256)
    conv_kernels: tuple[int, ...] = (5, 3, 3, 3)
    conv_dropout_after: int = 2          # index of the conv block followed by dropout
    dense_units: tuple[int, ...] = (512, 128, 64)
    dense_dropout: tuple[bool, ...] = (True, True, False)
    dropout: float = 0.2

    def __post_init__(self) -> None:
        for name in ("conv_filters", "conv_kernels", "dense_units", "dense_dropout"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
        if len(self.conv_filters) != len(self.conv_kernels) or not self.conv_filters:
            raise ConfigError(f"conv_filters {self.conv_filters} and conv_kernels {self.conv_kernels} "
                              "must be non-empty and of equal length")
        if len(self.dense_units) != len(self.dense_dropout):
            raise ConfigError(f"dense_units {self.dense_units} and dense_dropout {self.dense_dropout} "
                              "must be of equal length")
        if not 8 <= self.image_size_px <= 1024:
            raise ConfigError(f"image_size_px={self.image_size_px} must be in 8..1024")
        if not 0.0 <= self.dropout < 1.0:
            raise ConfigError(f"dropout={self.dropout} must lie in [0, 1)")
        if any(k < 1 or k % 2 == 0 for k in self.conv_kernels):
            raise ConfigError(f"conv_kernels {self.conv_kernels} must be odd and positive")
        if self.feature_px < 1:
            raise ConfigError(f"image_size_px={self.image_size_px} is too small for {len(self.conv_filters)} "
                              "stride-2 convolutions")

    @property
    def feature_px(self) -> int:
        """Side of the last feature map (each stride-2 "same" conv halves it, rounding up)."""
        size = self.image_size_px
        for _ in self.conv_filters:
            size = (size + 1) // 2
        return size

    def to_dict(self) -> dict[str, Any]:
        return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> BCConfig:
        unknown = set(d) - set(cls.__dataclass_fields__)
        if unknown:
            raise ConfigError(f"unknown BC config keys {sorted(unknown)} (valid: {sorted(cls.__dataclass_fields__)})")
        return cls(**d)


BC_PRESETS = {"cpu": BCConfig(image_size_px=64), "paper": BCConfig(image_size_px=160)}


class BCNet(nn.Module):
    """`(B, 1, H, W)` masks in [0, 1] -> `(B,)` steering (unbounded; trained towards [-1, 1])."""

    def __init__(self, config: BCConfig | None = None) -> None:
        super().__init__()
        self.config = config or BCConfig()
        cfg = self.config
        layers: list[nn.Module] = []
        c_in = 1
        for i, (c, k) in enumerate(zip(cfg.conv_filters, cfg.conv_kernels)):
            layers += [nn.Conv2d(c_in, c, k, stride=2, padding=k // 2, bias=False), nn.BatchNorm2d(c),
                       nn.ReLU(inplace=True)]
            if i == cfg.conv_dropout_after:
                layers.append(nn.Dropout(cfg.dropout))
            c_in = c
        self.features = nn.Sequential(*layers)
        dense: list[nn.Module] = []
        n_in = c_in * cfg.feature_px ** 2
        for units, drop in zip(cfg.dense_units, cfg.dense_dropout):
            dense += [nn.Linear(n_in, units), nn.ReLU(inplace=True)]
            if drop:
                dense.append(nn.Dropout(cfg.dropout))
            n_in = units
        dense.append(nn.Linear(n_in, 1))
        self.head = nn.Sequential(*dense)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        size = self.config.image_size_px
        if x.ndim != 4 or x.shape[1] != 1 or x.shape[2:] != (size, size):
            raise ConfigError(f"BCNet expects masks (B, 1, {size}, {size}), got {tuple(x.shape)}")
        return self.head(self.features(x).flatten(1))[:, 0]   # (B,)


def build_bc_model(config: dict[str, Any]) -> BCNet:
    return BCNet(BCConfig.from_dict(config))
