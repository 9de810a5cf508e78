"""Procedural networks unlike the built-in towns: SUMO's `netgenerate` grid, spider and random
networks, and interchanges with ramps, a lane drop and a roundabout written as OSM extracts
(`pml_sumo.towns.osm_extracts`, imported with netconvert's OSM options), with one to four lanes
and lane widths of 2.75 to 4.0 m, each with found tracks.

`network_specs(family, count, seed)` draws the specs (deterministic in the seed); `build_network`
writes `<name>.net.xml`, `<name>.tracks.yaml` (the track finder's) and `<name>.spec.json` into a
folder of its own; `make_networks` does both. Same family, count and seed give the same networks.
Split training / validation / test sets by network (different seeds), never by frame.
"""
from __future__ import annotations

import json
import re
import subprocess
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from pml_sumo.errors import ConfigError, NetworkBuildError
from pml_sumo.towns.build import find_sumo_binary, run_netconvert
from pml_sumo.towns.osm_extracts import RampsLayout, ramps_osm
from pml_sumo.towns.osm_import import default_typemap, netconvert_osm_args
from pml_sumo.towns.track_finder import FinderConfig, TrackSearch, find_tracks, read_net, write_tracks_file
from pml_sumo.utils.numbers import check_seed
from pml_sumo.utils.output_paths import check_output_dir
from pml_sumo.utils.temp_dirs import temp_directory

FAMILIES = ("grid", "spider", "random", "ramps", "bendy")
LANES_RANGE = (1, 4)
LANE_WIDTH_RANGE_M = (2.75, 4.0)


@dataclass(frozen=True)
class NetworkSpec:
    """One procedural network: family, size, lanes per direction and lane width, netgenerate seed."""

    family: str
    index: int
    seed: int
    lanes: int
    lane_width_m: float
    junctions: int = 4          # grid: junctions per side; spider: arms; random: iterations / 25
    spacing_m: float = 150.0    # grid: street length; spider: circle spacing; random: max edge length
    junction_radius_m: float = 8.0
    ramp_radius_m: float = 0.0        # ramps: radius of the ramps' bends
    roundabout_radius_m: float = 0.0  # ramps: radius of the roundabout

    def __post_init__(self) -> None:
        if self.family not in FAMILIES:
            raise ConfigError(f"network family {self.family!r} is not one of {list(FAMILIES)}")
        if not LANES_RANGE[0] <= self.lanes <= LANES_RANGE[1]:
            raise ConfigError(f"lanes={self.lanes} must be in {LANES_RANGE[0]}..{LANES_RANGE[1]}")
        if not LANE_WIDTH_RANGE_M[0] <= self.lane_width_m <= LANE_WIDTH_RANGE_M[1]:
            raise ConfigError(f"lane_width_m={self.lane_width_m} must be in "
                              f"{LANE_WIDTH_RANGE_M[0]}..{LANE_WIDTH_RANGE_M[1]} m")
        if not 3 <= self.junctions <= 12 or not 60.0 <= self.spacing_m <= 600.0:
            raise ConfigError(f"junctions={self.junctions} must be in 3..12 and spacing_m={self.spacing_m} "
                              "in 60..600 m")

    @property
    def name(self) -> str:
        return f"{self.family}{self.index:02d}_s{self.seed}"

    def netgenerate_args(self) -> list[str]:
        common = ["--default.lanenumber", str(self.lanes), "--default.lanewidth", f"{self.lane_width_m:.2f}",
                  "--default.junctions.radius", f"{self.junction_radius_m:g}", "--no-turnarounds", "true",
                  "--seed", str(self.seed), "--write-license", "false"]
        if self.family == "grid":
            return ["--grid", "--grid.number", str(self.junctions), "--grid.length", f"{self.spacing_m:g}",
                    *common]
        if self.family == "spider":
            return ["--spider", "--spider.arm-number", str(self.junctions + 2), "--spider.circle-number", "3",
                    "--spider.space-radius", f"{self.spacing_m:g}", "--spider.omit-center", *common]
        if self.family == "bendy":   # random streets whose nodes mostly join two edges: bends, few junctions
            return ["--rand", "--rand.iterations", str(20 * self.junctions), "--rand.max-distance",
                    f"{self.spacing_m:g}", "--rand.min-distance", f"{0.4 * self.spacing_m:g}",
                    "--rand.min-angle", "35", "--rand.connectivity", "0.95", "--rand.neighbor-dist1", "0",
                    "--rand.neighbor-dist2", "6", "--rand.neighbor-dist3", "3", "--rand.neighbor-dist4", "1",
                    "--rand.neighbor-dist5", "0", "--rand.neighbor-dist6", "0", *common]
        return ["--rand", "--rand.iterations", str(25 * self.junctions), "--rand.max-distance",
                f"{self.spacing_m:g}", "--rand.min-distance", f"{0.6 * self.spacing_m:g}",
                "--rand.min-angle", "60", "--rand.connectivity", "0.9", *common]


