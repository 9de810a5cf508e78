"""The scenario matrix: towns x tracks x lane variants x agents x seeds x perturbations.

A `Scenario` is one episode; its `episode_id` is stable (readable prefix + hash of every field),
so a rerun recognises finished episodes. A `Matrix` expands to scenarios; it is built from
keyword arguments, the command line, or a small YAML file whose unknown keys are errors.

Suites: `lane` is the paper's lane-keeping table (goal within 5 m); `corl2017` is the CoRL2017
style benchmark (25 straight and 25 one-turn episodes per small town, success within 2 m of the
goal, time budget = length at 10 km/h + 10 s), its episodes cycling over lane variants, start
offsets along the track and seeds.
"""
from __future__ import annotations

import hashlib
import json
import math
import re
import warnings
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from pml_sumo.driving.motion import DYNAMICS
from pml_sumo.driving.speed_profile import SPEED_PROFILES
from pml_sumo.driving.starts import START_MODES, start_errors
from pml_sumo.errors import ConfigError, UnknownTownError
from pml_sumo.scenario.perturbations import (  # noqa: F401  (re-exported: the matrix's perturbations)
    PRESET_PERTURBATIONS,
    ROBUSTNESS_FAMILIES,
    ROBUSTNESS_SEEDS,
    ROBUSTNESS_SET,
    ROBUSTNESS_TOWNS,
    ROBUSTNESS_TRACKS,
    Perturbation,
    check_delay_in_steps,
    perturbation_from,
    robustness_perturbations,
)
from pml_sumo.scenario.town_cache import can_change_lane_width, get_town, use_tracks_files
from pml_sumo.towns.town import Town
from pml_sumo.utils.data_yaml import load_yaml_data

SUITES = ("lane", "corl2017")
MATRIX_SUITES = ("lane", "corl2017", "robustness")
DEFAULT_TOWNS = ("highway", "mountain", "bridges", "village")
DEFAULT_TRACKS = ("A", "B", "C")
DEFAULT_AGENTS = ("mp", "pml", "oracle-pml", "pml-road", "oracle-pml-road", "bc")
CORL_TOWNS = ("village", "bridges")          # the small towns (CARLA Town01 / Town02 analogues)
CORL_TASKS = ("straight", "one_turn")        # track kinds of the CoRL2017 tasks we reproduce
CORL_EPISODES = 25
CORL_OFFSET_STEP_M = 5.0
CORL_GOAL_RADIUS_M = 2.0
MAX_ID_PREFIX = 160          # characters of an episode id before its hash (a town path can be long)
MAX_STEP_LENGTH_S = 1.0     # longer SUMO steps make the 0.1 s control loop meaningless
def suite_defaults(suite: str) -> dict[str, Any]:
    """Matrix keys a named suite sets (`pml-sumo evaluate --suite`); the caller's keys win."""
    if suite not in MATRIX_SUITES:
        raise ConfigError(f"suite {suite!r} is not one of {MATRIX_SUITES}")
    if suite == "robustness":
        return {"towns": list(ROBUSTNESS_TOWNS), "tracks": list(ROBUSTNESS_TRACKS),
                "seeds": list(ROBUSTNESS_SEEDS), "perturbations": list(robustness_perturbations())}
    if suite == "corl2017":
        return {"corl2017": True, "lane_suite": False}
    return {}


