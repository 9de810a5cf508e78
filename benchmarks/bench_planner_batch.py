"""Imagining and scoring many egos' candidates at once: time per ego by chunk size, one thread.

For `--egos` egos (default 48) and the shipped forward model (64 px, 21 candidates, bf16 inference
model), imagines and scores (SSIM against one preference per ego) `chunk` egos at a time, for
chunk sizes 1 .. 12 (the planner's `chunk_images // 21`), and prints milliseconds per ego for each
part. One torch thread, as each evaluation worker uses.

    python benchmarks/bench_planner_batch.py [--egos 48] [--repeats 3]
"""
from __future__ import annotations

import argparse
import time

import numpy as np
import torch

from pml_sumo.models.inference import InferenceForwardModel
from pml_sumo.models.loading import load_forward_model, shipped_model_dir
from pml_sumo.utils.allocator import keep_freed_memory
from pml_sumo.utils.ssim import ssim_to_references


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--egos", type=int, default=48)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    torch.set_num_threads(1)
    keep_freed_memory()  # as evaluation workers do
    model, _ = load_forward_model(shipped_model_dir("forward"))
    fast = InferenceForwardModel(model, torch.bfloat16)
    cands = torch.linspace(-1, 1, 21)
    n = model.config.image_size_px
    x = (torch.rand(args.egos, 1, n, n) > 0.5).float()
    pref = torch.rand(args.egos, n, n).numpy()

    def run(chunk: int) -> tuple[float, float]:
        t_img = t_ssim = 0.0
        with torch.inference_mode():
            for lo in range(0, args.egos, chunk):
                t0 = time.perf_counter()
                out = fast.imagine(x[lo:lo + chunk], cands).float().numpy()
                t1 = time.perf_counter()
                ssim_to_references(out, pref[lo:lo + chunk])
                t_img, t_ssim = t_img + t1 - t0, t_ssim + time.perf_counter() - t1
        return t_img, t_ssim

    print(f"torch {torch.__version__}, 1 thread, {args.egos} egos, 21 candidates, {n} px")
    for chunk in (1, 2, 3, 4, 6, 8, 12):
        run(chunk)
        times = [run(chunk) for _ in range(args.repeats)]
        t_img = float(np.median([a for a, _ in times])) * 1e3 / args.egos
        t_ssim = float(np.median([b for _, b in times])) * 1e3 / args.egos
        print(f"chunk {chunk:2d} egos ({chunk * 21:3d} futures): imagine {t_img:.2f} ms/ego, "
              f"SSIM {t_ssim:.2f} ms/ego, total {t_img + t_ssim:.2f} ms/ego")


if __name__ == "__main__":
    main()
