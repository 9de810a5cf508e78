"""Train a small PPO policy on ego-view masks, then evaluate it beside `pml` with the same matrix.

    pip install 'pml-sumo[rl]'            # stable-baselines3
    python examples/train_ppo.py --timesteps 50000 --out runs/ppo

Training steps `--egos` egos of `pml_sumo/LaneKeepingVector-v0` (one SUMO session) through a thin
stable-baselines3 `VecEnv` adapter; the policy is SB3's `CnnPolicy` on the `(64, 64, 1)` road
mask. The trained policy then drives the village B and C tracks as agent `policy`
(`callable=train_ppo:load_policy`, `argument=<model.zip>`) in `pml_sumo.evaluate`, beside the
shipped `pml` agent, with the same outcome rules. Not part of the test run.
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import Any, Callable

import gymnasium
import numpy as np

import pml_sumo.gym  # noqa: F401  (registers the environments)
from pml_sumo.gym import VECTOR_ENV_ID

try:
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecEnv
except ImportError as exc:  # optional extra
    raise SystemExit(f"this example needs stable-baselines3: pip install 'pml-sumo[rl]' ({exc})") from None


class NativeVecEnv(VecEnv):
    """stable-baselines3's `VecEnv` over a `LaneKeepingVectorEnv` (same-step autoreset)."""

    def __init__(self, env: Any) -> None:
        self.env = env
        super().__init__(env.num_envs, env.single_observation_space, env.single_action_space)
        self._actions: np.ndarray | None = None

    def reset(self) -> np.ndarray:
        obs, _ = self.env.reset(seed=self._seeds[0] if getattr(self, "_seeds", None) else None)
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions, dtype=np.float32).reshape(self.num_envs, 1)

    def step_wait(self):
        obs, reward, terminated, truncated, info = self.env.step(self._actions)
        infos = []
        for i in range(self.num_envs):
            row = {"TimeLimit.truncated": bool(truncated[i] and not terminated[i]),
                   "progress_m": float(info["progress_m"][i])}
            if terminated[i] or truncated[i]:
                row["terminal_observation"] = info["final_obs"][i]
                row["is_success"] = bool(info["final_info"]["is_success"][i])
            infos.append(row)
        return obs, reward.astype(np.float32), terminated | truncated, infos

    def close(self) -> None:
        self.env.close()

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        return [getattr(self.env, attr_name)] * len(self._indices(indices))

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        setattr(self.env, attr_name, value)

    def env_method(self, method_name: str, *args: Any, indices=None, **kwargs: Any) -> list[Any]:
        return [getattr(self.env, method_name)(*args, **kwargs)] * len(self._indices(indices))

    def env_is_wrapped(self, wrapper_class: type, indices=None) -> list[bool]:
        return [False] * len(self._indices(indices))

    def _indices(self, indices) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        return [indices] if isinstance(indices, int) else list(indices)


def load_policy(path: str) -> Callable[[np.ndarray], np.ndarray]:
    """The `policy` agent's factory: a saved PPO model as `masks (K, H, W, 1) -> steering (K,)`."""
    model = PPO.load(path, device="cpu")

    def act(masks: np.ndarray) -> np.ndarray:
        action, _ = model.predict(masks, deterministic=True)
        return np.clip(np.asarray(action, dtype=float).reshape(-1), -1.0, 1.0)

    return act


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Short PPO run on masks, then evaluation beside pml.")
    ap.add_argument("--timesteps", type=int, default=50_000)
    ap.add_argument("--egos", type=int, default=16)
    ap.add_argument("--town", default="village")
    ap.add_argument("--out", default="runs/ppo")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--eval-agents", nargs="+", default=["policy", "pml"])
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    env = NativeVecEnv(gymnasium.make_vec(VECTOR_ENV_ID, num_envs=args.egos, town=args.town,
                                          track=["A", "B", "C"], autoreset_mode="same_step"))
    env.seed(args.seed)
    model = PPO("CnnPolicy", env, n_steps=256, batch_size=512, n_epochs=4, learning_rate=3e-4,
                gamma=0.98, seed=args.seed, device="cpu", verbose=1)
    model.learn(total_timesteps=args.timesteps)
    model_path = out / "model.zip"
    model.save(model_path)
    env.close()
    print(f"model -> {model_path}")

    from pml_sumo.eval.api import evaluate

    # evaluation workers import this file as module `train_ppo`
    here = str(Path(__file__).resolve().parent)
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [here, os.environ.get("PYTHONPATH")]))
    sys.path.insert(0, here)
    df = evaluate(towns=[args.town], tracks=["B", "C"], agents=args.eval_agents,
                  agent_options={"policy": {"callable": "train_ppo:load_policy", "argument": str(model_path.resolve())}},
                  out_dir=out / "eval", progress=False)
    for agent, g in df.groupby("agent", sort=True):
        print(f"{agent:>8}: {100 * g['success'].mean():5.1f} % success over {len(g)} episodes, "
              f"mean deviation {g['mean_deviation_m'].mean():.3f} m")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
