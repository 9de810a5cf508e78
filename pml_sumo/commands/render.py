"""`pml-sumo render`: drive a track variant with an agent and write a video of the ego view."""
from __future__ import annotations

import argparse
from pathlib import Path

import cv2
import numpy as np

from pml_sumo.agents.base import make_agent
from pml_sumo.commands import arg_types
from pml_sumo.driving.episode import run_episodes
from pml_sumo.errors import ConfigError, ImageError
from pml_sumo.renderers.camera import CameraConfig
from pml_sumo.sim.pose import VehicleBody, centre_to_rear_axle
from pml_sumo.sim.session import SessionConfig
from pml_sumo.towns.town import load_town
from pml_sumo.views.ego_view import EgoView

NAME = "render"
HELP = "Drive a track variant (agent mp by default) and write a video and a PNG strip of the ego view."


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--town", required=True, help="town name or path to a .net.xml")
    parser.add_argument("--track", required=True, help="track id, e.g. B")
    parser.add_argument("--tracks", default=None, metavar="FILE",
                        help="tracks file (default: the one beside the net, else tracks found on the fly)")
    parser.add_argument("--lane", type=int, default=0, help="lane variant of the track (default 0)")
    parser.add_argument("-o", "--output", required=True, help="video file to write (.mp4)")
    parser.add_argument("--agent", default="mp", help="registered agent name (default mp)")
    parser.add_argument("--size", type=int, default=160, help="mask size in pixels, square (default 160)")
    parser.add_argument("--markings", action="store_true", help="draw lane markings (road 160, paint 255)")
    parser.add_argument("--bev", action="store_true", help="top-down camera instead of the front camera")
    parser.add_argument("--speed-kmh", type=float, default=30.0, help="constant speed (30)")
    parser.add_argument("--step-length", type=float, default=0.1, help="SUMO step in s (0.1)")
    parser.add_argument("--seed", type=arg_types.seed, default=0, help="SUMO seed (0)")
    parser.add_argument("--fps", type=float, default=None, help="video frame rate (default: real time)")
    parser.add_argument("--scale", type=int, default=None,
                        help="integer upscaling of the video frames (default: to at least 320 px)")
    parser.add_argument("--strip", default=None, help="PNG strip to write (default: OUTPUT with .png)")
    parser.add_argument("--strip-frames", type=int, default=8, help="frames in the PNG strip (8)")


def _frames_strip(masks, n: int):
    idx = np.unique(np.linspace(0, len(masks) - 1, max(1, min(n, len(masks)))).round().astype(int))
    gap = np.full((masks.shape[1], 2), 128, np.uint8)
    parts = []
    for i in idx:
        parts += [masks[i], gap]
    return np.concatenate(parts[:-1], axis=1)


def run(args: argparse.Namespace) -> int:

    if not 8 <= args.size <= 1024:
        raise ConfigError(f"--size {args.size} must be in 8..1024")
    if args.strip_frames < 1:
        raise ConfigError(f"--strip-frames {args.strip_frames} must be at least 1")
    out = Path(args.output)
    if out.suffix.lower() != ".mp4":
        raise ConfigError(f"--output {out} must end in .mp4")
    town = load_town(args.town, tracks=args.tracks)
    variant = town.variant(args.track, args.lane)
    agent = make_agent(args.agent)
    result = run_episodes(town, [variant], agent, speed_kmh=args.speed_kmh,
                          session_config=SessionConfig(step_length_s=args.step_length, seed=args.seed))
    (res,) = result.results
    rec = result.records.sort_values("step")
    camera = (CameraConfig(mode="bev", width_px=args.size, height_px=args.size) if args.bev
              else CameraConfig(width_px=args.size, height_px=args.size))
    view = EgoView(town, image_size_px=args.size, camera=camera, markings=args.markings)
    yaw = rec["yaw_rad"].to_numpy(float)
    rear = centre_to_rear_axle(rec[["x_m", "y_m"]].to_numpy(float), yaw, VehicleBody())  # records hold centres
    masks = view.render(np.column_stack([rear, yaw]))              # (T, H, W) uint8

    scale = args.scale if args.scale is not None else max(1, -(-320 // args.size))
    if scale < 1:
        raise ConfigError(f"--scale {scale} must be at least 1")
    fps = args.fps if args.fps is not None else 1.0 / args.step_length
    h, w = masks.shape[1] * scale, masks.shape[2] * scale
    out.parent.mkdir(parents=True, exist_ok=True)
    writer = cv2.VideoWriter(str(out), cv2.VideoWriter_fourcc(*"mp4v"), fps, (w, h), isColor=False)
    if not writer.isOpened():
        raise ImageError(f"cannot open a video writer for {out} (OpenCV without an mp4v encoder?)")
    try:
        for m in masks:
            writer.write(np.ascontiguousarray(np.repeat(np.repeat(m, scale, axis=0), scale, axis=1)))
    finally:
        writer.release()
    strip_path = Path(args.strip) if args.strip else out.with_suffix(".png")
    strip = _frames_strip(masks, args.strip_frames)
    if not cv2.imwrite(str(strip_path), np.repeat(np.repeat(strip, scale, axis=0), scale, axis=1)):
        raise ImageError(f"cannot write the PNG strip {strip_path}")
    print(f"{town.name} {variant.name} agent {args.agent}: {res.outcome} - {res.reason}; "
          f"mean deviation {res.mean_deviation_m:.3f} m")
    print(f"  {len(masks)} frames {masks.shape[1]} x {masks.shape[2]} "
          f"({'BEV' if args.bev else 'front camera'}{', markings' if args.markings else ''}) "
          f"-> {out} ({fps:g} fps, x{scale}), strip -> {strip_path}")
    return 0
