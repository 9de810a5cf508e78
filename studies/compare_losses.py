"""Does the forward model's loss change how PML drives? Compares the pml rows of evaluation runs.

Each run drives the 24 B/C episodes of the three unseen towns with one forward model trained by
the same command but for its loss (all on the same data, 6 epochs, lr 1e-3):

    pml-sumo train-forward --data DATA --out runs/fwd_mse --epochs 6 --lr 1e-3 --loss mse
    pml-sumo train-forward --data DATA --out runs/fwd_bce_ssim --epochs 6 --lr 1e-3 --loss bce+ssim
    pml-sumo evaluate --town village --town bridges --town mountain --track B --track C --agent pml \\
        --workers 2 --out runs/eval_loss_bce                      # the shipped model (bce)
    pml-sumo evaluate ... --agent-option pml:model_dir=runs/fwd_mse/best --out runs/eval_loss_mse
    python studies/compare_losses.py runs/eval_loss_bce/results.csv runs/eval_loss_mse/results.csv ...

Prints success and mean deviation per run and, against the first run, the paired per-episode
difference with its standard error.
"""
import sys

import numpy as np
import pandas as pd

KEY = ["town", "track", "lane"]


def pml_rows(path: str) -> pd.DataFrame:
    d = pd.read_csv(path)
    d = d[(d.agent == "pml") & d.town.isin(["village", "bridges", "mountain"]) & d.track.isin(["B", "C"])]
    return d.set_index(KEY).sort_index()


def main() -> None:
    runs = [(path, pml_rows(path)) for path in sys.argv[1:]]
    base_path, base = runs[0]
    for path, d in runs:
        per_town = d.groupby("town")["mean_deviation_m"].mean().round(3).to_dict()
        line = (f"{path}: {len(d)} episodes, success {100 * d.success.mean():.1f} %, "
                f"mean deviation {d.mean_deviation_m.mean():.3f} m, per town {per_town}")
        if path != base_path:
            diff = (d.mean_deviation_m - base.mean_deviation_m).dropna()
            line += (f"; vs {base_path}: {diff.mean():+.4f} m +- {diff.std() / np.sqrt(len(diff)):.4f} "
                     f"(standard error), lower in {(diff < 0).sum()} of {len(diff)} episodes")
        print(line)


if __name__ == "__main__":
    main()
