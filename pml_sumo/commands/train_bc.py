"""`pml-sumo train-bc`: train the behavioural-cloning baseline on demonstrations (resumable)."""
from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

from pml_sumo.commands import arg_types
from pml_sumo.driving.interface import COMMANDS
from pml_sumo.models.bc import BC_PRESETS
from pml_sumo.training.train_bc import BCTrainConfig, train_bc
from pml_sumo.utils.output_paths import check_output_dir

NAME = "train-bc"
HELP = ("Train the BC network (the paper's CNN) on demonstrations with flips and steering-bin balancing; "
        "resumes from OUT/last; writes OUT/best and a training curve.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--data", type=Path, required=True, help="dataset folder from `pml-sumo collect-demos`")
    parser.add_argument("--out", type=Path, required=True, help="run folder (checkpoints last/, best/)")
    parser.add_argument("--preset", choices=["cpu", "paper"], default="cpu",
                        help="input size preset: cpu (64 px) or paper (160 px)")
    parser.add_argument("--image-size", type=int, default=None, help="input size in pixels (overrides preset)")
    parser.add_argument("--epochs", type=int, default=25)
    parser.add_argument("--batch-size", type=int, default=64)
    parser.add_argument("--lr", type=arg_types.learning_rate, default=1e-3)
    parser.add_argument("--bins", type=int, default=21, help="steering bins for balancing (centred on -1..1)")
    parser.add_argument("--per-bin", type=int, default=None,
                        help="samples per bin after balancing (default: the paper's kept share of the data)")
    parser.add_argument("--no-flip", action="store_true", help="do not add mirrored copies")
    parser.add_argument("--holdout", type=float, default=0.1, help="share of road sections held out")
    parser.add_argument("--seed", type=arg_types.seed, default=0)
    parser.add_argument("--commands", action="store_true",
                        help="command-conditioned BC: one output branch per navigator command (follow, left, right, "
                             "straight), as conditional imitation learning; needs demonstrations with commands")
    parser.add_argument("--precision", choices=["auto", "bf16", "fp32"], default="auto",
                        help="training arithmetic: auto (default: bf16 autocast where the CPU runs bf16 natively, "
                             "AMX or AVX512-BF16; fp32 elsewhere, where bf16 is emulated and ~30x slower), bf16 or fp32")
    parser.add_argument("--force-resume", action="store_true",
                        help="continue OUT/last even with other data or options, or without its optimizer state")
    parser.add_argument("--threads", type=arg_types.threads, default=0, help="torch threads (default: torch's choice)")


def run(args: argparse.Namespace) -> int:
    check_output_dir(args.out, "--out")

    model_cfg = BC_PRESETS[args.preset]
    if args.image_size is not None:
        model_cfg = replace(model_cfg, image_size_px=args.image_size)
    if args.commands:
        model_cfg = replace(model_cfg, commands=len(COMMANDS))
    cfg = BCTrainConfig(epochs=args.epochs, batch_size=args.batch_size, lr=args.lr, seed=args.seed,
                        holdout_fraction=args.holdout, flip=not args.no_flip, n_bins=args.bins,
                        per_bin=args.per_bin, threads=args.threads, precision=args.precision)
    result = train_bc(args.data, args.out, model_cfg, cfg, command=arg_types.command_line(args, NAME), force_resume=args.force_resume)
    last = result["history"][-1]
    print(f"done: {len(result['history'])} epochs in {result['seconds']:.0f} s; last val MSE {last['val_mse']:.4f} "
          f"MAE {last['val_mae']:.4f}; best val MSE {result['best_val_mse']:.4f} -> {args.out}/best")
    return 0
