"""Environment steps per second: `pml_sumo/LaneKeeping-v0`, `pml_sumo/LaneKeepingVector-v0` with 64
egos, and highway-env's `lane-keeping-v0` with a grayscale observation of the same image size.

    python benchmarks/bench_gym.py [--size 64] [--steps 2000] [--egos 64] [--rounds 3] [--policy zero]

Every environment steps with `--policy` steering (`random`: uniform, the default; `zero`: straight
wheels), episodes ending and resetting as they would in RL training (resets are counted in the
time), and is measured `--rounds` times, interleaved, so a changing load on a shared machine hits
all of them alike; the best round is printed, as wall time and as this process's CPU time (the
fairer figure when other jobs share the cores). A vector env step counts `num_envs` environment
steps. highway-env is skipped if not installed; it renders offscreen with SDL's `dummy` video
driver (set here unless SDL_VIDEODRIVER is set already: without it pygame looks for a display,
and highway-env runs about 6x slower on a machine that has none). `--sumo-share` then times the libsumo calls inside the
vector env (its C time per ego-step): the ceiling SUMO alone sets on an environment that moves every
ego through it each step. `--profile N` then profiles one
more round of each pml_sumo environment (cProfile) and prints its N functions of most own time.
"""
from __future__ import annotations

import argparse
import cProfile
import os
import platform
import pstats
import time
from typing import Any, Callable

import gymnasium
import numpy as np

import pml_sumo.gym  # noqa: F401  (registers the environments)
from pml_sumo.gym import ENV_ID, VECTOR_ENV_ID


def _action(env: Any, policy: str) -> Any:
    return env.action_space.sample() if policy == "random" else np.zeros(env.action_space.shape, np.float32)


def _time_single(env: Any, steps: int, seed: int, policy: str) -> tuple[float, float]:
    env.action_space.seed(seed)
    env.reset(seed=seed)
    for _ in range(20):  # warm-up (compilation, caches)
        if any(env.step(_action(env, policy))[2:4]):
            env.reset()
    t, c = time.perf_counter(), time.process_time()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(_action(env, policy))
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - t), steps / (time.process_time() - c)


def _time_vector(env: Any, steps: int, seed: int, policy: str) -> tuple[float, float]:
    env.action_space.seed(seed)
    env.reset(seed=seed)
    for _ in range(30):  # warm-up: also builds the tasks of the starts drawn most (cached per start)
        env.step(_action(env, policy))
    n = env.num_envs
    t, c = time.perf_counter(), time.process_time()
    for _ in range(steps):
        env.step(_action(env, policy))  # autoreset restarts finished rows
    return steps * n / (time.perf_counter() - t), steps * n / (time.process_time() - c)


