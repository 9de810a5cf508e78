"""Reproduce the shipped `ppo` agent: its training networks, its training run and curve, its evaluation.

    pip install 'pml-sumo[rl]'                       # stable-baselines3
    python examples/train_ppo.py --out runs/ppo      # the shipped recipe (about 80 min on 2 cores)
    python examples/train_ppo.py --out runs/ppo_try --timesteps 20000 --egos 8   # a quick look

Steps, each printed before it runs and skipped where its output exists (so the script resumes):
1. the training networks (`pml-sumo make-networks`, the recipe of the shipped models, docs/models.md);
2. `pml-sumo train-ppo` on them and `highway` (resumable; OUT/curve.png is the training curve);
3. `pml-sumo evaluate` of the trained policy beside `pml` and `bc` on village's tracks.
"""
from __future__ import annotations

import argparse
import shlex
import subprocess
import sys
from pathlib import Path

SHIPPED = {"timesteps": 1_500_000, "egos": 32}
NETWORKS = [f"pml-sumo make-networks --family {f} --count 12 --seed 1 --out {{nets}}" for f in ("grid", "spider", "random")]
NETWORKS.append("pml-sumo make-networks --family ramps --count 6 --seed 1 --out {nets}")


def run(command: str) -> None:
    print(f"$ {command}", flush=True)
    subprocess.run(shlex.split(command), check=True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("runs/ppo"))
    ap.add_argument("--nets", type=Path, default=Path("nets/train12"), help="folder of the training networks")
    ap.add_argument("--timesteps", type=int, default=SHIPPED["timesteps"])
    ap.add_argument("--egos", type=int, default=SHIPPED["egos"])
    ap.add_argument("--skip-eval", action="store_true")
    args = ap.parse_args(argv)
    exe = Path(sys.executable).parent
    prefix = str(exe / "pml-sumo") if (exe / "pml-sumo").exists() else "pml-sumo"

    if not any(args.nets.glob("*/*.net.xml")):
        for command in NETWORKS:
            run(command.format(nets=args.nets).replace("pml-sumo", prefix, 1))
    run(f"{prefix} train-ppo --out {args.out} --town highway --town-set {args.nets} --timesteps {args.timesteps} "
        f"--egos {args.egos} --n-steps 128 --batch-size 1024 --epochs 4 --threads 2 --seed 0")
    print(f"training curve: {args.out / 'curve.png'}")
    if not args.skip_eval:
        run(f"{prefix} evaluate --town village --agent ppo --agent pml --agent bc "
            f"--agent-option ppo:model_dir={args.out / 'model'} --workers 2 --out {args.out / 'eval'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
