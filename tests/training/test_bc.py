"""Behavioural cloning: demonstrations, balancing, the network, training, checkpoints and the agent."""
from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from pml_sumo.agents.mp import PurePursuitAgent
from pml_sumo.cli import main
from pml_sumo.data.demos import DEMO_PRESETS, DemoCollector, DemoConfig, balance_indices, collect_demos, steering_bins
from pml_sumo.errors import CheckpointError, ConfigError
from pml_sumo.models.bc import BCConfig, BCNet
from pml_sumo.training.train_bc import BCTrainConfig, load_bc_model, prepare_data, train_bc


@pytest.fixture(scope="module", autouse=True)
def one_thread():
    """Small networks: one torch thread is as fast and immune to a busy machine."""
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


@pytest.fixture(scope="module")
def demos_dir(tmp_path_factory):
    """A tiny demonstration set of the highway town, collected through the command line."""
    out = tmp_path_factory.mktemp("demos")
    assert main(["collect-demos", "--town", "highway", "--out", str(out), "--preset", "tiny",
                 "--demos", "300", "--recovery", "300"]) == 0
    return out


@pytest.fixture(scope="module")
def bc_run(demos_dir, tmp_path_factory):
    """One epoch of training on the tiny set, through the command line."""
    out = tmp_path_factory.mktemp("bc_run")
    assert main(["train-bc", "--data", str(demos_dir), "--out", str(out), "--epochs", "1", "--holdout", "0.2"]) == 0
    return out


# -- network -------------------------------------------------------------------------------------
def test_network_shapes_and_input_check():
    net = BCNet(BCConfig(image_size_px=64)).eval()
    assert net.config.feature_px == 4
    assert net(torch.rand(3, 1, 64, 64)).shape == (3,)
    convs = [m for m in net.features if isinstance(m, torch.nn.Conv2d)]
    assert [c.out_channels for c in convs] == [32, 64, 128, 256]
    assert [c.kernel_size for c in convs] == [(5, 5), (3, 3), (3, 3), (3, 3)]
    assert all(c.stride == (2, 2) for c in convs)
    dense = [m for m in net.head if isinstance(m, torch.nn.Linear)]
    assert [d.out_features for d in dense] == [512, 128, 64, 1]
    assert sum(isinstance(m, torch.nn.Dropout) for m in net.modules()) == 3
    with pytest.raises(ConfigError, match=r"\(B, 1, 64, 64\)"):
        net(torch.rand(2, 1, 32, 32))
    assert BCNet(BCConfig(image_size_px=160)).config.feature_px == 10
    with pytest.raises(ConfigError, match="unknown BC config"):
        BCConfig.from_dict({"image_size_px": 64, "filters": [1]})


def _band_masks(offsets_px: np.ndarray, size: int = 32) -> np.ndarray:
    """Synthetic road masks `(N, size, size)`: a vertical band shifted sideways by `offsets_px`."""
    cols = np.arange(size)[None, None, :]
    centre = size / 2 + offsets_px[:, None, None]
    return np.broadcast_to((np.abs(cols - centre) < size / 5) * 255, (len(offsets_px), size, size)).astype(np.uint8)


def test_tiny_overfit():
    torch.manual_seed(0)
    offsets = np.linspace(-5, 5, 12)
    x = torch.from_numpy(_band_masks(offsets, size=24)).float().div(255.0)[:, None]
    y = torch.from_numpy((offsets / 5.0).astype(np.float32))
    net = BCNet(BCConfig(image_size_px=24))
    opt = torch.optim.Adam(net.parameters(), lr=1e-3)
    for _ in range(100):
        net.train()
        loss = torch.mean((net(x) - y) ** 2)
        opt.zero_grad()
        loss.backward()
        opt.step()
    net.eval()
    with torch.no_grad():
        mse = float(torch.mean((net(x) - y) ** 2))
    assert mse < 0.01, mse  # targets spread over [-1, 1]: an unfitted net is far off


# -- balancing -----------------------------------------------------------------------------------
def test_steering_bins_are_centred_on_the_tenths():
    a = np.array([-1.2, -1.0, -0.96, -0.04, 0.04, 0.06, 0.5, 0.96, 1.0, 1.3])
    assert steering_bins(a, 21).tolist() == [0, 0, 0, 10, 10, 11, 15, 20, 20, 20]
    with pytest.raises(ConfigError):
        steering_bins(a, 1)


def test_balancing_equalises_the_bins():
    rng = np.random.default_rng(0)
    a = np.concatenate([rng.normal(0.0, 0.03, 5000), rng.uniform(-1, 1, 900), np.full(40, 0.72)])
    before = np.bincount(steering_bins(a, 21), minlength=21)
    assert before.max() > 20 * before.min()  # heavily skewed to start with
    idx = balance_indices(a, 21, np.random.default_rng(1))
    after = np.bincount(steering_bins(a[idx], 21), minlength=21)
    assert after.max() <= 1.1 * after.min()
    assert after.min() == before.min()              # default: drawn down to the smallest bin
    assert len(np.unique(idx)) == len(idx)          # without replacement
    idx = balance_indices(a, 21, np.random.default_rng(1), per_bin=300)
    after = np.bincount(steering_bins(a[idx], 21), minlength=21)
    assert after.max() <= 1.1 * after.min() and after.min() == 300  # small bins filled up
    sparse = np.array([0.0] * 50 + [0.5] * 5)       # empty bins stay empty
    after = np.bincount(steering_bins(sparse[balance_indices(sparse, 21, np.random.default_rng(2))], 21),
                        minlength=21)
    assert after[10] == after[15] == 5 and after.sum() == 10


