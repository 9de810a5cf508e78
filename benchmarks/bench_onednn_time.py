"""How much of one ego's decision is oneDNN's own work: its primitives' reported times.

Runs one 64 px decision (encoder once, decoder for 21 candidates, the inference model in bf16 where
the CPU runs it, else fp32)
in a child process, the last one with oneDNN's verbose mode on (what `ONEDNN_VERBOSE=2` prints),
sums the execution and creation times oneDNN reports for it, and prints them beside the
decision's wall time (median of 50, verbose off) and the count of primitives. What is left over is torch's dispatch, its binding to oneDNN and the other
operations: the floor `bench_planner.py` prints.

    python benchmarks/bench_onednn_time.py [--preset cpu]
"""
from __future__ import annotations

import argparse
import subprocess
import sys

MARK = "=== timed decision ==="


def child(preset: str) -> None:
    import time

    import torch

    from pml_sumo.models.forward import PRESETS, ForwardModel
    from pml_sumo.models.inference import InferenceForwardModel
    from pml_sumo.models.precision import numeric_support, resolve_precision, torch_dtype
    from pml_sumo.utils.allocator import keep_freed_memory

    keep_freed_memory()   # as the planner's learned imaginer does
    torch.manual_seed(0)
    precision = resolve_precision("auto")
    print(f"numeric path {precision}; CPU {numeric_support().label()}", flush=True)
    model = InferenceForwardModel(ForwardModel(PRESETS[preset]).eval(), torch_dtype(precision))
    n = PRESETS[preset].image_size_px
    x, cands = torch.rand(1, 1, n, n), torch.linspace(-1, 1, 21)
    with torch.inference_mode():
        for _ in range(20):
            model.imagine(x, cands)
        walls = []
        for _ in range(50):
            t = time.perf_counter()
            model.imagine(x, cands)
            walls.append(time.perf_counter() - t)
        print(MARK, flush=True)
        with torch.backends.mkldnn.verbose(torch.backends.mkldnn.VERBOSE_ON_CREATION):
            model.imagine(x, cands)
    print(f"wall {sorted(walls)[len(walls) // 2] * 1e3:.3f}", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--preset", default="cpu")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        child(args.preset)
        return
    out = subprocess.run([sys.executable, __file__, "--child", "--preset", args.preset], capture_output=True,
                         text=True, check=True).stdout
    lines = out.split(MARK, 1)[1].splitlines()
    times: dict[str, list[float]] = {}
    wall_ms = float("nan")
    for line in lines:
        fields = line.split(",")
        if line.startswith("onednn_verbose") and len(fields) > 5 and fields[3].startswith(("exec", "create")):
            if fields[3].startswith("exec:check"):
                continue
            kind = f"{fields[3].split(':')[0]} {fields[5]}"       # e.g. "exec convolution"
            times.setdefault(kind, []).append(float(fields[-1]))
        elif line.startswith("wall "):
            wall_ms = float(line.split()[1])
    total = sum(sum(v) for v in times.values())
    print(f"{args.preset} preset, one ego, 21 candidates: decision {wall_ms:.2f} ms wall (median of 50); "
          f"oneDNN's own reported time {total:.2f} ms")
    for kind, v in sorted(times.items()):
        print(f"   {kind:24s} {len(v):3d} calls, {sum(v):.3f} ms")


if __name__ == "__main__":
    main()
