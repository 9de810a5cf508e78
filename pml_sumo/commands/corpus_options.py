"""Options shared by `collect` and `collect-demos` for corpora over many towns (`--town-set`)."""
from __future__ import annotations

import argparse
from pathlib import Path

from pml_sumo.data.corpus import CorpusMember
from pml_sumo.data.town_sets import parse_weights, town_member, town_set_members


def add_corpus_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--town-set", action="append", type=Path, default=None, metavar="DIR",
                        help="folder of networks from `pml-sumo make-networks` to collect over (repeatable); "
                             "--out then becomes a corpus with one dataset per network")
    parser.add_argument("--val-town-set", action="append", type=Path, default=None, metavar="DIR",
                        help="networks collected as validation members: training never sees them (repeatable)")
    parser.add_argument("--town-weight", action="append", default=None, metavar="NAME=WEIGHT",
                        help="a town's share of the budget relative to the others' weight 1 (e.g. highway=4)")


def corpus_members(args: argparse.Namespace) -> list[CorpusMember] | None:
    """The corpus' members, or None for a plain single-town dataset."""
    towns = args.town or []
    if not args.town_set and not args.val_town_set and len(towns) <= 1:
        if args.town_weight:
            parse_weights(args.town_weight)
        return None
    members = [town_member(t) for t in towns]
    for folder in args.town_set or []:
        members += town_set_members(folder, "train")
    for folder in args.val_town_set or []:
        members += town_set_members(folder, "val")
    return members


def single_town(args: argparse.Namespace) -> str:
    return (args.town or ["highway"])[0]
