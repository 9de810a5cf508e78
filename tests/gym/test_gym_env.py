"""`pml_sumo/LaneKeeping-v0`: Gymnasium's checker, spaces, seeding, outcomes, rendering, the adapter."""
from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import pml_sumo.gym  # noqa: F401  (registers the environments)
from pml_sumo.agents.base import make_agent
from pml_sumo.driving.interface import COMMANDS
from pml_sumo.errors import ConfigError, PmlSumoError
from pml_sumo.gym import ENV_ID, AgentController, LaneKeepingEnv

OPTION_SETS = {
    "default": {"town": "village", "track": "B"},
    "dict-markings-J": {"town": "village", "track": "J", "observation": "dict", "markings": True,
                        "image_size_px": 48},
    "bev-perturbed": {"town": "village", "track": ["A", "C"], "camera": "bev", "perturbation": "mask-flip",
                      "speed_kmh": 20.0, "start_offset_max_m": 40.0},
    "delay-noise": {"town": "village", "track": "C", "lane": 2,
                    "perturbation": "noisy:delay_s=0.2,steer_noise_std=0.1"},
}


@pytest.fixture
def make():
    made = []

    def _make(**kwargs):
        env = gymnasium.make(ENV_ID, **kwargs)
        made.append(env)
        return env

    yield _make
    for env in made:
        env.close()


@pytest.mark.parametrize("name", sorted(OPTION_SETS))
def test_check_env_passes(make, name):
    env = make(render_mode="rgb_array", **OPTION_SETS[name])
    check_env(env.unwrapped)


def test_spaces_and_dtypes(make):
    env = make(town="village", track="B")
    assert env.observation_space == gymnasium.spaces.Box(0, 255, (64, 64, 1), np.uint8)
    assert env.action_space == gymnasium.spaces.Box(-1.0, 1.0, (1,), np.float32)
    obs, info = env.reset(seed=0)
    assert obs.dtype == np.uint8 and obs.shape == (64, 64, 1) and env.observation_space.contains(obs)
    assert {"deviation_m", "progress_m", "outcome"} <= set(info) and info["outcome"] == ""
    assert set(np.unique(obs)) <= {0, 255} and (obs == 255).any()  # road-only mask
    env.close()
    env = make(town="village", track="J", lane=0, observation="dict", image_size_px=32)
    obs, _ = env.reset(seed=0)
    assert set(obs) == {"mask", "speed", "command"} and env.observation_space.contains(obs)
    assert obs["mask"].shape == (32, 32, 1) and obs["speed"].dtype == np.float32
    assert obs["speed"][0] == pytest.approx(30 / 3.6, rel=1e-5)
    variant = env.unwrapped.core.episodes[0].variant
    assert obs["command"] == COMMANDS.index("follow")      # the junction is more than COMMAND_ISSUE_M ahead
    commands = []
    for _ in range(40):                                   # the navigator's command comes before the junction
        obs, _, done, truncated, info = env.step(np.zeros(1, np.float32))
        commands.append(int(obs["command"]))
        if done or truncated:
            break
    assert COMMANDS.index(variant.route_command) in commands and commands[0] == 0


def test_seeded_resets_reproduce_observations(make):
    env = make(town="village", track=None, lane=None)
    actions = np.linspace(-0.3, 0.3, 15, dtype=np.float32)[:, None]

    def rollout(seed):
        obs, info = env.reset(seed=seed)
        frames = [obs]
        for a in actions:
            obs, *_ = env.step(a)
            frames.append(obs)
        return (info["track"], info["lane"]), np.stack(frames)

    where_a, obs_a = rollout(11)
    rollout(12)
    where_b, obs_b = rollout(11)
    assert where_a == where_b
    np.testing.assert_array_equal(obs_a, obs_b)
    drawn = {rollout(s)[0] for s in range(8)}
    assert len(drawn) > 2  # lane=None, track=None: variants drawn per reset


def test_leaving_the_road_terminates(make):
    env = make(town="village", track="A", lane=0)
    env.reset(seed=0)
    for _ in range(200):
        obs, reward, terminated, truncated, info = env.step(np.array([1.0], np.float32))
        if terminated or truncated:
            break
    assert terminated and not truncated
    assert info["outcome"] == "off_track" and info["deviation_m"] > 2.0
    assert reward < -9.0  # the failure penalty (10) dominates
    with pytest.raises(PmlSumoError):
        env.step(np.array([0.0], np.float32))  # the episode is over: SUMO no longer has the ego


def test_time_budget_truncates(make):
    env = make(town="village", track="B", lane=0, rules={"budget_speed_m_s": 100.0, "budget_margin_s": 1.0})
    obs, info = env.reset(seed=0)
    budget_s = info["length_m"] / 100.0 + 1.0
    ctl = AgentController(make_agent("mp"))
    ctl.reset(env)
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(ctl(env))
        steps += 1
        if terminated or truncated:
            break
    assert truncated and not terminated and info["outcome"] == "timeout"
    assert steps == int(np.floor(budget_s / 0.1 + 1e-9)) + 1
    assert info["deviation_m"] < 0.3 and reward > 0.5  # a well-driven step still earns progress


def test_mp_through_the_env_completes_a_village_track(make):
    env = make(town="village", track="C", lane=1, render_mode="rgb_array")
    env.reset(seed=0)
    ctl = AgentController(make_agent("mp"))
    ctl.reset(env)
    total, devs = 0.0, []
    while True:
        obs, reward, terminated, truncated, info = env.step(ctl(env))
        total += reward
        devs.append(info["deviation_m"])
        if terminated or truncated:
            break
    assert terminated and info["outcome"] == "success" and info["is_success"]
    assert np.mean(devs) < 0.2
    assert total > 0.8 * info["length_m"] / (30 / 3.6 * 0.1)  # ~1 per step of progress
    frame = env.render()
    assert frame.shape == (256, 512, 3) and frame.dtype == np.uint8


def test_bad_options_are_one_line_errors(make):
    for kwargs, match in [({"town": "atlantis"}, "atlantis"), ({"track": "Z"}, "Z"),
                          ({"track": "A", "lane": 9}, "lane=9"), ({"camera": "fisheye"}, "fisheye"),
                          ({"reward": {"progress_weight": -1}}, "progress_weight"),
                          ({"reward": {"bonus": 1}}, "bonus"), ({"observation": "pixels"}, "pixels"),
                          ({"perturbation": "nope"}, "nope")]:
        with pytest.raises(PmlSumoError, match=match):
            make(**kwargs)
    with pytest.raises(ConfigError, match="ansi"):
        LaneKeepingEnv(render_mode="ansi")
