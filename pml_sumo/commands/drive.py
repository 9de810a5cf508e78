"""`pml-sumo drive`: one agent drives one track variant of a town in SUMO."""
from __future__ import annotations

import argparse
import math

from pml_sumo.commands import arg_types
from pml_sumo.driving.episode import run_episodes
from pml_sumo.driving.motion import DYNAMICS, DynamicsConfig
from pml_sumo.driving.single_track import DEFAULT_VEHICLE, VEHICLES
from pml_sumo.driving.speed_profile import SPEED_PROFILES, SpeedProfileConfig
from pml_sumo.driving.starts import START_MODES, StartSpread, start_errors
from pml_sumo.errors import ConfigError
from pml_sumo.eval.agents import build_agent
from pml_sumo.plots.decision_video import DecisionRecorder, write_decision_video
from pml_sumo.plots.trajectory_plot import save_trajectory_png
from pml_sumo.sim.session import SessionConfig
from pml_sumo.towns.town import load_town
from pml_sumo.utils.output_paths import check_output_file

NAME = "drive"
HELP = "Drive one track variant of a town with an agent; print the outcome and deviation."


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--town", required=True, help="town name or path to a .net.xml")
    parser.add_argument("--track", required=True, help="track id, e.g. A")
    parser.add_argument("--tracks", default=None, metavar="FILE",
                        help="tracks file (default: the one beside the net, else tracks found on the fly)")
    parser.add_argument("--lane", type=int, default=0, help="lane variant of the track (default 0)")
    parser.add_argument("--agent", default="mp", help="registered agent name (default mp)")
    parser.add_argument("--agent-option", action="append", type=arg_types.agent_option, default=[],
                        metavar="KEY=VALUE", help="keyword argument for the agent (repeatable)")
    parser.add_argument("--speed-kmh", type=float, default=30.0, help="constant speed (30)")
    parser.add_argument("--step-length", type=float, default=0.1, help="SUMO step in s (0.1)")
    parser.add_argument("--seed", type=arg_types.seed, default=0, help="SUMO seed and start draw (0)")
    parser.add_argument("--dynamics", choices=DYNAMICS, default="kinematic",
                        help="what moves the ego: the kinematic bicycle (default) or the dynamic "
                             "single-track model with tyre slip (agents still imagine kinematically)")
    parser.add_argument("--vehicle", choices=tuple(VEHICLES), default=DEFAULT_VEHICLE,
                        help=f"single-track parameter set (default {DEFAULT_VEHICLE})")
    parser.add_argument("--speed-profile", choices=SPEED_PROFILES, default="constant",
                        help="constant speed (default) or slowed by the track's curvature "
                             "(lateral acceleration <= 3 m/s^2)")
    parser.add_argument("--start", choices=START_MODES, default="random",
                        help="random (default): offset within +-0.5 m and heading within +-3 deg, "
                             "drawn from --seed; ideal: on the centreline, heading along it")
    parser.add_argument("--plot", default=None, metavar="PNG",
                        help="save the trajectory over the map to this PNG file")
    parser.add_argument("--records", default=None, metavar="CSV",
                        help="save the per-step records to this CSV file")
    parser.add_argument("--video", default=None, metavar="MP4",
                        help="for planner agents (pml, oracle-pml, pml-road, pml-tuned, ...): a video of ego view, preference, "
                             "chosen imagined mask and the candidates' scores (.mp4 or .gif)")


def run(args: argparse.Namespace) -> int:
    # output paths and formats first: nothing is driven for an output that cannot be written
    if args.video:
        check_output_file(args.video, (".mp4", ".gif"), "--video")
    if args.records:
        check_output_file(args.records, (".csv",), "--records")
    if args.plot:
        check_output_file(args.plot, (".png",), "--plot")
    town = load_town(args.town, tracks=args.tracks)
    variant = town.variant(args.track, args.lane)
    # agents that need masks (pml, oracle-pml) get the town's ego-view renderer with them
    agent, renderer = build_agent(args.agent, town, dict(args.agent_option))
    if args.video and not agent.needs_masks:
        raise ConfigError(f"--video shows an agent's masks and decisions, but agent {args.agent!r} sees no masks; "
                          "use a mask agent (pml, oracle-pml, pml-road, bc, ...)")
    if args.video:
        agent = DecisionRecorder(agent)
    start = start_errors(args.seed, f"{town.name}/{args.track}/{args.lane}", StartSpread(), args.start)
    run_ = run_episodes(town, [variant], agent, speed_kmh=args.speed_kmh, renderer=renderer,
                        session_config=SessionConfig(step_length_s=args.step_length,
                                                     seed=args.seed),
                        dynamics=DynamicsConfig(args.dynamics, vehicle=args.vehicle),
                        speed_profile=SpeedProfileConfig(args.speed_profile), start_errors=[start])
    (res,) = run_.results
    kind = town.track(args.track).kind
    print(f"{town.name} {variant.name} ({kind}, {res.length_m:.1f} m) agent {args.agent} at "
          f"{args.speed_kmh:g} km/h ({args.dynamics}, {args.speed_profile} speed, start offset "
          f"{start[0]:+.2f} m, heading {math.degrees(start[1]):+.1f} deg): {res.outcome} - {res.reason}")
    if variant.junction_commands:
        print("  route: " + ", ".join(f"{c.command} at junction {c.junction_id} ({c.s_m:.0f} m)"
                                      for c in variant.junction_commands))
    steer = run_.records["steering"].dropna().to_numpy()
    smooth = float(abs(steer[1:] - steer[:-1]).mean()) if len(steer) > 1 else 0.0
    print(f"  mean deviation {res.mean_deviation_m:.3f} m, max {res.max_deviation_m:.3f} m, "
          f"progress {res.progress_m:.1f} / {res.length_m:.1f} m, {res.n_steps} steps, "
          f"steering smoothness (mean |a_t - a_t-1|) {smooth:.3f}")
    if args.video:
        print(f"  video -> {write_decision_video(agent.frames, args.video)}")
    if args.records:
        run_.records.to_csv(args.records, index=False)
        print(f"  records -> {args.records}")
    if args.plot:
        title = (f"{town.name} {variant.name}, agent {args.agent}: {res.outcome}, mean deviation "
                 f"{res.mean_deviation_m:.3f} m")
        out = save_trajectory_png(town, variant.centreline_xyz, run_.records, title, args.plot)
        print(f"  plot -> {out}")
    return 0 if res.success else 1
