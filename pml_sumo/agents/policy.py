"""`policy`: any callable steering policy on the Gymnasium environments' observations, as an agent.

The environments of `pml_sumo.gym` and this agent share one `ObservationFormat`, so a policy
trained in `pml_sumo/LaneKeeping-v0` sees in `pml-sumo evaluate` (or `drive`) exactly what it saw
in training: the ego-view mask `(H, W, 1)` uint8, or a dict with the mask, the speed `(1,)`
float32 in m/s and the navigator's command (an int, `COMMANDS.index(...)`: 0 follow the lane).

The callable is named `module:attribute` (option `callable`). It receives a *batch* of the active
egos' observations (`(K, H, W, 1)` masks, or a dict of `(K, ...)` arrays) and returns `(K,)` or
`(K, 1)` steering in [-1, 1]. With option `argument=TEXT` the named attribute is a factory,
called once as `factory(TEXT)` (e.g. a model path), that returns such a callable.

    pml-sumo evaluate --agent policy --agent-option policy:callable=mypkg.rl:act ...
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import import_module
from typing import Any, Callable

import numpy as np

from pml_sumo.agents.base import AgentBase, Observation, config_from_kwargs, register_agent
from pml_sumo.driving.interface import CAMERA_INPUTS, command_index, restricted
from pml_sumo.errors import ConfigError
from pml_sumo.renderers.camera import CameraConfig
from pml_sumo.views.ego_view import DEFAULT_MAX_RANGE_M, EgoView

"""Route commands as observation integers: index 0 = no command (the lane is followed)."""
CAMERAS = ("front", "bev")
OBSERVATION_KINDS = ("mask", "dict")
MAX_SPEED_M_S = 70.0


@dataclass(frozen=True)
class ObservationFormat:
    """What an environment observation holds and which camera draws its mask.

    image_size_px: the square mask's side. markings: lane paint in the mask (road 160, paint
    255; otherwise road 255). camera: `front` (the agents' perspective camera) or `bev`
    (top-down, `bev_ahead_m` ahead and `bev_half_width_m` to each side of the rear axle).
    kind: `mask` (the array alone) or `dict` (mask, speed, command).
    """

    image_size_px: int = 64
    markings: bool = False
    camera: str = "front"
    kind: str = "mask"
    bev_ahead_m: float = 30.0
    bev_half_width_m: float = 15.0

    def __post_init__(self) -> None:
        if isinstance(self.image_size_px, bool) or not isinstance(self.image_size_px, int) \
                or not 8 <= self.image_size_px <= 512:
            raise ConfigError(f"image_size_px={self.image_size_px!r} must be an int in 8..512")
        if self.camera not in CAMERAS:
            raise ConfigError(f"camera={self.camera!r} is not one of {CAMERAS}")
        if self.kind not in OBSERVATION_KINDS:
            raise ConfigError(f"observation kind {self.kind!r} is not one of {OBSERVATION_KINDS}")
        for name in ("bev_ahead_m", "bev_half_width_m"):
            v = getattr(self, name)
            if not (math.isfinite(v) and 1.0 <= v <= 500.0):
                raise ConfigError(f"{name}={v!r} must be in [1, 500] m")
        if not isinstance(self.markings, bool):
            raise ConfigError(f"markings must be True or False, got {self.markings!r}")

    @property
    def mask_shape(self) -> tuple[int, int, int]:
        return (self.image_size_px, self.image_size_px, 1)

    def make_view(self, town: Any) -> EgoView:
        """The `EgoView` of `town` that draws this format's masks."""
        if self.camera == "front":
            return EgoView(town, image_size_px=self.image_size_px, markings=self.markings)
        cam = CameraConfig(mode="bev", width_px=self.image_size_px, height_px=self.image_size_px,
                           bev_ahead_m=self.bev_ahead_m, bev_behind_m=0.0,
                           bev_half_width_m=self.bev_half_width_m, max_range_m=DEFAULT_MAX_RANGE_M)
        return EgoView(town, image_size_px=self.image_size_px, camera=cam, markings=self.markings,
                       mount_forward_m=0.0)

    def batch(self, masks: np.ndarray, speed_m_s: np.ndarray, commands: np.ndarray) -> Any:
        """Observations of `K` egos: masks `(K, H, W)` uint8, speed `(K,)`, command ints `(K,)`."""
        m = np.ascontiguousarray(np.asarray(masks, dtype=np.uint8)[..., None])  # (K, H, W, 1)
        if self.kind == "mask":
            return m
        return {"mask": m,
                "speed": np.clip(np.asarray(speed_m_s, dtype=np.float32), 0.0, MAX_SPEED_M_S)[:, None],
                "command": np.asarray(commands, dtype=np.int64)}

    def from_observation(self, observation: Observation, rows: np.ndarray) -> Any:
        """The batch for `rows` of a driver's `Observation` (its masks must be this format's)."""
        if observation.masks is None:
            raise ConfigError("the observation carries no masks; the driver must render them")
        if observation.speed_m_s is None or observation.commands is None:   # a full one (a script's)
            observation = restricted(observation, CAMERA_INPUTS)
        return self.batch(observation.masks[rows], np.asarray(observation.speed_m_s)[rows],
                          np.array([command_index(observation.commands[i]) for i in rows], dtype=np.int64))


def observation_format_from(**kwargs: Any) -> ObservationFormat:
    """An `ObservationFormat` from keyword arguments; unknown keys are a ConfigError."""
    return config_from_kwargs(ObservationFormat, kwargs)


def resolve_callable(spec: str | Callable[..., Any], argument: str = "") -> Callable[..., Any]:
    """The policy named `module:attribute` (or given), called as a factory when `argument` is set."""
    if callable(spec):
        target = spec
    else:
        module, sep, attr = str(spec).partition(":")
        if not (sep and module and attr):
            raise ConfigError(f"callable must be 'module:attribute', got {spec!r}")
        try:
            target = import_module(module)
        except ImportError as exc:
            raise ConfigError(f"callable {spec!r}: cannot import {module!r}: {exc}") from exc
        for part in attr.split("."):
            try:
                target = getattr(target, part)
            except AttributeError:
                raise ConfigError(f"callable {spec!r}: module {module!r} has no {attr!r}") from None
    if not callable(target):
        raise ConfigError(f"callable {spec!r} names {type(target).__name__}, which is not callable")
    if argument:
        target = target(argument)
        if not callable(target):
            raise ConfigError(f"callable {spec!r} called with {argument!r} returned "
                              f"{type(target).__name__}, not a policy")
    return target


class PolicyAgent(AgentBase):
    """Steers every active ego with `policy(batch of env observations) -> (K,) steering`."""

    inputs = frozenset({"mask", "speed", "command"})

    def __init__(self, policy: Callable[..., Any], fmt: ObservationFormat | None = None,
                 town: Any = None, name: str = "policy") -> None:
        self.policy = policy
        self.format = fmt or ObservationFormat()
        self.name = name
        self.mask_size_px = self.format.image_size_px
        self.markings = self.format.markings
        # a front-camera format is the default ego view of the agent's mask size; others need the town
        if self.format.camera != "front" and town is None:
            raise ConfigError(f"camera={self.format.camera!r} needs the town to build the agent's ego view")
        self.ego_view = None if self.format.camera == "front" else self.format.make_view(town)

    def act(self, observation: Observation) -> np.ndarray:
        rows = np.flatnonzero(observation.active)
        out = np.zeros(observation.n_egos)
        if len(rows) == 0:
            return out
        raw = np.asarray(self.policy(self.format.from_observation(observation, rows)), dtype=float)
        if raw.shape not in ((len(rows),), (len(rows), 1)):
            raise ConfigError(f"policy {self.name!r} returned shape {raw.shape} for {len(rows)} "
                              f"observations; expected ({len(rows)},) or ({len(rows)}, 1)")
        out[rows] = np.clip(raw.reshape(-1), -1.0, 1.0)
        if not np.all(np.isfinite(out)):
            raise ConfigError(f"policy {self.name!r} returned non-finite steering")
        return out


def make_policy(callable: str = "", argument: str = "", town: Any = None, **format_options: Any) -> PolicyAgent:
    """Factory: `callable=module:attribute`, optional `argument`, and `ObservationFormat` fields."""
    if not callable:
        raise ConfigError("agent 'policy' needs callable=module:attribute "
                          "(e.g. --agent-option policy:callable=mypkg.rl:act)")
    fmt = observation_format_from(**format_options)
    return PolicyAgent(resolve_callable(callable, argument), fmt, town=town, name=callable)


def zero_steering(batch: Any) -> np.ndarray:
    """A trivial policy (straight wheels) for smoke tests and the agent contract test."""
    masks = batch["mask"] if isinstance(batch, dict) else batch
    return np.zeros(len(masks))


register_agent("policy", make_policy, "any callable policy on the Gymnasium observations "
               "(callable=module:attribute)",
               contract_kwargs=lambda: {"callable": "pml_sumo.agents.policy:zero_steering"})
