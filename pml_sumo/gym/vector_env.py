"""`pml_sumo/LaneKeepingVector-v0`: `num_envs` egos in ONE SUMO session as a native
`gymnasium.vector.VectorEnv`, with autoreset.

Every row is an independent episode of the same configuration in one town (drawn per full
`reset`); egos never collide with each other, and each starts clear of the others (starts spread
by `start_offset_max_m`, default 200 m here). A finished row restarts with a new episode (a new
ego in the same session): at the next step (`autoreset_mode="next_step"`, Gymnasium's default;
that step's action for the row is ignored, its reward is 0) or at once (`"same_step"`, with the
last observation and info in `info["final_obs"]` / `info["final_info"]`).

For more cores, run several of these (or of the single env) in processes with
`gymnasium.vector.AsyncVectorEnv`.
"""
from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from pml_sumo.driving.interface import Observation
from pml_sumo.errors import ConfigError
from pml_sumo.gym.config import AUTORESET_MODES, config_from
from pml_sumo.gym.core import LaneKeepingCore
from pml_sumo.gym.frames import FrameRenderer
from pml_sumo.gym.spaces import action_space, check_reset_options, observation_space, steering_from

VECTOR_START_OFFSET_MAX_M = 200.0
_MODES = {"next_step": AutoresetMode.NEXT_STEP, "same_step": AutoresetMode.SAME_STEP}


class LaneKeepingVectorEnv(VectorEnv):
    """`num_envs` lane-keeping egos stepped together in one SUMO session.

    Keyword arguments: those of `LaneKeepingEnv` (`start_offset_max_m` defaults to 200 m here),
    `num_envs`, `autoreset_mode` (`next_step` | `same_step`) and `render_mode`.
    """

    def __init__(self, num_envs: int = 8, autoreset_mode: str = "next_step", render_mode: str | None = None,
                 **kwargs: Any) -> None:
        if autoreset_mode not in AUTORESET_MODES:
            raise ConfigError(f"autoreset_mode={autoreset_mode!r} is not one of {AUTORESET_MODES}")
        if render_mode not in (None, "rgb_array"):
            raise ConfigError(f"render_mode={render_mode!r} is not 'rgb_array' or None")
        kwargs.setdefault("start_offset_max_m", VECTOR_START_OFFSET_MAX_M)
        self.config = config_from(**kwargs)
        self.core = LaneKeepingCore(self.config, num_envs)
        self.num_envs = num_envs
        self.render_mode = render_mode
        self.metadata = {"autoreset_mode": _MODES[autoreset_mode], "render_modes": ["rgb_array"],
                         "render_fps": round(1.0 / self.config.step_length_s)}
        self.single_observation_space = observation_space(self.config.observation)
        self.single_action_space = action_space()
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self._pending = np.zeros(num_envs, dtype=bool)  # next_step: rows to restart at the next step
        self._frames: dict[str, FrameRenderer] = {}

    def reset(self, *, seed: int | list[int] | None = None, options: dict[str, Any] | None = None
              ) -> tuple[Any, dict[str, Any]]:
        check_reset_options(options)
        if isinstance(seed, (list, tuple)):
            seed = seed[0] if seed else None  # one session, one generator: the first seed rules
        super().reset(seed=seed)
        self.core.reset_all(self.np_random)
        self._pending[:] = False
        return self._observations(), self._infos(np.arange(self.num_envs))

    def step(self, actions: Any) -> tuple[Any, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        steering = steering_from(actions, self.num_envs)
        restart = np.flatnonzero(self._pending)
        out = self.core.step(steering, self.np_random, checked=True)
        reward = out.reward.copy()
        terminated, truncated = out.terminated.copy(), out.truncated.copy()
        ended = out.ended
        if self.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP:
            self.core.restart(restart, self.np_random)
            self._pending[:] = False
            self._pending[ended] = True
            return self._observations(), reward, terminated, truncated, self._infos(np.arange(self.num_envs))
        infos = self._infos(np.arange(self.num_envs))
        if len(ended):
            final_obs = self._observations()
            final_info = self._infos(ended)
            self.core.restart(ended, self.np_random)
            infos = self._infos(np.arange(self.num_envs))
            infos["final_obs"] = np.full(self.num_envs, None, dtype=object)
            for i in ended:
                infos["final_obs"][i] = row_of(final_obs, i)
            infos["_final_obs"] = np.isin(np.arange(self.num_envs), ended)
            infos["final_info"] = final_info
            infos["_final_info"] = infos["_final_obs"].copy()
        return self._observations(), reward, terminated, truncated, infos

    def render(self) -> tuple[np.ndarray, ...] | None:
        """One frame per row (`LaneKeepingEnv.render`), with render_mode='rgb_array'."""
        if self.render_mode is None:
            return None
        fleet = self.core._fleet()
        town = self.core.town
        if town not in self._frames:
            self._frames[town] = FrameRenderer(self.core.view())
        return tuple(self._frames[town].frame(fleet.batch.states[i], fleet.tracks[i].path.xyz_m[:, :2],
                                              self.core.masks[i]) for i in range(self.num_envs))

    def close_extras(self, **kwargs: Any) -> None:
        self.core.close()

    def agent_observation(self) -> Observation:
        """The privileged driver's `Observation` of every row (no masks) for `pml_sumo` agents."""
        return self.core.agent_observation()

    # -- helpers ----------------------------------------------------------------------------------
    def _observations(self) -> Any:
        c, fmt = self.core, self.config.observation
        if fmt.kind == "mask":   # the masks alone: no speeds or commands to read
            return fmt.batch(c.masks.copy(), None, None)
        return fmt.batch(c.masks.copy(), c.speeds_m_s(), c.commands())

    def _infos(self, rows: np.ndarray) -> dict[str, Any]:
        """Info arrays over all rows (`_key` masks set for `rows`), as Gymnasium's vector envs give."""
        mask = np.zeros(self.num_envs, dtype=bool)
        mask[rows] = True
        infos: dict[str, Any] = {}
        for key, values in self.core.info_arrays().items():
            infos[key] = values
            infos[f"_{key}"] = mask.copy()
        return infos


def row_of(batch: Any, i: int) -> Any:
    """Row `i` of a batched observation (an array, or a dict of arrays)."""
    return {k: v[i] for k, v in batch.items()} if isinstance(batch, dict) else batch[i]
