"""`pml-sumo collect`: task-agnostic zigzag exploration pairs from a town (resumable shards)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pml_sumo.agents.mp import PurePursuitAgent
from pml_sumo.commands import arg_types
from pml_sumo.commands.corpus_options import add_corpus_arguments, corpus_members, single_town
from pml_sumo.data.collect import COLLECT_PRESETS, CollectConfig, collect
from pml_sumo.data.town_sets import collect_corpus, parse_weights
from pml_sumo.utils.output_paths import check_output_dir

NAME = "collect"
HELP = "Collect exploration pairs (o_t, a, o_{t+H}) with a zigzag policy; resumes an interrupted run."



def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--town", action="append", default=None,
                        help="town to explore (default: highway, the training town); repeat it, or add --town-set, "
                             "for a corpus with one dataset per town" )
    add_corpus_arguments(parser)
    parser.add_argument("--out", type=Path, required=True, help="dataset folder (created; resumed if it exists)")
    parser.add_argument("--preset", choices=["cpu", "paper", "tiny"], default="cpu",
                        help="size preset: cpu (24,000 pairs, 64 px), paper (36,000 pairs, 160 px), tiny")
    parser.add_argument("--pairs", type=int, default=None, help="number of pairs (overrides the preset)")
    parser.add_argument("--horizon", type=int, default=4, help="control steps the steering is held (H)")
    parser.add_argument("--control-period", type=float, default=0.1, help="control period in seconds")
    parser.add_argument("--speed-kmh", type=float, default=30.0, help="constant speed in km/h")
    parser.add_argument("--image-size", type=int, default=None, help="mask size in pixels (overrides the preset)")
    parser.add_argument("--egos", type=int, default=None, help="egos simulated together per worker")
    parser.add_argument("--shard-size", type=int, default=None, help="pairs per shard")
    parser.add_argument("--seed", type=arg_types.seed, default=0)
    parser.add_argument("--steering-sampler", choices=["stratified", "uniform"], default="stratified",
                        help="exploration steering: stratified over 0.1 bins (default) or i.i.d. uniform "
                             "(how the shipped model's data was drawn)")
    parser.add_argument("--road-share", type=float, default=0.0,
                        help="share of spawns on a road drawn uniformly (short streets, ramps and junctions "
                             "then weigh as much as long roads); the rest are drawn by lane length (default 0)")
    parser.add_argument("--markings", action="store_true",
                        help="draw lane markings into the masks (road 160, markings 255; default road only)")
    parser.add_argument("--workers", type=int, default=0, help="worker processes (default: every core)")


def run(args: argparse.Namespace) -> int:
    check_output_dir(args.out, "--out")
    options = dict(COLLECT_PRESETS[args.preset])
    for key, value in (("pairs", args.pairs), ("image_size_px", args.image_size), ("egos", args.egos),
                       ("shard_size", args.shard_size)):
        if value is not None:
            options[key] = value
    cfg = CollectConfig(town=single_town(args), horizon_steps=args.horizon, control_period_s=args.control_period,
                        speed_kmh=args.speed_kmh, seed=args.seed, preset=args.preset,
                        steering_sampler=args.steering_sampler, markings=args.markings,
                        road_share=args.road_share, **options)
    members = corpus_members(args)
    if members is not None:
        result = collect_corpus(cfg, members, args.out, PurePursuitAgent, parse_weights(args.town_weight),
                                workers=args.workers, command="pml-sumo " + " ".join(sys.argv[1:]))
        print(f"{args.out}: corpus of {result['towns']} towns, {result['pairs']} pairs; {result['new_pairs']} new "
              f"in {result['seconds']:.1f} s ({result['pairs_per_s']:.0f} pairs/s); `pml-sumo dataset-stats "
              f"{args.out}` shows the spread")
        return 0
    result = collect(cfg, args.out, PurePursuitAgent, workers=args.workers)
    print(f"{args.out}: {result['pairs']} pairs in {result['shards']} shards; "
          f"{result['new_pairs']} new in {result['seconds']:.1f} s ({result['pairs_per_s']:.0f} pairs/s)")
    return 0
