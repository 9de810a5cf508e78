"""An inference-only copy of a trained forward model, rearranged for fast CPU decisions.

Same function as `ForwardModel` (eval mode), fewer and cheaper operations:
- every BatchNorm folded into the convolution before it;
- stride-1 transposed convolutions rewritten as ordinary convolutions (flipped, transposed
  kernels), which oneDNN runs faster;
- the first up block's convolutions split into a part on the encoder features (once per ego) and
  a part on the action map (once per candidate set, cached: the planner's candidates are fixed);
- no upsampled feature map is ever built: each later up block's first convolution reads the
  previous block's output through its sub-pixel form (4 output phases at the lower resolution:
  one 2x2 convolution of each phase's only taps, or for few channels two 3x3 row-phase ones),
  its 1x1 residual runs before upsampling (nearest upsampling commutes with 1x1 convolutions),
  and the output convolution reads the last block's output through its sub-pixel form too;
- on the CPU, ReLUs and residual sums run inside the convolutions before them (oneDNN post-ops,
  `torch.ops.mkldnn`): no extra pass over a feature map for them; elsewhere plain operations;
- the encoder's max pooling without torch's argmax indices (a numba kernel for bfloat16);
- channels-last layout, optionally bfloat16 weights (no autocast casts per call), on the CPU kept
  in oneDNN's blocked layout (reordered once, not at every call); outputs float32.

`benchmarks/bench_planner.py` times it beside the plain model; `tests/training/test_forward_model.py` checks that
its outputs match the plain model's.
"""
from __future__ import annotations

import copy
from typing import Any

import torch
import torch.nn.functional as F
from torch import nn

from pml_sumo.models.forward import DownBlock, ForwardModel, SeparableConv2d, UpBlock


def _fusable(x: torch.Tensor) -> bool:
    """Whether oneDNN can run a convolution on x with its ReLU or sum fused (CPU, fp32 / bf16)."""
    return x.device.type == "cpu" and x.dtype in (torch.float32, torch.bfloat16) and _MKLDNN


_MKLDNN = torch.backends.mkldnn.is_available() and hasattr(torch.ops.mkldnn, "_convolution_pointwise")
_PACKED = _MKLDNN and hasattr(torch._C._nn, "mkldnn_reorder_conv2d_weight")


def _numba_gathers(x: torch.Tensor) -> bool:
    """Whether the phases of x are put in place by the numba kernels (`_phase_kernels`): CPU
    tensors of 16-bit values (their bit patterns are copied)."""
    return x.device.type == "cpu" and x.dtype == torch.bfloat16 and NUMBA_GATHERS


NUMBA_GATHERS = True   # False: torch's strided copies and pooling (the same values; slower)


def _bits(x: torch.Tensor) -> Any:
    """A NumPy view of a CPU bfloat16 tensor's 16-bit patterns (shares its memory)."""
    return x.view(torch.int16).numpy()


def _onednn_args(conv: nn.Conv2d, x: torch.Tensor) -> tuple[torch.Tensor, list[int], list[int], list[int]]:
    """conv's weight in oneDNN's blocked layout for inputs of x's shape, with its padding, stride
    and dilation as lists: reordered once per input shape and kept on the module (re-made if the
    weight changes) instead of at every call, which at one ego's batch costs about as much as the
    convolution itself. The layout oneDNN wants depends on the input's shape (on AVX2 a batch of
    21 takes another block size than a batch of 1): a weight packed for another shape is reordered
    again inside every call, 14 ms for a 128 x 128 x 3 x 3 kernel there. (The model's weights are
    fixed: an in-place change to one is not seen.)"""
    w = conv.weight
    key = (w.data_ptr(), w.dtype, w.shape)
    cached = conv.__dict__.get("_onednn_cache")
    if cached is None or cached[0] != key:
        cached = (key, {})
        conv.__dict__["_onednn_cache"] = cached
    by_shape = cached[1]
    shape = tuple(x.shape)
    args = by_shape.get(shape)
    if args is None:
        if len(by_shape) >= PACKED_SHAPES_KEPT:
            by_shape.clear()
        padding, stride, dilation = list(conv.padding), list(conv.stride), list(conv.dilation)
        packed = (torch._C._nn.mkldnn_reorder_conv2d_weight(w.detach().to_mkldnn(), padding, stride, dilation,
                                                             conv.groups, list(shape)) if _PACKED else w)
        args = by_shape[shape] = (packed, padding, stride, dilation)
    return args


