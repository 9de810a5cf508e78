"""`pml-sumo collect-demos`: expert (mp) demonstrations and recovery manoeuvres for BC (resumable)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pml_sumo.agents.mp import PurePursuitAgent
from pml_sumo.commands import arg_types
from pml_sumo.commands.corpus_options import add_corpus_arguments, corpus_members, single_town
from pml_sumo.data.demos import DEMO_PRESETS, DemoConfig, camera_from, collect_demos, demo_stats
from pml_sumo.data.town_sets import collect_demo_corpus, parse_weights
from pml_sumo.utils.output_paths import check_output_dir

NAME = "collect-demos"
HELP = ("Record expert (mp) demonstrations over every lane of a town plus recovery manoeuvres, "
        "as ego-view masks with steering; resumes an interrupted run.")



def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--town", action="append", default=None,
                        help="town to drive (default: highway, the training town); repeat it, or add --town-set, "
                             "for a corpus with one dataset per town" )
    add_corpus_arguments(parser)
    parser.add_argument("--out", type=Path, required=True, help="dataset folder (created; resumed if it exists)")
    parser.add_argument("--preset", choices=["cpu", "paper", "tiny"], default="cpu",
                        help="size preset: cpu (24,000 demos + 12,000 recovery, 64 px), "
                             "paper (61,000 + 32,000, 160 px), tiny")
    parser.add_argument("--demos", type=int, default=None, help="demonstration samples (overrides the preset)")
    parser.add_argument("--recovery", type=int, default=None, help="recovery samples (overrides the preset)")
    parser.add_argument("--image-size", type=int, default=None, help="mask size in pixels (overrides the preset)")
    parser.add_argument("--camera-from", type=Path, default=None,
                        help="dataset or checkpoint folder whose camera to use (default: the shipped forward "
                             "model's camera, or the ego-view defaults if it is not installed)")
    parser.add_argument("--speed-kmh", type=float, default=30.0, help="constant speed in km/h")
    parser.add_argument("--control-period", type=float, default=0.1, help="control period in seconds")
    parser.add_argument("--egos", type=int, default=None, help="egos simulated together per shard")
    parser.add_argument("--shard-size", type=int, default=None, help="samples per shard")
    parser.add_argument("--seed", type=arg_types.seed, default=0)
    parser.add_argument("--workers", type=int, default=1, help="worker processes (default 1; 0: every core)")


def run(args: argparse.Namespace) -> int:
    check_output_dir(args.out, "--out")
    options = dict(DEMO_PRESETS[args.preset])
    for key, value in (("demos", args.demos), ("recovery", args.recovery), ("image_size_px", args.image_size),
                       ("egos", args.egos), ("shard_size", args.shard_size)):
        if value is not None:
            options[key] = value
    camera = camera_from(args.camera_from)
    if camera is not None and args.image_size is None:
        options["image_size_px"] = int(camera["width_px"])
    cfg = DemoConfig(town=single_town(args), speed_kmh=args.speed_kmh, control_period_s=args.control_period,
                     seed=args.seed, preset=args.preset, **options)
    members = corpus_members(args)
    if members is not None:
        result = collect_demo_corpus(cfg, members, args.out, PurePursuitAgent, camera=camera,
                                     weights=parse_weights(args.town_weight), workers=args.workers,
                                     command="pml-sumo " + " ".join(sys.argv[1:]))
        print(f"{args.out}: corpus of {result['towns']} towns, {result['samples']} samples; "
              f"{result['new_samples']} new in {result['seconds']:.1f} s ({result['samples_per_s']:.0f} samples/s)")
        return 0
    result = collect_demos(cfg, args.out, PurePursuitAgent, camera=camera, workers=args.workers)
    stats = demo_stats(args.out)
    print(f"{args.out}: {result['samples']} samples ({result['demos']} demonstrations + {result['recovery']} "
          f"recovery) in {result['shards']} shards; {result['new_samples']} new in {result['seconds']:.1f} s "
          f"({result['samples_per_s']:.0f} samples/s)")
    lanes = stats["demo_samples_per_normal_lane"]
    print(f"  lanes visited {stats['lanes']} (demonstrations on {lanes['lanes']} normal lanes, "
          f"{lanes['min']}..{lanes['max']} samples each), sections {stats['sections']}")
    print("  steering bin centre: " + " ".join(f"{c:+.1f}" for c in stats["bin_centres"]))
    print("  samples:             " + " ".join(f"{n:4d}" for n in stats["bin_counts"]))
    return 0
