"""Summarise evaluation runs side by side: per run folder and agent, success, mean and worst lane
deviation, and how many lane variants lie above a threshold.

    python studies/summarise_runs.py RUN_DIR [RUN_DIR ...] [--tracks B C] [--threshold-m 0.2]
"""
import argparse
from pathlib import Path

import pandas as pd
from pml_sumo.eval.tables import markdown


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path, help="folders written by `pml-sumo evaluate --out`")
    ap.add_argument("--tracks", nargs="*", default=None, help="only these track ids (default: all)")
    ap.add_argument("--threshold-m", type=float, default=0.20)
    args = ap.parse_args()
    rows = []
    for run in args.runs:
        df = pd.read_csv(run / "results.csv")
        df = df[df["perturbation"] == "none"] if "perturbation" in df else df
        if args.tracks:
            df = df[df["track"].isin(args.tracks)]
        for agent, d in df.groupby("agent", sort=False):
            rows.append({"run": run.name, "agent": agent, "episodes": len(d),
                         "success %": round(100 * d["success"].mean(), 1),
                         "mean m": round(d["mean_deviation_m"].mean(), 3),
                         "worst lane m": round(d["mean_deviation_m"].max(), 3),
                         f"lanes > {args.threshold_m:g} m": int((d["mean_deviation_m"] > args.threshold_m).sum())})
    print(markdown(pd.DataFrame(rows), floats={"success %": "{:.1f}"}))


if __name__ == "__main__":
    main()
