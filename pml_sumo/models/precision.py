"""Which numeric path the learned models take on this machine: bf16 or fp32.

bf16 with oneDNN's packed weights is several times faster on CPUs that run bfloat16 natively
(AMX, AVX-512 BF16) and is refused outright by oneDNN on CPUs without AVX-512 (most AMD and
desktop Intel CPUs: "bf16 path needs the cpu support avx_ne_convert or avx512bw, avx512vl and
avx512dq"). `precision="auto"` (the default everywhere) asks torch what this CPU supports and
probes the one bf16 oneDNN call the inference model needs; training autocasts to bf16 only where
the CPU has native bf16 arithmetic (emulated bf16 trains about 30 times slower than fp32).

The environment variable `PML_SUMO_PRECISION` (`fp32` or `bf16`) replaces "auto": CI forces the
portable path with `PML_SUMO_PRECISION=fp32` on machines that would take bf16. `tools/as_avx2 CMD`
goes further and runs CMD as on an AVX2 CPU (torch's AVX2 kernels, oneDNN capped at AVX2, numba
compiled for Haswell), so the probe is refused as it is on such a CPU.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import torch

from pml_sumo.errors import ConfigError

PRECISIONS = ("auto", "bf16", "fp32")
PRECISION_ENV_VAR = "PML_SUMO_PRECISION"
Purpose = Literal["inference", "training"]


@dataclass(frozen=True)
class NumericSupport:
    """What this CPU and this torch build can do in bfloat16.

    cpu_capability: torch's dispatch level ("AVX2", "AVX512", "DEFAULT", ...).
    bf16_inference: the bf16 oneDNN convolution with packed weights runs here (probed).
    bf16_native: the CPU computes bf16 in hardware (AMX tiles or AVX-512 BF16), so bf16 autocast
    training is faster than fp32 rather than emulated.
    """

    cpu_capability: str
    bf16_inference: bool
    bf16_native: bool
    amx: bool
    avx512_bf16: bool
    probe_error: str = ""
    onednn_isa_cap: str = ""   # ONEDNN_MAX_CPU_ISA where set (`tools/as_avx2` sets AVX2)

    def label(self) -> str:
        """A short description for benchmark rows and bug reports, e.g. 'AVX2, no bf16'."""
        extra = [name for name, has in (("AMX", self.amx), ("AVX512-BF16", self.avx512_bf16)) if has]
        bf16 = "bf16 native" if self.bf16_native else ("bf16 emulated" if self.bf16_inference else "no bf16")
        cap = [f"oneDNN capped at {self.onednn_isa_cap}"] if self.onednn_isa_cap else []
        return ", ".join([self.cpu_capability, *extra, bf16, *cap])


def _cpu_flag(name: str) -> bool:
    check = getattr(torch.cpu, f"_is_{name}_supported", None)
    try:
        return bool(check()) if check is not None else False
    except RuntimeError:
        return False


def _probe_bf16_onednn() -> str:
    """'' if a tiny bf16 oneDNN convolution with packed weights runs here, else the error."""
    if not (torch.backends.mkldnn.is_available() and hasattr(torch.ops.mkldnn, "_convolution_pointwise")
            and hasattr(torch._C._nn, "mkldnn_reorder_conv2d_weight")):
        return "this torch build has no oneDNN bf16 convolution"
    try:
        w = torch.ones(4, 4, 3, 3, dtype=torch.bfloat16)
        x = torch.ones(1, 4, 4, 4, dtype=torch.bfloat16).contiguous(memory_format=torch.channels_last)
        packed = torch._C._nn.mkldnn_reorder_conv2d_weight(w.to_mkldnn(), [1, 1], [1, 1], [1, 1], 1)
        out = torch.ops.mkldnn._convolution_pointwise(x, packed, None, [1, 1], [1, 1], [1, 1], 1, "none", [], "")
        if not bool(torch.isfinite(out.float()).all()):
            return "the bf16 oneDNN convolution gave non-finite values"
    except RuntimeError as exc:
        return str(exc).splitlines()[0]
    return ""


@lru_cache(maxsize=1)
def numeric_support() -> NumericSupport:
    """This machine's bfloat16 support (probed once per process)."""
    error = _probe_bf16_onednn()
    amx, avx512_bf16 = _cpu_flag("amx_tile"), _cpu_flag("avx512_bf16")
    return NumericSupport(cpu_capability=torch.backends.cpu.get_cpu_capability(), bf16_inference=not error,
                          bf16_native=not error and (amx or avx512_bf16), amx=amx, avx512_bf16=avx512_bf16,
                          probe_error=error, onednn_isa_cap=os.environ.get("ONEDNN_MAX_CPU_ISA", "").strip())


