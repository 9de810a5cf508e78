"""Agent `policy`: a callable on the environments' observations, evaluated by the same matrix as PML."""
from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from pml_sumo.eval.api import evaluate

import pml_sumo.gym  # noqa: F401  (registers the environments)
from pml_sumo.agents.base import make_agent
from pml_sumo.agents.policy import ObservationFormat, PolicyAgent, resolve_callable
from pml_sumo.driving.dynamics import BicycleConfig, make_state
from pml_sumo.driving.interface import Observation, TrackInfo
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.errors import ConfigError
from pml_sumo.gym import ENV_ID


def test_a_policy_sees_in_evaluation_what_it_saw_in_the_env(tmp_path):
    """Zero steering on village A0: the env episode and the evaluated episode end alike."""
    env = gymnasium.make(ENV_ID, town="village", track="A", lane=0)
    try:
        obs, info = env.reset(seed=0)
        steps, devs = 0, [info["deviation_m"]]
        while True:
            obs, reward, terminated, truncated, info = env.step(np.zeros(1, np.float32))
            steps += 1
            devs.append(info["deviation_m"])
            if terminated or truncated:
                break
    finally:
        env.close()
    df = evaluate(towns=["village"], tracks=["A"], lanes=[0], agents=["policy"],
                  agent_options={"policy": {"callable": "pml_sumo.agents.policy:zero_steering"}},
                  start="ideal", out_dir=tmp_path / "eval", workers=1, progress=False)  # the env starts ideal
    (row,) = df.to_dict("records")
    assert row["outcome"] == info["outcome"]
    assert row["steps"] == steps + 1  # the evaluation also counts the judging step at the start
    assert row["mean_deviation_m"] == pytest.approx(np.mean(devs), abs=1e-6)


def test_policy_agent_batches_active_rows_and_validates():
    seen = []

    def policy(batch):
        seen.append(batch)
        return np.full((len(batch["mask"]), 1), 0.25)

    fmt = ObservationFormat(kind="dict", image_size_px=16)
    agent = make_agent("policy", callable="pml_sumo.agents.policy:zero_steering", image_size_px=16)
    assert agent.needs_masks and agent.mask_size_px == 16
    path = ReferencePath.from_polyline(np.stack([np.linspace(0, 50, 20), np.zeros(20)], axis=1))
    obs = Observation(time_s=0.0, dt_s=0.1, states=make_state([0, 1, 2], 0, 0, 8.0), z_m=np.zeros(3),
                      progress_m=np.zeros(3), deviation_m=np.zeros(3), active=np.array([True, False, True]),
                      tracks=(TrackInfo(path), TrackInfo(path, junction_commands=((5.0, "left"),)),
                              TrackInfo(path, junction_commands=((5.0, "right"),))),
                      bicycle=BicycleConfig(), masks=np.zeros((3, 16, 16), np.uint8))
    out = PolicyAgent(policy, fmt).act(obs)
    np.testing.assert_allclose(out, [0.25, 0.0, 0.25])
    assert seen[0]["mask"].shape == (2, 16, 16, 1) and list(seen[0]["command"]) == [0, 2]
    with pytest.raises(ConfigError, match="shape"):
        PolicyAgent(lambda b: np.zeros(5), fmt).act(obs)
    for spec, match in [("nomodule", "module:attribute"), ("pml_sumo.nope:f", "cannot import"),
                        ("pml_sumo.agents.policy:nope", "no 'nope'"), ("pml_sumo.agents.policy:MAX_SPEED_M_S", "not callable")]:
        with pytest.raises(ConfigError, match=match):
            resolve_callable(spec)
    with pytest.raises(ConfigError, match="callable=module:attribute"):
        make_agent("policy")
