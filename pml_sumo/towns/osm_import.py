"""Import an OpenStreetMap file as a town: netconvert for car networks, tracks found automatically.

`import_osm(path, name)` checks the file (OSM XML, not truncated, some road cars may use), builds
`NAME.net.xml` with the netconvert options SUMO recommends for OSM plus: keep only edges cars may
use, drop isolated edges, keep the largest connected part. It then finds tracks (see
`track_finder`) and writes `NAME.tracks.yaml` and `NAME.import.json` (provenance). Everything is
built in a hidden temporary folder of `user_towns_dir()` and moved into place at the end, so a
failed import leaves nothing under the town's name.
"""
from __future__ import annotations

import gzip
import hashlib
import json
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
# Keep what cars can drive on, connected: passenger edges, no isolated ones, the largest component.
CAR_NETWORK_OPTIONS = ["--keep-edges.by-vclass", "passenger", "--remove-edges.isolated",
                       "--keep-edges.components", "1"]
# As for the built-in towns: no U-turn connections, street names kept for track descriptions.
TOWN_OPTIONS = ["--no-turnarounds", "true", "--output.street-names", "true", "--write-license", "false"]

# highway=* values that SUMO's default OSM typemap opens to passenger cars.
CAR_HIGHWAYS = frozenset({
    "motorway", "trunk", "primary", "secondary", "tertiary", "motorway_link", "trunk_link",
    "primary_link", "secondary_link", "tertiary_link", "unclassified", "residential",
    "living_street", "unsurfaced", "road",
})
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

    def report_lines(self) -> list[str]:
        return [f"imported town {self.town.name!r} -> {self.town.net_path.parent}",
                f"  OSM: {self.contents.n_nodes} nodes, {self.contents.n_ways} ways, "
                f"{self.contents.n_car_ways} car roads",
                f"  network: {self.summary.line()}",
                f"  tracks ({self.town.tracks_path.name if self.town.tracks_path else '-'}):",
                *[f"    {line}" for line in self.track_lines]]


EXAMPLE_OSM = "altmarkt.osm.xml"


def example_osm_path() -> Path:
    """The made-up example town shipped with the package (`networks/osm_examples/`)."""
    return builtin_networks_dir() / "osm_examples" / EXAMPLE_OSM


def check_town_name(name: str, force: bool = False, towns_dir: Path | None = None) -> Path:
    """The folder the town will occupy; OsmImportError for a bad or taken name."""
    if not TOWN_NAME_RE.match(name or ""):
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


def check_osm_file(path: Path, require_car_roads: bool = True) -> OsmContents:
    """Stream through an OSM XML file (optionally gzipped); OsmImportError if it cannot be used."""
    path = Path(path)
    if not path.is_file():
        raise OsmImportError(f"OSM file {path} does not exist")
    if path.stat().st_size == 0:
        raise OsmImportError(f"OSM file {path} is empty")
    n_nodes = n_ways = n_car = 0
    highways: dict[str, int] = {}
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
                if elem.tag == "node":
                    n_nodes += 1
                elif elem.tag == "way":
                    n_ways += 1
                    tags = {t.get("k"): t.get("v") for t in elem.iter("tag")}
                    hw = tags.get("highway")
                    if hw:
                        highways[hw] = highways.get(hw, 0) + 1
                        if hw in CAR_HIGHWAYS and len(elem.findall("nd")) >= 2:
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
        raise OsmImportError(f"{path} has no road cars may use: {n_nodes} nodes, {n_ways} ways, highway "
                             f"tags found: {found} (drivable: {', '.join(sorted(CAR_HIGHWAYS))})")
    return contents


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


def import_osm(osm_path: str | Path, name: str, *, lefthand: bool = False, force: bool = False,
               type_files: list[Path] | None = None, finder_config: Any = None,
               towns_dir: Path | None = None) -> ImportResult:
    """Build town `name` from an OSM file into `towns_dir` (default `user_towns_dir()`).

    force: replace an existing imported town of that name. type_files: netconvert type maps
    replacing the default one. finder_config: a `track_finder.FinderConfig`.
    Raises OsmImportError for bad input; nothing is left under the town's name on failure.
    """

    osm_path = Path(osm_path)
    root = Path(towns_dir or user_towns_dir())
    final = check_town_name(name, force, root)
    for p in type_files or []:
        if not Path(p).is_file():
            raise OsmImportError(f"type file {p} does not exist")
    contents = check_osm_file(osm_path, require_car_roads=not type_files)
    root.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=f".{name}.importing-", dir=root))
    try:
        net_path = work / f"{name}.net.xml"
        args = netconvert_osm_args(osm_path, lefthand, type_files)
        try:
            run_netconvert(args, net_path)
        except NetworkBuildError as exc:
            raise OsmImportError(f"netconvert could not build a car network from {osm_path}: {exc}") from exc
        net = read_net(net_path)
        if not any(lane.allows("passenger") for e in net.getEdges(withInternal=False) for lane in e.getLanes()):
            raise OsmImportError(f"{osm_path} gave no road cars may use after netconvert kept only "
                                 "connected, non-isolated edges open to passenger cars "
                                 f"({contents.n_car_ways} car ways in the file)")
        summary = summarize_network(net)
        search = find_tracks(net, finder_config)
        header = [f"Town {name}, imported from {osm_path.name} by `pml-sumo import-osm`."]
        write_tracks_file(net, search, work / f"{name}.tracks.yaml", name, header)
        provenance = {"source": str(osm_path.resolve()), "sha256": _sha256(osm_path),
                      "netconvert_args": args, "lefthand": lefthand,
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
    return ImportResult(town, summary, contents, search.summary_lines())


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
