"""Benchmark of the ego-view mask renderer (fast path), single process.

For every town (and a synthetic 5 x 5 km grid city) it prints the geometry preparation time, the
memory of the prepared geometry and masks/s at 64 x 64 and 160 x 160 for batches of poses on the
lanes, road-only (the paper's observation) and with lane markings.

    python benchmarks/bench_renderer.py            # all towns + 5 km city
    python benchmarks/bench_renderer.py --quick    # smaller batches
    python benchmarks/bench_renderer.py --check    # exit 1 if a target is missed

Targets: >= 10,000 masks/s at 64 x 64 and >= 5,000 masks/s at 160 x 160 (road-only, batched);
prepared geometry < 50 MB for the 5 x 5 km city. The machine may be shared: each figure is the
best of `--repeats` timed batches.
"""
from __future__ import annotations

import argparse
import math
import sys
import time

import numpy as np

TARGET_MASKS_PER_S = {64: 10_000, 160: 5_000}
TARGET_CITY_MB = 50.0


def lane_poses(net, n: int, rng: np.random.Generator) -> np.ndarray:
    lanes = [ln for e in net.getEdges() for ln in e.getLanes() if ln.allows("passenger")]
    out = np.empty((n, 3))
    for i in range(n):
        shape = np.asarray(lanes[rng.integers(len(lanes))].getShape(), dtype=float)[:, :2]
        k = rng.integers(len(shape) - 1)
        a, b = shape[k], shape[k + 1]
        p = a + rng.random() * (b - a)
        out[i] = (p[0], p[1], math.atan2(b[1] - a[1], b[0] - a[0]) + rng.normal(0.0, 0.1))
    return out


def city_poses(size_m: float, block_m: float, n: int, rng: np.random.Generator) -> np.ndarray:
    along = rng.uniform(0.0, size_m, n)
    street = rng.integers(0, int(size_m // block_m) + 1, n) * block_m + rng.normal(0.0, 1.5, n)
    horizontal = rng.random(n) < 0.5
    yaw = np.where(horizontal, 0.0, math.pi / 2) + rng.choice([0.0, math.pi], n) + rng.normal(0.0, 0.1, n)
    return np.column_stack([np.where(horizontal, along, street), np.where(horizontal, street, along), yaw])


def masks_per_s(renderer, poses: np.ndarray, repeats: int) -> float:
    renderer.render(poses[:8])                 # compile / warm up
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        renderer.render(poses)
        best = min(best, time.perf_counter() - t0)
    return len(poses) / best


def bench_scene(name: str, scene, poses: np.ndarray, sizes: list[int], repeats: int) -> list[dict]:
    from pml_sumo.renderers import CameraConfig, MaskRenderer

    rows = []
    for classes in (("road",), ("road", "markings")):
        t0 = time.perf_counter()
        base = MaskRenderer(scene, CameraConfig(), classes=classes).prepare()
        prep_s = time.perf_counter() - t0
        for size in sizes:
            r = base.with_camera(CameraConfig(width_px=size, height_px=size))
            rate = masks_per_s(r, poses, repeats)
            rows.append({"scene": name, "classes": "+".join(classes), "size": size, "prep_s": prep_s,
                         "mb": base.nbytes / 1e6, "rate": rate})
            print(f"{name:>16}  {'+'.join(classes):>13}  {size:>3} x {size:<3}  prep {prep_s:6.2f} s  "
                  f"geometry {base.nbytes / 1e6:7.2f} MB  {rate:9,.0f} masks/s", flush=True)
    return rows


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--towns", nargs="*", default=None, help="towns to run (default: all known)")
    p.add_argument("--batch", type=int, default=2048, help="poses per timed batch")
    p.add_argument("--repeats", type=int, default=3, help="timed batches per figure (best is kept)")
    p.add_argument("--sizes", type=int, nargs="*", default=[64, 160])
    p.add_argument("--city-km", type=float, default=5.0, help="side of the synthetic grid city (0: skip)")
    p.add_argument("--quick", action="store_true", help="batch 512, 2 repeats")
    p.add_argument("--check", action="store_true", help="exit 1 if a target is missed")
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args(argv)
    if args.quick:
        args.batch, args.repeats = 512, 2

    from pml_sumo.renderers.synthetic import grid_city_scene

    from pml_sumo.towns.town import known_towns, load_town
    from pml_sumo.views.road_scene import road_scene_from_net

    rng = np.random.default_rng(args.seed)
    rows: list[dict] = []
    for town in (args.towns if args.towns is not None else known_towns()):
        t = load_town(town)
        scene = road_scene_from_net(t.net, name=town)
        rows += bench_scene(town, scene, lane_poses(t.net, args.batch, rng), args.sizes, args.repeats)
    city_mb = None
    if args.city_km > 0:
        size_m = args.city_km * 1000.0
        t0 = time.perf_counter()
        city = grid_city_scene(size_m, block_m=100.0)
        print(f"grid city {args.city_km:g} x {args.city_km:g} km: {len(city.road_polygons)} road polygons, "
              f"{len(city.markings)} marking lines ({time.perf_counter() - t0:.2f} s)", flush=True)
        city_rows = bench_scene(f"city-{args.city_km:g}km", city, city_poses(size_m, 100.0, args.batch, rng),
                                args.sizes, args.repeats)
        rows += city_rows
        city_mb = max(r["mb"] for r in city_rows if r["classes"] == "road")

    failed = []
    for r in rows:
        target = TARGET_MASKS_PER_S.get(r["size"])
        if r["classes"] == "road" and target and r["rate"] < target:
            failed.append(f"{r['scene']} {r['size']} px: {r['rate']:,.0f} < {target:,} masks/s")
    if city_mb is not None and city_mb >= TARGET_CITY_MB:
        failed.append(f"city geometry {city_mb:.1f} MB >= {TARGET_CITY_MB} MB")
    print("targets:", "all met" if not failed else "MISSED: " + "; ".join(failed))
    return 1 if (failed and args.check) else 0


if __name__ == "__main__":
    sys.exit(main())
