"""Corpora over many networks: one dataset per network, split by network, spread reported, training reads them."""
from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from pml_sumo.agents.mp import PurePursuitAgent
from pml_sumo.data.collect import CollectConfig
from pml_sumo.data.corpus import (
    CorpusMember,
    corpus_summary,
    dataset_fingerprint,
    held_out_rows,
    read_dataset_manifest,
    read_dataset_meta,
)
from pml_sumo.data.pairs import load_pair_splits
from pml_sumo.data.stats import dataset_stats
from pml_sumo.data.town_sets import collect_corpus, parse_weights, split_budget, town_member, town_set_members
from pml_sumo.errors import ConfigError, DatasetError, ResumeError
from pml_sumo.towns.procedural import make_networks

BASE = CollectConfig(pairs=120, shard_size=200, egos=16, image_size_px=32, seed=5, preset="tiny")


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    nets = tmp_path_factory.mktemp("nets")
    make_networks("grid", 2, 7, nets / "train")
    make_networks("random", 1, 8, nets / "val")
    members = [town_member("village"), *town_set_members(nets / "train"), *town_set_members(nets / "val", "val")]
    out = tmp_path_factory.mktemp("corpus") / "pairs"
    collect_corpus(BASE, members, out, PurePursuitAgent, weights={"village": 2}, workers=1, progress=False)
    return out, members, nets


def test_each_network_has_its_own_dataset_and_the_budget_follows_the_weights(corpus):
    out, members, _ = corpus
    assert [m.family for m in members] == ["builtin", "grid", "grid", "random"]
    meta = read_dataset_meta(out)
    assert [m["pairs"] for m in meta["members"]] == [48, 24, 24, 24]
    manifest = read_dataset_manifest(out)
    for m in members:   # every row of a member's folder comes from that network alone
        rows = manifest[manifest["town"] == m.name]
        assert len(rows) == {"village": 48}.get(m.name, 24)
        assert rows["section"].str.startswith(m.name + "/").all()
    assert (manifest["lane_width_m"] > 2.0).all() and np.isfinite(manifest["curvature_1pm"]).all()


def test_validation_networks_never_reach_training(corpus):
    out, members, _ = corpus
    train, val, info = load_pair_splits(out, seed=0)
    val_name = members[-1].name
    assert info["held_out_towns"] == [val_name]
    assert len(val) == 24 and len(train) == 2 * 96      # training pairs are flipped
    manifest = read_dataset_manifest(out)
    held = held_out_rows(manifest, 0.15, 0)
    assert set(manifest["town"][held]) == {val_name} and val_name not in set(manifest["town"][~held])


def test_without_validation_members_whole_networks_are_held_out():
    import pandas as pd

    df = pd.DataFrame({"town": ["a"] * 4 + ["b"] * 4 + ["c"] * 4, "role": "train",
                       "section": [f"{t}/s{i % 2}" for t in "abc" for i in range(4)]})
    held = held_out_rows(df, 0.34, 0)
    assert held.sum() == 4 and df["town"][held].nunique() == 1


def test_stats_show_families_widths_and_curvature(corpus):
    out, members, _ = corpus
    stats = dataset_stats(out)
    assert stats["pairs"] == 120 and stats["towns"] == 4
    assert stats["by_role"] == pytest.approx({"train": 96 / 120, "val": 24 / 120})
    assert set(stats["by_family"]) == {"builtin (train)", "grid (train)", "random (val)"}
    assert sum(stats["by_lane_width_m"].values()) == pytest.approx(1.0)
    assert sum(stats["by_curvature_1pm"].values()) == pytest.approx(1.0)
    summary = corpus_summary(out)
    assert summary["families"] == ["builtin", "grid", "random"]
    assert summary["networks"]["val"] == [members[-1].name]


def test_resume_refuses_other_towns_and_a_resumed_corpus_is_unchanged(corpus, tmp_path):
    out, members, _ = corpus
    before = dataset_fingerprint(out)
    collect_corpus(BASE, members, out, PurePursuitAgent, weights={"village": 2}, workers=1, progress=False)
    assert dataset_fingerprint(out) == before
    with pytest.raises(ResumeError, match="other towns"):
        collect_corpus(BASE, members[:2], out, PurePursuitAgent, workers=1, progress=False)


def test_members_must_agree_on_the_image_size(corpus, tmp_path):
    out, members, _ = corpus
    bad = tmp_path / "mixed"
    collect_corpus(BASE, members[:2], bad, PurePursuitAgent, workers=1, progress=False)
    # a member collected at another size: the corpus is refused, naming the member
    collect_corpus(replace(BASE, image_size_px=24), [members[1], members[2]], tmp_path / "other",
                   PurePursuitAgent, workers=1, progress=False)
    (bad / members[1].name).rename(bad / "old")
    (tmp_path / "other" / members[1].name).rename(bad / members[1].name)
    with pytest.raises(DatasetError, match="image_size_px"):
        read_dataset_meta(bad)


def test_bad_inputs_name_the_value(tmp_path):
    with pytest.raises(ConfigError, match="holds no networks"):
        town_set_members(tmp_path)
    with pytest.raises(ConfigError, match="not a folder"):
        town_set_members(tmp_path / "missing")
    with pytest.raises(ConfigError, match="NAME=WEIGHT"):
        parse_weights(["highway"])
    with pytest.raises(ConfigError, match="NAME=WEIGHT"):
        parse_weights(["highway=-1"])
    with pytest.raises(ConfigError, match="not in the corpus"):
        split_budget(10, [CorpusMember("a", "a", "grid")], {"b": 2})
    with pytest.raises(ConfigError, match="role"):
        CorpusMember("a", "a", "grid", role="test")
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / "corpus.json").write_text(json.dumps({"kind": "exploration_pairs", "members": []}))
    with pytest.raises(DatasetError, match="non-empty list"):
        read_dataset_meta(tmp_path / "c")


def test_split_budget_sums_to_the_total():
    members = [CorpusMember(n, n, "grid") for n in "abc"]
    assert split_budget(10, members, {}) == [4, 3, 3]
    assert split_budget(10, members, {"a": 3}) == [6, 2, 2]