PACKED_SHAPES_KEPT = 32   # input shapes per convolution whose packed weights are kept (batch sizes seen)


def conv_plain(conv: nn.Conv2d, x: torch.Tensor) -> torch.Tensor:
    """conv(x), through oneDNN with the kept weight where it runs."""
    if not _fusable(x):
        return conv(x)
    w, padding, stride, dilation = _onednn_args(conv, x)
    return torch.ops.mkldnn._convolution_pointwise(x, w, conv.bias, padding, stride, dilation, conv.groups,
                                                   "none", [], "")


def conv_relu(conv: nn.Conv2d, x: torch.Tensor) -> torch.Tensor:
    """relu(conv(x)), the ReLU inside the convolution where oneDNN runs it."""
    if not _fusable(x):
        return F.relu(conv(x))
    w, padding, stride, dilation = _onednn_args(conv, x)
    return torch.ops.mkldnn._convolution_pointwise(x, w, conv.bias, padding, stride, dilation, conv.groups,
                                                   "relu", [], "")


def conv_add_(out: torch.Tensor, conv: nn.Conv2d, x: torch.Tensor) -> torch.Tensor:
    """out += conv(x) in place (a sum post-op where oneDNN runs it); out has conv(x)'s shape."""
    if not _fusable(x) or out.dtype != x.dtype or not out.is_contiguous(memory_format=torch.channels_last):
        return out.add_(conv(x))
    w, padding, stride, dilation = _onednn_args(conv, x)
    return torch.ops.mkldnn._convolution_pointwise_.binary(
        out, x, w, conv.bias, padding, stride, dilation, conv.groups, "add", None, None, [], None)


def _folded(weight: torch.Tensor, bias: torch.Tensor | None, bn: nn.BatchNorm2d) -> tuple[torch.Tensor, torch.Tensor]:
    scale = bn.weight / torch.sqrt(bn.running_var + bn.eps)
    bias = torch.zeros_like(bn.running_mean) if bias is None else bias
    return weight * scale.reshape(-1, 1, 1, 1), (bias - bn.running_mean) * scale + bn.bias


def _conv(weight: torch.Tensor, bias: torch.Tensor, stride: int = 1, padding: int = 1,
          groups: int = 1) -> nn.Conv2d:
    c_out, c_in_g, kh, kw = weight.shape
    conv = nn.Conv2d(c_in_g * groups, c_out, (kh, kw), stride=stride, padding=padding, groups=groups)
    conv.weight.data.copy_(weight)
    conv.bias.data.copy_(bias)
    return conv


def _transposed_as_conv(ct: nn.ConvTranspose2d) -> tuple[torch.Tensor, torch.Tensor]:
    """Kernel and bias of the ordinary convolution equal to a stride-1 transposed one."""
    if ct.stride != (1, 1) or ct.groups != 1 or ct.dilation != (1, 1):
        raise ValueError("only stride-1, ungrouped transposed convolutions can be rewritten")
    return ct.weight.transpose(0, 1).flip(2, 3), ct.bias


