"""A Ray cluster of two nodes on this one machine runs a matrix; its results equal the local pool's.

Starts a head node (`ray start --head --num-cpus 1`) and a second node that joins it
(`ray start --address HOST:PORT --num-cpus 1`), as one would on two machines, then runs the same
matrix with `--backend ray --address HOST:PORT` and with the local pool of two workers, and prints:
the nodes the cluster has, the episodes each node ran, whether every episode's outcome, steps and
deviations equal the local pool's, and the throughput of both: wall time with start-up, and
ego-decisions per second of session time (start-up excluded: the sum of the SUMO sessions' wall
times, divided by the worker slots). Stops both nodes at the end (`ray stop` stops every Ray process
of this user on the machine).

    python benchmarks/bench_ray_cluster.py                       # village, mp, tracks A and B
    python benchmarks/bench_ray_cluster.py --agent pml --towns highway --tracks A
"""
from __future__ import annotations

import argparse
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

COMPARED = ("episode_id", "outcome", "success", "steps", "mean_deviation_m", "max_deviation_m")


def ray_cli() -> str:
    beside = Path(sys.executable).parent / "ray"      # the environment's own, even when not on PATH
    path = str(beside) if beside.is_file() else shutil.which("ray")
    if path is None:
        raise SystemExit("the ray command is not installed: pip install 'pml-sumo[ray]'")
    return path


def start_cluster(port: int) -> str:
    ray = ray_cli()
    subprocess.run([ray, "stop", "--force"], capture_output=True)
    head = subprocess.run([ray, "start", "--head", "--num-cpus", "1", "--port", str(port),
                           "--include-dashboard", "false", "--disable-usage-stats"], capture_output=True, text=True)
    if head.returncode != 0:
        raise SystemExit(f"ray start --head failed:\n{head.stderr[-1500:]}")
    address = f"{socket.gethostbyname(socket.gethostname())}:{port}"
    node = subprocess.run([ray, "start", "--address", address, "--num-cpus", "1", "--disable-usage-stats"],
                          capture_output=True, text=True)
    if node.returncode != 0:
        raise SystemExit(f"ray start --address {address} failed:\n{node.stderr[-1500:]}")
    return address


def cluster_nodes(address: str) -> list[str]:
    import ray

    ray.init(address=address, log_to_driver=False, configure_logging=False)
    try:
        return [f"node-{n['NodeID'][:8]} ({n['Resources'].get('CPU', 0):g} CPU)" for n in ray.nodes() if n["Alive"]]
    finally:
        ray.shutdown()


def run(backend: str, args: argparse.Namespace, out: Path, address: str | None) -> tuple[pd.DataFrame, float]:
    from pml_sumo.eval.api import build_matrix
    from pml_sumo.eval.runner import run_matrix

    matrix = build_matrix(None, towns=args.towns, tracks=args.tracks, lanes=args.lanes, agents=[args.agent],
                          seeds=args.seeds, max_egos_per_session=args.egos)
    t0 = time.perf_counter()
    df = run_matrix(matrix, out, backend=backend, workers=2, address=address, progress=False)
    return df, time.perf_counter() - t0


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--towns", nargs="+", default=["village"])
    p.add_argument("--tracks", nargs="+", default=["A", "B"])
    p.add_argument("--lanes", nargs="+", type=int, default=[0, 1])
    p.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2, 3])
    p.add_argument("--agent", default="mp")
    p.add_argument("--egos", type=int, default=4, help="egos per SUMO session")
    p.add_argument("--port", type=int, default=6390)
    p.add_argument("--verbose", action="store_true", help="print session time per worker")
    args = p.parse_args()
    address = start_cluster(args.port)
    try:
        print(f"cluster at {address}: " + ", ".join(cluster_nodes(address)))
        with tempfile.TemporaryDirectory(prefix="bench_ray_cluster_") as tmp:
            results = {}
            for backend in ("local", "ray"):
                df, wall = run(backend, args, Path(tmp) / backend, address if backend == "ray" else None)
                ok = df[df["outcome"] != "error"]
                busy_s = float(ok["wall_s"].sum()) / 2
                results[backend] = df
                if args.verbose:
                    print(df.groupby("worker")["wall_s"].agg(["count", "sum"]).to_string())
                print(f"{backend:>5}: {len(df)} episodes ({int((df['outcome'] == 'error').sum())} errors) in "
                      f"{wall:.1f} s with start-up; {int(ok['steps'].sum()) / busy_s:.0f} ego-decisions/s of "
                      f"session time (start-up excluded)")
            nodes = results["ray"]["worker"].str.extract(r"(node-[0-9a-f]+)")[0].value_counts()
            print("episodes per Ray node: " + ", ".join(f"{n} {c}" for n, c in nodes.items()))
            a, b = (results[k].sort_values("episode_id")[list(COMPARED)].reset_index(drop=True)
                    for k in ("local", "ray"))
            same = a.equals(b)
            print(f"results identical to the local pool's ({', '.join(COMPARED[1:])}): {same}")
            if len(nodes) < 2 or not same:
                raise SystemExit(1)
    finally:
        subprocess.run([ray_cli(), "stop", "--force"], capture_output=True)


if __name__ == "__main__":
    main()
