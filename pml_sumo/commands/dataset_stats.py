"""`pml-sumo dataset-stats`: size, steering histogram and deviation spread of a dataset."""
from __future__ import annotations

import argparse
from pathlib import Path

from pml_sumo.data.stats import dataset_stats, save_histogram_png
from pml_sumo.utils.output_paths import check_output_file

NAME = "dataset-stats"
HELP = ("Print a dataset's size, steering histogram (0.1 bins), deviation spread and pairs per road; "
        "save the histogram PNG.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("data", type=Path, help="dataset folder")
    parser.add_argument("-o", "--output", type=Path, default=None,
                        help="histogram PNG (default: DATA/steering_histogram.png)")


def run(args: argparse.Namespace) -> int:
    if args.output:
        check_output_file(args.output, (".png",), "-o/--output")
    stats = dataset_stats(args.data)
    print(f"{args.data}: {stats['pairs']} pairs ({stats['pairs'] * 2} with flips), {stats['shards']} shards, "
          f"{stats['image_size_px']} px, H={stats['horizon_steps']} x {stats['control_period_s']} s")
    print("steering bin      share")
    for lo, share in zip(stats["bin_edges"][:-1], stats["bin_shares"]):
        print(f"  [{lo:+.1f}, {lo + 0.1:+.1f})  {100 * share:5.2f} %")
    print(f"smallest bin share: {100 * min(stats['bin_shares']):.2f} % (target >= 3 %)")
    d = stats["deviation_m"]
    print(f"deviation at o_t [m]: mean {d['mean']:.3f}, p50 {d['p50']:.3f}, p90 {d['p90']:.3f}, max {d['max']:.3f}")
    print(f"sections (places): {stats['sections']}, lanes: {stats['lanes']}")
    roads = list(stats["road_shares"].items())
    print("pairs per road: " + ", ".join(f"{road} {100 * share:.1f} %" for road, share in roads[:12])
          + (f" (and {len(roads) - 12} more roads)" if len(roads) > 12 else ""))
    if stats["towns"] > 1:
        print(f"towns: {stats['towns']}; pairs by role: " + _line(stats["by_role"]))
        print("pairs by family: " + _line(stats["by_family"]))
    if stats["by_lane_width_m"]:
        print("pairs by lane width: " + _line(stats["by_lane_width_m"]))
        print("pairs by curvature: " + _line(stats["by_curvature_1pm"]))
    out = save_histogram_png(stats, args.output or args.data / "steering_histogram.png")
    print(f"histogram -> {out}")
    return 0


def _line(shares: dict[str, float]) -> str:
    return ", ".join(f"{k} {100 * v:.1f} %" for k, v in shares.items())
