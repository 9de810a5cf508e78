"""Imagining and scoring many egos' candidates at once: time per ego by chunk size, one thread.

For `--egos` egos (default 48) and the shipped forward model (64 px, 21 candidates, inference
model in bf16 where the CPU runs it, else fp32), imagines and scores (SSIM against one preference per ego) `chunk` egos at a time, for
chunk sizes 1 .. 24 (the planner's `chunk_images // 21`), and prints milliseconds per ego for each
part, with every candidate imagined and with the planner's ladder search (11 of 21; encoder once
per chunk, then three rungs). One torch thread, as each evaluation worker uses.

    python benchmarks/bench_planner_batch.py [--egos 48] [--repeats 3] [--search all|ladder|both]
"""
from __future__ import annotations

import argparse
import time

import numpy as np
import torch

from pml_sumo.agents.candidate_search import ladder_scores
from pml_sumo.models.inference import InferenceForwardModel
from pml_sumo.models.loading import load_forward_model, shipped_model_dir
from pml_sumo.models.precision import numeric_support, resolve_precision, torch_dtype
from pml_sumo.utils.allocator import keep_freed_memory
from pml_sumo.utils.ssim import References, references, ssim_to_references


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--egos", type=int, default=48)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--stride", type=int, default=4, help="the ladder's first stride")
    ap.add_argument("--inner", action="store_true", help="the ladder's first rung without the end candidates "
                                                         "(pml's: 9 of 21)")
    ap.add_argument("--search", choices=("all", "ladder", "both"), default="both",
                    help="imagine every candidate, a ladder of them (stride 4: 11 of 21), or each in turn")
    args = ap.parse_args()
    torch.set_num_threads(1)
    keep_freed_memory()  # as evaluation workers do
    model, _ = load_forward_model(shipped_model_dir("forward"))
    precision = resolve_precision("auto")   # bf16 where this CPU runs it, else fp32 (PML_SUMO_PRECISION forces it)
    print(f"numeric path {precision}; CPU {numeric_support().label()}")
    fast = InferenceForwardModel(model, torch_dtype(precision))
    cands = torch.linspace(-1, 1, 21)
    n = model.config.image_size_px
    x = (torch.rand(args.egos, 1, n, n) > 0.5).float()
    pref = torch.rand(args.egos, n, n).numpy()

    def run(chunk: int, search: str) -> tuple[float, float]:
        t = {"img": 0.0, "ssim": 0.0}
        with torch.inference_mode():
            for lo in range(0, args.egos, chunk):
                t0 = time.perf_counter()
                terms = fast.feature_terms(x[lo:lo + chunk])
                t["img"] += time.perf_counter() - t0
                t0 = time.perf_counter()
                refs = references(pref[lo:lo + chunk])            # once per chunk, as the planner does
                t["ssim"] += time.perf_counter() - t0

                def score(index: np.ndarray | None, refs: References = refs, terms=terms) -> np.ndarray:
                    t0 = time.perf_counter()
                    idx = None if index is None else torch.from_numpy(index)
                    out = fast.decode_candidates(terms, cands, idx).float().numpy()
                    t1 = time.perf_counter()
                    sim = ssim_to_references(out, refs)
                    t["img"] += t1 - t0
                    t["ssim"] += time.perf_counter() - t1
                    return 1.0 - sim

                if search == "all":
                    score(None)
                else:
                    ladder_scores(score, len(refs.images), len(cands), args.stride, not args.inner)
        return t["img"], t["ssim"]

    print(f"torch {torch.__version__}, 1 thread, {args.egos} egos, 21 candidates, {n} px")
    for search in (("all", "ladder") if args.search == "both" else (args.search,)):
        for chunk in (1, 2, 3, 4, 6, 8, 12, 16, 24):
            run(chunk, search)
            times = [run(chunk, search) for _ in range(args.repeats)]
            t_img = float(np.median([a for a, _ in times])) * 1e3 / args.egos
            t_ssim = float(np.median([b for _, b in times])) * 1e3 / args.egos
            print(f"{search:6s} chunk {chunk:2d} egos: imagine {t_img:.2f} ms/ego, "
                  f"SSIM {t_ssim:.2f} ms/ego, total {t_img + t_ssim:.2f} ms/ego")

if __name__ == "__main__":
    main()
