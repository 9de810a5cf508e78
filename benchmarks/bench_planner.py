"""Planner decision time: one ego, all K candidates, CPU default and paper-size forward models.

Prints, side by side in one run: the naive one-candidate-at-a-time loop, the batched decision
(encoder once, decoder per candidate) in fp32, the batched decision under bf16 autocast +
channels-last (the planner's path before `InferenceForwardModel`), and the planner's default: the same batch
through `InferenceForwardModel` (batch norms folded, transposed convs as convs, bf16 weights),
each including the SSIM scoring, as milliseconds and as ratios to the naive loop. Then whole
decisions through the planner itself (`CovertActionPlanner.act`, one ego on village B): the
paper-style lane preference, the `pml-tuned` settings (imagined lane preferences, fine
candidates, near-field SSIM) and the `pml-map` settings (`ROUTE_PLANNER`: route view rendered, and
imagined by the model once more, every decision), each with every candidate imagined
and with the ladder search (`PlannerConfig.search`). Last, the floor one ego's decision cannot go
below on this path: its number of convolution calls times the cost of the smallest call. Untrained
weights: speed does not depend on them.

The inference model and the planners run on `--precision` (default auto: bf16 where this CPU runs
it, fp32 elsewhere); the header names the path and the CPU's capability. Autocast bf16 is timed
only where the CPU runs bf16 natively (elsewhere it would time an emulation).

    python benchmarks/bench_planner.py [--threads N] [--repeats R] [--precision auto|bf16|fp32]
"""
from __future__ import annotations

import argparse
import inspect
from typing import Callable

import numpy as np
import torch
from _timing import median_ms  # benchmarks/ is on the path when run as a script
from torch import nn
from torch.utils._python_dispatch import TorchDispatchMode

