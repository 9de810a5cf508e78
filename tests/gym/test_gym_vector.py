"""`pml_sumo/LaneKeepingVector-v0`: many egos in one SUMO session, autoreset, and the async wrapper.

Gymnasium has no checker for vector environments; `_check_vector_env` applies check_env's checks
that carry over (spaces, seeded determinism of reset and step, data not reused, info arrays).
"""
from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.passive_env_checker import check_obs
from gymnasium.vector import AutoresetMode

import pml_sumo.gym  # noqa: F401  (registers the environments)
from pml_sumo.agents.base import make_agent
from pml_sumo.gym import ENV_ID, VECTOR_ENV_ID, AgentController, LaneKeepingVectorEnv


@pytest.fixture
def make_vec():
    made = []

    def _make(**kwargs):
        env = gymnasium.make_vec(VECTOR_ENV_ID, **kwargs)
        made.append(env)
        return env

    yield _make
    for env in made:
        env.close()


def _check_vector_env(env, seed=5):
    n = env.num_envs
    assert env.observation_space == gymnasium.vector.utils.batch_space(env.single_observation_space, n)
    assert env.action_space.shape == (n, 1) and env.action_space.dtype == np.float32
    obs_a, info_a = env.reset(seed=seed)
    assert env.observation_space.contains(obs_a)
    for i in range(n):
        row = {k: v[i] for k, v in obs_a.items()} if isinstance(obs_a, dict) else obs_a[i]
        check_obs(row, env.single_observation_space, "reset")
    for key in ("deviation_m", "progress_m", "outcome"):
        assert len(info_a[key]) == n and info_a[f"_{key}"].all()
    env.action_space.seed(seed)
    action = env.action_space.sample()
    step_a = env.step(action)
    obs_b, info_b = env.reset(seed=seed)
    np.testing.assert_array_equal(_flat(obs_a), _flat(obs_b))  # seeded reset reproduces the observations
    assert list(info_a["track"]) == list(info_b["track"])
    step_b = env.step(action)
    np.testing.assert_array_equal(_flat(step_a[0]), _flat(step_b[0]))
    np.testing.assert_array_equal(step_a[1], step_b[1])
    assert step_b[1].dtype == np.float64 and step_b[2].dtype == bool and step_b[3].dtype == bool
    assert not np.shares_memory(_flat(step_a[0]), _flat(step_b[0]))  # returned data is not reused


def _flat(obs):
    return obs["mask"] if isinstance(obs, dict) else obs


@pytest.mark.parametrize("kwargs", [{"num_envs": 8}, {"num_envs": 4, "observation": "dict", "track": ["B", "J"],
                                                       "image_size_px": 32, "perturbation": "mask-blur"}])
def test_vector_env_checks(make_vec, kwargs):
    env = make_vec(town="village", **kwargs)
    assert isinstance(env.unwrapped, LaneKeepingVectorEnv)
    assert env.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
    _check_vector_env(env)


def test_make_vec_of_the_single_id_is_the_native_vector_env():
    env = gymnasium.make_vec(ENV_ID, num_envs=3, vectorization_mode="vector_entry_point", town="village")
    try:
        assert isinstance(env, LaneKeepingVectorEnv) and env.num_envs == 3
    finally:
        env.close()


def _drive_until_first_end(env, steering):
    for step in range(400):
        obs, reward, terminated, truncated, info = env.step(steering)
        if (terminated | truncated).any():
            return step, obs, reward, terminated, truncated, info
    raise AssertionError("no row ended")


def test_next_step_autoreset_restarts_a_row_in_the_same_session(make_vec):
    env = make_vec(num_envs=6, town="village", track="A")
    env.reset(seed=3)
    session = env.unwrapped.core.session
    steering = np.zeros((6, 1), np.float32)
    steering[2] = 1.0  # row 2 leaves the road
    _, obs, reward, terminated, truncated, info = _drive_until_first_end(env, steering)
    assert terminated[2] and info["outcome"][2] == "off_track" and reward[2] < -9.0
    assert not terminated[[0, 1, 3, 4, 5]].any()
    last_mask = obs[2].copy()
    obs, reward, terminated, truncated, info = env.step(steering)  # the reset step of row 2
    assert reward[2] == 0.0 and not terminated[2] and not truncated[2]
    assert info["outcome"][2] == "" and info["elapsed_s"][2] == 0.0 and info["progress_m"][2] == 0.0
    assert not np.array_equal(obs[2], last_mask)
    assert env.unwrapped.core.session is session  # same SUMO session, a new ego in it
    assert len(session.ego_ids) == 6


def test_same_step_autoreset_returns_final_observation(make_vec):
    env = make_vec(num_envs=3, town="village", track="A", autoreset_mode="same_step")
    assert env.metadata["autoreset_mode"] is AutoresetMode.SAME_STEP
    env.reset(seed=0)
    steering = np.array([[0.0], [-1.0], [0.0]], np.float32)
    _, obs, reward, terminated, truncated, info = _drive_until_first_end(env, steering)
    assert terminated[1] and info["_final_obs"][1] and not info["_final_obs"][0]
    assert info["final_info"]["outcome"][1] == "off_track"
    assert info["outcome"][1] == "" and info["elapsed_s"][1] == 0.0  # already the new episode
    assert info["final_obs"][1].shape == (64, 64, 1) and not np.array_equal(info["final_obs"][1], obs[1])


def test_mp_drives_many_egos_and_episodes_end_in_success(make_vec):
    env = make_vec(num_envs=32, town="village")
    env.reset(seed=1)
    ctl = AgentController(make_agent("mp"))
    ctl.reset(env)
    outcomes = []
    for _ in range(250):
        obs, reward, terminated, truncated, info = env.step(ctl(env))
        outcomes += list(info["outcome"][terminated | truncated])
    assert len(outcomes) >= 8 and set(outcomes) == {"success"}


def test_async_vector_env_over_the_single_env():
    # "module:id" makes each spawned worker import pml_sumo.gym (which registers the ids) first
    env = gymnasium.vector.AsyncVectorEnv(
        [lambda: gymnasium.make(f"pml_sumo.gym:{ENV_ID}", town="village", track="B")] * 2, context="spawn")
    try:
        obs, info = env.reset(seed=[1, 2])
        assert obs.shape == (2, 64, 64, 1) and obs.dtype == np.uint8
        for _ in range(5):
            obs, reward, terminated, truncated, info = env.step(np.zeros((2, 1), np.float32))
        assert reward.shape == (2,) and (info["progress_m"] > 3.0).all()
    finally:
        env.close()
