"""Compare two evaluation results files episode by episode (behaviour-unchanged checks).

    python tools/compare_results.py OLD/results.csv NEW/results.csv [--tolerance 0]

Rows are matched by `episode_id`; the columns that describe the run rather than the episode
(wall time, worker, timestamps, attempt, trace path) are left out. Prints every difference and
exits 1 if there is one (or if either file has episodes the other lacks).
"""
from __future__ import annotations

import argparse
import sys

import numpy as np
import pandas as pd

RUN_COLUMNS = {"wall_s", "worker", "finished_at", "attempt", "trace", "session_egos"}


def compare(old: pd.DataFrame, new: pd.DataFrame, tolerance: float = 0.0) -> list[str]:
    """Differences between two results frames, one line each."""
    out = []
    old_ids, new_ids = set(old.episode_id), set(new.episode_id)
    for missing in sorted(old_ids - new_ids):
        out.append(f"{missing}: only in the old results")
    for extra in sorted(new_ids - old_ids):
        out.append(f"{extra}: only in the new results")
    cols = [c for c in old.columns if c in new.columns and c not in RUN_COLUMNS]
    a = old.set_index("episode_id").loc[sorted(old_ids & new_ids), [c for c in cols if c != "episode_id"]]
    b = new.set_index("episode_id").loc[a.index, a.columns]
    for col in a.columns:
        x, y = a[col], b[col]
        if pd.api.types.is_numeric_dtype(x) and pd.api.types.is_numeric_dtype(y):
            same = np.isclose(x.to_numpy(float), y.to_numpy(float), rtol=0.0, atol=tolerance, equal_nan=True)
        else:
            same = (x.fillna("").astype(str) == y.fillna("").astype(str)).to_numpy()
        for ep in a.index[~same]:
            out.append(f"{ep}: {col} {x[ep]!r} -> {y[ep]!r}")
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--tolerance", type=float, default=0.0, help="absolute tolerance for numbers (default 0: exact)")
    args = parser.parse_args(argv)
    old, new = pd.read_csv(args.old), pd.read_csv(args.new)
    diffs = compare(old, new, args.tolerance)
    for line in diffs:
        print(line)
    print(f"{len(set(old.episode_id) & set(new.episode_id))} episodes compared, {len(diffs)} differences")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