def network_specs(family: str, count: int, seed: int = 0) -> list[NetworkSpec]:
    """`count` specs of one family, drawn from `seed` (lanes 1-4, widths 2.75-4.0 m in 0.05 m)."""
    if family not in FAMILIES:
        raise ConfigError(f"network family {family!r} is not one of {list(FAMILIES)}")
    if not 1 <= count <= 1000:
        raise ConfigError(f"count={count} must be in 1..1000")
    check_seed(seed)
    rng = np.random.default_rng([seed, FAMILIES.index(family)])
    out = []
    for k in range(count):
        lanes = int(rng.integers(LANES_RANGE[0], LANES_RANGE[1] + 1))
        width = round(float(rng.uniform(*LANE_WIDTH_RANGE_M)) / 0.05) * 0.05
        junctions = int(rng.integers(3, 6))
        spacing = float(rng.choice([120.0, 150.0, 200.0, 250.0]))
        radius = float(rng.choice([6.0, 8.0, 12.0]))
        extra = {}
        if family == "ramps":   # drawn after the others, so the other families' specs stay as they were
            extra = {"ramp_radius_m": float(rng.choice([30.0, 40.0, 50.0, 60.0])),
                     "roundabout_radius_m": float(rng.choice([12.0, 16.0, 20.0, 25.0]))}
        out.append(NetworkSpec(family, k, int(seed * 1000 + k), lanes, round(min(width, 4.0), 2), junctions,
                               spacing, radius, **extra))
    return out


_DATE_COMMENT = re.compile(r"<!-- generated on .*?-->\s*", re.S)


def build_network(spec: NetworkSpec, out_dir: str | Path, finder: FinderConfig | None = None
                  ) -> tuple[Path, TrackSearch]:
    """Write `spec`'s network, found tracks and spec into `out_dir/<name>/`; returns the net path."""
    folder = Path(out_dir) / spec.name
    folder.mkdir(parents=True, exist_ok=True)
    net_path = folder / f"{spec.name}.net.xml"
    with temp_directory("netgen") as tmp:
        raw = Path(tmp) / "net.xml"
        if spec.family == "ramps":
            _build_extract(spec, folder, raw)
        else:
            cmd = [find_sumo_binary("netgenerate"), *spec.netgenerate_args(), "--output-file", str(raw)]
            proc = subprocess.run(cmd, capture_output=True, text=True)
            if proc.returncode != 0 or not raw.is_file():
                raise NetworkBuildError(f"netgenerate failed for {spec.name} (exit {proc.returncode}): "
                                        f"{(proc.stderr or proc.stdout).strip()}")
        # the header (date, temporary output path) is all that differs between two runs: drop it
        net_path.write_text(_DATE_COMMENT.sub("", raw.read_text(encoding="utf-8"), count=1), encoding="utf-8")
    net = read_net(net_path)
    search = find_tracks(net, finder)
    write_tracks_file(net, search, folder / f"{spec.name}.tracks.yaml", spec.name,
                      [f"Procedural network {spec.name} ({spec.family}, {spec.lanes} lanes per direction, "
                       f"{spec.lane_width_m:.2f} m lanes), `pml-sumo make-networks`."])
    (folder / f"{spec.name}.spec.json").write_text(json.dumps(asdict(spec), indent=2) + "\n")
    return net_path, search


def _build_extract(spec: NetworkSpec, folder: Path, net_path: Path) -> None:
    """A ramps network: its OSM extract written to `folder/<name>.osm` (the source, kept), then
    imported with the OSM options of `import-osm` and the spec's lane width."""
    layout = RampsLayout(lanes=spec.lanes, ramp_radius_m=spec.ramp_radius_m,
                         roundabout_radius_m=spec.roundabout_radius_m)
    osm = folder / f"{spec.name}.osm"
    osm.write_text(ramps_osm(layout, spec.lane_width_m), encoding="utf-8")
    type_files = [default_typemap()]
    run_netconvert([*netconvert_osm_args(osm, type_files=type_files), "--default.lanewidth",
                    f"{spec.lane_width_m:.2f}", "--default.junctions.radius", f"{spec.junction_radius_m:g}"],
                   net_path)


def make_networks(family: str, count: int, seed: int, out_dir: str | Path,
                  finder: FinderConfig | None = None) -> list[tuple[NetworkSpec, Path, TrackSearch]]:
    """Draw and build `count` networks of `family`; reuse ones already built from the same spec."""
    check_output_dir(out_dir, "networks folder")
    out = []
    for spec in network_specs(family, count, seed):
        folder = Path(out_dir) / spec.name
        done = folder / f"{spec.name}.spec.json"
        if done.is_file() and json.loads(done.read_text()) == asdict(spec) \
                and (folder / f"{spec.name}.tracks.yaml").is_file():
            out.append((spec, folder / f"{spec.name}.net.xml", None))
            continue
        net_path, search = build_network(spec, out_dir, finder)
        out.append((spec, net_path, search))
    return out
