"""Import an OpenStreetMap file as a town: netconvert for car networks, tracks found automatically.

`import_osm(path, name)` checks the file (OSM XML, not truncated, some road cars may use), builds
`NAME.net.xml` with the netconvert options SUMO recommends for OSM plus: keep only edges cars may
use (raceways and service roads opened to cars unless `road_types` says otherwise),
keep the largest connected part. It then finds tracks (see
`track_finder`) and writes `NAME.tracks.yaml` and `NAME.import.json` (provenance). Everything is
built in a hidden temporary folder of `user_towns_dir()` and moved into place at the end, so a
failed import leaves nothing under the town's name.
"""
from __future__ import annotations

import gzip
import hashlib
import json
import os
import re
import shutil
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import sumolib

from pml_sumo.errors import NetworkBuildError, OsmImportError
from pml_sumo.towns.build import run_netconvert
from pml_sumo.towns.town import BUILTIN_TOWNS, Town, builtin_networks_dir, load_town, user_towns_dir
from pml_sumo.towns.track_finder import find_tracks, read_net, write_tracks_file

# The options SUMO's documentation recommends for importing OSM networks.
OSM_RECOMMENDED_OPTIONS = ["--geometry.remove", "--ramps.guess", "--junctions.join",
                           "--tls.guess-signals", "--tls.discard-simple", "--tls.join"]
# Keep what cars can drive on, connected: passenger edges, the largest connected component (not
# `--remove-edges.isolated`: it drops a closed circuit that nothing else joins, a race track).
CAR_NETWORK_OPTIONS = ["--keep-edges.by-vclass", "passenger", "--keep-edges.components", "1"]
# As for the built-in towns: no U-turn connections, street names kept for track descriptions.
TOWN_OPTIONS = ["--no-turnarounds", "true", "--output.street-names", "true", "--write-license", "false"]

# highway=* values that SUMO's default OSM typemap opens to passenger cars.
CAR_HIGHWAYS = frozenset({
    "motorway", "trunk", "primary", "secondary", "tertiary", "motorway_link", "trunk_link",
    "primary_link", "secondary_link", "tertiary_link", "unclassified", "residential",
    "living_street", "unsurfaced", "road",
})
# Ways cars can physically drive that SUMO's default typemap closes to passenger cars: kept by
# default (when connected to the rest), through an extra type map that opens them to cars.
EXTRA_CAR_ROAD_TYPES = ("raceway", "service")
_OPEN_TO_CARS = ("rail rail_urban rail_electric rail_fast tram drone aircraft scooter container wheelchair "
                 "subway cable_car ship")
_EXTRA_TYPE_ATTRS = {"raceway": 'numLanes="2" speed="83.33" priority="15" oneway="false"',
                     "service": 'numLanes="1" speed="5.56" priority="1" oneway="false"',
                     "track": 'numLanes="1" speed="5.56" priority="1" oneway="false"'}
TOWN_NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$")


@dataclass(frozen=True)
class OsmContents:
    """What an OSM file holds, counted while checking it."""

    n_nodes: int
    n_ways: int
    n_car_ways: int
    highway_counts: dict[str, int]


@dataclass(frozen=True)
class NetworkSummary:
    """Size of a network: road length (two-way streets once), lane length, lanes, junctions."""

    road_km: float
    lane_km: float
    n_edges: int
    n_lanes: int
    n_junctions: int        # junctions where three or more streets meet
    n_nodes: int            # every junction SUMO has, dead ends and bends included

    def line(self) -> str:
        return (f"{self.road_km:.2f} km of road ({self.lane_km:.2f} lane-km), {self.n_edges} edges, "
                f"{self.n_lanes} lanes, {self.n_junctions} junctions ({self.n_nodes} nodes)")


@dataclass
class ImportResult:
    """An imported town with its network summary and the track finder's report."""

    town: Town
    summary: NetworkSummary
    contents: OsmContents
    track_lines: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)    # e.g. way types dropped, and how to keep them

    def report_lines(self) -> list[str]:
        return [f"imported town {self.town.name!r} -> {self.town.net_path.parent}",
                f"  OSM: {self.contents.n_nodes} nodes, {self.contents.n_ways} ways, "
                f"{self.contents.n_car_ways} car roads",
                f"  network: {self.summary.line()}",
                f"  tracks ({self.town.tracks_path.name if self.town.tracks_path else '-'}):",
                *[f"    {line}" for line in self.track_lines],
                *[f"  note: {n}" for n in self.notes]]


