"""Reinforcement learning on the toolkit's environments (needs the `rl` extra: stable-baselines3).

`pml_sumo.rl.sb3_env.Sb3VectorEnv` adapts `pml_sumo/LaneKeepingVector-v0` to stable-baselines3;
`pml_sumo.rl.train_ppo.train_ppo` trains the `ppo` agent's policy (`pml-sumo train-ppo`).
"""