def _sumo_share(vector: Any, steps: int, seed: int, policy: str) -> tuple[float, dict[str, float]]:
    """The vector env's ego-steps/s and the seconds per ego-step spent inside each of SUMO's own
    calls (every libsumo function of `vehicle`, `route`, `simulation` and `simulationStep`, timed
    around the call), with restarts as in training: the C time no faster Python or renderer removes."""
    import libsumo

    spent: dict[str, float] = {}
    patched: list[tuple[Any, str, Any]] = []

    def timed(name: str, fn: Callable[..., Any]) -> Callable[..., Any]:
        def call(*a: Any, **k: Any) -> Any:
            t0 = time.perf_counter()
            try:
                return fn(*a, **k)
            finally:
                spent[name] = spent.get(name, 0.0) + time.perf_counter() - t0
        return call

    for owner in (libsumo.vehicle, libsumo.route, libsumo.simulation):
        for name, fn in list(vars(owner).items()):
            if not name.startswith("_") and callable(fn):
                patched.append((owner, name, fn))
                setattr(owner, name, staticmethod(timed(f"{owner.__name__}.{name}", fn)))
    patched.append((libsumo, "simulationStep", libsumo.simulationStep))
    libsumo.simulationStep = timed("simulationStep", libsumo.simulationStep)
    try:
        _time_vector(vector, steps // 2, seed, policy)   # warm-up with the wrappers in place
        spent.clear()
        t = time.perf_counter()
        for _ in range(steps):
            vector.step(_action(vector, policy))   # autoreset restarts finished rows
        wall = time.perf_counter() - t
        n = steps * vector.num_envs
        return n / wall, {k: v / n for k, v in spent.items()}
    finally:
        for owner, name, fn in patched:
            setattr(owner, name, fn)


def _highway(size: int) -> Any | None:
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    try:
        import highway_env  # noqa: F401  (optional: registers highway-env's ids)
    except ImportError:
        return None
    obs = {"type": "GrayscaleObservation", "observation_shape": (size, size), "stack_size": 1,
           "weights": [0.2989, 0.5870, 0.1140], "scaling": 1.75}
    return gymnasium.make("lane-keeping-v0", config={"observation": obs, "offscreen_rendering": True})


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=64, help="observation side in pixels (64)")
    ap.add_argument("--steps", type=int, default=2000, help="steps per round, single envs (2000)")
    ap.add_argument("--vector-steps", type=int, default=100, help="vector steps per round (100)")
    ap.add_argument("--egos", type=int, default=64, help="egos of the vector env (64)")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds (3)")
    ap.add_argument("--town", default="village")
    ap.add_argument("--track", default=None, help="one track of the town (default: all)")
    ap.add_argument("--policy", choices=["random", "zero"], default="random", help="steering of every step")
    ap.add_argument("--sumo-share", action="store_true",
                    help="then time SUMO's own calls inside the vector env (the ceiling they set)")
    ap.add_argument("--profile", type=int, default=0, metavar="N",
                    help="profile one more round of each pml_sumo env and print its N top functions (own time)")
    args = ap.parse_args(argv)
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores; steering {args.policy}; "
          f"SDL_VIDEODRIVER={os.environ.get('SDL_VIDEODRIVER', 'dummy (set for highway-env)')}")

    runs: dict[str, Callable[[int], tuple[float, float]]] = {}
    single = gymnasium.make(ENV_ID, town=args.town, track=args.track, image_size_px=args.size)
    runs[f"pml_sumo LaneKeeping-v0 ({args.town}, {args.size} px)"] = \
        lambda r: _time_single(single, args.steps, r, args.policy)
    vector = gymnasium.make_vec(VECTOR_ENV_ID, num_envs=args.egos, town=args.town, track=args.track,
                                image_size_px=args.size)
    runs[f"pml_sumo LaneKeepingVector-v0 ({args.egos} egos, one session)"] = \
        lambda r: _time_vector(vector, args.vector_steps, r, args.policy)
    highway = _highway(args.size)
    if highway is not None:
        shape = highway.observation_space.shape
        runs[f"highway-env lane-keeping-v0 (grayscale {shape[-2]}x{shape[-1]})"] = \
            lambda r: _time_single(highway, args.steps, r, args.policy)
    else:
        print("highway-env is not installed: benchmarking pml_sumo alone")
    best: dict[str, tuple[float, float]] = {k: (0.0, 0.0) for k in runs}
    profiles: dict[str, pstats.Stats] = {}
    share: tuple[float, float] | None = None
    try:
        for r in range(args.rounds):
            for name, run in runs.items():
                wall, cpu = run(r)
                best[name] = (max(best[name][0], wall), max(best[name][1], cpu))
        for name, run in runs.items():
            if args.profile > 0 and name.startswith("pml_sumo"):
                prof = cProfile.Profile()
                prof.runcall(run, args.rounds)
                profiles[name] = pstats.Stats(prof)
        if args.sumo_share:
            share = _sumo_share(vector, args.vector_steps, 10_000, args.policy)
    finally:
        single.close()
        vector.close()
        if highway is not None:
            highway.close()
    ref = next((v for k, v in best.items() if k.startswith("highway")), None)
    print(f"{'environment':<58} {'steps/s (wall)':>15} {'steps/s (CPU)':>14}" + ("  vs highway-env (CPU)" if ref else ""))
    for name, (wall, cpu) in best.items():
        rel = f"  {cpu / ref[1]:.1f}x" if ref else ""
        print(f"{name:<58} {wall:>15,.0f} {cpu:>14,.0f}{rel}")
    if share is not None:
        rate, per_call = share
        sumo_s = sum(per_call.values())
        ceiling = 1.0 / sumo_s
        print(f"\nvector env, {args.egos} egos: {rate:,.0f} steps/s, of which SUMO's own calls take "
              f"{sumo_s * 1e6:.1f} us per ego-step ({sumo_s * rate:.0%} of the time); with nothing but them "
              f"it would reach {ceiling:,.0f} steps/s" + (f" = {ceiling / ref[1]:.1f}x highway-env" if ref else ""))
        top = sorted(per_call.items(), key=lambda kv: -kv[1])[:6]
        print("  " + ", ".join(f"{name} {s * 1e6:.2f} us ({s / sumo_s:.0%})" for name, s in top))
    for name, stats in profiles.items():
        print(f"\n-- {name}: cProfile of one round (it slows Python code, not C), {args.profile} functions of most own time")
        stats.sort_stats("tottime").print_stats(args.profile)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