@dataclass(frozen=True)
class Scenario:
    """One episode of the matrix."""

    town: str
    track: str
    lane: int
    agent: str
    seed: int = 0
    perturbation: Perturbation = field(default_factory=Perturbation)
    suite: str = "lane"
    start_offset_m: float = 0.0
    agent_options: tuple[tuple[str, Any], ...] = ()
    step_length_s: float = 0.1
    dynamics: str = "kinematic"
    speed_profile: str = "constant"
    start: str = "random"

    def __post_init__(self) -> None:
        if self.suite not in SUITES:
            raise ConfigError(f"suite {self.suite!r} is not one of {SUITES}")
        if self.dynamics not in DYNAMICS:
            raise ConfigError(f"dynamics {self.dynamics!r} is not one of {DYNAMICS}")
        if self.speed_profile not in SPEED_PROFILES:
            raise ConfigError(f"speed_profile {self.speed_profile!r} is not one of {SPEED_PROFILES}")
        if self.start not in START_MODES:
            raise ConfigError(f"start {self.start!r} is not one of {START_MODES}")
        if not (isinstance(self.lane, int) and self.lane >= 0):
            raise ConfigError(f"lane must be an int >= 0, got {self.lane!r}")
        if not (isinstance(self.seed, int) and 0 <= self.seed < 2**31):
            raise ConfigError(f"seed must be an int in [0, 2**31), got {self.seed!r}")
        if not (math.isfinite(self.start_offset_m) and 0.0 <= self.start_offset_m <= 5000.0):
            raise ConfigError(f"start_offset_m must be in [0, 5000] m, got {self.start_offset_m!r}")
        check_step_length(self.step_length_s)
        if not (math.isfinite(self.step_length_s) and 0.01 <= self.step_length_s <= 1.0):
            raise ConfigError(f"step_length_s must be in [0.01, 1] s, got {self.step_length_s!r}")

    def key(self) -> dict[str, Any]:
        """Every field as plain JSON-able values (the perturbation flattened)."""
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        d["perturbation"] = asdict(self.perturbation)
        d["agent_options"] = [list(kv) for kv in self.agent_options]
        return d

    def start_errors(self) -> tuple[float, float]:
        """`(lateral_offset_m, heading_error_rad)` of this episode's start: drawn from the seed
        and the start's place (not the agent; a network file by its name, wherever it lies),
        zeros for `start="ideal"`."""
        key = f"{self.suite}/{town_label(self.town)}/{self.track}/{self.lane}/{self.start_offset_m:g}"
        return start_errors(self.seed, key, self.perturbation.start_spread, self.start)

    @property
    def noise_key(self) -> str:
        """What this episode's perturbation noise is drawn from: its id with a network file named
        by its file name, so that the same network in another folder draws the same noise."""
        key = dict(self.key(), town=town_label(self.town))
        return json.dumps(key, sort_keys=True, default=str)

    @property
    def episode_id(self) -> str:
        """Stable, file-name safe id: readable prefix and a hash of every field."""
        digest = hashlib.sha1(json.dumps(self.key(), sort_keys=True, default=str).encode()
                              ).hexdigest()[:10]
        offset = f"-o{self.start_offset_m:g}" if self.start_offset_m else ""
        extra = "".join(tag for tag, on in (("-st", self.dynamics == "single-track"),
                                            ("-curv", self.speed_profile != "constant"),
                                            ("-ideal", self.start == "ideal")) if on)
        prefix = (f"{self.suite}-{self.town}-{self.track}{self.lane}-{self.agent}-s{self.seed}-"
                  f"{self.perturbation.name}{offset}{extra}")
        # capped: the id names files (traces/<id>.csv.gz, errors/<id>-<attempt>.txt; 255 bytes at most)
        return re.sub(r"[^A-Za-z0-9_.+-]", "_", prefix)[:MAX_ID_PREFIX] + "-" + digest

    @property
    def town_key(self) -> str:
        """The town actually driven (a lane-width copy is a different network)."""
        w = self.perturbation.lane_width_m
        return self.town if w is None else f"{self.town}@{w:g}m"


def town_label(town: str) -> str:
    """A town as seeds see it: a built-in name as it is, a network file by its file name (so a
    network's random starts and noise do not depend on the folder it was given from)."""
    return Path(town).name if ("/" in town or "\\" in town or town.endswith((".xml", ".osm"))) else town


