"""Train the `ppo` agent: stable-baselines3's PPO on `pml_sumo/LaneKeepingVector-v0` (resumable).

The policy sees what `pml` and `bc` see: the 64 px front-camera mask, the speedometer and the
navigator's command (`observation="dict"`). Rollouts step `egos` egos in one SUMO session and
move to a newly drawn town every `town_every_steps` vector steps (`Sb3VectorEnv`).

OUT/last holds the resume state (the whole policy and Adam's moments as safetensors, progress as
JSON: nothing is pickled); OUT/curve.csv one row per rollout; at the end OUT/model (the actor as
safetensors with its card, what `ppo` loads) and OUT/curve.png.
"""
from __future__ import annotations

import csv
import json
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np
import torch
from safetensors.torch import load_file, save_file
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from torch import nn

import pml_sumo.gym  # noqa: F401  (registers the environments)
from pml_sumo.errors import ConfigError, ResumeError
from pml_sumo.gym import VECTOR_ENV_ID
from pml_sumo.models.checkpoint import load_optimizer_state, save_checkpoint, save_optimizer_state
from pml_sumo.models.ppo_net import PPO_MODEL_TYPE, PpoActor, PpoNetConfig, PpoTrunk
from pml_sumo.rl.sb3_env import Sb3VectorEnv
from pml_sumo.towns.town import net_stem
from pml_sumo.views.ego_view import EgoView

CURVE_FIELDS = ("timesteps", "wall_s", "episodes", "mean_return", "success_rate", "mean_length_steps", "town")


@dataclass(frozen=True)
class PpoTrainConfig:
    """What a PPO run trains on and how (stable-baselines3's PPO options by their names)."""

    towns: tuple[str, ...] = ("village",)
    egos: int = 32
    timesteps: int = 1_000_000
    speed_kmh: float = 30.0
    town_every_steps: int = 1024
    n_steps: int = 128
    batch_size: int = 1024
    n_epochs: int = 4
    learning_rate: float = 3e-4
    gamma: float = 0.99
    gae_lambda: float = 0.95
    clip_range: float = 0.2
    ent_coef: float = 0.0
    log_std_init: float = -1.0
    seed: int = 0
    threads: int = 0
    checkpoint_every_steps: int = 50_000
    reward: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not self.towns:
            raise ConfigError("train-ppo needs at least one town")
        for name in ("egos", "timesteps", "town_every_steps", "n_steps", "batch_size", "n_epochs",
                     "checkpoint_every_steps"):
            if int(getattr(self, name)) < 1:
                raise ConfigError(f"{name} must be >= 1, got {getattr(self, name)!r}")
        if self.batch_size > self.egos * self.n_steps:
            raise ConfigError(f"batch_size {self.batch_size} exceeds a rollout of egos x n_steps = "
                              f"{self.egos * self.n_steps} samples")

    def resume_key(self) -> dict[str, Any]:
        """What a resumed run must share with the run it continues (all but the step budget)."""
        d = asdict(self)
        d.pop("timesteps")
        d.pop("threads")
        d.pop("checkpoint_every_steps")
        d["towns"] = list(self.towns)
        return d


class TrunkExtractor(BaseFeaturesExtractor):
    """`PpoTrunk` as stable-baselines3's features extractor (its obs arrive preprocessed: the mask
    channel-first in [0, 1], the command one-hot)."""

    def __init__(self, observation_space: gymnasium.spaces.Dict, net: dict[str, Any]) -> None:
        config = PpoNetConfig.from_dict(net)
        super().__init__(observation_space, features_dim=config.features)
        self.trunk = PpoTrunk(config)

    def forward(self, obs: dict[str, torch.Tensor]) -> torch.Tensor:
        command = obs["command"]
        return self.trunk(obs["mask"], obs["speed"], command.reshape(command.shape[0], -1))


def make_env(config: PpoTrainConfig) -> Sb3VectorEnv:
    vec = gymnasium.make_vec(VECTOR_ENV_ID, num_envs=config.egos, town=list(config.towns), observation="dict",
                             speed_kmh=config.speed_kmh, autoreset_mode="same_step",
                             reward=dict(config.reward) or None)
    return Sb3VectorEnv(vec, town_every_steps=config.town_every_steps)


def make_ppo(config: PpoTrainConfig, env: Sb3VectorEnv, net: PpoNetConfig) -> PPO:
    policy_kwargs = {"features_extractor_class": TrunkExtractor, "features_extractor_kwargs": {"net": net.to_dict()},
                     "net_arch": {"pi": list(net.policy_hidden), "vf": list(net.policy_hidden)},
                     "activation_fn": nn.Tanh, "log_std_init": config.log_std_init}
    return PPO("MultiInputPolicy", env, n_steps=config.n_steps, batch_size=config.batch_size,
               n_epochs=config.n_epochs, learning_rate=config.learning_rate, gamma=config.gamma,
               gae_lambda=config.gae_lambda, clip_range=config.clip_range, ent_coef=config.ent_coef,
               seed=config.seed, device="cpu", policy_kwargs=policy_kwargs, verbose=0)