def check_precision_name(precision: str) -> str:
    if precision not in PRECISIONS:
        raise ConfigError(f"precision {precision!r} is not one of {list(PRECISIONS)}")
    return precision


def requested_precision(precision: str = "auto") -> str:
    """`precision`, with "auto" replaced by `PML_SUMO_PRECISION` where that is set."""
    check_precision_name(precision)
    forced = os.environ.get(PRECISION_ENV_VAR, "").strip().lower()
    if precision == "auto" and forced:
        if forced not in PRECISIONS:
            raise ConfigError(f"{PRECISION_ENV_VAR}={forced!r} is not one of {list(PRECISIONS)}")
        return forced
    return precision


def resolve_precision(precision: str = "auto", purpose: Purpose = "inference", device: str | torch.device = "cpu") -> str:
    """'bf16' or 'fp32' for `precision` ('auto', 'bf16', 'fp32') on this machine.

    'auto': bf16 where it runs (inference) or runs natively (training), fp32 otherwise. 'bf16' on a
    CPU that cannot run it (or would emulate it, for training) is a ConfigError naming the CPU's
    capability and the option that works.
    """
    precision = requested_precision(precision)
    if precision == "fp32":
        return "fp32"
    device = torch.device(device)
    if device.type == "cuda":
        supported = torch.cuda.is_available() and torch.cuda.is_bf16_supported()
        if precision == "bf16" and not supported:
            raise ConfigError("precision 'bf16' asked for, but this GPU does not support bfloat16; use precision='fp32' or 'auto'")
        return "bf16" if supported else "fp32"
    support = numeric_support()
    ok = support.bf16_inference if purpose == "inference" else support.bf16_native
    if precision == "bf16" and not ok:
        why = (f"oneDNN refuses bf16 here ({support.probe_error})" if not support.bf16_inference
               else "this CPU emulates bf16 (no AMX or AVX512-BF16), so bf16 training runs many times slower than fp32")
        raise ConfigError(f"precision 'bf16' for {purpose} is not available on this CPU ({support.label()}): {why}; "
                          "use precision='fp32' (or 'auto', which chooses it here)")
    return "bf16" if ok else "fp32"


def torch_dtype(precision: str) -> torch.dtype:
    """The torch dtype of a resolved precision ('bf16' or 'fp32')."""
    return {"bf16": torch.bfloat16, "fp32": torch.float32}[precision]


# oneDNN's fp32 convolution backward on AVX2 CPUs corrupts the heap for convolutions of fewer than
# 8 channels (torch 2.13: "corrupted double-linked list" in a ForwardModel of width 0.125 or less,
# `tests/training/test_precision.py`); training such a model there runs torch's own kernels instead
ONEDNN_MIN_TRAIN_CHANNELS = 8


def onednn_trains(model: torch.nn.Module) -> bool:
    """Whether training `model` may use oneDNN on this CPU (see `ONEDNN_MIN_TRAIN_CHANNELS`)."""
    if numeric_support().cpu_capability.startswith("AVX512"):
        return True
    convs = [m for m in model.modules() if isinstance(m, (torch.nn.Conv2d, torch.nn.ConvTranspose2d))
             and min(m.in_channels, m.out_channels) > 1]     # the one-channel input and output convolutions run
    return all(min(m.in_channels, m.out_channels) >= ONEDNN_MIN_TRAIN_CHANNELS for m in convs)
