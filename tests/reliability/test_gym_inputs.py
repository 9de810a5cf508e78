"""Gymnasium inputs a careless caller passes (issue 32): actions that are inf, complex, of the wrong
shape or type, or None; reset options of the wrong kind; `make(town=[])`. Each is a ConfigError
naming the value and what would be valid, never a clipped, truncated or ignored value."""
from __future__ import annotations

import gymnasium
import numpy as np
import pytest

import pml_sumo.gym  # noqa: F401  (registers the environments)
from pml_sumo.errors import ConfigError
from pml_sumo.gym import LaneKeepingEnv, LaneKeepingVectorEnv

BAD_ACTIONS = {   # action -> words the error must hold
    "inf": ([np.inf], ("inf", "finite")),
    "minus_inf": (np.array([-np.inf], np.float32), ("-inf", "finite")),
    "nan": ([np.nan], ("nan", "finite")),
    "complex": (np.array([0.3 + 0.5j]), ("complex", "real")),
    "python_complex": (0.3 + 0.5j, ("complex",)),
    "two_values": ([0.1, 0.2], ("shape (2,)", "shape (1,)")),
    "empty": ([], ("shape (0,)",)),
    "none": (None, ("None",)),
    "text": ("left", ("'left'", "dtype <U4")),
    "bool": (True, ("True", "dtype bool")),
    "dict": ({"steer": 0.1}, ("'steer'",)),
    "ragged": ([[0.1], [0.2, 0.3]], ("not an array of numbers",)),
}


@pytest.mark.parametrize("name", list(BAD_ACTIONS))
def test_bad_action_is_refused_before_any_simulation(name):
    action, needles = BAD_ACTIONS[name]
    env = LaneKeepingEnv(town="village", track="A", lane=0, image_size_px=32)
    with pytest.raises(ConfigError) as info:
        env.step(action)
    message = str(info.value)
    assert "\n" not in message and "[-1, 1]" in message and all(n in message for n in needles), message
    env.close()


@pytest.mark.parametrize("name", ["inf", "complex", "two_values", "none"])
def test_bad_action_of_the_vector_env(name):
    action, needles = BAD_ACTIONS[name]
    env = LaneKeepingVectorEnv(num_envs=2, town="village", track="A", lane=0, image_size_px=32)
    bad = None if action is None else [action, action] if name != "two_values" else [0.1, 0.2, 0.3]
    with pytest.raises(ConfigError, match=r"2 real steering value\(s\)"):
        env.step(bad)
    env.close()


@pytest.mark.parametrize("options", ["fast", 3, ["track", "B"], {"track": "B"}])
def test_reset_options_of_the_wrong_kind(options):
    env = LaneKeepingEnv(town="village", track="A", lane=0, image_size_px=32)
    with pytest.raises(ConfigError, match="no reset options are supported"):
        env.reset(seed=0, options=options)
    env.close()


@pytest.mark.parametrize("town", [[], (), [""], [3], ["village", None]])
def test_make_with_no_town(town):
    with pytest.raises(ConfigError, match="non-empty list of names"):
        gymnasium.make("pml_sumo/LaneKeeping-v0", town=town)


def test_a_driven_step_refuses_inf_and_keeps_driving():
    """After a reset: inf is refused (not clipped to 1), the episode goes on with a good action."""
    env = LaneKeepingEnv(town="village", track="A", lane=0, image_size_px=32)
    env.reset(seed=0)
    with pytest.raises(ConfigError, match="finite"):
        env.step([np.inf])
    _, _, terminated, truncated, info = env.step(np.zeros(1, np.float32))
    assert not (terminated or truncated) and info["outcome"] == ""
    env.close()


def test_async_vector_env_snippet_has_a_main_guard():
    """docs/gym.md's AsyncVectorEnv example (spawned workers re-import the script) builds its envs
    only under `if __name__ == "__main__":`."""
    import ast
    import re
    from pathlib import Path

    doc = (Path(__file__).resolve().parents[2] / "docs" / "gym.md").read_text()
    blocks = [b for b in re.findall(r"```python\n(.*?)```", doc, re.S) if "AsyncVectorEnv(" in b]
    assert len(blocks) == 1
    tree = ast.parse(blocks[0])
    guards = [n for n in tree.body if isinstance(n, ast.If) and "__main__" in ast.unparse(n.test)]
    assert len(guards) == 1 and "AsyncVectorEnv(" in ast.unparse(guards[0])
    assert all("AsyncVectorEnv(" not in ast.unparse(n) for n in tree.body if n not in guards)


# -- the Python driving API beside Gym: run_episodes misuse ---------------------------------------------
@pytest.mark.parametrize("case", ["town_name", "one_variant", "no_variants", "variant_ids", "agent_name",
                                  "speed_text"])
def test_run_episodes_misuse(case):
    from pml_sumo.agents.base import make_agent
    from pml_sumo.driving.episode import run_episodes
    from pml_sumo.towns.town import load_town

    town = load_town("village")
    variant = town.variant("A", 0)
    args = {"town": town, "variants": [variant], "agent": make_agent("mp"), "speed_kmh": 30.0}
    args.update({"town_name": {"town": "village"}, "one_variant": {"variants": variant},
                 "no_variants": {"variants": []}, "variant_ids": {"variants": ["A"]},
                 "agent_name": {"agent": "mp"}, "speed_text": {"speed_kmh": "30"}}[case])
    with pytest.raises(ConfigError) as info:
        run_episodes(args.pop("town"), args.pop("variants"), args.pop("agent"), **args)
    assert "\n" not in str(info.value) and ("must be" in str(info.value))