# -- demonstrations ------------------------------------------------------------------------------
def test_demonstrations_and_recoveries(demos_dir):
    from pml_sumo.data.shards import load_arrays, read_manifest, read_meta

    meta = read_meta(demos_dir)
    m = read_manifest(demos_dir)
    arrays = load_arrays(demos_dir, ("obs", "steering"))
    assert arrays["obs"].shape == (600, 64, 64) and arrays["obs"].dtype == np.uint8
    assert m["kind"].value_counts().to_dict() == {"demo": 300, "recovery": 300}
    np.testing.assert_allclose(m["steering"], arrays["steering"], atol=1e-6)
    cam = meta["camera"]
    assert (cam["width_px"], cam["max_range_m"], cam["forward_offset_m"]) == (64, 150.0, 1.4)
    demo, rec = m[m["kind"] == "demo"], m[m["kind"] == "recovery"]
    assert demo["deviation_m"].median() < 0.1 and rec["deviation_m"].quantile(0.9) > 0.5
    assert rec["deviation_m"].mean() > 3 * demo["deviation_m"].mean()
    assert rec["deviation_m"].max() <= 1.75
    # the expert steers back: left of the line (offset > 0) -> steer right (a > 0)
    assert np.corrcoef(rec["offset_m"], rec["steering"])[0, 1] > 0.5
    assert demo["lane"].nunique() >= 5
    assert 0.05 < (arrays["obs"] > 127).mean() < 0.9  # road and off-road both in view


def test_collection_is_deterministic_and_resumable(demos_dir):
    cfg = DemoConfig(**{**DEMO_PRESETS["tiny"], "demos": 300, "recovery": 300, "preset": "tiny"})
    from pml_sumo.data.shards import read_meta

    camera = read_meta(demos_dir)["camera"]
    again = collect_demos(cfg, demos_dir, PurePursuitAgent, camera=camera, progress=False)
    assert again["new_samples"] == 0
    with pytest.raises(ConfigError, match="another config"):
        collect_demos(DemoConfig(**{**DEMO_PRESETS["tiny"], "demos": 301, "recovery": 300, "preset": "tiny"}), demos_dir, PurePursuitAgent,
                      camera=camera, progress=False)
    collector = DemoCollector(cfg, PurePursuitAgent, camera)
    a1, m1 = collector.collect_shard(2)
    a2, _ = collector.collect_shard(2)
    np.testing.assert_array_equal(a1["obs"], a2["obs"])
    with np.load(demos_dir / "shard_00002.npz") as z:
        np.testing.assert_array_equal(z["obs"], a1["obs"])
    assert set(m1["kind"]) == {"recovery"}
    with pytest.raises(ConfigError, match="recovery_offset_m"):
        DemoConfig(recovery_offset_m=2.0)


def test_prepare_data_flips_and_balances(demos_dir):
    cfg = BCTrainConfig(holdout_fraction=0.2, n_bins=21)
    train, val, info = prepare_data(demos_dir, cfg)
    assert info["n_train_mirrored"] == 2 * info["n_train_raw"]
    after = np.array(info["bin_counts_after"])
    assert after[after > 0].max() <= 1.1 * after[after > 0].min()
    assert np.array_equal(after, after[::-1])  # mirrored copies make the bins symmetric
    assert len(train) == info["n_train_balanced"] == after.sum()
    # a mirrored item is the mirrored mask with the negated steering and the mirrored command
    i = int(np.flatnonzero(train.mirrored)[0])
    x, y, c = train.batch(np.array([i]))
    row = train.rows[i]
    np.testing.assert_allclose(x[0, 0].numpy(), train.obs[row][:, ::-1] / 255.0)
    assert float(y[0]) == pytest.approx(-float(train.steering[row]))
    assert not val.mirrored.any() and not set(val.rows) & set(train.rows)
    commanded, _, _ = prepare_data(demos_dir, cfg, commands=True)
    assert commanded.command is not None and set(np.unique(commanded.command)) <= {0, 1, 2, 3}
    for code, mirrored in ((0, 0), (1, 2), (2, 1), (3, 3)):   # follow, left <-> right, straight
        rows = np.flatnonzero((commanded.command[commanded.rows] == code) & commanded.mirrored)[:1]
        if len(rows):
            assert int(commanded.batch(rows)[2][0]) == mirrored


