"""stable-baselines3's `VecEnv` over a `LaneKeepingVectorEnv`, drawing a new town now and then.

The vector env keeps one town until its next full `reset`; stable-baselines3 resets only once.
`Sb3VectorEnv` therefore ends every row (as a time-limit truncation, so that PPO bootstraps its
value) and resets into a newly drawn town every `town_every_steps` vector steps. It also reports
finished episodes as `info["episode"]` (return `r`, length `l`), as stable-baselines3's Monitor.
"""
from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3.common.vec_env import VecEnv

from pml_sumo.errors import ConfigError
from pml_sumo.gym.vector_env import row_of


class Sb3VectorEnv(VecEnv):
    """A `LaneKeepingVectorEnv` (made with `autoreset_mode="same_step"`) for stable-baselines3."""

    def __init__(self, env: Any, town_every_steps: int = 1024) -> None:
        if env.metadata["autoreset_mode"].name != "SAME_STEP":
            raise ConfigError("Sb3VectorEnv needs a vector env made with autoreset_mode='same_step'")
        if town_every_steps < 1:
            raise ConfigError(f"town_every_steps must be >= 1, got {town_every_steps}")
        self.env = env
        super().__init__(env.num_envs, env.single_observation_space, env.single_action_space)
        self.town_every_steps = int(town_every_steps)
        self._actions: np.ndarray | None = None
        self._seed: int | None = None
        self._steps_in_town = 0
        self._return = np.zeros(self.num_envs)
        self._length = np.zeros(self.num_envs, dtype=np.int64)
        self.towns_visited: list[str] = []

    def reset(self) -> Any:
        obs, info = self.env.reset(seed=self._seed)
        self._seed = None
        self._steps_in_town = 0
        self._return[:] = 0.0
        self._length[:] = 0
        self.towns_visited.append(str(info["town"][0]))
        return obs

    def seed(self, seed: int | None = None) -> list[int | None]:
        self._seed = seed
        return [seed] * self.num_envs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions, dtype=np.float32).reshape(self.num_envs, 1)

    def step_wait(self) -> tuple[Any, np.ndarray, np.ndarray, list[dict[str, Any]]]:
        obs, reward, terminated, truncated, info = self.env.step(self._actions)
        self._return += reward
        self._length += 1
        self._steps_in_town += 1
        done = terminated | truncated
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for i in np.flatnonzero(done):
            infos[i] = {"terminal_observation": info["final_obs"][i],
                        "TimeLimit.truncated": bool(truncated[i] and not terminated[i]),
                        "is_success": bool(info["final_info"]["is_success"][i]),
                        "episode": {"r": float(self._return[i]), "l": int(self._length[i])}}
        self._return[done] = 0.0
        self._length[done] = 0
        if self._steps_in_town >= self.town_every_steps:   # all rows cut here: a new town
            for i in np.flatnonzero(~done):
                infos[i] = {"terminal_observation": row_of(obs, i), "TimeLimit.truncated": True}
            done = np.ones(self.num_envs, dtype=bool)
            obs = self.reset()
        return obs, reward.astype(np.float32), done, infos

    def close(self) -> None:
        self.env.close()

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        return [getattr(self.env, attr_name)] * len(self._indices(indices))

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        setattr(self.env, attr_name, value)

    def env_method(self, method_name: str, *args: Any, indices: Any = None, **kwargs: Any) -> list[Any]:
        return [getattr(self.env, method_name)(*args, **kwargs)] * len(self._indices(indices))

    def env_is_wrapped(self, wrapper_class: type, indices: Any = None) -> list[bool]:
        return [False] * len(self._indices(indices))

    def _indices(self, indices: Any) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        return [indices] if isinstance(indices, int) else list(indices)