def actor_from_policy(policy: Any, net: PpoNetConfig) -> PpoActor:
    """The deterministic actor of a stable-baselines3 policy (trunk, policy MLP, action layer)."""
    actor = PpoActor(net)
    actor.trunk.load_state_dict(policy.features_extractor.trunk.state_dict())
    actor.pi.load_state_dict(policy.mlp_extractor.policy_net.state_dict())
    actor.action.load_state_dict(policy.action_net.state_dict())
    return actor.eval()


# -- resume state (no pickle: safetensors and JSON) -------------------------------------------------
def save_resume_state(model: PPO, last: Path, config: PpoTrainConfig, net: PpoNetConfig, wall_s: float) -> None:
    last.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().clone().contiguous() for k, v in model.policy.state_dict().items()}
    save_file(state, str(last / "policy.safetensors.tmp"))
    os.replace(last / "policy.safetensors.tmp", last / "policy.safetensors")
    save_optimizer_state(model.policy.optimizer, last / "optimizer.safetensors.tmp")
    os.replace(last / "optimizer.safetensors.tmp", last / "optimizer.safetensors")
    progress = {"num_timesteps": int(model.num_timesteps), "wall_s": wall_s, "config": config.resume_key(),
                "net": net.to_dict()}
    (last / "progress.json.tmp").write_text(json.dumps(progress, indent=1))
    os.replace(last / "progress.json.tmp", last / "progress.json")


def load_resume_state(model: PPO, last: Path, config: PpoTrainConfig, net: PpoNetConfig) -> tuple[int, float]:
    """Restore `last` into `model`; returns (timesteps done, wall seconds spent so far)."""
    progress = json.loads((last / "progress.json").read_text())
    if progress.get("config") != config.resume_key() or progress.get("net") != net.to_dict():
        diff = {k: (progress.get("config", {}).get(k), v) for k, v in config.resume_key().items()
                if progress.get("config", {}).get(k) != v}
        raise ResumeError(f"{last} was trained with other options (recorded, now): {diff}; choose a new --out")
    model.policy.load_state_dict(load_file(str(last / "policy.safetensors")))
    load_optimizer_state(model.policy.optimizer, last / "optimizer.safetensors")
    model.num_timesteps = int(progress["num_timesteps"])
    return model.num_timesteps, float(progress["wall_s"])


class CurveLogger(BaseCallback):
    """One curve row per rollout (episodes that ended in it), a resume state every so often."""

    def __init__(self, out: Path, config: PpoTrainConfig, net: PpoNetConfig, wall_before_s: float,
                 progress: bool = True) -> None:
        super().__init__()
        self.out, self.config, self.net, self.progress = out, config, net, progress
        self.wall_before_s = wall_before_s
        self.t0 = time.perf_counter()
        self._returns: list[float] = []
        self._lengths: list[int] = []
        self._success: list[bool] = []
        self._last_saved = 0

    def wall_s(self) -> float:
        return self.wall_before_s + time.perf_counter() - self.t0

    def _on_training_start(self) -> None:
        self._last_saved = self.model.num_timesteps

    def _on_step(self) -> bool:
        for info in self.locals["infos"]:
            ep = info.get("episode")
            if ep is not None:
                self._returns.append(ep["r"])
                self._lengths.append(ep["l"])
                self._success.append(bool(info.get("is_success")))
        return True

    def _on_rollout_end(self) -> None:
        n = len(self._returns)
        row = {"timesteps": self.model.num_timesteps, "wall_s": round(self.wall_s(), 1), "episodes": n,
               "mean_return": round(float(np.mean(self._returns)), 3) if n else "",
               "success_rate": round(float(np.mean(self._success)), 4) if n else "",
               "mean_length_steps": round(float(np.mean(self._lengths)), 1) if n else "",
               "town": net_stem(self.training_env.towns_visited[-1])}
        path = self.out / "curve.csv"
        new = not path.exists()
        with path.open("a", newline="") as f:
            w = csv.DictWriter(f, fieldnames=CURVE_FIELDS)
            if new:
                w.writeheader()
            w.writerow(row)
        self._returns, self._lengths, self._success = [], [], []
        if self.model.num_timesteps - self._last_saved >= self.config.checkpoint_every_steps:
            save_resume_state(self.model, self.out / "last", self.config, self.net, self.wall_s())
            self._last_saved = self.model.num_timesteps
        if self.progress:
            pct = 100.0 * self.model.num_timesteps / self.config.timesteps
            print(f"[train-ppo] {self.model.num_timesteps:,}/{self.config.timesteps:,} steps ({pct:.0f} %) "
                  f"{row['wall_s']:.0f} s: {n} episodes, return {row['mean_return']}, "
                  f"success {row['success_rate']} ({row['town']})", flush=True)


