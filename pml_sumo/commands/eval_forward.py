"""`pml-sumo eval-forward`: forward-model metrics on datasets and a PNG grid of predictions."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pml_sumo.errors import ConfigError
from pml_sumo.models.checkpoint import update_card
from pml_sumo.models.loading import load_forward_model, shipped_model_dir
from pml_sumo.training.evaluate_forward import evaluate_forward, save_prediction_grid, time_per_candidate_ms
from pml_sumo.utils.output_paths import check_output_file

NAME = "eval-forward"
HELP = ("Report prediction SSIM, the copy-current-frame baseline and action identifiability (with the exact "
        "simulator's ceiling) of a forward model; save a PNG grid of predictions.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--model", type=Path, default=None, help="checkpoint folder (default: the shipped model)")
    parser.add_argument("--data", type=Path, nargs="+", required=True, help="dataset folders (any towns)")
    parser.add_argument("--max-pairs", type=int, default=1000, help="pairs scored per dataset")
    parser.add_argument("--no-ceiling", action="store_true", help="skip the exact-simulator ceiling")
    parser.add_argument("--grid", type=Path, default=None, help="PNG grid file (default: MODEL/predictions.png)")
    parser.add_argument("--csv", type=Path, default=None, help="also write the table as CSV")
    parser.add_argument("--write-card", action="store_true",
                        help="record the table and the forward-pass time per candidate in the model's card")


def run(args: argparse.Namespace) -> int:
    if args.max_pairs < 1:
        raise ConfigError(f"--max-pairs {args.max_pairs} must be a positive number of pairs")
    if args.grid:
        check_output_file(args.grid, (".png",), "--grid")
    if args.csv:
        check_output_file(args.csv, (".csv",), "--csv")
    model_dir = args.model or shipped_model_dir("forward")
    model, card = load_forward_model(model_dir)
    table = evaluate_forward(model, card, args.data, args.max_pairs, ceiling=not args.no_ceiling)
    cols = [c for c in ("town", "split", "n_pairs", "pred_ssim", "copy_ssim", "identifiability",
                        "identifiability_exact_sim", "steering_abs_err") if c in table]
    print(table[cols].to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    if args.csv:
        table.to_csv(args.csv, index=False)
    if args.write_card:
        timing = time_per_candidate_ms(model)
        update_card(model_dir, {"evaluation": {"command": "pml-sumo " + " ".join(sys.argv[1:]),
                                               "table": table.to_dict(orient="records")},
                                "timing": timing})
        print(f"forward pass per candidate: {timing}")
    grid = save_prediction_grid(model, args.data[0], args.grid or Path(model_dir) / "predictions.png")
    print(f"prediction grid -> {grid}")
    return 0
