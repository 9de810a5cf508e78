"""`pml-sumo train-forward`: train the forward model f_s on an exploration dataset (resumable)."""
from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

from pml_sumo.commands import arg_types
from pml_sumo.models.forward import PRESETS
from pml_sumo.training.train_forward import TrainConfig, train_forward
from pml_sumo.utils.output_paths import check_output_dir

NAME = "train-forward"
HELP = "Train the forward transition model on a dataset; resumes from OUT/last; writes OUT/best and a curve."


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--data", type=Path, required=True, help="dataset folder from `pml-sumo collect`")
    parser.add_argument("--out", type=Path, required=True, help="run folder (checkpoints last/, best/)")
    parser.add_argument("--preset", choices=["cpu", "paper"], default="cpu",
                        help="architecture preset: cpu (64 px, width 0.5) or paper (160 px, width 1)")
    parser.add_argument("--image-size", type=int, default=None, help="input size in pixels (overrides preset)")
    parser.add_argument("--width", type=float, default=None, help="filter width multiplier (overrides preset)")
    parser.add_argument("--up-filters", type=_filters, default=None,
                        help="decoder filter counts before --width, comma-separated (preset: 256,128,64,32); "
                             "fewer make every imagined future cheaper")
    parser.add_argument("--distill-from", default="", metavar="MODEL",
                        help="a trained forward model (shipped name such as `forward`, or a checkpoint folder) "
                             "whose predictions the loss also matches (distillation)")
    parser.add_argument("--distill-weight", type=float, default=None,
                        help="weight of the teacher's predictions in the loss (default 0.5 with --distill-from)")
    parser.add_argument("--distill-candidates", type=int, default=0, metavar="K",
                        help="also match the teacher's futures at K more steering values per pair, drawn "
                             "uniformly from [-1, 1] (default 0: only at the demonstrated steering)")
    parser.add_argument("--distill-near", type=float, default=0.0, metavar="SHARE",
                        help="the share of --distill-candidates drawn within 0.2 of the pair's demonstrated "
                             "steering instead (default 0)")
    parser.add_argument("--init-from", default="", metavar="MODEL",
                        help="start from this model's tensors wherever name and shape agree (e.g. the encoder)")
    parser.add_argument("--epochs", type=int, default=10)
    parser.add_argument("--batch-size", type=int, default=128)
    parser.add_argument("--lr", type=arg_types.learning_rate, default=1e-4)
    parser.add_argument("--loss", choices=["bce", "mse", "bce+ssim"], default="bce")
    parser.add_argument("--seed", type=arg_types.seed, default=0)
    parser.add_argument("--lr-schedule", choices=["constant", "cosine"], default="constant",
                        help="learning rate: constant (default) or a half cosine over --epochs down to 5%% of --lr "
                             "(a resume that extends --epochs stretches the rest of it)")
    parser.add_argument("--precision", choices=["auto", "bf16", "fp32"], default="auto",
                        help="training arithmetic: auto (default: bf16 autocast where the CPU runs bf16 natively, "
                             "AMX or AVX512-BF16; fp32 elsewhere, where bf16 is emulated and ~30x slower), bf16 or fp32")
    parser.add_argument("--force-resume", action="store_true",
                        help="continue OUT/last even with other data or options, or without its optimizer state")
    parser.add_argument("--threads", type=arg_types.threads, default=0, help="torch threads (default: every core)")


def _filters(text: str) -> tuple[int, ...]:
    try:
        values = tuple(int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a comma-separated list of filter counts, e.g. 128,64,32,16")
    if not values or min(values) < 1:
        raise argparse.ArgumentTypeError(f"filter counts {text!r} must be positive integers")
    return values


def run(args: argparse.Namespace) -> int:
    check_output_dir(args.out, "--out")

    model_cfg = PRESETS[args.preset]
    if args.image_size is not None:
        model_cfg = replace(model_cfg, image_size_px=args.image_size)
    if args.width is not None:
        model_cfg = replace(model_cfg, width=args.width)
    if args.up_filters is not None:
        model_cfg = replace(model_cfg, up_filters=args.up_filters)
    distill_weight = args.distill_weight if args.distill_weight is not None else (0.5 if args.distill_from else 0.0)
    cfg = TrainConfig(epochs=args.epochs, batch_size=args.batch_size, lr=args.lr, loss=args.loss,
                      seed=args.seed, threads=args.threads,
                      precision=args.precision, lr_schedule=args.lr_schedule, distill_from=args.distill_from,
                      distill_weight=distill_weight, init_from=args.init_from,
                      distill_candidates=args.distill_candidates, distill_near=args.distill_near)
    result = train_forward(args.data, args.out, model_cfg, cfg, command="pml-sumo " + " ".join(sys.argv[1:]),
                          force_resume=args.force_resume)
    last = result["history"][-1]
    print(f"done: {len(result['history'])} epochs; val identifiability {last['identifiability']:.3f}, "
          f"pred SSIM {last['pred_ssim']:.3f} vs copy {last['copy_ssim']:.3f} -> {args.out}")
    return 0
