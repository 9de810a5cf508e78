"""A digest of fixed-seed rollouts of both Gym environments, to show that a change to the step
left every observation and reward as it was:

    python tools/gym_rollout_digest.py            # this checkout
    python benchmarks/compare_with_commit.py COMMIT tools/gym_rollout_digest.py --this-script

It steps `LaneKeeping-v0` (village, seeded random steering, `--steps` steps, resetting when an
episode ends) and `LaneKeepingVector-v0` (`--egos` egos, `--vector-steps` steps, autoreset), and
prints the SHA-1 of every observation in order and the sum of every reward. The same digest on
the same machine means the same episodes (numpy's and numba's math may differ across CPUs).
"""
from __future__ import annotations

import argparse
import hashlib

import gymnasium
import numpy as np

import pml_sumo.gym  # noqa: F401  (registers the environments)
from pml_sumo.gym import ENV_ID, VECTOR_ENV_ID


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=3000, help="single-env steps (3000)")
    ap.add_argument("--vector-steps", type=int, default=300, help="vector-env steps (300)")
    ap.add_argument("--egos", type=int, default=16, help="egos of the vector env (16)")
    ap.add_argument("--seed", type=int, default=3)
    args = ap.parse_args(argv)
    digest, rewards, episodes = hashlib.sha1(), [], 1
    env = gymnasium.make(ENV_ID, town="village")
    env.action_space.seed(args.seed + 2)
    obs, _ = env.reset(seed=args.seed)
    for _ in range(args.steps):
        obs, reward, terminated, truncated, _ = env.step(env.action_space.sample())
        digest.update(np.ascontiguousarray(obs).tobytes())
        rewards.append(reward)
        if terminated or truncated:
            obs, _ = env.reset()
            digest.update(np.ascontiguousarray(obs).tobytes())
            episodes += 1
    env.close()
    vector = gymnasium.make_vec(VECTOR_ENV_ID, num_envs=args.egos, town="village")
    vector.action_space.seed(args.seed + 2)
    obs, _ = vector.reset(seed=args.seed)
    for _ in range(args.vector_steps):
        obs, reward, _, _, _ = vector.step(vector.action_space.sample())
        digest.update(np.ascontiguousarray(obs).tobytes())
        rewards.extend(np.asarray(reward).tolist())
    vector.close()
    print(f"single env {args.steps} steps ({episodes} episodes), vector env {args.egos} egos x "
          f"{args.vector_steps} steps: observations sha1 {digest.hexdigest()}, reward sum {float(np.sum(rewards))!r}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
