"""Configuration of the lane-keeping environments: what is driven, what is observed, the reward.

Frozen dataclasses validated on construction; `config_from(**kwargs)` builds one from the keyword
arguments of `gymnasium.make` (unknown keys are a ConfigError).
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field, fields, replace
from typing import Any, Mapping, Sequence

from pml_sumo.agents.policy import ObservationFormat
from pml_sumo.driving.outcomes import OutcomeRules
from pml_sumo.errors import ConfigError
from pml_sumo.eval.scenario import Perturbation, perturbation_from

AUTORESET_MODES = ("next_step", "same_step")


@dataclass(frozen=True)
class RewardConfig:
    """Reward per step (`pml_sumo.gym.reward.step_reward`), all terms weighted:

    + progress_weight * progress_m / (speed_m_s * dt_s)   (1.0 per step at full speed along the track)
    - centring_weight * (deviation_m / max_deviation_m) ** 2   (0 on the centreline, 1 at the limit)
    - steering_change_weight * |a_t - a_{t-1}|
    + success_reward on `success`; - failure_penalty on `off_track`, `collision`, `dropped`
    (nothing extra on `timeout`, which truncates).
    """

    progress_weight: float = 1.0
    centring_weight: float = 1.0
    steering_change_weight: float = 0.0
    success_reward: float = 10.0
    failure_penalty: float = 10.0

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and v >= 0.0):
                raise ConfigError(f"RewardConfig.{f.name} must be a finite number >= 0, got {v!r}")


@dataclass(frozen=True)
class LaneKeepingConfig:
    """One environment's configuration.

    towns: sampled uniformly per reset (the vector env draws one per full reset). tracks: track ids
    (None: every track of each town). lane: the lane variant (None: drawn per reset).
    perturbation: the evaluation's `Perturbation` (speed, steering noise, actuation delay, mask
    noise, background traffic, lane width). start_offset_max_m: each episode starts a uniformly
    drawn multiple of 5 m in [0, start_offset_max_m] along its track (capped at the track length
    - 50 m; the vector env spreads its egos this way). rules: the episode outcome rules.
    """

    towns: tuple[str, ...] = ("village",)
    tracks: tuple[str, ...] | None = None
    lane: int | None = None
    observation: ObservationFormat = field(default_factory=ObservationFormat)
    reward: RewardConfig = field(default_factory=RewardConfig)
    rules: OutcomeRules = field(default_factory=OutcomeRules)
    perturbation: Perturbation = field(default_factory=Perturbation)
    start_offset_max_m: float = 0.0
    step_length_s: float = 0.1

    def __post_init__(self) -> None:
        if not self.towns or not all(isinstance(t, str) and t for t in self.towns):
            raise ConfigError(f"towns must be one or more town names, got {self.towns!r}")
        if self.tracks is not None and (not self.tracks or not all(isinstance(t, str) and t for t in self.tracks)):
            raise ConfigError(f"tracks must be None or one or more track ids, got {self.tracks!r}")
        if self.lane is not None and (isinstance(self.lane, bool) or not isinstance(self.lane, int) or self.lane < 0):
            raise ConfigError(f"lane must be None or an int >= 0, got {self.lane!r}")
        if not (math.isfinite(self.start_offset_max_m) and 0.0 <= self.start_offset_max_m <= 5000.0):
            raise ConfigError(f"start_offset_max_m must be in [0, 5000] m, got {self.start_offset_max_m!r}")
        if not (math.isfinite(self.step_length_s) and 0.01 <= self.step_length_s <= 1.0):
            raise ConfigError(f"step_length_s must be in [0.01, 1] s, got {self.step_length_s!r}")
        for name, cls in (("observation", ObservationFormat), ("reward", RewardConfig),
                          ("rules", OutcomeRules), ("perturbation", Perturbation)):
            if not isinstance(getattr(self, name), cls):
                raise ConfigError(f"{name} must be a {cls.__name__}, got {type(getattr(self, name)).__name__}")

    @property
    def speed_m_s(self) -> float:
        return self.perturbation.speed_kmh / 3.6


def _names(value: str | Sequence[str] | None, what: str) -> tuple[str, ...] | None:
    if value is None:
        return None
    if isinstance(value, (str, os.PathLike)):
        value = [value]
    if isinstance(value, Sequence) and value and all(isinstance(v, (str, os.PathLike)) and os.fspath(v)
                                                     for v in value):
        return tuple(os.fspath(v) for v in value)
    raise ConfigError(f"{what} must be a name or a non-empty list of names, got {value!r}")


def _dataclass(cls: type, value: Any, what: str) -> Any:
    if value is None:
        return cls()
    if isinstance(value, cls):
        return value
    if isinstance(value, Mapping):
        valid = {f.name for f in fields(cls)}
        unknown = sorted(set(value) - valid)
        if unknown:
            raise ConfigError(f"unknown {what} option(s) {unknown}; valid: {sorted(valid)}")
        return cls(**dict(value))
    raise ConfigError(f"{what} must be a {cls.__name__} or a mapping of its fields, got {value!r}")


def config_from(town: str | Sequence[str] = "village", track: str | Sequence[str] | None = None,
                lane: int | None = None, *, image_size_px: int = 64, markings: bool = False,
                camera: str = "front", observation: str = "mask", speed_kmh: float | None = None,
                perturbation: str | Mapping[str, Any] | Perturbation | None = None,
                reward: RewardConfig | Mapping[str, float] | None = None,
                rules: OutcomeRules | Mapping[str, float] | None = None,
                start_offset_max_m: float = 0.0, step_length_s: float = 0.1,
                config: LaneKeepingConfig | None = None) -> LaneKeepingConfig:
    """A `LaneKeepingConfig` from `gymnasium.make` keyword arguments (`config` wins if given).

    observation: `mask` (the `(H, W, 1)` array) or `dict` (mask, speed, route command).
    perturbation: a preset name (`mask-flip`, `delay`, ...), `NAME:key=value,...` or a mapping.
    speed_kmh: overrides the perturbation's speed.
    """
    if config is not None:
        if not isinstance(config, LaneKeepingConfig):
            raise ConfigError(f"config must be a LaneKeepingConfig, got {type(config).__name__}")
        return config
    pert = perturbation_from(perturbation if perturbation is not None else "none")
    if speed_kmh is not None:
        pert = replace(pert, speed_kmh=speed_kmh)
    return LaneKeepingConfig(
        towns=_names(town, "town") or ("village",), tracks=_names(track, "track"), lane=lane,
        observation=ObservationFormat(image_size_px=image_size_px, markings=markings, camera=camera,
                                      kind=observation),
        reward=_dataclass(RewardConfig, reward, "reward"), rules=_dataclass(OutcomeRules, rules, "rules"),
        perturbation=pert, start_offset_max_m=float(start_offset_max_m), step_length_s=float(step_length_s))
