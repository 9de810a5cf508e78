"""Parameters and FLOPs of one decision (encoder once, 21 imagined futures) of the shipped forward models.

    python benchmarks/model_cost.py [--model forward --model forward-small]
"""
from __future__ import annotations

import argparse

import torch
from torch.utils.flop_counter import FlopCounterMode

from pml_sumo.models.forward import count_parameters
from pml_sumo.models.loading import checkpoint_dir, load_forward_model


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", action="append", default=None, help="shipped name or checkpoint folder (repeatable)")
    args = ap.parse_args()
    for name in args.model or ["forward", "forward-small"]:
        model, _ = load_forward_model(checkpoint_dir(name))
        n = model.config.image_size_px
        with torch.no_grad(), FlopCounterMode(display=False) as flops:
            model.eval().imagine(torch.rand(1, 1, n, n), torch.linspace(-1, 1, 21))
        print(f"{name}: {count_parameters(model):,} parameters, {flops.get_total_flops() / 1e9:.2f} GFLOP per decision")


if __name__ == "__main__":
    main()
