"""Exploration data: even steering, the held-steering rule, flips, resume, bad options; a training smoke run."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from pml_sumo.agents.mp import PurePursuitAgent
from pml_sumo.data.collect import CollectConfig, StratifiedSteering, collect
from pml_sumo.data.pairs import PairDataset, load_pair_splits
from pml_sumo.data.shards import finished_shards, load_arrays, read_manifest, read_meta, shard_stem
from pml_sumo.errors import ConfigError

TINY = CollectConfig(town="highway", pairs=240, shard_size=80, egos=16, image_size_px=32, seed=3, preset="tiny")


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    out = tmp_path_factory.mktemp("data")
    collect(TINY, out, PurePursuitAgent, workers=1, progress=False)
    return out


def test_steering_covers_every_bin_evenly(dataset):
    a = read_manifest(dataset)["steering"].to_numpy()
    counts, _ = np.histogram(a, bins=np.linspace(-1, 1, 21))
    assert len(a) == TINY.pairs and counts.min() / len(a) >= 0.03
    draws = StratifiedSteering(np.random.default_rng(0)).take(2000)
    counts, _ = np.histogram(draws, bins=np.linspace(-1, 1, 21))
    assert counts.min() == counts.max() == 100


def test_pairs_per_road_merge_pieces_and_junctions():
    from pml_sumo.data.stats import JUNCTIONS, road_shares

    shares = road_shares(["eb_c_0", "eb_c.49_1", "eb_c.99_0", ":eb_c.49_0_0", "s13_0", "-s13_0", ":s1_2_0", "s13_0"])
    assert shares == {"eb_c": 3 / 8, "s13": 2 / 8, JUNCTIONS: 2 / 8, "-s13": 1 / 8}
    assert list(shares)[0] == "eb_c"


def test_recorded_pairs_resimulate_exactly(dataset):
    from pml_sumo.driving.dynamics import BicycleConfig, step
    from pml_sumo.towns.town import load_town
    from pml_sumo.views.ego_view import ego_view_from_description

    meta = read_meta(dataset)
    view = ego_view_from_description(load_town("highway"), meta["camera"])
    arrays = load_arrays(dataset, ("obs", "future", "steering"))
    rows = read_manifest(dataset).iloc[:25]
    state = rows[["x", "y", "yaw", "speed"]].to_numpy(float)
    assert np.array_equal(view.render(state), arrays["obs"][:25])
    for _ in range(meta["horizon_steps"]):
        state, _m = step(state, rows["steering"].to_numpy(), BicycleConfig(**meta["bicycle"]), meta["control_period_s"])
    assert np.array_equal(view.render(state), arrays["future"][:25])


def test_flip_mirrors_both_masks_and_negates_steering(dataset):
    arrays = load_arrays(dataset, ("obs", "future", "steering"))
    ds = PairDataset(arrays["obs"], arrays["future"], arrays["steering"], flip=True)
    n = len(arrays["steering"])
    assert len(ds) == 2 * n
    o, a, f = ds[5]
    mo, ma, mf = ds[n + 5]
    assert float(ma) == -float(a)
    assert np.array_equal(mo.numpy()[0], o.numpy()[0, :, ::-1]) and np.array_equal(mf.numpy()[0], f.numpy()[0, :, ::-1])
    bo, ba, bf = ds.batch(np.array([5, n + 5]))
    assert np.array_equal(bo[1, 0].numpy(), o.numpy()[0, :, ::-1]) and float(ba[1]) == -float(a)


def test_split_is_by_place(dataset):
    train, val, info = load_pair_splits(dataset, holdout_fraction=0.3, seed=0, flip=False)
    manifest = read_manifest(dataset)
    held = set(info["held_out_sections"])
    assert held and len(val) == manifest["section"].astype(str).isin(held).sum()
    assert len(train) + len(val) == len(manifest)


def test_resume_after_a_killed_run_reproduces_the_data(dataset, tmp_path):
    import shutil

    copy = tmp_path / "copy"
    shutil.copytree(dataset, copy)
    (copy / f"{shard_stem(1)}.npz").unlink()                     # the run died while writing shard 1
    (copy / f"{shard_stem(1)}.tmp.npz").write_bytes(b"half")
    assert finished_shards(copy) == [0, 2]
    result = collect(TINY, copy, PurePursuitAgent, workers=1, progress=False)
    assert result["new_pairs"] == TINY.shard_pairs(1) and finished_shards(copy) == [0, 1, 2]
    a, b = load_arrays(dataset, ("obs", "steering")), load_arrays(copy, ("obs", "steering"))
    assert np.array_equal(a["obs"], b["obs"]) and np.array_equal(a["steering"], b["steering"])
    with pytest.raises(ConfigError, match="other options"):
        collect(replace(TINY, horizon_steps=2), copy, PurePursuitAgent, workers=1, progress=False)


@pytest.mark.parametrize("bad", [dict(horizon_steps=0), dict(pairs=0), dict(speed_kmh=500.0),
                                 dict(recovery_steps=(5, 2)), dict(control_period_s=3.0),
                                 dict(road_share=1.5)])
def test_bad_options_are_rejected(bad):
    with pytest.raises(ConfigError):
        replace(TINY, **bad)


def test_unknown_town_is_rejected(tmp_path):
    from pml_sumo.errors import UnknownTownError

    with pytest.raises(UnknownTownError, match="known towns"):
        collect(replace(TINY, town="atlantis"), tmp_path / "x", PurePursuitAgent, workers=1, progress=False)


def test_train_forward_smoke_and_resume(dataset, tmp_path):
    from pml_sumo.models.forward import ForwardModelConfig
    from pml_sumo.training.train_forward import TrainConfig, load_forward_model, train_forward

    cfg = ForwardModelConfig(image_size_px=32, width=0.1)
    train_forward(dataset, tmp_path / "run", cfg, TrainConfig(epochs=1, batch_size=64, lr=1e-3, val_pairs_max=40,
                                                              holdout_fraction=0.2), progress=False)
    out = train_forward(dataset, tmp_path / "run", cfg, TrainConfig(epochs=2, batch_size=64, lr=1e-3,
                                                                    val_pairs_max=40, holdout_fraction=0.2),
                        progress=False)
    assert [h["epoch"] for h in out["history"]] == [1, 2]
    model, card = load_forward_model(tmp_path / "run" / "best")
    assert card["data"]["horizon_steps"] == TINY.horizon_steps and card["config"] == cfg.to_dict()
    assert (tmp_path / "run" / "training_curve.png").exists()
    with pytest.raises(ConfigError, match="masks are 32 px"):
        train_forward(dataset, tmp_path / "run2", ForwardModelConfig(image_size_px=64, width=0.1),
                      TrainConfig(epochs=1), progress=False)


def test_markings_option_draws_lane_markings_and_is_recorded(tmp_path):
    from pml_sumo.data.demos import camera_from

    out = tmp_path / "marked"
    cfg = replace(TINY, pairs=80, shard_size=80, markings=True)
    collect(cfg, out, PurePursuitAgent, workers=1, progress=False)
    obs = load_arrays(out, ("obs",))["obs"]
    assert set(np.unique(obs)) == {0, 160, 255}  # off-road, road, markings
    assert camera_from(out)["markings"] is True
    with pytest.raises(ConfigError, match="other options"):  # no mixing with a road-only dataset
        collect(replace(cfg, markings=False), out, PurePursuitAgent, workers=1, progress=False)


def test_road_share_spreads_spawns_over_short_roads():
    from collections import Counter

    from pml_sumo.towns.lane_graph import LaneGraph
    from pml_sumo.towns.pieces import base_edge_of
    from pml_sumo.towns.town import load_town

    graph = LaneGraph(load_town("highway").net)
    rng = np.random.default_rng(0)

    def road_counts(share: float) -> Counter:
        return Counter(base_edge_of(graph.net.getLane(graph.random_start_lane(rng, share)).getEdge().getID())
                       for _ in range(3000))

    by_length, by_road = road_counts(0.0), road_counts(1.0)
    carriageways = {"eb_c", "wb_c"}
    # by length the two long carriageways hold most lanes; drawn by road each road gets about 1/26
    assert sum(by_length[r] for r in carriageways) / 3000 > 0.6
    assert set(by_road) == set(graph.road_ids)
    assert max(by_road.values()) / 3000 < 2.0 / len(graph.road_ids)