def test_command_bc_branches_on_the_command_and_demos_record_it(demos_dir):
    """A branched BC net's output for a mask is its command's branch; the demonstrations carry the
    navigator's commands (follow on most samples, turns at junctions)."""
    from pml_sumo.data.corpus import load_dataset_arrays

    torch.manual_seed(0)
    net = BCNet(BCConfig(commands=4)).eval()
    x = torch.rand(1, 1, 64, 64).repeat(4, 1, 1, 1)
    with torch.no_grad():
        out = net(x, torch.arange(4))
        assert len(set(out.tolist())) == 4
        for k in range(4):
            assert float(net(x[:1], torch.tensor([k]))) == pytest.approx(float(out[k]), abs=1e-6)
    with pytest.raises(ConfigError, match="command branches"):
        net(x)
    commands = load_dataset_arrays(demos_dir, ("command",))["command"]
    assert commands.dtype == np.int8 and (commands == 0).mean() > 0.3


# -- training, checkpoints, agent ----------------------------------------------------------------
def test_checkpoint_round_trip_and_card(bc_run, demos_dir):
    model, card = load_bc_model(bc_run / "best")
    fresh = BCNet(BCConfig.from_dict(card["config"])).eval()
    x = torch.rand(2, 1, 64, 64)
    with torch.no_grad():
        assert not torch.allclose(model(x), fresh(x))
        fresh.load_state_dict(model.state_dict())
        torch.testing.assert_close(model(x), fresh(x))
    from pml_sumo.data.shards import dataset_fingerprint

    assert card["model_type"] == "pml_bc"
    assert card["data"]["fingerprint"] == dataset_fingerprint(demos_dir)
    assert card["train"]["lr"] == 1e-3 and card["train"]["batch_size"] == 64
    assert card["command"].startswith("pml-sumo train-bc") and card["code_revision"]
    assert {"val_mse", "val_mae"} <= set(card["metrics"])
    assert card["data"]["camera"]["width_px"] == 64
    assert (bc_run / "training_curve.png").stat().st_size > 1000
    # corrupted weights are refused
    bad = bc_run / "corrupt"
    bad.mkdir()
    (bad / "card.json").write_text((bc_run / "best" / "card.json").read_text())
    (bad / "model.safetensors").write_bytes(b"\0" * 64)
    with pytest.raises(CheckpointError, match="corrupted"):
        load_bc_model(bad)
    card_fwd = json.loads((bc_run / "best" / "card.json").read_text())
    card_fwd["model_type"] = "pml_forward"
    (bad / "card.json").write_text(json.dumps(card_fwd))
    with pytest.raises(CheckpointError, match="expected 'pml_bc'"):
        load_bc_model(bad)


def test_training_resumes_from_last(bc_run, demos_dir, tmp_path):
    import shutil

    run = tmp_path / "run"
    shutil.copytree(bc_run, run)
    cfg = BCTrainConfig(epochs=2, holdout_fraction=0.2)
    result = train_bc(demos_dir, run, BCConfig(), cfg, progress=False)
    assert [h["epoch"] for h in result["history"]] == [1, 2]
    with pytest.raises(ConfigError, match="trained with config"):
        train_bc(demos_dir, run, BCConfig(dropout=0.3), BCTrainConfig(epochs=3, holdout_fraction=0.2),
                 progress=False)


def test_agent_uses_the_card_camera_and_resizes(bc_run):
    from pml_sumo.agents.base import Observation, TrackInfo, make_agent
    from pml_sumo.driving.dynamics import BicycleConfig, make_state
    from pml_sumo.driving.reference import ReferencePath
    from pml_sumo.towns.town import load_town

    agent = make_agent("bc", model_dir=bc_run / "best")
    assert agent.needs_masks and agent.ego_view.shape == (64, 64) and agent.ego_view.town is None
    card_cam = {k: v for k, v in agent.card["data"]["camera"].items() if k != "town"}
    view_cam = {k: v for k, v in agent.ego_view.describe().items() if k != "town"}
    assert view_cam == card_cam
    path = ReferencePath.from_polyline(np.array([[0.0, 0.0], [50.0, 0.0]]))
    states = make_state([0.0, 1.0], [0.0, 0.5], [0.0, 0.0], [8.3, 8.3])
    masks = agent.ego_view.in_town(load_town("village")).render(states)
    obs = Observation(time_s=0.0, dt_s=0.1, states=states, z_m=np.zeros(2), progress_m=np.zeros(2),
                      deviation_m=np.zeros(2), active=np.ones(2, bool), tracks=(TrackInfo(path),) * 2,
                      bicycle=BicycleConfig(), masks=masks)
    a = agent.act(obs)
    assert a.shape == (2,) and np.all(np.abs(a) <= 1.0)
    with torch.no_grad():
        direct = agent.model(torch.from_numpy(masks).float().div(255.0)[:, None]).numpy()
    np.testing.assert_allclose(a, np.clip(direct, -1, 1), atol=1e-5)
    big = np.repeat(np.repeat(masks, 2, axis=1), 2, axis=2)   # (2, 128, 128): resampled back to 64
    from dataclasses import replace

    np.testing.assert_allclose(agent.act(replace(obs, masks=big)), a, atol=1e-4)
    with pytest.raises(ConfigError, match="needs ego-view masks"):
        agent.act(replace(obs, masks=None))
