"""`pml-sumo train-ppo`: train the PPO baseline on the vector environment (resumable; the `rl` extra)."""
from __future__ import annotations

import argparse
from pathlib import Path

from pml_sumo.commands import arg_types
from pml_sumo.errors import ConfigError
from pml_sumo.utils.output_paths import check_output_dir

NAME = "train-ppo"
HELP = ("Train the PPO baseline (stable-baselines3, `pip install 'pml-sumo[rl]'`) on "
        "pml_sumo/LaneKeepingVector-v0 with mask + speed + command; resumes OUT/last; writes OUT/model "
        "(what agent `ppo` loads with --agent-option ppo:model_dir=OUT/model) and OUT/curve.png.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, required=True, help="run folder (last/, model/, curve.csv, curve.png)")
    parser.add_argument("--town", action="append", default=None,
                        help="a town to train in (repeatable; default village unless --town-set is given)")
    parser.add_argument("--town-set", action="append", type=Path, default=None, metavar="DIR",
                        help="a folder of networks from `pml-sumo make-networks`, every one a training town")
    parser.add_argument("--timesteps", type=int, default=1_000_000, help="environment steps in all (1,000,000)")
    parser.add_argument("--egos", type=int, default=32, help="egos of the vector env, one SUMO session (32)")
    parser.add_argument("--speed-kmh", type=float, default=30.0)
    parser.add_argument("--town-every-steps", type=int, default=1024,
                        help="vector steps in one town before a new one is drawn (1024)")
    parser.add_argument("--n-steps", type=int, default=128, help="vector steps per rollout (128)")
    parser.add_argument("--batch-size", type=int, default=1024)
    parser.add_argument("--epochs", type=int, default=4, help="PPO epochs per rollout (4)")
    parser.add_argument("--lr", type=arg_types.learning_rate, default=3e-4)
    parser.add_argument("--gamma", type=float, default=0.99)
    parser.add_argument("--log-std-init", type=float, default=-1.0, help="initial log std of the steering (-1)")
    parser.add_argument("--seed", type=arg_types.seed, default=0)
    parser.add_argument("--threads", type=arg_types.threads, default=0, help="torch threads (default: torch's choice)")
    parser.add_argument("--checkpoint-every", type=int, default=50_000,
                        help="steps between resume states in OUT/last (50,000)")
    parser.add_argument("--no-progress", action="store_true")


def training_towns(args: argparse.Namespace) -> tuple[str, ...]:
    """The --town names and the networks of every --town-set (paths as given, sorted by name)."""
    from pml_sumo.data.town_sets import town_set_members

    towns = list(args.town or [])
    for folder in args.town_set or []:
        towns += [str(Path(folder) / m.name / f"{m.name}.net.xml") for m in town_set_members(folder)]
    return tuple(towns or ["village"])


def run(args: argparse.Namespace) -> int:
    check_output_dir(args.out, "--out")
    try:
        from pml_sumo.rl.train_ppo import PpoTrainConfig, train_ppo
    except ImportError as exc:
        raise ConfigError(f"train-ppo needs stable-baselines3: pip install 'pml-sumo[rl]' ({exc})") from None
    cfg = PpoTrainConfig(towns=training_towns(args), egos=args.egos, timesteps=args.timesteps,
                         speed_kmh=args.speed_kmh, town_every_steps=args.town_every_steps, n_steps=args.n_steps,
                         batch_size=args.batch_size, n_epochs=args.epochs, learning_rate=args.lr, gamma=args.gamma,
                         log_std_init=args.log_std_init, seed=args.seed, threads=args.threads,
                         checkpoint_every_steps=args.checkpoint_every)
    result = train_ppo(cfg, args.out, command=arg_types.command_line(args, NAME), progress=not args.no_progress)
    print(f"done: {result['timesteps']:,} steps in {result['train_wall_s']:.0f} s; last 50 rollouts: return "
          f"{result['last_50_rollouts_mean_return']}, success {result['last_50_rollouts_success_rate']} "
          f"-> {result['model_dir']}")
    return 0
