"""`pml-sumo info`: what a bug report needs: versions, this CPU's numeric path, threads, GPU."""
from __future__ import annotations

import argparse
import os
import platform
from importlib import metadata

NAME = "info"
HELP = ("Print versions (pml_sumo, SUMO, torch, numba, ...), this CPU's capability, the precision and "
        "kernels the learned agents will use, threads and any GPU torch sees: paste it into a bug report.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--precision", choices=["auto", "bf16", "fp32"], default="auto",
                        help="the precision to resolve (default auto, as the learned agents do)")


def _version(dist: str) -> str:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return "not installed"


def _sumo_version() -> str:
    try:
        import libsumo

        return str(libsumo.getVersion()[1]) if hasattr(libsumo, "getVersion") else _version("libsumo")
    except Exception as exc:  # noqa: BLE001 - a bug report wants the failure, whatever it is
        return f"libsumo fails to load: {exc}"


def _cpu_model() -> str:
    try:
        for line in open("/proc/cpuinfo", encoding="utf-8"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def info_lines(precision: str = "auto") -> list[tuple[str, str]]:
    """(what, value) pairs of `pml-sumo info`."""
    import torch

    import pml_sumo
    from pml_sumo.errors import ConfigError
    from pml_sumo.models import inference
    from pml_sumo.models.precision import PRECISION_ENV_VAR, numeric_support, resolve_precision

    support = numeric_support()
    try:
        resolved = resolve_precision(precision, "inference")
    except ConfigError as exc:
        resolved = f"refused: {exc}"
    try:
        training = resolve_precision(precision, "training")
    except ConfigError as exc:
        training = f"refused: {exc}"
    bf16 = resolved == "bf16"
    kernels = ("oneDNN fused convolutions with packed bf16 weights, numba bf16 pooling and phase kernels" if bf16
               else "oneDNN fused fp32 convolutions with packed weights, torch pooling and phase copies"
               if inference._MKLDNN else "plain torch fp32 operations")
    gpu = (", ".join(torch.cuda.get_device_name(i) for i in range(torch.cuda.device_count()))
           if torch.cuda.is_available() else "none seen by torch")
    return [
        ("pml_sumo", f"{pml_sumo.__version__} ({os.path.dirname(pml_sumo.__file__)})"),
        ("python", f"{platform.python_version()} on {platform.system()} {platform.machine()}"),
        ("SUMO (libsumo)", _sumo_version()),
        ("eclipse-sumo, sumolib", f"{_version('eclipse-sumo')}, {_version('sumolib')}"),
        ("torch", f"{torch.__version__} (oneDNN {'yes' if torch.backends.mkldnn.is_available() else 'no'})"),
        ("numba", _version("numba")),
        ("numpy, opencv", f"{_version('numpy')}, {_version('opencv-python-headless')}"),
        ("CPU", f"{_cpu_model()}; {support.label()}"),
        ("bf16 probe", "runs" if support.bf16_inference else f"refused ({support.probe_error})"),
        (PRECISION_ENV_VAR, os.environ.get(PRECISION_ENV_VAR, "(not set)")),
        ("learned agents' precision", f"{resolved} (asked: {precision})"),
        ("learned agents' kernels", kernels),
        ("training precision", training),
        ("threads", f"torch {torch.get_num_threads()} of {os.cpu_count()} CPUs"),
        ("GPU", gpu),
    ]


def run(args: argparse.Namespace) -> int:
    rows = info_lines(args.precision)
    width = max(len(k) for k, _ in rows)
    for key, value in rows:
        print(f"{key:<{width}}  {value}")
    return 0
