"""Cost of the SUMO bridge per ego-step, beside plain SUMO steps/s.

Places N egos (default 64) on the four lanes of one single-edge track (highway C), staggered
along it, and drives them with `mp` for a fixed number of steps. Reports:
- the bridge's own cost per ego-step (bicycle model, moveToXY override, readback, reference
  projection, outcome rules, records), i.e. loop time minus SUMO's step and the agent;
- a breakdown of those parts, timed in isolation on the same egos;
- SUMO steps/s inside the loop, and plain SUMO steps/s with the same number of SUMO-driven cars.
Times are this process's CPU time (`time.process_time`), so other jobs on a shared machine
inflate them less; the best of `--repeat` runs is shown.

moveToXY's cost is mostly SUMO mapping each pose onto a lane: it scans the whole shape of every
lane whose bounding box lies near the ego, so long, finely curved edges make it expensive. The
towns are therefore written as pieces of at most 50 m with thinned shapes
(`tools/generate_town_sources.py --max-edge-m`, which also lets one try other lengths).

`--town testnet` uses the tiny test network instead (lanes with few shape points).
`--dynamics` picks the model moving the egos; `both` (default) runs the kinematic bicycle and the
dynamic single-track model side by side.

Run: python benchmarks/bench_bridge.py [--town highway --track C] [--egos 64]
     [--steps 200] [--repeat 3] [--dynamics both|kinematic|single-track]
"""
from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from pml_sumo.agents.base import make_agent
from pml_sumo.driving import single_track
from pml_sumo.driving.dynamics import ActuatorState, BicycleConfig, make_state, step
from pml_sumo.driving.episode import EgoTask, run_egos, tasks_from_variants
from pml_sumo.driving.motion import DynamicsConfig
from pml_sumo.driving.reference import ProgressTracker, ReferencePath
from pml_sumo.sim.pose import VehicleBody, centre_to_rear_axle
from pml_sumo.sim.session import EgoStart, SessionConfig, SumoSession
from pml_sumo.towns.town import load_town


