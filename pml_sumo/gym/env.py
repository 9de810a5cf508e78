"""`pml_sumo/LaneKeeping-v0`: one ego in one SUMO session as a `gymnasium.Env`.

Each reset draws a town (when several are given), a track, a lane variant (with `lane=None`) and
a start offset from the environment's seeded generator, so `reset(seed=s)` repeats its episode
and its observations exactly. A new town (or background traffic) restarts SUMO; otherwise the
session stays open and the new episode is a new ego in it. libsumo runs one simulation per
process: use `gymnasium.vector.AsyncVectorEnv` (one process per env) or `LaneKeepingVector-v0`
(many egos in one session) for more than one.
"""
from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np

from pml_sumo.driving.interface import Observation
from pml_sumo.errors import ConfigError
from pml_sumo.gym.config import LaneKeepingConfig, config_from
from pml_sumo.gym.core import LaneKeepingCore
from pml_sumo.gym.frames import FrameRenderer
from pml_sumo.gym.spaces import action_space, check_reset_options, observation_space, steering_from

RENDER_MODES = ("rgb_array",)


class LaneKeepingEnv(gymnasium.Env):
    """Lane keeping from the ego-view road mask; steering in [-1, 1] (negative = left).

    Keyword arguments are those of `pml_sumo.gym.config.config_from` (town, track, lane,
    image_size_px, markings, camera, observation, speed_kmh, perturbation, reward, rules,
    start_offset_max_m, step_length_s, or a whole `config`) and `render_mode`.
    """

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": 10}

    def __init__(self, render_mode: str | None = None, **kwargs: Any) -> None:
        if render_mode is not None and render_mode not in RENDER_MODES:
            raise ConfigError(f"render_mode={render_mode!r} is not one of {RENDER_MODES} (or None)")
        self.config: LaneKeepingConfig = config_from(**kwargs)
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": round(1.0 / self.config.step_length_s)}
        self.observation_space = observation_space(self.config.observation)
        self.action_space = action_space()
        self.core = LaneKeepingCore(self.config, 1)
        self._frames: dict[str, FrameRenderer] = {}

    # -- gymnasium API ------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[Any, dict[str, Any]]:
        check_reset_options(options)
        super().reset(seed=seed)
        self.core.reset_all(self.np_random)
        return self._observation(), self.core.row_info(0)

    def step(self, action: Any) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        steering = steering_from(action, 1)
        if not self.core._fleet().active[0]:
            raise ConfigError(f"the episode is over ({self.core.row_info(0)['outcome']}): call reset() first")
        out = self.core.step(steering, self.np_random, checked=True)
        return (self._observation(), float(out.reward[0]), bool(out.terminated[0]), bool(out.truncated[0]),
                self.core.row_info(0))

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            return None
        fleet = self.core._fleet()
        town = self.core.town
        if town not in self._frames:
            self._frames[town] = FrameRenderer(self.core.view())
        return self._frames[town].frame(fleet.batch.states[0], fleet.tracks[0].path.xyz_m[:, :2], self.core.masks[0])

    def close(self) -> None:
        self.core.close()
        super().close()

    # -- beyond gymnasium ---------------------------------------------------------------------------
    def agent_observation(self) -> Observation:
        """The privileged driver's `Observation` (one row, no masks) for `pml_sumo` agents."""
        return self.core.agent_observation()

    def _observation(self) -> Any:
        c, fmt = self.core, self.config.observation
        if fmt.kind == "mask":   # the mask alone: no speed or command to read
            return fmt.batch(c.masks[:1].copy(), None, None)[0]
        batch = fmt.batch(c.masks[:1].copy(), c.speeds_m_s()[:1], c.commands()[:1])
        return {k: v[0] for k, v in batch.items()} if isinstance(batch, dict) else batch[0]
