"""Loading and locating model checkpoints: the forward model and the BC network, shipped or trained.

A checkpoint folder holds `model.safetensors` and `card.json` (config, data, metrics, command); see
`pml_sumo.models.checkpoint`. Training lives in `pml_sumo.training`, above this module.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from pml_sumo.errors import ConfigError
from pml_sumo.models.bc import BCNet, build_bc_model
from pml_sumo.models.checkpoint import load_checkpoint
from pml_sumo.models.forward import ForwardModel, ForwardModelConfig

FORWARD_MODEL_TYPE = "pml_forward"
BC_MODEL_TYPE = "pml_bc"
SHIPPED_ROOT = Path(__file__).resolve().parent / "shipped"
# `forward` and `bc`: the generalists (procedural corpus plus highway), the defaults of `pml` and `bc`;
# `forward-highway` and `bc-highway`: trained in highway alone as the paper does (`pml-paper`, `bc-paper`);
# `forward-small`: `forward` distilled into a decoder of a quarter of its multiply-adds (the default `pml`'s)
SHIPPED_KINDS = ("forward", "bc", "forward-highway", "bc-highway", "forward-small", "ppo")


def shipped_model_dir(kind: str = "forward") -> Path:
    """The folder of a model shipped inside the package (one of `SHIPPED_KINDS`)."""
    if kind not in SHIPPED_KINDS:
        raise ConfigError(f"unknown shipped model {kind!r}; shipped: {', '.join(SHIPPED_KINDS)}")
    return SHIPPED_ROOT / kind


def checkpoint_dir(value: str | Path, option: str = "--model", kind_prefix: str = "forward") -> Path:
    """A checkpoint folder, or the folder of the shipped model named `value` (`forward`, ...)."""
    if str(value) in SHIPPED_KINDS:
        return shipped_model_dir(str(value))
    path = Path(value)
    if not (path / "card.json").is_file():
        raise ConfigError(f"{option} {value} is neither a checkpoint folder (with card.json) nor a shipped model "
                          f"({', '.join(k for k in SHIPPED_KINDS if k.startswith(kind_prefix))})")
    return path


def build_forward_model(config: dict[str, Any]) -> ForwardModel:
    return ForwardModel(ForwardModelConfig.from_dict(config))


def load_forward_model(ckpt_dir: str | Path) -> tuple[ForwardModel, dict[str, Any]]:
    """Load a forward-model checkpoint folder (safetensors + card), checked against its card."""
    model, card = load_checkpoint(ckpt_dir, FORWARD_MODEL_TYPE, build_forward_model)
    return model, card  # type: ignore[return-value]


def load_bc_model(ckpt_dir: str | Path) -> tuple[BCNet, dict[str, Any]]:
    """Load a BC checkpoint folder (safetensors + card), checked against its card."""
    model, card = load_checkpoint(ckpt_dir, BC_MODEL_TYPE, build_bc_model)
    return model, card  # type: ignore[return-value]