def read_curve(out: Path) -> list[dict[str, str]]:
    path = Path(out) / "curve.csv"
    if not path.exists():
        return []
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def plot_curve(out: Path, window: int = 20) -> Path:
    """OUT/curve.png: episode return and success rate against training steps (moving means)."""
    from matplotlib.figure import Figure  # not pyplot: no global registry to leak figures into

    rows = [r for r in read_curve(out) if r["episodes"] not in ("", "0")]
    steps = np.array([int(r["timesteps"]) for r in rows])
    fig = Figure(figsize=(10, 3.6))
    axes = fig.subplots(1, 2)
    for ax, key, label in ((axes[0], "mean_return", "episode return"), (axes[1], "success_rate", "success rate")):
        y = np.array([float(r[key]) for r in rows])
        ax.plot(steps, y, lw=0.6, alpha=0.35, color="C0")
        if len(y) >= window:
            ax.plot(steps[window - 1:], np.convolve(y, np.ones(window) / window, mode="valid"), color="C0",
                    label=f"mean of {window} rollouts")
            ax.legend(loc="lower right")
        ax.set_xlabel("environment steps")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    fig.suptitle("PPO on pml_sumo/LaneKeepingVector-v0 (mask + speed + command)")
    fig.tight_layout()
    path = Path(out) / "curve.png"
    fig.savefig(path, dpi=110)
    return path


def train_ppo(config: PpoTrainConfig, out: str | Path, *, command: str = "", progress: bool = True,
              net: PpoNetConfig | None = None) -> dict[str, Any]:
    """Train (or resume OUT/last) to `config.timesteps`; writes OUT/model, OUT/curve.csv and .png."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    net = net or PpoNetConfig()
    if config.threads:
        torch.set_num_threads(config.threads)
    env = make_env(config)
    env.seed(config.seed)
    model = make_ppo(config, env, net)
    done, wall_before = 0, 0.0
    if (out / "last" / "progress.json").exists():
        done, wall_before = load_resume_state(model, out / "last", config, net)
        if progress:
            print(f"[train-ppo] resuming {out / 'last'} at {done:,} steps")
        rows = [r for r in read_curve(out) if int(r["timesteps"]) <= done]   # drop rows after the checkpoint
        with (out / "curve.csv").open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=CURVE_FIELDS)
            w.writeheader()
            w.writerows(rows)
    elif (out / "curve.csv").exists():
        (out / "curve.csv").unlink()   # a curve without a resume state belongs to no run we can continue
    logger = CurveLogger(out, config, net, wall_before, progress)
    try:
        if done < config.timesteps:
            model.learn(total_timesteps=config.timesteps - done, callback=logger, reset_num_timesteps=done == 0)
    finally:
        save_resume_state(model, out / "last", config, net, logger.wall_s())
        env.close()
    curve = read_curve(out)
    tail = [r for r in curve[-50:] if r["episodes"] not in ("", "0")]
    metrics = {"timesteps": int(model.num_timesteps), "train_wall_s": round(logger.wall_s(), 1),
               "last_50_rollouts_mean_return": round(float(np.mean([float(r["mean_return"]) for r in tail])), 3)
               if tail else None,
               "last_50_rollouts_success_rate": round(float(np.mean([float(r["success_rate"]) for r in tail])), 4)
               if tail else None}
    actor = actor_from_policy(model.policy, net)
    card = {"command": command, "inputs": ["mask", "speed", "command"],
            "train": {**asdict(config), "towns": [_portable(t) for t in config.towns]},
            "data": {"environment": VECTOR_ENV_ID, "towns": [_portable(t) for t in config.towns],
                     "observation": f"dict ({net.image_size_px} px front mask, speed, navigator command)",
                     "camera": EgoView(None, image_size_px=net.image_size_px).describe()},
            "metrics": metrics, "curve": curve}
    save_checkpoint(actor, out / "model", PPO_MODEL_TYPE, net.to_dict(), card)
    plot_curve(out)
    return {"model_dir": out / "model", **metrics}


def _portable(town: str) -> str:
    """A town as the card records it: a name, or a path relative to the working folder."""
    p = Path(town)
    if p.is_absolute():
        try:
            return str(p.relative_to(Path.cwd()))
        except ValueError:
            return p.name
    return town
