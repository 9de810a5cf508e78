"""An inference-only copy of a trained forward model, rearranged for fast CPU decisions.

Same function as `ForwardModel` (eval mode), fewer and cheaper operations:
- every BatchNorm folded into the convolution before it;
- stride-1 transposed convolutions rewritten as ordinary convolutions (flipped, transposed
  kernels), which oneDNN runs faster;
- each up block's nearest-neighbour upsampling done once, after the sum of body and residual,
  with the residual 1x1 convolution applied before upsampling (4x fewer multiply-adds; nearest
  upsampling commutes with 1x1 convolutions);
- the last upsampling and the 3x3 output convolution replaced by one sub-pixel convolution at
  the lower resolution (four output phases, then a pixel shuffle), so the largest feature map is
  never built;
- optionally bfloat16 weights in channels-last layout, so no autocast casts per call.

`benchmarks/bench_planner.py` times it beside the plain model; `tests/test_forward.py` checks that
its outputs match the plain model's.
"""
from __future__ import annotations

import copy

import torch
import torch.nn.functional as F
from torch import nn

from pml_sumo.models.forward import DownBlock, ForwardModel, SeparableConv2d, UpBlock


def _folded(weight: torch.Tensor, bias: torch.Tensor | None, bn: nn.BatchNorm2d) -> tuple[torch.Tensor, torch.Tensor]:
    scale = bn.weight / torch.sqrt(bn.running_var + bn.eps)
    bias = torch.zeros_like(bn.running_mean) if bias is None else bias
    return weight * scale.reshape(-1, 1, 1, 1), (bias - bn.running_mean) * scale + bn.bias


def _conv(weight: torch.Tensor, bias: torch.Tensor, stride: int = 1, padding: int = 1,
          groups: int = 1) -> nn.Conv2d:
    c_out, c_in_g, k, _ = weight.shape
    conv = nn.Conv2d(c_in_g * groups, c_out, k, stride=stride, padding=padding, groups=groups)
    conv.weight.data.copy_(weight)
    conv.bias.data.copy_(bias)
    return conv


def _transposed_as_conv(ct: nn.ConvTranspose2d) -> tuple[torch.Tensor, torch.Tensor]:
    """Kernel and bias of the ordinary convolution equal to a stride-1 transposed one."""
    if ct.stride != (1, 1) or ct.groups != 1 or ct.dilation != (1, 1):
        raise ValueError("only stride-1, ungrouped transposed convolutions can be rewritten")
    return ct.weight.transpose(0, 1).flip(2, 3), ct.bias


class _FastDown(nn.Module):
    def __init__(self, block: DownBlock) -> None:
        super().__init__()
        sep1, bn1, sep2, bn2, pool = block.body[1], block.body[2], block.body[4], block.body[5], block.body[6]
        assert isinstance(sep1, SeparableConv2d) and isinstance(sep2, SeparableConv2d)
        self.dw1, self.dw2 = copy.deepcopy(sep1.depthwise), copy.deepcopy(sep2.depthwise)
        self.pw1 = _conv(*_folded(sep1.pointwise.weight, sep1.pointwise.bias, bn1), padding=0)
        self.pw2 = _conv(*_folded(sep2.pointwise.weight, sep2.pointwise.bias, bn2), padding=0)
        self.pool = copy.deepcopy(pool)
        self.residual = copy.deepcopy(block.residual)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.pw1(self.dw1(F.relu(x)))
        y = self.pw2(self.dw2(F.relu(y)))
        return self.pool(y) + self.residual(x)