from pml_sumo.agents.base import Observation, TrackInfo, agent_entry, make_agent
from pml_sumo.agents.pml import ROUTE_PLANNER, TUNED_PLANNER, CovertActionPlanner, LearnedImaginer, PlannerConfig
from pml_sumo.driving.dynamics import BicycleConfig
from pml_sumo.driving.interface import agent_inputs, restricted
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.models.forward import PRESETS, ForwardModel
from pml_sumo.models.inference import InferenceForwardModel, conv_relu
from pml_sumo.models.precision import PRECISIONS, numeric_support, resolve_precision, torch_dtype
from pml_sumo.towns.town import load_town
from pml_sumo.utils.ssim import ssim_batch
from pml_sumo.views.ego_view import EgoView, agent_view_in


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--threads", type=int, default=0, help="torch threads (default: every core)")
    ap.add_argument("--repeats", type=int, default=20)
    ap.add_argument("--precision", choices=PRECISIONS, default="auto",
                    help="the inference model's and planners' arithmetic (default auto)")
    ap.add_argument("--agent", action="append", default=None, metavar="NAME",
                    help="registered agents whose whole act() is timed on their own inputs (repeatable; "
                         "default: pml, the default agent)")
    ap.add_argument("--agent-option", action="append", type=agent_option, default=[], metavar="KEY=VALUE",
                    help="keyword argument for every --agent (repeatable), e.g. search=ladder")
    ap.add_argument("--agents-only", action="store_true", help="time only the registered agents")
    args = ap.parse_args()
    precision = resolve_precision(args.precision)
    dtype = torch_dtype(precision)
    support = numeric_support()
    if args.threads:
        torch.set_num_threads(args.threads)
    cands = torch.linspace(-1, 1, 21)
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads, K = {len(cands)} candidates, one ego; "
          f"numeric path {precision} (asked {args.precision}); CPU {support.label()}")
    if args.agents_only:
        print_agent_decisions(args.agent or ["pml"], dict(args.agent_option), args.repeats, precision, support)
        return
    print(f"{'model':8s} {'naive loop':>11s} {'batched fp32':>13s} {'autocast bf16':>14s} "
          f"{'inference ' + precision:>15s}   ratios vs naive")
    planners = {}
    for name, cfg in PRESETS.items():
        torch.manual_seed(0)
        model = ForwardModel(cfg).eval()
        n = cfg.image_size_px
        x = torch.rand(1, 1, n, n)
        pref = (torch.rand(n, n) > 0.5).float()

        def naive() -> None:
            with torch.inference_mode():
                futures = torch.cat([model(x, cands[k:k + 1]) for k in range(len(cands))])
                ssim_batch(futures[:, 0], pref)

        def batched() -> None:
            with torch.inference_mode():
                ssim_batch(model.imagine(x, cands)[0], pref)

        model_cl = ForwardModel(cfg).eval().to(memory_format=torch.channels_last)
        x_cl = x.contiguous(memory_format=torch.channels_last)

        def batched_bf16() -> None:
            with torch.inference_mode(), torch.autocast("cpu", dtype=torch.bfloat16):
                out = model_cl.imagine(x_cl, cands)
            ssim_batch(out.float()[0], pref)

        fast = InferenceForwardModel(model, dtype)

        def inference() -> None:
            with torch.inference_mode():
                out = fast.imagine(x, cands)
            ssim_batch(out.float()[0], pref)

        r = max(3, args.repeats // (4 if n > 100 else 1))
        t_naive = median_ms(naive, max(2, r // 4))
        t_fp32 = median_ms(batched, r)
        t_bf16 = median_ms(batched_bf16, r) if support.bf16_native else float("nan")
        t_fast = median_ms(inference, r)
        print(f"{name + ' ' + str(n):8s} {t_naive:9.1f}ms {t_fp32:11.1f}ms {t_bf16:12.1f}ms "
              f"{t_fast:13.1f}ms   fp32 x{t_naive / t_fp32:.1f}, autocast x{t_naive / t_bf16:.1f}, "
              f"inference x{t_naive / t_fast:.1f} (x{t_bf16 / t_fast:.2f} vs autocast)")
        planners[name] = (model, n)
    town = load_town("village")
    print(f"{'model':8s} {'search':7s} {'paper-style':>12s} {'pml-tuned':>10s} {'pml-map':>10s}   "
          "(whole act(), village B, one ego; pml-map: the route's view ahead, imagined)")
    styles = {"paper-style": {}, "pml-tuned": TUNED_PLANNER, "pml-map": ROUTE_PLANNER}
    for name, (model, n) in planners.items():
        view = EgoView(town, image_size_px=n)
        obs = village_b_observation(town, view)
        imaginer = LearnedImaginer(model, precision)
        r = max(3, args.repeats // (4 if n > 100 else 1))
        times = {}
        for search in ("all", "ladder"):
            for style, settings in styles.items():
                cfg = PlannerConfig(**{**settings, "search": search})
                planner = CovertActionPlanner(imaginer, {0: obs.masks[0]}, config=cfg, ego_view=view)
                times[search, style] = median_ms(lambda p=planner: p.act(obs), r)
            t = [times[search, s] for s in styles]
            print(f"{name + ' ' + str(n):8s} {search:7s} {t[0]:10.1f}ms {t[1]:8.1f}ms {t[2]:8.1f}ms   "
                  f"x{t[1] / t[0]:.2f}, x{t[2] / t[0]:.2f} vs paper-style"
                  + ("" if search == "all" else "; vs search 'all': " + ", ".join(
                      f"x{times['all', s] / times['ladder', s]:.2f}" for s in styles)))

    print_call_floor(planners["cpu"][0], dtype)
    print_agent_decisions(args.agent or ["pml"], dict(args.agent_option), args.repeats, precision, support)


def village_b_observation(town: object, view: EgoView | None) -> Observation:
    """One ego on village B, 60 m in, on the centreline at 30 km/h; masks from `view` (or none)."""
    variant = town.variant("B", 0)
    path = ReferencePath.from_polyline(variant.centreline_xyz)
    i = int(60.0 / path.spacing_m)
    state = np.array([[path.xyz_m[i, 0], path.xyz_m[i, 1], path.heading_rad[i], 30 / 3.6]])
    return Observation(0.0, 0.1, state, np.zeros(1), np.array([60.0]), np.zeros(1), np.ones(1, bool),
                       (TrackInfo(path, "B", 0, None, variant.lane_ids),), BicycleConfig(),
                       masks=view.render(state) if view is not None else None)


def agent_option(text: str) -> tuple[str, object]:
    """KEY=VALUE, the value an int, float or bool (`true` / `false`) where it reads as one (as `pml-sumo drive --agent-option`;
    a copy of `pml_sumo.commands.arg_types.agent_option`, so that `compare_with_commit.py
    --this-script` can run this script against packages older than that function)."""
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"agent options are KEY=VALUE, got {text!r}")
    if value.lower() in ("true", "false"):
        return key, value.lower() == "true"
    for cast in (int, float):
        try:
            return key, cast(value)
        except ValueError:
            pass
    return key, value


def print_agent_decisions(names: list[str], options: dict[str, object], repeats: int, precision: str,
                          support: object) -> None:
    """Whole act() of registered agents on one ego of village B (60 m in, 30 km/h), each fed what it
    declares (`restricted`) with masks from its own camera: the decision a user's agent makes."""
    town = load_town("village")
    opts = {"precision": precision, **options}
    label = ", ".join(f"{k}={v}" for k, v in opts.items())
    print(f"registered agents, whole act() on their own inputs, one ego (village B, 60 m in), "
          f"{torch.get_num_threads()} threads, CPU {support.label()}, options {label}:")
    for name in names:
        takes = inspect.signature(agent_entry(name).factory).parameters
        kwargs = {k: v for k, v in opts.items() if k != "precision" or "precision" in takes}
        if "town" in takes:                          # a privileged agent, built from the map
            kwargs.setdefault("town", town)
        agent = make_agent(name, **kwargs)
        agent.reset(1)
        seen = restricted(village_b_observation(town, agent_view_in(agent, town) if agent.needs_masks else None),
                          agent_inputs(agent))
        with torch.inference_mode():
            ms = median_ms(lambda: agent.act(seen), max(5, repeats))
        print(f"  {name:14s} {ms:7.1f} ms per decision ({', '.join(sorted(agent_inputs(agent)))})")


class _CountedOperations(TorchDispatchMode):
    """Counts the torch operations run under it (each call once, not the ones it makes)."""

    def __init__(self) -> None:
        super().__init__()
        self.names: list[str] = []

    def __torch_dispatch__(self, func, types, args=(), kwargs=None):  # noqa: ANN001
        self.names.append(func.name())
        return func(*args, **(kwargs or {}))


def operation_counts(fn: Callable[[], object]) -> tuple[int, int]:
    """(torch operations, of which convolutions) that one call of fn runs."""
    with _CountedOperations() as counted:
        fn()
    return len(counted.names), sum("conv2d" in name or "convolution" in name for name in counted.names)


def print_call_floor(model: ForwardModel, dtype: torch.dtype) -> None:
    """What one ego's decision costs before any arithmetic: its number of convolution calls times
    the cost of the smallest call (16 channels, 4x4 pixels, one image) through the planner's path."""
    fast = InferenceForwardModel(model, dtype)
    n = model.config.image_size_px
    x, cands = torch.rand(1, 1, n, n), torch.linspace(-1, 1, 21)
    tiny = nn.Conv2d(16, 16, 3, padding=1).to(dtype).to(memory_format=torch.channels_last).requires_grad_(False)
    x_tiny = torch.rand(1, 16, 4, 4).to(dtype).contiguous(memory_format=torch.channels_last)
    with torch.inference_mode():
        fast.imagine(x, cands)
        n_ops, calls = operation_counts(lambda: fast.imagine(x, cands))
        one_call_ms = median_ms(lambda: conv_relu(tiny, x_tiny), 2000)
    print(f"one ego, {n} px: {n_ops} torch operations, {calls} of them convolutions, per decision (encoder "
          f"once, decoder for all 21 candidates); the smallest convolution call costs {one_call_ms * 1e3:.0f} us -> {calls * one_call_ms:.2f} ms "
          "of fixed cost before any arithmetic")


if __name__ == "__main__":
    main()
