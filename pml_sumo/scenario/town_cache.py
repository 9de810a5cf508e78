"""Towns for the evaluation: by name, or a copy rebuilt with another lane width.

A lane-width copy is an imported town built from the original's plain-XML sources with every
edge's `width` replaced, its tracks and polygons copied; it lives in a cache folder
(`$PML_SUMO_CACHE/lane_width_towns`, default `~/.cache/pml_sumo/lane_width_towns`) and is built
once per machine (atomically, so parallel workers may race safely).

Tracks files given for a town (`pml-sumo evaluate --tracks`) travel in the matrix
(`Matrix.tracks_files`) and its batches; each process registers them with `use_tracks_files`
before it loads a town.
"""
from __future__ import annotations

import os
import re
import shutil
import tempfile
from pathlib import Path
from typing import Any

from pml_sumo.errors import ConfigError
from pml_sumo.towns.build import NETCONVERT_OPTIONS, run_netconvert
from pml_sumo.towns.town import Town, load_town
from pml_sumo.utils.env_folders import cache_root
from pml_sumo.utils.temp_dirs import temp_directory

_TOWNS: dict[tuple[str, float | None], Any] = {}
_WIDTH_RE = re.compile(r'(<edge\b[^>]*?\swidth=")([^"]*)(")')


def cache_dir() -> Path:
    return cache_root() / "lane_width_towns"


_TRACKS_FILES: dict[str, str] = {}   # town -> tracks file, for this process


def use_tracks_files(files: dict[str, str]) -> None:
    """Load town `t` with tracks file `files[t]` in this process from now on (towns already
    loaded with other tracks are loaded again)."""
    for town, path in files.items():
        if not Path(path).is_file():
            raise ConfigError(f"tracks file {path} for town {town!r} does not exist")
    changed = {t: str(Path(p).resolve()) for t, p in files.items()}
    changed = {t: p for t, p in changed.items() if _TRACKS_FILES.get(t) != p}
    _TRACKS_FILES.update(changed)
    for key in [k for k in _TOWNS if k[0] in changed]:
        del _TOWNS[key]


def tracks_files() -> dict[str, str]:
    """Town -> tracks file registered in this process (`use_tracks_files`)."""
    return dict(_TRACKS_FILES)


def can_change_lane_width(town: Any) -> bool:
    """Whether a lane-width copy can be built: the town has its plain-XML sources beside its net."""
    src = Path(town.net_path).parent
    return (src / f"{town.name}.nod.xml").is_file() and (src / f"{town.name}.edg.xml").is_file()


def get_town(name: str, lane_width_m: float | None = None) -> Any:
    """The `Town` called `name`, or its copy with `lane_width_m` lanes (cached per process)."""
    key = (name, lane_width_m)
    if key not in _TOWNS:
        town = load_town(name, tracks=tracks_files().get(name))
        if lane_width_m is not None:
            town = load_town(build_lane_width_copy(town, lane_width_m))
        _TOWNS[key] = town
    return _TOWNS[key]


def copy_name(town_name: str, lane_width_m: float) -> str:
    return f"{town_name}_w{lane_width_m:g}".replace(".", "p")


def build_lane_width_copy(town: Town, lane_width_m: float, folder: Path | None = None) -> Path:
    """Build (once) `town` with every lane `lane_width_m` wide; returns the copy's net path."""
    src = Path(town.net_path).parent
    nodes, edges = src / f"{town.name}.nod.xml", src / f"{town.name}.edg.xml"
    if not (nodes.is_file() and edges.is_file()):
        raise ConfigError(f"lane_width_m needs the plain-XML sources of town {town.name!r} "
                          f"({nodes.name}, {edges.name} next to its net); {src} has none")
    name = copy_name(town.name, lane_width_m)
    out = (folder or cache_dir()) / name
    net = out / f"{name}.net.xml"
    if net.is_file() and (out / f"{name}.tracks.yaml").is_file():
        return net
    out.mkdir(parents=True, exist_ok=True)
    text = edges.read_text(encoding="utf-8")
    new_edges = _WIDTH_RE.sub(lambda m: f"{m.group(1)}{lane_width_m:.3f}{m.group(3)}", text)
    with temp_directory("width") as tmp:
        edg = Path(tmp) / f"{name}.edg.xml"
        edg.write_text(new_edges, encoding="utf-8")
        args = ["--node-files", str(Path(nodes).resolve()), "--edge-files", str(edg),
                "--default.lanewidth", f"{lane_width_m:.3f}"]
        cons = src / f"{town.name}.con.xml"
        if cons.is_file():
            args += ["--connection-files", str(cons.resolve())]
        run_netconvert(args + NETCONVERT_OPTIONS, net)   # netconvert runs in net's folder: absolute inputs
    for ext in (".poly.xml", ".tracks.yaml"):
        if (src / f"{town.name}{ext}").is_file():
            _atomic_copy(src / f"{town.name}{ext}", out / f"{name}{ext}")
    return net


def lane_width_of(town: Town, variant: Any) -> float:
    """Mean width of the variant's normal (non-junction) lanes, in metres."""
    widths = [town.net.getLane(lid).getWidth() for lid in variant.lane_ids if not lid.startswith(":")]
    return float(sum(widths) / len(widths)) if widths else float("nan")


def _atomic_copy(src: Path, dst: Path) -> None:
    fd, tmp = tempfile.mkstemp(prefix=dst.name + ".", suffix=".tmp", dir=dst.parent)
    os.close(fd)
    shutil.copyfile(src, tmp)
    os.replace(tmp, dst)
