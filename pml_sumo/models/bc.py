"""The behavioural-cloning network of the paper's table: mask -> steering; optionally
command-conditioned (conditional imitation learning, Codevilla et al. 2018: one output branch per
navigator command, the branch of the ego's command chosen).

Four Conv2D + BN + ReLU blocks (32 5x5/2, 64 3x3/2, 128 3x3/2 then dropout 0.2, 256 3x3/2),
flatten, Dense 512 + ReLU + dropout 0.2, Dense 128 + ReLU + dropout 0.2, Dense 64 + ReLU,
Dense 1 (linear; the agent clips to [-1, 1]). The input is the one-channel road mask PML sees
(the paper's BC took a 3-channel 160 x 160 camera image). Padding is "same" (k // 2), a choice
the paper leaves open: at 64 px it keeps a 4 x 4 grid before the dense layers. With `commands`
> 0 the last dense layer and the output are branched: `commands` heads of Dense 64 + ReLU + Dense 1
on the shared features, the head of each sample's command applied.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from numbers import Integral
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
    commands: int = 0                    # > 0: one output branch per navigator command (COMMANDS)

    def __post_init__(self) -> None:
        for name in ("conv_filters", "conv_kernels", "dense_units", "dense_dropout"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
        if len(self.conv_filters) != len(self.conv_kernels) or not self.conv_filters:
            raise ConfigError(f"conv_filters {self.conv_filters} and conv_kernels {self.conv_kernels} "
                              "must be non-empty and of equal length")
        if len(self.dense_units) != len(self.dense_dropout):
            raise ConfigError(f"dense_units {self.dense_units} and dense_dropout {self.dense_dropout} "
                              "must be of equal length")
        if isinstance(self.image_size_px, bool) or not isinstance(self.image_size_px, Integral) \
                or not 8 <= self.image_size_px <= 1024:
            raise ConfigError(f"image_size_px={self.image_size_px} must be in 8..1024")
        if not 0.0 <= self.dropout < 1.0:
            raise ConfigError(f"dropout={self.dropout} must lie in [0, 1)")
        if any(k < 1 or k % 2 == 0 for k in self.conv_kernels):
            raise ConfigError(f"conv_kernels {self.conv_kernels} must be odd and positive")
        if self.commands < 0 or self.commands == 1:
            raise ConfigError(f"commands={self.commands} must be 0 (no command input) or the number of commands (>= 2)")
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
        n_in = c_in * cfg.feature_px ** 2
        layers_spec = list(zip(cfg.dense_units, cfg.dense_dropout))
        shared, branch = (layers_spec, []) if not cfg.commands else (layers_spec[:-1], layers_spec[-1:])
        dense, n_in = _dense(n_in, shared, cfg.dropout)
        if not cfg.commands:
            dense.append(nn.Linear(n_in, 1))
        self.head = nn.Sequential(*dense)
        self.branches = nn.ModuleList()
        for _ in range(cfg.commands):
            layers, n_out = _dense(n_in, branch, cfg.dropout)
            self.branches.append(nn.Sequential(*layers, nn.Linear(n_out, 1)))

    def forward(self, x: torch.Tensor, command: torch.Tensor | None = None) -> torch.Tensor:
        """Steering `(B,)`; `command` `(B,)` int64 codes (`COMMANDS`), needed by a branched net."""
        size = self.config.image_size_px
        if x.ndim != 4 or x.shape[1] != 1 or x.shape[2:] != (size, size):
            raise ConfigError(f"BCNet expects masks (B, 1, {size}, {size}), got {tuple(x.shape)}")
        h = self.head(self.features(x).flatten(1))
        if not self.config.commands:
            return h[:, 0]   # (B,)
        if command is None or command.shape != (x.shape[0],):
            raise ConfigError(f"this BC net has {self.config.commands} command branches: pass command (B,) with the masks")
        out = torch.stack([b(h)[:, 0] for b in self.branches], dim=1)   # (B, commands)
        return out.gather(1, command.long().clamp(0, self.config.commands - 1)[:, None])[:, 0]


def _dense(n_in: int, spec: list[tuple[int, bool]], dropout: float) -> tuple[list[nn.Module], int]:
    layers: list[nn.Module] = []
    for units, drop in spec:
        layers += [nn.Linear(n_in, units), nn.ReLU(inplace=True)]
        if drop:
            layers.append(nn.Dropout(dropout))
        n_in = units
    return layers, n_in


def build_bc_model(config: dict[str, Any]) -> BCNet:
    return BCNet(BCConfig.from_dict(config))
