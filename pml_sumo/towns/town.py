"""Towns: a SUMO network with its tracks and display polygons, found by name or path.

Tracks come from the town's tracks file (`<stem>.tracks.yaml` beside the net), from a file given
with `load_town(..., tracks=FILE)` (any folder, any net file name, a read-only network folder), or,
where neither exists, from the track finder on first use: found once per network and cached in
`$PML_SUMO_CACHE/found_tracks` (default `~/.cache/pml_sumo/found_tracks`), with a printed note.
"""
from __future__ import annotations

import hashlib
import os
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from functools import cached_property
from numbers import Integral
from pathlib import Path
from typing import Any

import numpy as np
import sumolib

import pml_sumo.networks
from pml_sumo.errors import NetworkFileError, TrackFileError, UnknownTownError
from pml_sumo.towns.net_file import check_net_file, check_net_path, looks_like_path
from pml_sumo.towns.track_finder import find_tracks, write_tracks_file
from pml_sumo.towns.tracks import Track, TrackVariant, load_tracks
from pml_sumo.utils.env_folders import cache_root, env_folder

BUILTIN_TOWNS = ("highway", "mountain", "bridges", "village")
MAX_CACHED_NAME = 100   # characters of a town name kept in a cache file's name (the OS allows 255 bytes)


def builtin_networks_dir() -> Path:
    """Folder of the built-in towns (installed with the package)."""
    return Path(pml_sumo.networks.__file__).resolve().parent


def user_towns_dir() -> Path:
    """Folder of imported towns: $PML_SUMO_TOWNS, else ~/.local/share/pml_sumo/towns."""
    return env_folder("PML_SUMO_TOWNS", Path.home() / ".local" / "share" / "pml_sumo" / "towns")


def known_towns() -> list[str]:
    """Names of the built-in towns followed by imported ones."""
    names = [t for t in BUILTIN_TOWNS if (builtin_networks_dir() / t / f"{t}.net.xml").exists()]
    udir = user_towns_dir()
    if udir.is_dir():
        names += sorted(p.name for p in udir.iterdir()
                        if (p / f"{p.name}.net.xml").exists() and p.name not in names)
    return names


@dataclass
class Town:
    """A drivable town: net file, lazily parsed network, tracks and display polygons."""

    name: str
    net_path: Path
    tracks_path: Path | None = None
    poly_path: Path | None = None
    _tracks: dict[str, Track] | None = field(default=None, repr=False)
    find_missing_tracks: bool = True   # no tracks file: find tracks on first use (cached on disk)

    @cached_property
    def net(self) -> Any:
        """The sumolib network, internal junction lanes included."""
        check_net_file(Path(self.net_path))
        try:
            return sumolib.net.readNet(str(self.net_path), withInternal=True)
        except Exception as exc:  # sumolib raises plain SAX/Value errors on bad XML
            raise NetworkFileError(f"cannot read SUMO network {self.net_path}: {exc}") from exc

    @property
    def tracks(self) -> dict[str, Track]:
        """Tracks by id (validated on first access): from the tracks file, else found on the fly
        (unless `find_missing_tracks` is off: then none)."""
        if self._tracks is None:
            if self.tracks_path and self.tracks_path.exists():
                self._tracks = load_tracks(self.net, self.tracks_path)
            elif self.find_missing_tracks:
                self.tracks_path = found_tracks_file(self)
                self._tracks = load_tracks(self.net, self.tracks_path)
            else:
                self._tracks = {}
        return self._tracks

    def track(self, track_id: str) -> Track:
        try:
            return self.tracks[track_id]
        except (KeyError, TypeError):   # TypeError: an unhashable id
            raise UnknownTownError(f"town {self.name!r} has no track {track_id!r} "
                                   f"(known: {sorted(self.tracks)})") from None

    def variant(self, track_id: str, lane: int) -> TrackVariant:
        track = self.track(track_id)
        if isinstance(lane, bool) or not isinstance(lane, Integral) or not 0 <= lane < len(track.variants):
            raise UnknownTownError(f"track {track_id!r} of town {self.name!r} has no lane variant {lane!r} "
                                   f"(valid: 0..{len(track.variants) - 1})")
        return track.variants[lane]

    @cached_property
    def polygons(self) -> list[tuple[str, str, np.ndarray]]:
        """Display polygons (id, type, (N, 2) shape) from the town's additional file, e.g. rivers."""
        if not self.poly_path or not self.poly_path.exists():
            return []

        out = []
        for poly in ET.parse(self.poly_path).getroot().iter("poly"):
            pts = np.array([[float(v) for v in p.split(",")[:2]] for p in poly.get("shape", "").split()])
            out.append((poly.get("id", ""), poly.get("type", ""), pts))
        return out

    def bounds_xy(self) -> tuple[float, float, float, float]:
        xmin, ymin, xmax, ymax = self.net.getBoundary()
        return float(xmin), float(ymin), float(xmax), float(ymax)