class _FastDown(nn.Module):
    """A down block; `input_nonnegative`: its input is a ReLU's output already (the first block's,
    after the entry convolution), so its own ReLU is skipped."""

    def __init__(self, block: DownBlock, input_nonnegative: bool = False) -> None:
        super().__init__()
        self.input_nonnegative = input_nonnegative
        sep1, bn1, sep2, bn2, pool = block.body[1], block.body[2], block.body[4], block.body[5], block.body[6]
        assert isinstance(sep1, SeparableConv2d) and isinstance(sep2, SeparableConv2d)
        self.dw1, self.dw2 = copy.deepcopy(sep1.depthwise), copy.deepcopy(sep2.depthwise)
        self.pw1 = _conv(*_folded(sep1.pointwise.weight, sep1.pointwise.bias, bn1), padding=0)
        self.pw2 = _conv(*_folded(sep2.pointwise.weight, sep2.pointwise.bias, bn2), padding=0)
        self.pool = copy.deepcopy(pool)
        self.pool_3x3_s2 = (pool.kernel_size, pool.stride, pool.padding, pool.dilation, pool.ceil_mode) in (
            (3, 2, 1, 1, False), ((3, 3), (2, 2), (1, 1), (1, 1), False))
        self.residual = copy.deepcopy(block.residual)

    def _pooled(self, y: torch.Tensor) -> torch.Tensor:
        """The block's max pooling (a numba kernel for CPU bfloat16, channels-last)."""
        if not (self.pool_3x3_s2 and _numba_gathers(y) and y.is_contiguous(memory_format=torch.channels_last)):
            return self.pool(y)
        from pml_sumo.models._pool_kernel import max_pool_3x3_s2

        n, c, h, w = y.shape
        out = torch.empty((n, (h + 1) // 2, (w + 1) // 2, c), dtype=y.dtype, device=y.device)
        max_pool_3x3_s2(_bits(y.permute(0, 2, 3, 1)), _bits(out))
        return out.permute(0, 3, 1, 2)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = conv_relu(self.pw1, conv_plain(self.dw1, x if self.input_nonnegative else F.relu(x)))
        y = conv_plain(self.pw2, conv_plain(self.dw2, y))
        return conv_add_(self._pooled(y), self.residual, x)


def _fold_matrix(scale: int) -> torch.Tensor:
    """fold[a, r, tap]: which low-resolution row r (0: i-1, 1: i, 2: i+1) tap `tap` of a 3x3
    convolution reads for output row `scale*i + a` of an image upsampled `scale` times (nearest)."""
    fold = torch.zeros(scale, 3, 3)
    for a in range(scale):
        for tap in range(3):
            fold[a, (a + tap - 1) // scale + 1, tap] = 1.0
    return fold


def _subpixel_phases(weight: torch.Tensor, scale: int) -> torch.Tensor:
    """conv3x3(upsample_nearest(z, scale)) as 3x3 kernels on z: `(s, s, C_out, C_in, 3, 3)`, one
    per output row phase a and column phase b (output (c, scale*i + a, scale*j + b)). Needs a
    3x3, stride-1, padding-1 convolution."""
    fold = _fold_matrix(scale).to(weight.dtype)
    return torch.einsum("apy,bqx,oiyx->aboipq", fold, fold, weight)


# below this many output channels a sub-pixel block keeps the row-phase form (for C = 16 the
# 2x2-phase form measured no faster on bf16 / AMX: its gather moves runs of only C values)
QUAD_MIN_CHANNELS = 32


def _subpixel_row_convs(weight: torch.Tensor, bias: torch.Tensor) -> nn.ModuleList:
    """The 2x sub-pixel form as one convolution per output row phase a, channel b*C + c for column
    phase b: in channels-last memory each output is then a block of whole output rows. (2x3
    kernels, each phase's only rows, measured no faster: the 3x3 ones are kept.)"""
    phases = _subpixel_phases(weight, 2)
    c_out, c_in = weight.shape[:2]
    return nn.ModuleList([_conv(phases[a].reshape(2 * c_out, c_in, 3, 3), bias.repeat(2), padding=1)
                          for a in range(2)])


def _subpixel_quad_conv(weight: torch.Tensor, bias: torch.Tensor) -> nn.ModuleList:
    """The 2x sub-pixel form with only the taps it needs: output phase (a, b) reads the 2x2
    low-resolution pixels rows i - 1 + a .. i + a, columns j - 1 + b .. j + b (its 3x3 kernel's
    other taps are zero), so one 2x2 convolution with padding 1 (output (h + 1, w + 1)) computes
    every phase, channel (2a + b)*C + c, phase (a, b) of pixel (i, j) at (i + a, j + b): 4/9 of
    the row-phase form's multiply-adds."""
    phases = _subpixel_phases(weight, 2)                               # (a, b, C, C_in, 3, 3)
    kernels = []
    for a in range(2):
        for b in range(2):
            unused_row, unused_col = 2 - 2 * a, 2 - 2 * b
            if phases[a, b, :, :, unused_row].abs().max() > 0 or phases[a, b, :, :, :, unused_col].abs().max() > 0:
                raise ValueError("a sub-pixel phase reads more than 2x2 low-resolution pixels")
            kernels.append(phases[a, b, :, :, a:a + 2, b:b + 2])
    return nn.ModuleList([_conv(torch.cat(kernels), bias.repeat(4), padding=1)])


def _subpixel_conv(weight: torch.Tensor, bias: torch.Tensor) -> nn.Conv2d:
    """The 2x sub-pixel form as one convolution of all phases, channel (2a + b)*C + c."""
    phases = _subpixel_phases(weight, 2)
    c_out, c_in = weight.shape[:2]
    return _conv(phases.reshape(4 * c_out, c_in, 3, 3), bias.repeat(4), padding=1)


def _check_3x3(conv_weight: torch.Tensor, padding: int, what: str) -> None:
    if tuple(conv_weight.shape[-2:]) != (3, 3) or padding != 1:
        raise ValueError(f"the sub-pixel rewrite needs a 3x3, padding-1 {what}")


def _relu_phases_as_image(convs: nn.ModuleList, z: torch.Tensor, channels: int) -> torch.Tensor:
    """ReLU of the image `(N, C, 2h, 2w)` (channels-last memory) that the sub-pixel convolutions
    `convs` compute from z `(N, C_in, h, w)` (two from `_subpixel_row_convs` or one from
    `_subpixel_quad_conv`), the ReLU inside each convolution, the phases put in place by one plain
    copy each (a ReLU writing there directly ran at half a copy's speed)."""
    n, _, h, w = z.shape
    out = torch.empty((n, h, 2, w, 2 * channels), dtype=z.dtype, device=z.device)
    if len(convs) == 1:
        o = conv_relu(convs[0], z).contiguous(memory_format=torch.channels_last)  # (N, 4C, h+1, w+1)
        if _numba_gathers(o):
            from pml_sumo.models._phase_kernels import quad_phases_to_image

            quad_phases_to_image(_bits(o.permute(0, 2, 3, 1)), _bits(out).reshape(n, 2 * h, 2 * w, channels))
        else:
            s0, _, s1, s2 = o.stride()
            out.view(n, h, 2, w, 2, channels).copy_(o.as_strided(
                (n, h, 2, w, 2, channels), (s0, s1, s1 + 2 * channels, s2, s2 + channels, 1), o.storage_offset()))
    else:
        for a, conv in enumerate(convs):
            out[:, :, a].copy_(conv_relu(conv, z).permute(0, 2, 3, 1))
    return out.view(n, 2 * h, 2 * w, channels).permute(0, 3, 1, 2)


def _write_image_phases(conv: nn.Conv2d, z: torch.Tensor, out: torch.Tensor) -> None:
    """Write the one-channel image `(N, 2h, 2w)` float32 that the all-phases sub-pixel
    convolution `conv` (`_subpixel_conv`) computes from z `(N, C_in, h, w)` into `out`."""
    n, _, h, w = z.shape
    phases = conv_plain(conv, z)
    if _numba_gathers(phases) and out.is_contiguous():
        from pml_sumo.models._phase_kernels import head_phases_to_image

        head_phases_to_image(_bits(phases.permute(0, 2, 3, 1)), out.numpy())
        return
    phases = phases.permute(0, 2, 3, 1).float().view(n, h, w, 2, 2).permute(0, 1, 3, 2, 4)
    out.view(n, h, 2, w, 2).copy_(phases)


class _FirstUp(nn.Module):
    """The first up block, its input the concatenation of encoder features and the action map,
    split in two: every convolution of the concatenation is the sum of one on the features (per
    ego) and one on the action map (per candidate steering, the same for every ego)."""

    def __init__(self, block: UpBlock, feature_channels: int) -> None:
        super().__init__()
        ct1, bn1, ct2, bn2 = block.body[1], block.body[2], block.body[4], block.body[5]
        w1, b1 = _folded(*_transposed_as_conv(ct1), bn1)
        p1 = ct1.kernel_size[0] - 1 - ct1.padding[0]
        res = block.residual[1]
        f = feature_channels
        self.conv1_features = _conv(w1[:, :f], b1, padding=p1)
        self.conv1_action = _conv(w1[:, f:], torch.zeros_like(b1), padding=p1)
        self.residual_features = _conv(res.weight[:, :f], res.bias, padding=0)
        self.residual_action = _conv(res.weight[:, f:], torch.zeros_like(res.bias), padding=0)
        self.conv2 = _conv(*_folded(*_transposed_as_conv(ct2), bn2), padding=ct2.kernel_size[0] - 1 - ct2.padding[0])

    def feature_terms(self, features: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return conv_plain(self.conv1_features, F.relu(features)), conv_plain(self.residual_features, features)

    def action_terms(self, action_map: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return conv_plain(self.conv1_action, F.relu(action_map)), conv_plain(self.residual_action, action_map)

    def forward(self, body: torch.Tensor, residual: torch.Tensor) -> torch.Tensor:
        """Block output before its upsampling, from the summed terms (body before its ReLU);
        both are temporaries, overwritten."""
        return conv_add_(residual, self.conv2, body.relu_())


class _SubpixelUp(nn.Module):
    """A later up block, given the previous block's output before its 2x upsampling (y): the
    first convolution reads up2(relu(y)) through its sub-pixel form, the 1x1 residual runs on y
    (it commutes with nearest upsampling) and the second convolution is summed into its
    upsampled result."""

    def __init__(self, block: UpBlock) -> None:
        super().__init__()
        ct1, bn1, ct2, bn2 = block.body[1], block.body[2], block.body[4], block.body[5]
        w1, b1 = _folded(*_transposed_as_conv(ct1), bn1)
        _check_3x3(w1, ct1.kernel_size[0] - 1 - ct1.padding[0], "first convolution of an up block")
        self.conv1 = (_subpixel_quad_conv(w1, b1) if ct1.out_channels >= QUAD_MIN_CHANNELS
                      else _subpixel_row_convs(w1, b1))
        self.conv2 = _conv(*_folded(*_transposed_as_conv(ct2), bn2), padding=ct2.kernel_size[0] - 1 - ct2.padding[0])
        self.residual = copy.deepcopy(block.residual[1])
        self.channels = ct1.out_channels

    def forward(self, y: torch.Tensor) -> torch.Tensor:
        """The block's output before its own upsampling, at twice y's resolution."""
        body = _relu_phases_as_image(self.conv1, F.relu(y), self.channels)
        residual = F.interpolate(conv_plain(self.residual, y), scale_factor=2, mode="nearest")
        return conv_add_(residual.contiguous(memory_format=torch.channels_last), self.conv2, body)


class InferenceForwardModel(nn.Module):
    """`ForwardModel` rearranged for inference; `encode`, `decode`, `imagine` as the original
    (outputs float32 in [0, 1])."""

    def __init__(self, model: ForwardModel, dtype: torch.dtype = torch.float32) -> None:
        super().__init__()
        model = model.eval()
        self.config = model.config
        self.dtype = dtype
        conv, bn = model.entry[0], model.entry[1]
        self.entry = _conv(*_folded(conv.weight, conv.bias, bn), stride=conv.stride[0], padding=conv.padding[0])
        self.down = nn.Sequential(*[_FastDown(b, input_nonnegative=i == 0) for i, b in enumerate(model.down)])
        self.action_mlp = copy.deepcopy(model.action_mlp)
        self.action_channels = model.action_channels
        blocks = list(model.up)
        if len(blocks) < 2:
            raise ValueError("the inference model needs at least two up blocks")
        self.first_up = _FirstUp(blocks[0], blocks[0].body[1].in_channels - model.action_channels)
        self.up = nn.ModuleList([_SubpixelUp(b) for b in blocks[1:]])
        _check_3x3(model.head.weight, model.head.padding[0], "output convolution")
        # the output convolution reads up2(last block's output before its upsampling)
        self.head = _subpixel_conv(model.head.weight, model.head.bias)
        self._action_cache: dict[bytes, tuple[torch.Tensor, torch.Tensor]] = {}
        self.requires_grad_(False)
        self.eval()
        if dtype != torch.float32:
            self.to(dtype)
        self.to(memory_format=torch.channels_last)

    def _prepare(self, x: torch.Tensor) -> torch.Tensor:
        return x.to(self.dtype).contiguous(memory_format=torch.channels_last)

    def encode(self, obs: torch.Tensor) -> torch.Tensor:
        return self.down(conv_relu(self.entry, self._prepare(obs)))

    def _action_terms(self, steering: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        b = self.config.bottleneck_px
        a = self.action_mlp(steering.reshape(-1, 1).to(self.dtype))
        return self.first_up.action_terms(self._prepare(a.reshape(-1, self.action_channels, b, b)))

    def _candidate_terms(self, candidates: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """The action terms of a candidate set, computed once per set (the planner's is fixed)."""
        key = candidates.detach().to("cpu", torch.float32).numpy().tobytes()
        if key not in self._action_cache:
            if len(self._action_cache) > 16:
                self._action_cache.clear()
            self._action_cache[key] = self._action_terms(candidates)
        return self._action_cache[key]

    def _decode_terms(self, body: torch.Tensor, residual: torch.Tensor) -> torch.Tensor:
        """Futures `(N, 1, H, W)` float32 from the first up block's summed terms."""
        y = self.first_up(self._prepare(body), self._prepare(residual))
        for block in self.up:
            y = block(y)
        n, h, w = y.shape[0], 2 * y.shape[2], 2 * y.shape[3]
        logits = torch.empty((n, h, w), dtype=torch.float32, device=y.device)
        _write_image_phases(self.head, y, logits)
        return logits.sigmoid_()[:, None]

    def decode(self, features: torch.Tensor, steering: torch.Tensor) -> torch.Tensor:
        body_f, res_f = self.first_up.feature_terms(features.to(self.dtype))
        body_a, res_a = self._action_terms(steering)
        return self._decode_terms(body_f + body_a, res_f + res_a)

    def forward(self, obs: torch.Tensor, steering: torch.Tensor) -> torch.Tensor:
        return self.decode(self.encode(obs), steering)

    def feature_terms(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """The per-ego part of the first up block `(B, C, b, b)` x 2 for masks `(B, 1, H, W)`:
        computed once per decision, whichever candidates are then decoded."""
        return self.first_up.feature_terms(self.encode(obs))

    def _candidate_sums(self, terms: tuple[torch.Tensor, torch.Tensor], candidates: torch.Tensor,
                        index: torch.Tensor | None) -> tuple[torch.Tensor, torch.Tensor, int]:
        """The first up block's summed terms `(B*M, C, b, b)` x 2 of every ego's candidates, and M."""
        body_f, res_f = terms                                           # (B, C, b, b)
        body_a, res_a = self._candidate_terms(candidates)               # (K, C, b, b)
        if index is None:
            body, res = body_f[:, None] + body_a[None], res_f[:, None] + res_a[None]
        else:
            body, res = body_f[:, None] + body_a[index], res_f[:, None] + res_a[index]
        return body.flatten(0, 1), res.flatten(0, 1), body.shape[1]

    def decode_candidates(self, terms: tuple[torch.Tensor, torch.Tensor], candidates: torch.Tensor,
                          index: torch.Tensor | None = None) -> torch.Tensor:
        """Futures `(B, M, H, W)` from `feature_terms`: every candidate `(K,)` for every ego (M = K),
        or each ego's own candidates `index (B, M)` into them."""
        body, res, m = self._candidate_sums(terms, candidates, index)
        out = self._decode_terms(body, res)
        return out.reshape(-1, m, *out.shape[-2:])

    def decode_candidates_with(self, terms: tuple[torch.Tensor, torch.Tensor], candidates: torch.Tensor,
                               index: torch.Tensor | None, other_terms: tuple[torch.Tensor, torch.Tensor],
                               other_steering: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """`decode_candidates` and, in the same decoder pass, the futures `(E, H, W)` of other
        encoded masks `other_terms` `(E, C, b, b)` x 2 under one steering each `(E,)` (the
        planner's imagined preferences): one ego's decision then runs the decoder's operations
        once, not twice. The same values as decoding them apart."""
        body, res, m = self._candidate_sums(terms, candidates, index)
        body_o, res_o = self._action_terms(other_steering)
        out = self._decode_terms(torch.cat([body, other_terms[0] + body_o]), torch.cat([res, other_terms[1] + res_o]))
        n = body.shape[0]
        return out[:n].reshape(-1, m, *out.shape[-2:]), out[n:, 0]

    def imagine(self, obs: torch.Tensor, candidates: torch.Tensor) -> torch.Tensor:
        """Futures `(B, K, H, W)` for masks `(B, 1, H, W)` and candidates `(K,)`."""
        return self.decode_candidates(self.feature_terms(obs), candidates)