EXAMPLE_OSM = "altmarkt.osm.xml"


def example_osm_path() -> Path:
    """The made-up example town shipped with the package (`networks/osm_examples/`)."""
    return builtin_networks_dir() / "osm_examples" / EXAMPLE_OSM


def check_town_name(name: str, force: bool = False, towns_dir: Path | None = None) -> Path:
    """The folder the town will occupy; OsmImportError for a bad or taken name."""
    if not TOWN_NAME_RE.fullmatch(name or ""):
        raise OsmImportError(f"town name {name!r} is not valid: use 1-64 letters, digits, '_' or '-', "
                             "starting with a letter or digit")
    if name in BUILTIN_TOWNS:
        raise OsmImportError(f"town name {name!r} is a built-in town; choose another name "
                             f"(built-in: {', '.join(BUILTIN_TOWNS)})")
    folder = Path(towns_dir or user_towns_dir()) / name
    if folder.exists() and not force:
        raise OsmImportError(f"town {name!r} already exists at {folder}; pass --force (force=True) to "
                             "replace it, or choose another name")
    return folder


def _open_maybe_gzip(path: Path):
    with open(path, "rb") as fh:
        magic = fh.read(2)
    return gzip.open(path, "rb") if magic == b"\x1f\x8b" else open(path, "rb")


def _check_unique_id(path: Path, elem: ET.Element, ids: set[str]) -> None:
    """An OSM element's id is new among its kind: netconvert keeps one of two and only warns."""
    elem_id = elem.get("id", "")
    if elem_id in ids:
        raise OsmImportError(f"{path}: {elem.tag} id {elem_id!r} appears twice; OSM ids are unique "
                             "(a badly merged or edited file: keep one of them)")
    ids.add(elem_id)


def check_osm_file(path: Path, require_car_roads: bool = True,
                   extra_car_types: tuple[str, ...] = EXTRA_CAR_ROAD_TYPES) -> OsmContents:
    """Stream through an OSM XML file (optionally gzipped); OsmImportError if it cannot be used."""
    path = Path(path)
    if not path.is_file():
        raise OsmImportError(f"OSM file {path} does not exist")
    if path.stat().st_size == 0:
        raise OsmImportError(f"OSM file {path} is empty")
    n_nodes = n_ways = n_car = 0
    highways: dict[str, int] = {}
    seen: dict[str, set[str]] = {"node": set(), "way": set(), "relation": set()}
    root_tag = None
    try:
        with _open_maybe_gzip(path) as fh:
            for event, elem in ET.iterparse(fh, events=("start", "end")):
                if root_tag is None:
                    root_tag = elem.tag
                    if root_tag != "osm":
                        hint = ("; it is a SUMO network: use `pml-sumo find-tracks` for .net.xml files"
                                if root_tag == "net" else "")
                        raise OsmImportError(f"{path} is not OSM XML: its root element is <{root_tag}>, "
                                             f"expected <osm>{hint}")
                    continue
                if event != "end":
                    continue
                if elem.tag in seen:
                    _check_unique_id(path, elem, seen[elem.tag])
                if elem.tag == "node":
                    n_nodes += 1
                elif elem.tag == "way":
                    n_ways += 1
                    tags = {t.get("k"): t.get("v") for t in elem.iter("tag")}
                    hw = tags.get("highway")
                    if hw:
                        highways[hw] = highways.get(hw, 0) + 1
                        if (hw in CAR_HIGHWAYS or hw in extra_car_types) and len(elem.findall("nd")) >= 2:
                            n_car += 1
                if elem.tag in ("node", "way", "relation"):
                    elem.clear()
    except ET.ParseError as exc:
        line, col = exc.position
        raise OsmImportError(f"{path} is not well-formed XML (truncated or not XML?) at line {line}, "
                             f"column {col}: {exc}") from None
    except (OSError, EOFError, gzip.BadGzipFile) as exc:
        raise OsmImportError(f"cannot read OSM file {path}: {exc}") from None
    if root_tag is None:
        raise OsmImportError(f"{path} holds no XML element")
    contents = OsmContents(n_nodes, n_ways, n_car, dict(sorted(highways.items())))
    if require_car_roads and n_car == 0:
        found = ", ".join(f"{k}: {v}" for k, v in contents.highway_counts.items()) or "none"
        closed = [t for t in contents.highway_counts if t in _EXTRA_TYPE_ATTRS and t not in extra_car_types]
        hint = (f"; {', '.join(closed)} ways are closed to passenger cars in SUMO's type map: "
                f"--road-types {','.join(closed)} opens them" if closed else "")
        raise OsmImportError(f"{path} has no road cars may use: {n_nodes} nodes, {n_ways} ways, highway "
                             f"tags found: {found} (drivable: {', '.join(sorted(CAR_HIGHWAYS))}, "
                             f"and {', '.join(extra_car_types) or 'no other types'} by --road-types){hint}")
    return contents