def found_tracks_dir() -> Path:
    return cache_root() / "found_tracks"


def found_tracks_file(town: Town) -> Path:
    """The tracks file of a network without one: found by the track finder once per network
    content and kept in `found_tracks_dir()`; says so on stderr."""
    digest = hashlib.sha1(Path(town.net_path).read_bytes()).hexdigest()[:12]
    path = found_tracks_dir() / f"{town.name[:MAX_CACHED_NAME]}-{digest}.tracks.yaml"
    if path.is_file():
        print(f"pml-sumo: {town.name} has no tracks file; using the tracks found before in {path}", file=sys.stderr)
        return path
    search = find_tracks(town.net)
    write_tracks_file(town.net, search, path, town.name,
                      [f"Tracks of {Path(town.net_path).name}, found on the fly (no tracks file given)."])
    print(f"pml-sumo: {town.name} has no tracks file; found {len(search.tracks)} tracks "
          f"({', '.join(search.tracks) or 'none'}) on the fly -> {path} "
          f"(pass --tracks FILE, or write one with `pml-sumo find-tracks NET -o FILE`)", file=sys.stderr)
    return path


def _town_in(folder: Path, name: str) -> Town:
    return Town(name, folder / f"{name}.net.xml", folder / f"{name}.tracks.yaml", folder / f"{name}.poly.xml")


def net_stem(path: str | os.PathLike) -> str:
    """'x' for x.net.xml, x.net.xml.gz or x.xml; 'osm' for osm.net.xml."""
    path = Path(path)
    name = path.name
    for suffix in (".net.xml.gz", ".net.xml", ".xml"):
        if name.endswith(suffix):
            return name[:-len(suffix)]
    return path.stem


def load_town(name_or_path: str | os.PathLike, tracks: str | os.PathLike | None = None) -> Town:
    """A town by name (built-in or imported) or from any `.net.xml` path (tracks file beside it).

    tracks: a tracks file to use instead of the one beside the net (it may lie anywhere, so a
    read-only network folder, or a net called `osm.net.xml`, needs no file beside it)."""
    town = _find_town(name_or_path)
    if tracks is not None:
        path = Path(tracks)
        if not path.is_file():
            raise TrackFileError(f"tracks file {path} does not exist (give a YAML tracks file; "
                                 "`pml-sumo find-tracks NET -o FILE` writes one)")
        town.tracks_path = path
    return town


def _find_town(name_or_path: str | os.PathLike) -> Town:
    text = str(name_or_path)
    if looks_like_path(text):
        path = Path(text)
        check_net_path(path)
        stem = net_stem(path)
        if stem == "osm" and path.parent.name:   # an OSM extract's usual file name: name it by its folder
            return Town(path.parent.name, path, path.parent / "osm.tracks.yaml", path.parent / "osm.poly.xml")
        return _town_in(path.parent, stem) if (path.parent / f"{stem}.net.xml") == path else Town(stem, path)
    if text in BUILTIN_TOWNS and (builtin_networks_dir() / text / f"{text}.net.xml").exists():
        return _town_in(builtin_networks_dir() / text, text)
    user = user_towns_dir() / text
    if (user / f"{text}.net.xml").exists():
        return _town_in(user, text)
    raise UnknownTownError(f"unknown town {text!r}; known towns: {', '.join(known_towns())} "
                           "(or give a path to a .net.xml file)")
