"""Compare two evaluation results files episode by episode (behaviour-unchanged checks).

    python tools/compare_results.py OLD/results.csv NEW/results.csv [--tolerance 0] [--ignore-options]

Rows are matched by `episode_id` (`--ignore-options`: by its readable prefix, without the hash of
every field, so that a run whose `--agent-option`s restore an older behaviour is matched with the
older run's episodes); the columns that describe the run rather than the episode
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


def without_hash(results: pd.DataFrame, path: str) -> pd.DataFrame:
    """The results with each `episode_id` cut to its readable prefix (an error if two then clash)."""
    out = results.assign(episode_id=results.episode_id.str.replace(r"-[0-9a-f]{10}$", "", regex=True))
    clash = out.episode_id[out.episode_id.duplicated()]
    if len(clash):
        raise SystemExit(f"{path}: episodes {sorted(set(clash))[:3]} differ only in their hash; "
                         "compare them without --ignore-options")
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--tolerance", type=float, default=0.0, help="absolute tolerance for numbers (default 0: exact)")
    parser.add_argument("--ignore-options", action="store_true",
                        help="match episodes by their id without its hash (runs with other agent options)")
    args = parser.parse_args(argv)
    old, new = pd.read_csv(args.old), pd.read_csv(args.new)
    if args.ignore_options:
        old, new = without_hash(old, args.old), without_hash(new, args.new)
    diffs = compare(old, new, args.tolerance)
    for line in diffs:
        print(line)
    print(f"{len(set(old.episode_id) & set(new.episode_id))} episodes compared, {len(diffs)} differences")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