def check_road_types(road_types: tuple[str, ...] | list[str]) -> tuple[str, ...]:
    """Validated extra road types (highway=* values to open to cars)."""
    bad = [t for t in road_types if t not in _EXTRA_TYPE_ATTRS]
    if bad:
        raise OsmImportError(f"road type(s) {bad} cannot be opened to cars; valid: "
                             f"{', '.join(_EXTRA_TYPE_ATTRS)} (or 'none')")
    return tuple(dict.fromkeys(road_types))


def default_typemap() -> Path:
    """SUMO's default OSM type map (in the eclipse-sumo wheel or $SUMO_HOME)."""
    homes = [os.environ.get("SUMO_HOME", "")]
    try:
        import sumo  # the eclipse-sumo wheel

        homes.append(sumo.SUMO_HOME)
    except ImportError:
        pass
    for home in filter(None, homes):
        path = Path(home) / "data" / "typemap" / "osmNetconvert.typ.xml"
        if path.is_file():
            return path
    raise OsmImportError("SUMO's default OSM type map (data/typemap/osmNetconvert.typ.xml) was not found; "
                         "set SUMO_HOME or install eclipse-sumo")


def write_extra_typemap(road_types: tuple[str, ...], folder: Path) -> Path:
    """A type map that opens `road_types` to passenger cars (read after SUMO's default one)."""
    lines = ['<types>'] + [f'    <type id="highway.{t}" {_EXTRA_TYPE_ATTRS[t]} disallow="{_OPEN_TO_CARS}"/>'
                           for t in road_types] + ['</types>']
    path = Path(folder) / "car_roads.typ.xml"
    path.write_text("\n".join(lines) + "\n")
    return path


def netconvert_osm_args(osm_path: Path, lefthand: bool = False,
                        type_files: list[Path] | None = None) -> list[str]:
    """netconvert arguments (output excluded) that build a car town from an OSM file."""
    args = ["--osm-files", str(Path(osm_path).resolve()), *OSM_RECOMMENDED_OPTIONS,
            *CAR_NETWORK_OPTIONS, *TOWN_OPTIONS]
    if type_files:
        args += ["--type-files", ",".join(str(Path(p).resolve()) for p in type_files)]
    if lefthand:
        args += ["--lefthand", "true"]
    return args


def summarize_network(net: Any) -> NetworkSummary:
    """Road and lane length, lanes and junctions of a sumolib network."""
    edges = list(net.getEdges(withInternal=False))
    lengths = {e.getID(): e.getLength() for e in edges}
    by_ends: dict[tuple[str, str], list[Any]] = {}
    for e in edges:
        by_ends.setdefault((e.getFromNode().getID(), e.getToNode().getID()), []).append(e)
    road_m = 0.0
    for e in edges:  # a street with an opposite edge of about the same length counts once
        back = by_ends.get((e.getToNode().getID(), e.getFromNode().getID()), [])
        two_way = any(abs(lengths[b.getID()] - lengths[e.getID()]) <= 0.25 * lengths[e.getID()] + 2.0
                      for b in back)
        road_m += lengths[e.getID()] / (2.0 if two_way else 1.0)
    lane_m = sum(lane.getLength() for e in edges for lane in e.getLanes())
    nodes = [n for n in net.getNodes() if n.getType() != "internal"]
    n_junctions = 0
    for n in nodes:
        neighbours = {e.getToNode().getID() for e in n.getOutgoing()} | \
                     {e.getFromNode().getID() for e in n.getIncoming()}
        n_junctions += len(neighbours) >= 3
    return NetworkSummary(road_m / 1000.0, lane_m / 1000.0, len(edges),
                          sum(e.getLaneNumber() for e in edges), n_junctions, len(nodes))


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def dropped_ways_note(contents: OsmContents, road_types: tuple[str, ...]) -> str | None:
    """Which way types the import drops for vehicle-class permissions, and the option that keeps them."""
    closed = {t: n for t, n in contents.highway_counts.items() if t in _EXTRA_TYPE_ATTRS and t not in road_types}
    if not closed:
        return None
    kept = ",".join(list(road_types) + list(closed))
    return (f"dropped for vehicle-class permissions (not open to passenger cars in SUMO's type map): "
            f"{', '.join(f'{n} {t} ways' for t, n in closed.items())}; --road-types {kept} keeps them")


