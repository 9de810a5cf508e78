"""Does the forward model's loss change how PML drives? Compares pml rows of two evaluation runs.

    pml-sumo train-forward --data DATA --out runs/fwd_bce_ssim --epochs 6 --lr 1e-3 --loss bce+ssim
    pml-sumo evaluate --town village --town bridges --town mountain --track B --track C --agent pml \\
        --agent-option pml:model_dir=runs/fwd_bce_ssim/best --out runs/eval_bce_ssim
    python studies/compare_losses.py runs/eval_full/results.csv runs/eval_bce_ssim/results.csv
"""
import sys

import pandas as pd


def main() -> None:
    for path in sys.argv[1:]:
        d = pd.read_csv(path)
        d = d[(d.agent == "pml") & d.town.isin(["village", "bridges", "mountain"]) & d.track.isin(["B", "C"])]
        per_town = d.groupby("town")["mean_deviation_m"].mean().round(3).to_dict()
        print(f"{path}: {len(d)} episodes, success {100 * d.success.mean():.1f} %, "
              f"mean deviation {d.mean_deviation_m.mean():.3f} m, per town {per_town}")


if __name__ == "__main__":
    main()