def staggered_tasks(town, track_id: str, n_egos: int, spacing_m: float) -> list[EgoTask]:
    """Egos spread over the track's lane variants, each starting `spacing_m` after the previous
    (`trim_start`: each route begins on the piece under the ego's front bumper)."""
    from dataclasses import replace

    from pml_sumo.errors import TrackFileError
    from pml_sumo.towns.tracks import trim_start

    variants = town.track(track_id).variants
    tasks = []
    for k in range(n_egos):
        v = variants[k % len(variants)]
        s0 = 10.0 + spacing_m * (k // len(variants))
        try:
            late = trim_start(town.net, v, s0)
        except TrackFileError:
            late = None
        if late is None or len(late.s_m) < 200:
            raise SystemExit(f"track {track_id} is too short for {n_egos} egos")
        (task,) = tasks_from_variants([late])
        tasks.append(replace(task, ego_id=f"ego{k}"))
    return tasks


def testnet_tasks(directory: Path, n_egos: int, spacing_m: float) -> tuple[Path, list[EgoTask]]:
    """Egos on the tiny test network (lanes with few shape points: cheap moveToXY mapping)."""
    from support.testnets import TEST_ROUTE, build_test_net, lane_route_centreline

    net = build_test_net(directory)
    groups = [(TEST_ROUTE[e:], lane) for e in range(len(TEST_ROUTE)) for lane in (0, 1)]
    per_group = -(-n_egos // len(groups))
    tasks = []
    for k in range(n_egos):
        route, lane = groups[k // per_group]
        centreline, lane_ids = lane_route_centreline(net, route, lane)
        path = ReferencePath.from_polyline(centreline)
        keep = path.s_m >= 5.0 + spacing_m * (k % per_group)
        tasks.append(EgoTask(f"ego{k}", ReferencePath.from_polyline(path.xyz_m[keep]),
                             tuple(route), lane_ids[0], lane_ids=tuple(lane_ids)))
    return net, tasks


def time_parts(net_path, tasks: list[EgoTask], repeats: int) -> dict[str, float]:
    """Microseconds per ego-step of the bridge's parts, each timed alone."""
    n = len(tasks)
    body, cfg = VehicleBody(), BicycleConfig()
    yaw = np.array([t.path.heading_rad[0] for t in tasks])
    centre = np.stack([t.path.xyz_m[0, :2] for t in tasks])
    rear = centre_to_rear_axle(centre, yaw, body)
    states = make_state(rear[:, 0], rear[:, 1], yaw, 30 / 3.6)
    memory = ActuatorState.initial(n, cfg, 0.1)
    steer = np.zeros(n)
    tracker = ProgressTracker([t.path for t in tasks])
    hint = np.zeros(n)
    out: dict[str, float] = {}

    t0 = time.process_time()
    for _ in range(repeats):
        step(states, steer, cfg, 0.1, memory)
    out["bicycle model"] = time.process_time() - t0
    st_cfg = DynamicsConfig("single-track").single_track
    st_state = single_track.from_pose(states[:, :2], states[:, 2], states[:, 3], st_cfg)
    target = np.zeros(n)
    single_track.step(st_state, target, st_cfg, 0.1)   # compile
    t0 = time.process_time()
    for _ in range(repeats):
        single_track.step(st_state, target, st_cfg, 0.1)
    out["single-track model"] = time.process_time() - t0
    t0 = time.process_time()
    for _ in range(repeats):
        tracker.project(centre, hint)
    out["reference projection"] = time.process_time() - t0
    ids = [t.ego_id for t in tasks]
    with SumoSession(net_path) as sess:
        sess.add_egos([EgoStart(t.ego_id, t.route_edges, t.start_lane_id, float(c[0]),
                                float(c[1]), float(y), t.speed_m_s)
                       for t, c, y in zip(tasks, centre, yaw)])
        t_move = t_read = 0.0
        for _ in range(repeats):
            states, memory = step(states, steer, cfg, 0.1, memory)
            t0 = time.process_time()
            sess.move_egos(ids, states[:, :2], states[:, 2])
            t_move += time.process_time() - t0
            sess.step()
            t0 = time.process_time()
            sess.read_egos(ids)
            t_read += time.process_time() - t0
    out["moveToXY override"] = t_move
    out["SUMO readback"] = t_read
    return {k: 1e6 * v / (repeats * n) for k, v in out.items()}


def plain_sumo_steps_per_s(net_path, tasks: list[EgoTask], steps: int) -> float:
    """Steps/s of SUMO alone with the same number of vehicles, driven by SUMO itself."""
    import libsumo

    from pml_sumo.utils.geometry import project_to_polyline

    with SumoSession(net_path) as sess:
        for k, t in enumerate(tasks):
            libsumo.route.add(f"plain{k}", list(t.route_edges))
            lane = t.start_lane_id
            shape = np.asarray(libsumo.lane.getShape(lane))[:, :2]
            front = t.path.xyz_m[:1, :2] + 2.3 * np.array([[np.cos(t.path.heading_rad[0]),
                                                            np.sin(t.path.heading_rad[0])]])
            pos = float(project_to_polyline(front, shape)[1][0])
            libsumo.vehicle.add(f"plain{k}", f"plain{k}", departLane=lane.rsplit("_", 1)[1],
                                departPos=f"{pos:.2f}", departSpeed="0")
        sess.step()
        n = len(sess.vehicle_ids())
        t0 = time.process_time()
        for _ in range(steps):
            sess.step()
        rate = steps / (time.process_time() - t0)
    print(f"  (plain SUMO run had {n} vehicles)")
    return rate


def bench(net_path, tasks: list[EgoTask], steps: int, repeat: int, dynamics: str = "both") -> None:
    for kind in (("kinematic", "single-track") if dynamics == "both" else (dynamics,)):
        print(f" dynamics {kind}:")
        bench_loop(net_path, tasks, steps, repeat, DynamicsConfig(kind))
    print("  parts, timed alone (us per ego-step):")
    for name, us in time_parts(net_path, tasks, 100).items():
        print(f"    {name:22s} {us:7.2f}")
    rate = plain_sumo_steps_per_s(net_path, tasks, steps)
    print(f"  plain SUMO, {len(tasks)} SUMO-driven cars: {rate:.0f} steps/s "
          f"({1e6 / rate / len(tasks):.1f} us per vehicle-step)")


def bench_loop(net_path, tasks: list[EgoTask], steps: int, repeat: int, dynamics: DynamicsConfig) -> None:
    runs = [run_egos(net_path, tasks, make_agent("mp"), session_config=SessionConfig(),
                     max_steps=steps, clock=time.process_time, dynamics=dynamics) for _ in range(repeat)]
    run = min(runs, key=lambda r: r.timings.bridge_s)  # best of `repeat`: the machine is shared
    tm = run.timings
    outcomes = {o: sum(r.outcome == o for r in run.results) for o in {r.outcome for r in run.results}}
    mean_dev = float(np.mean([r.mean_deviation_m for r in run.results]))
    per = 1e6 / tm.n_ego_steps
    print(f"  outcomes after the cap: {outcomes}; mean deviation {mean_dev:.4f} m; "
          f"{len(run.records)} records")
    print(f"  loop CPU time {tm.total_s:.2f} s = SUMO step {tm.sumo_step_s:.2f} s + agent "
          f"{tm.agent_s:.2f} s + bridge {tm.bridge_s:.2f} s")
    print(f"  bridge cost (best of {repeat}): {tm.bridge_us_per_ego_step:.1f} us per ego-step "
          f"(target <= 20), of which "
          f"moveToXY calls {per * tm.override_s:.1f} us and the rest (model, readback, "
          f"projection, rules, records) {per * (tm.bridge_s - tm.override_s):.1f} us")
    print(f"  agent (mp): {per * tm.agent_s:.1f} us per ego-step")
    print(f"  SUMO steps inside the loop: {tm.n_steps / tm.sumo_step_s:.0f} steps/s "
          f"({per * tm.sumo_step_s:.1f} us per ego-step)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--town", default="highway")
    parser.add_argument("--track", default="C")
    parser.add_argument("--egos", type=int, default=64)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--spacing-m", type=float, default=30.0)
    parser.add_argument("--repeat", type=int, default=3, help="runs per network; best is shown")
    parser.add_argument("--dynamics", choices=("both", "kinematic", "single-track"), default="both")
    args = parser.parse_args()

    if args.town == "testnet":
        with tempfile.TemporaryDirectory() as tmp:
            net_path, tasks = testnet_tasks(Path(tmp), args.egos, min(args.spacing_m, 15.0))
            print(f"{args.egos} egos on the tiny test network, {args.steps} steps of 0.1 s, mp")
            bench(net_path, tasks, args.steps, args.repeat, args.dynamics)
        return
    town = load_town(args.town)
    tasks = staggered_tasks(town, args.track, args.egos, args.spacing_m)
    print(f"{args.egos} egos on {args.town} track {args.track}, {args.steps} steps of 0.1 s, mp")
    bench(town.net_path, tasks, args.steps, args.repeat, args.dynamics)


if __name__ == "__main__":
    main()