def import_osm(osm_path: str | Path, name: str, *, lefthand: bool = False, force: bool = False,
               type_files: list[Path] | None = None, finder_config: Any = None,
               towns_dir: Path | None = None,
               road_types: tuple[str, ...] | list[str] = EXTRA_CAR_ROAD_TYPES) -> ImportResult:
    """Build town `name` from an OSM file into `towns_dir` (default `user_towns_dir()`).

    force: replace an existing imported town of that name. type_files: netconvert type maps
    replacing the default one. finder_config: a `track_finder.FinderConfig`. road_types: way types
    that SUMO's type map closes to cars but cars drive (raceway, service, track), opened to cars
    (default raceway and service; () keeps SUMO's map as it is; ignored with `type_files`).
    Raises OsmImportError for bad input; nothing is left under the town's name on failure.
    """

    osm_path = Path(osm_path)
    root = Path(towns_dir or user_towns_dir())
    final = check_town_name(name, force, root)
    for p in type_files or []:
        if not Path(p).is_file():
            raise OsmImportError(f"type file {p} does not exist")
    road_types = () if type_files else check_road_types(road_types)
    contents = check_osm_file(osm_path, require_car_roads=not type_files, extra_car_types=road_types)
    note = dropped_ways_note(contents, road_types) if not type_files else None
    root.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=f".{name}.importing-", dir=root))
    try:
        net_path = work / f"{name}.net.xml"
        if road_types:
            type_files = [default_typemap(), write_extra_typemap(road_types, work)]
        args = netconvert_osm_args(osm_path, lefthand, type_files)
        try:
            run_netconvert(args, net_path)
        except NetworkBuildError as exc:
            raise OsmImportError(f"netconvert could not build a car network from {osm_path}: {exc}"
                                 + (f" ({note})" if note else "")) from exc
        net = read_net(net_path)
        if not any(lane.allows("passenger") for e in net.getEdges(withInternal=False) for lane in e.getLanes()):
            raise OsmImportError(f"{osm_path} gave no road cars may use after netconvert kept only "
                                 "the largest connected part of the edges open to passenger cars "
                                 f"({contents.n_car_ways} car ways in the file)" + (f"; {note}" if note else ""))
        summary = summarize_network(net)
        search = find_tracks(net, finder_config)
        header = [f"Town {name}, imported from {osm_path.name} by `pml-sumo import-osm`."]
        write_tracks_file(net, search, work / f"{name}.tracks.yaml", name, header)
        provenance = {"source": str(osm_path.resolve()), "sha256": _sha256(osm_path),
                      "netconvert_args": args, "lefthand": lefthand, "road_types": list(road_types),
                      "sumolib": getattr(sumolib, "__version__", ""),
                      "summary": summary.__dict__, "tracks": sorted(search.tracks)}
        (work / f"{name}.import.json").write_text(json.dumps(provenance, indent=2, ensure_ascii=False) + "\n")
        work.chmod(0o755)
        _move_into_place(work, final, force)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    town = load_town(name) if root == user_towns_dir() else Town(
        name, final / f"{name}.net.xml", final / f"{name}.tracks.yaml", final / f"{name}.poly.xml")
    return ImportResult(town, summary, contents, search.summary_lines(), [note] if note else [])


def _move_into_place(work: Path, final: Path, force: bool) -> None:
    """Rename the finished folder to the town's name, replacing an old one only when forced."""
    old = None
    if final.exists():
        if not force:
            raise OsmImportError(f"town folder {final} appeared during the import; not replacing it")
        old = Path(tempfile.mkdtemp(prefix=f".{final.name}.old-", dir=final.parent))
        final.replace(old / final.name)
    try:
        work.replace(final)
    except OSError:
        if old is not None:  # put the old town back
            (old / final.name).replace(final)
        raise
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