def _subpixel_head(head: nn.Conv2d) -> nn.Conv2d:
    """conv3x3(upsample2x_nearest(z)) as a conv3x3 on z with 4 phases per output channel.

    Output pixel (2i+a, 2j+b) reads upsampled rows 2i+a-1 .. 2i+a+1, i.e. low-resolution rows
    {i-1, i} for a = 0 (taps -1 | 0+1) and {i, i+1} for a = 1 (taps -1+0 | +1); same for columns.
    Channel c*4 + a*2 + b of the result feeds `pixel_shuffle(.., 2)` at (c, 2i+a, 2j+b).
    """
    if head.kernel_size != (3, 3) or head.padding != (1, 1) or head.stride != (1, 1):
        raise ValueError("the sub-pixel rewrite needs a 3x3, stride-1, padding-1 output convolution")
    w = head.weight                                         # (C_out, C_in, 3, 3)
    fold = torch.tensor([[[1., 0., 0.], [0., 1., 1.], [0., 0., 0.]],    # a = 0: low rows i-1, i
                         [[0., 0., 0.], [1., 1., 0.], [0., 0., 1.]]],   # a = 1: low rows i, i+1
                        dtype=w.dtype)                       # fold[a, low_row, tap]
    phases = torch.einsum("apy,bqx,oiyx->oabipq", fold, fold, w)  # (C_out, 2, 2, C_in, 3, 3)
    c_out, c_in = w.shape[:2]
    bias = head.bias.repeat_interleave(4)
    return _conv(phases.reshape(c_out * 4, c_in, 3, 3), bias, padding=1)


class _FastUp(nn.Module):
    def __init__(self, block: UpBlock, upsample: bool = True) -> None:
        super().__init__()
        ct1, bn1, ct2, bn2 = block.body[1], block.body[2], block.body[4], block.body[5]
        self.conv1 = _conv(*_folded(*_transposed_as_conv(ct1), bn1), padding=ct1.kernel_size[0] - 1 - ct1.padding[0])
        self.conv2 = _conv(*_folded(*_transposed_as_conv(ct2), bn2), padding=ct2.kernel_size[0] - 1 - ct2.padding[0])
        self.residual = copy.deepcopy(block.residual[1])  # the 1x1 conv, applied before upsampling
        self.upsample = upsample

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.conv2(self.conv1(F.relu(x)).relu_())
        y = y.add_(self.residual(x))
        return F.interpolate(y, scale_factor=2, mode="nearest") if self.upsample else y


class InferenceForwardModel(nn.Module):
    """`ForwardModel` rearranged for inference; `encode`, `decode`, `imagine` as the original."""

    def __init__(self, model: ForwardModel, dtype: torch.dtype = torch.float32) -> None:
        super().__init__()
        model = model.eval()
        self.config = model.config
        self.dtype = dtype
        conv, bn = model.entry[0], model.entry[1]
        self.entry = _conv(*_folded(conv.weight, conv.bias, bn), stride=conv.stride[0], padding=conv.padding[0])
        self.down = nn.Sequential(*[_FastDown(b) for b in model.down])
        self.action_mlp = copy.deepcopy(model.action_mlp)
        self.action_channels = model.action_channels
        blocks = list(model.up)
        self.up = nn.Sequential(*[_FastUp(b, upsample=k < len(blocks) - 1) for k, b in enumerate(blocks)])
        self.head = _subpixel_head(model.head)   # includes the last block's upsampling
        self.requires_grad_(False)
        self.eval()
        if dtype != torch.float32:
            self.to(dtype)
        if dtype == torch.bfloat16:
            self.to(memory_format=torch.channels_last)

    def _prepare(self, x: torch.Tensor) -> torch.Tensor:
        x = x.to(self.dtype)
        return x.contiguous(memory_format=torch.channels_last) if self.dtype == torch.bfloat16 else x

    def encode(self, obs: torch.Tensor) -> torch.Tensor:
        return self.down(F.relu(self.entry(self._prepare(obs))))

    def decode(self, features: torch.Tensor, steering: torch.Tensor) -> torch.Tensor:
        b = self.config.bottleneck_px
        a = self.action_mlp(steering.reshape(-1, 1).to(self.dtype))
        a = a.reshape(-1, self.action_channels, b, b)
        x = self._prepare(torch.cat([features.to(self.dtype), a], dim=1))
        return torch.sigmoid(F.pixel_shuffle(self.head(self.up(x)), 2))

    def forward(self, obs: torch.Tensor, steering: torch.Tensor) -> torch.Tensor:
        return self.decode(self.encode(obs), steering)

    def imagine(self, obs: torch.Tensor, candidates: torch.Tensor) -> torch.Tensor:
        """Futures `(B, K, H, W)` for masks `(B, 1, H, W)` and candidates `(K,)`."""
        feats = self.encode(obs)
        B, K = feats.shape[0], candidates.shape[0]
        out = self.decode(feats.repeat_interleave(K, dim=0), candidates.repeat(B))
        return out.reshape(B, K, *out.shape[-2:])
