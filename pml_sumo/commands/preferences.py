"""`pml-sumo preferences`: the preference library a town uses, one tile per road cross-section."""
from __future__ import annotations

import argparse
from pathlib import Path

import cv2
import numpy as np

from pml_sumo.models.checkpoint import read_card
from pml_sumo.models.loading import shipped_model_dir
from pml_sumo.towns.town import load_town
from pml_sumo.views.ego_view import EgoView, ego_view_from_description
from pml_sumo.views.preferences import CrossSectionPreferences

NAME = "preferences"
HELP = ("Draw the lane preferences a town uses (one per road cross-section its tracks drive through: "
        "lanes, position, widths, what lies beside) to a PNG, each labelled.")
TILE_SCALE = 3


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--town", required=True, help="town name or path to a .net.xml")
    parser.add_argument("--tracks", default=None, metavar="FILE", help="tracks file (default: the town's)")
    parser.add_argument("-o", "--output", required=True, type=Path, help="PNG file to write")
    parser.add_argument("--model-dir", default=None, help="forward model whose camera to use (default: shipped)")
    parser.add_argument("--size", type=int, default=None, help="mask size without a model card (default 64)")


def _view(town, model_dir: str | None, size: int | None) -> EgoView:
    card_dir = Path(model_dir) if model_dir else shipped_model_dir("forward")
    camera = None
    if (card_dir / "card.json").exists() and size is None:
        camera = (read_card(card_dir).get("data") or {}).get("camera")
    return ego_view_from_description(town, camera) if camera else EgoView(town, image_size_px=size or 64)


def _tile(mask: np.ndarray, lines: list[str]) -> np.ndarray:
    img = cv2.resize(mask, (mask.shape[1] * TILE_SCALE, mask.shape[0] * TILE_SCALE),
                     interpolation=cv2.INTER_NEAREST)
    w = max(img.shape[1], 330)
    out = np.full((img.shape[0] + 16 * len(lines) + 6, w), 255, np.uint8)
    out[:img.shape[0], :img.shape[1]] = img
    for k, text in enumerate(lines):
        cv2.putText(out, text, (2, img.shape[0] + 14 + 16 * k), cv2.FONT_HERSHEY_SIMPLEX, 0.38, 0, 1, cv2.LINE_AA)
    return out


def run(args: argparse.Namespace) -> int:
    town = load_town(args.town, tracks=args.tracks)
    view = _view(town, args.model_dir, args.size)
    lib = CrossSectionPreferences(town.net, view)
    library = lib.library(town.tracks)
    tiles = []
    for section, names in library.items():
        label = section.label()
        head, _, beside = label.partition(", left: ")
        tiles.append(_tile(lib.image(section), [head, f"left: {beside}", "tracks " + " ".join(names[:8])
                                                + (" ..." if len(names) > 8 else "")]))
    h = max(t.shape[0] for t in tiles)
    tiles = [np.pad(t, ((0, h - t.shape[0]), (0, 8)), constant_values=255) for t in tiles]
    cols = min(4, len(tiles))
    rows = [np.hstack(tiles[i:i + cols] + [np.full_like(tiles[0], 255)] * (cols - len(tiles[i:i + cols])))
            for i in range(0, len(tiles), cols)]
    args.output.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(args.output), np.vstack(rows))
    print(f"{town.name}: {len(library)} cross-sections over {len(town.tracks)} tracks -> {args.output}")
    for section, names in library.items():
        print(f"  {section.label()}: {len(names)} variants")
    return 0
