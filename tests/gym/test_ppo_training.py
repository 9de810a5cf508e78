"""`pml-sumo train-ppo` end to end on a tiny budget: the exported actor is the trained policy's mean,
the run resumes where it stopped, and the `ppo` agent drives with the exported weights."""
from __future__ import annotations

import json

import gymnasium
import numpy as np
import pytest
import torch

pytest.importorskip("stable_baselines3")

import pml_sumo.gym  # noqa: E402,F401
from pml_sumo.agents.base import make_agent  # noqa: E402
from pml_sumo.cli import main  # noqa: E402
from pml_sumo.errors import ResumeError  # noqa: E402
from pml_sumo.gym import VECTOR_ENV_ID  # noqa: E402
from pml_sumo.models.ppo_net import PpoNetConfig  # noqa: E402
from pml_sumo.rl.sb3_env import Sb3VectorEnv  # noqa: E402
from pml_sumo.rl.train_ppo import PpoTrainConfig, actor_from_policy, make_env, make_ppo, train_ppo  # noqa: E402

TINY = dict(towns=("village",), egos=4, n_steps=32, batch_size=64, n_epochs=1, checkpoint_every_steps=128,
            town_every_steps=50, seed=3, threads=1)


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("ppo")
    result = train_ppo(PpoTrainConfig(timesteps=256, **TINY), out, command="test", progress=False)
    return out, result


def test_exported_actor_is_the_policys_deterministic_action(tiny_run):
    out, _ = tiny_run
    cfg = PpoTrainConfig(timesteps=256, **TINY)
    env = make_env(cfg)
    try:
        model = make_ppo(cfg, env, PpoNetConfig())
        from pml_sumo.rl.train_ppo import load_resume_state
        load_resume_state(model, out / "last", cfg, PpoNetConfig())
        obs = env.reset()
        expected, _ = model.predict(obs, deterministic=True)
        actor = actor_from_policy(model.policy, PpoNetConfig())
        with torch.no_grad():
            got = actor(torch.from_numpy(obs["mask"]).float().permute(0, 3, 1, 2) / 255.0,
                        torch.from_numpy(obs["speed"].reshape(-1)), torch.from_numpy(obs["command"]))
        np.testing.assert_allclose(np.clip(got.numpy(), -1, 1), expected.reshape(-1), atol=1e-5)
    finally:
        env.close()
    # the shipped format: the agent loads OUT/model without stable-baselines3's files
    agent = make_agent("ppo", model_dir=str(out / "model"))
    assert agent.inputs == frozenset({"mask", "speed", "command"})
    card = json.loads((out / "model" / "card.json").read_text())
    assert card["model_type"] == "pml_ppo" and card["metrics"]["timesteps"] == 256
    assert card["data"]["camera"]["width_px"] == 64 and card["curve"]
    assert (out / "curve.png").stat().st_size > 1000


def test_resume_continues_and_refuses_other_options(tiny_run, tmp_path):
    out, _ = tiny_run
    import shutil
    run = tmp_path / "run"
    shutil.copytree(out, run)
    before = (run / "curve.csv").read_text().splitlines()
    result = train_ppo(PpoTrainConfig(timesteps=384, **TINY), run, progress=False)
    after = (run / "curve.csv").read_text().splitlines()
    assert result["timesteps"] == 384
    assert after[: len(before)] == before and len(after) == len(before) + 1
    assert json.loads((run / "last" / "progress.json").read_text())["num_timesteps"] == 384
    with pytest.raises(ResumeError, match="gamma"):
        train_ppo(PpoTrainConfig(timesteps=512, gamma=0.9, **TINY), run, progress=False)


def test_town_switch_truncates_every_row_and_redraws():
    vec = gymnasium.make_vec(VECTOR_ENV_ID, num_envs=3, town=["village", "bridges"], observation="dict",
                             autoreset_mode="same_step")
    env = Sb3VectorEnv(vec, town_every_steps=5)
    try:
        env.seed(1)
        env.reset()
        for step in range(1, 11):
            env.step_async(np.zeros((3, 1), dtype=np.float32))
            obs, reward, done, infos = env.step_wait()
            if step % 5 == 0:
                assert done.all()
                assert all(i["TimeLimit.truncated"] for i in infos)
                assert all("terminal_observation" in i for i in infos)
            else:
                assert not done.any()
        assert len(env.towns_visited) == 3
    finally:
        env.close()


def test_cli_trains_and_the_agent_drives(tmp_path, capsys):
    out = tmp_path / "cli"
    assert main(["train-ppo", "--out", str(out), "--town", "village", "--timesteps", "128", "--egos", "4",
                 "--n-steps", "32", "--batch-size", "64", "--epochs", "1", "--no-progress", "--threads", "1"]) == 0
    assert "done: 128 steps" in capsys.readouterr().out
    card = json.loads((out / "model" / "card.json").read_text())
    assert card["command"].startswith("pml-sumo train-ppo --out") and "--town village" in card["command"]
    code = main(["drive", "--agent", "ppo", "--agent-option", f"model_dir={out / 'model'}", "--town", "village",
                 "--track", "B", "--lane", "0"])
    printed = capsys.readouterr().out
    assert "village B0" in printed and "agent ppo" in printed
    assert code == (0 if ": success" in printed else 1)   # drive exits 1 when the episode fails