@dataclass(frozen=True)
class Matrix:
    """What to evaluate; `scenarios()` expands it. Empty `agents` means the default set."""

    towns: tuple[str, ...] = DEFAULT_TOWNS
    tracks: tuple[str, ...] = DEFAULT_TRACKS
    lanes: tuple[int, ...] | None = None          # None: every lane variant of each track
    agents: tuple[str, ...] = ()
    seeds: tuple[int, ...] = (0,)
    perturbations: tuple[Perturbation, ...] = (Perturbation(),)
    lane_suite: bool = True
    corl2017: bool = False
    corl_towns: tuple[str, ...] = CORL_TOWNS
    corl_episodes: int = CORL_EPISODES
    agent_options: tuple[tuple[str, tuple[tuple[str, Any], ...]], ...] = ()
    agent_modules: tuple[str, ...] = ()
    step_length_s: float = 0.1
    max_egos_per_session: int = 16
    dynamics: tuple[str, ...] = ("kinematic",)
    speed_profile: str = "constant"
    start: str = "random"
    # None: every episode; N: only the first N of `scenarios()`'s stable order (a cut-down run for
    # smoke tests and `tools/reproduce.py --quick`; recorded in matrix.yaml and the report)
    max_episodes: int | None = None
    # town -> tracks file to drive it with in place of its own (`pml-sumo evaluate --tracks`); the
    # file paths travel with the matrix to every worker (`Batch.tracks_files`)
    tracks_files: tuple[tuple[str, str], ...] = ()

    def __post_init__(self) -> None:
        for name in ("towns", "tracks", "seeds", "perturbations", "agents", "corl_towns",
                     "agent_modules", "dynamics"):
            if not isinstance(getattr(self, name), tuple):
                raise ConfigError(f"Matrix.{name} must be a tuple, got {getattr(self, name)!r}")
        if self.lane_suite and not (self.towns and self.tracks):
            raise ConfigError("the lane suite needs at least one town and one track")
        if not self.seeds:
            raise ConfigError("the matrix needs at least one seed")
        if not self.perturbations:
            raise ConfigError("the matrix needs at least one perturbation (e.g. 'none')")
        names = [p.name for p in self.perturbations]
        if len(set(names)) != len(names):
            raise ConfigError(f"perturbation names must be unique, got {names}")
        check_step_length(self.step_length_s)
        for pert in self.perturbations:
            check_delay_in_steps(pert, self.step_length_s)
        if not (1 <= self.corl_episodes <= 1000):
            raise ConfigError(f"corl_episodes must be in 1..1000, got {self.corl_episodes}")
        if not (1 <= self.max_egos_per_session <= 1024):
            raise ConfigError(f"max_egos_per_session must be in 1..1024, "
                              f"got {self.max_egos_per_session}")
        if self.max_episodes is not None and not (1 <= self.max_episodes <= 10_000_000):
            raise ConfigError(f"max_episodes must be an integer >= 1 (or none: every episode), got {self.max_episodes}")
        if not (self.lane_suite or self.corl2017):
            raise ConfigError("nothing to run: enable the lane suite or corl2017")
        if not self.dynamics or len(set(self.dynamics)) != len(self.dynamics) or \
                any(d not in DYNAMICS for d in self.dynamics):
            raise ConfigError(f"dynamics must list distinct values of {DYNAMICS}, got {self.dynamics}")
        if self.speed_profile not in SPEED_PROFILES:
            raise ConfigError(f"speed_profile {self.speed_profile!r} is not one of {SPEED_PROFILES}")
        if self.start not in START_MODES:
            raise ConfigError(f"start {self.start!r} is not one of {START_MODES}")

    def options_for(self, agent: str) -> tuple[tuple[str, Any], ...]:
        return dict(self.agent_options).get(agent, ())

    def scenarios(self, agents: Sequence[str] | None = None) -> list[Scenario]:
        """Every episode, in a stable order (town, track, lane, agent, seed, perturbation, dynamics;
        then the CoRL2017 episodes); the first `max_episodes` of them where that is set.
        `agents` overrides the matrix's agent list."""
        agents = tuple(agents if agents is not None else (self.agents or DEFAULT_AGENTS))
        out: list[Scenario] = []
        use_tracks_files(dict(self.tracks_files))
        towns = {t: get_town(t) for t in dict.fromkeys(
            (self.towns if self.lane_suite else ()) + (self.corl_towns if self.corl2017 else ()))}
        if self.lane_suite:
            _check_track_ids(self.tracks, [towns[t] for t in self.towns])
            lanes_met: set[int] = set()
            for town_name in self.towns:
                town = towns[town_name]
                for track_id in self.tracks:
                    if track_id not in town.tracks:
                        warnings.warn(f"skipping {town_name} track {track_id}: the town has no such track "
                                      f"(it has {', '.join(sorted(town.tracks)) or 'none'})", stacklevel=2)
                        continue
                    n = len(town.track(track_id).variants)
                    lanes = range(n) if self.lanes is None else self.lanes
                    perts = [p for p in self.perturbations if _town_takes(town, p)]
                    for lane in lanes:
                        if self.lanes is not None and not 0 <= lane < n:
                            warnings.warn(f"skipping {town_name} track {track_id} lane {lane}: the track has "
                                          f"lane variants 0..{n - 1}", stacklevel=2)
                            continue
                        lanes_met.add(lane)
                        for agent in agents:
                            for seed in self.seeds:
                                for pert in perts:
                                    for dyn in self.dynamics:
                                        out.append(Scenario(
                                            town_name, track_id, lane, agent, seed, pert, "lane",
                                            agent_options=self.options_for(agent),
                                            step_length_s=self.step_length_s, dynamics=dyn,
                                            speed_profile=self.speed_profile, start=self.start))
            _check_some_track_met(self.tracks, [towns[t] for t in self.towns])
            unmet = sorted(set(self.lanes or ()) - lanes_met)
            if unmet:   # no town's track has it: a typo, not a cell to skip
                raise UnknownTownError(f"lane variant(s) {unmet} exist on none of the matrix's tracks "
                                       f"(tracks {list(self.tracks)} of {list(self.towns)})")
        if self.corl2017:
            for town_name in self.corl_towns:
                town = towns[town_name]
                for kind in CORL_TASKS:
                    track_id = _track_of_kind(town, kind)
                    n = len(town.track(track_id).variants)
                    for i in range(self.corl_episodes):
                        for agent in agents:
                            for dyn in self.dynamics:
                                out.append(Scenario(
                                    town_name, track_id, i % n, agent, seed=i,
                                    suite="corl2017", start_offset_m=(i // n) * CORL_OFFSET_STEP_M,
                                    agent_options=self.options_for(agent),
                                    step_length_s=self.step_length_s, dynamics=dyn,
                                    speed_profile=self.speed_profile, start=self.start))
        ids = [s.episode_id for s in out]
        if len(set(ids)) != len(ids):
            raise ConfigError("the matrix repeats an episode (duplicate towns, tracks, lanes, "
                              "agents or seeds?)")
        return out if self.max_episodes is None else out[:self.max_episodes]

    def to_dict(self) -> dict[str, Any]:
        """The matrix as the YAML config schema (for provenance files)."""
        return {
            "towns": list(self.towns), "tracks": list(self.tracks),
            "lanes": None if self.lanes is None else list(self.lanes),
            "agents": list(self.agents), "seeds": list(self.seeds),
            "perturbations": [asdict(p) for p in self.perturbations],
            "lane_suite": self.lane_suite, "corl2017": self.corl2017,
            "corl_towns": list(self.corl_towns), "corl_episodes": self.corl_episodes,
            "agent_options": {a: dict(o) for a, o in self.agent_options},
            "agent_modules": list(self.agent_modules), "step_length_s": self.step_length_s,
            "max_egos_per_session": self.max_egos_per_session,
            "dynamics": list(self.dynamics), "speed_profile": self.speed_profile, "start": self.start,
            "max_episodes": self.max_episodes,
            "tracks_files": dict(self.tracks_files),
        }


MATRIX_KEYS = {f.name for f in fields(Matrix)}


def matrix_from_dict(data: Mapping[str, Any], source: str = "matrix config") -> Matrix:
    """A `Matrix` from the YAML schema (lists for tuples); unknown keys are a ConfigError."""
    if not isinstance(data, Mapping):
        raise ConfigError(f"{source}: expected a mapping at the top level, got {type(data).__name__}")
    unknown = sorted(set(data) - MATRIX_KEYS)
    if unknown:
        raise ConfigError(f"{source}: unknown key(s) {unknown}; valid keys: {sorted(MATRIX_KEYS)}")
    kw: dict[str, Any] = {}
    for key, value in data.items():
        if key in ("towns", "tracks", "agents", "corl_towns", "agent_modules", "dynamics"):
            kw[key] = tuple(str(v) for v in _as_list(value, key, source))
        elif key == "seeds":
            kw[key] = tuple(_as_int(v, key, source) for v in _as_list(value, key, source))
        elif key == "lanes":
            kw[key] = (None if value in (None, "all")
                       else tuple(_as_int(v, key, source) for v in _as_list(value, key, source)))
        elif key == "perturbations":
            kw[key] = tuple(perturbation_from(v) for v in _as_list(value, key, source))
        elif key == "agent_options":
            if not isinstance(value, Mapping) or not all(isinstance(v, Mapping) for v in value.values()):
                raise ConfigError(f"{source}: agent_options maps agent names to option mappings, "
                                  f"got {value!r}")
            kw[key] = tuple((str(a), tuple(sorted((str(k), _freeze(v)) for k, v in o.items())))
                            for a, o in value.items())
        elif key in ("lane_suite", "corl2017"):
            if not isinstance(value, bool):
                raise ConfigError(f"{source}: {key} must be true or false, got {value!r}")
            kw[key] = value
        elif key in ("corl_episodes", "max_egos_per_session"):
            kw[key] = _as_int(value, key, source)
        elif key == "max_episodes":
            kw[key] = None if value is None else _as_int(value, key, source)
        elif key == "step_length_s":
            kw[key] = _as_number(value, key, source)
        elif key in ("speed_profile", "start"):
            kw[key] = str(value)
        elif key == "tracks_files":
            if not isinstance(value, Mapping) or not all(isinstance(v, str) for v in value.values()):
                raise ConfigError(f"{source}: tracks_files maps town names to tracks files, got {value!r}")
            kw[key] = tuple((str(t), str(f)) for t, f in value.items())
    return Matrix(**kw)


def load_matrix_config(path: str | Path) -> Matrix:
    """Read a YAML matrix config (see `matrix_from_dict`)."""
    path = Path(path)
    if not path.exists():
        raise ConfigError(f"matrix config {path} does not exist")
    data = load_yaml_data(path, ConfigError, "matrix config") or {}
    _refuse_code(data, path)
    return matrix_from_dict(data, str(path))


CODE_OPTIONS = ("callable",)   # agent options that name code to import and run


def _refuse_code(data: Any, path: Path) -> None:
    """A matrix file is data: one naming code to run (`agent_modules`, a policy's `callable`) is
    refused before anything is built; code comes from the command line or the Python API."""
    if not isinstance(data, Mapping):
        return
    if data.get("agent_modules"):
        raise ConfigError(f"matrix config {path}: agent_modules {data['agent_modules']!r} names code to import; a "
                          "matrix file may not (pass --agent-module NAME on the command line instead)")
    for agent, options in (data.get("agent_options") or {}).items():
        for key in CODE_OPTIONS:
            if isinstance(options, Mapping) and key in options:
                raise ConfigError(f"matrix config {path}: agent_options.{agent}.{key} {options[key]!r} names code to "
                                  f"run; a matrix file may not (pass --agent-option {agent}:{key}=... on the command "
                                  "line instead)")


KNOWN_TRACK_IDS = ("A", "B", "C", "J", "JB", "JC")   # the built-in towns' and the track finder's ids


def _check_track_ids(track_ids: Sequence[str], towns: Sequence[Town]) -> None:
    """A track id that no town of the matrix has and that is no usual id is a typo: an error."""
    have = set().union(*(t.tracks for t in towns)) if towns else set()
    bad = [t for t in track_ids if t not in have and t not in KNOWN_TRACK_IDS]
    if bad:
        raise ConfigError(f"unknown track id(s) {bad}: no town of the matrix has them "
                          f"(they have {sorted(have)}; usual ids {list(KNOWN_TRACK_IDS)})")


def _check_some_track_met(track_ids: Sequence[str], towns: Sequence[Town]) -> None:
    """At least one town of the matrix has one of its tracks (else there is nothing to drive)."""
    if not any(t in town.tracks for town in towns for t in track_ids):
        have = {town.name: sorted(town.tracks) for town in towns}
        raise UnknownTownError(f"no town of the matrix has track(s) {list(track_ids)}: the towns' tracks are "
                               f"{have} (a town without tracks has no road a car can follow; see "
                               "`pml-sumo show-town TOWN`)")


_SKIPPED_WIDTHS: set[tuple[str, str]] = set()


def _town_takes(town: Town, pert: Perturbation) -> bool:
    """Whether the town can be driven under `pert` (a lane-width change needs the town's plain-XML
    sources); says once per town and perturbation when it cannot."""
    if pert.lane_width_m is None or can_change_lane_width(town):
        return True
    if (town.name, pert.name) not in _SKIPPED_WIDTHS:
        _SKIPPED_WIDTHS.add((town.name, pert.name))
        warnings.warn(f"skipping {town.name} under perturbation {pert.name!r}: a lane width of "
                      f"{pert.lane_width_m:g} m needs the town's plain-XML sources ({town.name}.nod.xml, "
                      f"{town.name}.edg.xml beside its net), which it has not", stacklevel=3)
    return False


def _track_of_kind(town: Town, kind: str) -> str:
    for track_id, track in town.tracks.items():
        if track.kind == kind:
            return track_id
    raise ConfigError(f"town {town.name!r} has no {kind} track (kinds: "
                      f"{sorted({t.kind for t in town.tracks.values()})})")


def _freeze(value: Any) -> Any:
    """Lists as tuples (hashable option values)."""
    if isinstance(value, (list, tuple)):
        return tuple(_freeze(v) for v in value)
    if isinstance(value, Mapping):
        raise ConfigError(f"agent option values must be scalars or lists, got {value!r}")
    return value


def _as_list(value: Any, key: str, source: str) -> list[Any]:
    if isinstance(value, (str, int, float, Mapping)):
        return [value]
    if not isinstance(value, Iterable):
        raise ConfigError(f"{source}: {key} must be a list, got {value!r}")
    return list(value)


def _as_number(value: Any, key: str, source: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{source}: {key} must be a number, got {value!r}")
    return float(value)


def check_step_length(step_length_s: Any) -> None:
    """A SUMO step length: a finite number of seconds in (0, MAX_STEP_LENGTH_S]."""
    if isinstance(step_length_s, bool) or not isinstance(step_length_s, (int, float)) \
            or not (math.isfinite(step_length_s) and 0.0 < step_length_s <= MAX_STEP_LENGTH_S):
        raise ConfigError(f"step_length_s={step_length_s!r} must be a number of seconds in (0, {MAX_STEP_LENGTH_S:g}]")


def _as_int(value: Any, key: str, source: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ConfigError(f"{source}: {key} entries must be integers, got {value!r}")
    return value


def with_agents(matrix: Matrix, agents: Sequence[str]) -> Matrix:
    """The same matrix with an explicit agent list."""
    return replace(matrix, agents=tuple(agents))
