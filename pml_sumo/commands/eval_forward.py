"""`pml-sumo eval-forward`: forward-model metrics on datasets and a PNG grid of predictions."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

from pml_sumo.errors import ConfigError
from pml_sumo.models.checkpoint import update_card
from pml_sumo.models.loading import checkpoint_dir, load_forward_model
from pml_sumo.training.evaluate_forward import (
    evaluate_forward,
    expand_datasets,
    family_table,
    save_prediction_grid,
    time_per_candidate_ms,
)
from pml_sumo.utils.output_paths import check_output_file

NAME = "eval-forward"
HELP = ("Report prediction SSIM, the copy-current-frame baseline and action identifiability (with the exact "
        "simulator's ceiling) of a forward model; save a PNG grid of predictions.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--model", type=Path, action="append", default=None,
                        help="checkpoint folder, or a shipped model's name (forward, forward-highway); repeat it "
                             "to compare models side by side (default: the shipped generalist)")
    parser.add_argument("--data", type=Path, nargs="+", required=True,
                        help="dataset or corpus folders (a corpus is scored per member network)")
    parser.add_argument("--max-pairs", type=int, default=1000, help="pairs scored per dataset")
    parser.add_argument("--no-ceiling", action="store_true", help="skip the exact-simulator ceiling")
    parser.add_argument("--grid", type=Path, default=None,
                        help="PNG grid file (default: predictions_MODEL.png in the current folder; never written "
                             "into a model's folder unless named)")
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
    model_dirs = [_model_dir(m) for m in (args.model or [Path("forward")])]
    tables = []
    for model_dir in model_dirs:
        model, card = load_forward_model(model_dir)
        # the exact simulator's ceiling does not depend on the model: computed once per set of scored pairs
        first = tables[0][2] if tables else None
        reuse = first is not None and not args.no_ceiling
        table = evaluate_forward(model, card, args.data, args.max_pairs,
                                 ceiling=not args.no_ceiling and not reuse, progress=True)
        if reuse:
            if list(first["split"]) == list(table["split"]):
                table["identifiability_exact_sim"] = first["identifiability_exact_sim"].to_numpy()
            else:  # other pairs scored (another model's own held-out places): its own ceiling
                table = evaluate_forward(model, card, args.data, args.max_pairs, ceiling=True, progress=True)
        table.insert(0, "model", _model_label(model_dir, "/"))
        tables.append((model_dir, model, table))
    table = pd.concat([t for _, _, t in tables], ignore_index=True)
    cols = [c for c in ("model", "family", "town", "split", "n_pairs", "pred_ssim", "copy_ssim", "identifiability",
                        "identifiability_exact_sim", "steering_abs_err") if c in table]
    print(table[cols].to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    print("\nper family (pair-weighted means):")
    print(family_table(table).to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    if args.csv:
        table.to_csv(args.csv, index=False)
    for model_dir, model, own in tables:
        if args.write_card:
            timing = time_per_candidate_ms(model)
            update_card(model_dir, {"evaluation": {"command": "pml-sumo " + " ".join(sys.argv[1:]),
                                                   "table": own.to_dict(orient="records")},
                                    "timing": timing})
            print(f"{model_dir.name}: forward pass per candidate: {timing}")
        grid = save_prediction_grid(model, next(iter(expand_datasets(args.data))), _grid_path(args.grid, model_dir,
                                                                                           len(tables)))
        print(f"prediction grid -> {grid}")
    return 0


def _model_dir(value: Path) -> Path:
    """A checkpoint folder, or the folder of the shipped model named `value`."""
    return checkpoint_dir(value, "--model")


def _model_label(model_dir: Path, sep: str) -> str:
    """A model's name in tables and file names: its folder, with the run's for `best` / `last`."""
    return f"{model_dir.parent.name}{sep}{model_dir.name}" if model_dir.name in ("best", "last") else model_dir.name


def _grid_path(grid: Path | None, model_dir: Path, n_models: int) -> Path:
    """--grid (with the model's name added when several models are compared), else
    predictions_MODEL.png in the current folder (a model's own folder, shipped ones included, is left as it is)."""
    if grid is None:
        return Path(f"predictions_{_model_label(model_dir, '_')}.png")
    return grid if n_models == 1 else grid.with_name(f"{grid.stem}_{model_dir.name}{grid.suffix}")
