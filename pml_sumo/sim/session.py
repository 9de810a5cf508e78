"""A libsumo session for one network: the only module that imports libsumo.

Egos are remote-controlled: every step their poses go to SUMO with
`moveToXY(id, "", -1, x, y, angle, keepRoute=2)`, which places the front bumper exactly, also off
the route. SUMO drives optional background traffic (flows between chosen edges) that reacts to the
egos as to any vehicle. Collisions involving egos are detected (`--collision.action warn`,
`--collision.check-junctions`) but nobody is removed for them.

libsumo runs one simulation per process; a second open session in the same process is refused.
"""
from __future__ import annotations

import math
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from types import TracebackType
from typing import Any, Sequence
from xml.sax.saxutils import quoteattr

import libsumo
import numpy as np
from libsumo import constants as tc

from pml_sumo.errors import ConfigError, SimulationError
from pml_sumo.sim.pose import (
    VehicleBody,
    offset_along_heading,
    rear_axle_to_front_bumper,
    sumo_angle_deg_to_yaw,
    yaw_to_sumo_angle_deg,
)
from pml_sumo.utils.geometry import project_to_polyline
from pml_sumo.utils.temp_dirs import temp_directory

EGO_TYPE_ID = "pml_ego"
BACKGROUND_TYPE_ID = "pml_background"
COLLISION_ACTIONS = ("warn", "none", "teleport", "remove")
_MAX_START_OFFSET_M = 3.0  # an ego's front bumper must start this close to its start lane
_MAX_STARTS_KEPT = 4096    # start poses whose lane check is kept

_open_session: SumoSession | None = None


@dataclass(frozen=True)
class FlowSpec:
    """Background traffic driven by SUMO: vehicles from `from_edge` to `to_edge` (routed by SUMO)."""

    from_edge: str
    to_edge: str
    vehicles_per_hour: float
    begin_s: float = 0.0
    end_s: float = 3600.0
    via_edges: tuple[str, ...] = ()
    depart_lane: str = "best"
    depart_speed: str = "max"

    def __post_init__(self) -> None:
        if not self.from_edge or not self.to_edge:
            raise ConfigError(f"a flow needs from_edge and to_edge, got {self.from_edge!r} -> "
                              f"{self.to_edge!r}")
        if not (math.isfinite(self.vehicles_per_hour) and 0.0 < self.vehicles_per_hour <= 20000):
            raise ConfigError(f"vehicles_per_hour must be in (0, 20000], got {self.vehicles_per_hour!r}")
        if not (0.0 <= self.begin_s < self.end_s):
            raise ConfigError(f"a flow needs 0 <= begin_s < end_s, got {self.begin_s}, {self.end_s}")


@dataclass(frozen=True)
class SessionConfig:
    """How SUMO is started.

    match_threshold_m: how far from an ego SUMO's moveToXY looks for lanes to map it onto (SUMO's
    default is 100 m); farther egos are placed off-road. Small values make moveToXY cheaper.
    time_to_teleport_s: SUMO's jam teleport; None disables it (egos are never teleported away).
    quiet: suppress SUMO's warnings and step log. extra_sumo_args: appended verbatim.
    ego_collisions: whether a collision between two egos counts (False where egos are independent
    episodes sharing one session: evaluation batches, the vector environment).
    """

    step_length_s: float = 0.1
    seed: int = 0
    flows: tuple[FlowSpec, ...] = ()
    body: VehicleBody = field(default_factory=VehicleBody)
    collision_action: str = "warn"
    check_junction_collisions: bool = True
    match_threshold_m: float = 5.0
    time_to_teleport_s: float | None = None
    quiet: bool = True
    extra_sumo_args: tuple[str, ...] = ()
    ego_collisions: bool = True

    def __post_init__(self) -> None:
        if not (math.isfinite(self.step_length_s) and 0.001 <= self.step_length_s <= 1.0):
            raise ConfigError(f"step_length_s must be in [0.001, 1] s, got {self.step_length_s!r}")
        if not (isinstance(self.seed, int) and 0 <= self.seed < 2**31):
            raise ConfigError(f"seed must be an int in [0, 2**31), got {self.seed!r}")
        if self.collision_action not in COLLISION_ACTIONS:
            raise ConfigError(f"collision_action must be one of {COLLISION_ACTIONS}, "
                              f"got {self.collision_action!r}")
        if not (math.isfinite(self.match_threshold_m) and self.match_threshold_m > 0.0):
            raise ConfigError(f"match_threshold_m must be positive, got {self.match_threshold_m!r}")
        ttt = self.time_to_teleport_s
        if ttt is not None and not (math.isfinite(ttt) and ttt > 0.0):
            raise ConfigError(f"time_to_teleport_s must be positive or None, got {ttt!r}")
        if not isinstance(self.flows, tuple) or not isinstance(self.extra_sumo_args, tuple):
            raise ConfigError("flows and extra_sumo_args must be tuples")

    def sumo_args(self, net_path: Path, route_path: Path) -> list[str]:
        """The SUMO command line (the binary name is ignored by libsumo)."""
        args = ["sumo", "--net-file", str(net_path), "--route-files", str(route_path),
                "--step-length", f"{self.step_length_s:.6g}", "--seed", str(self.seed),
                "--collision.action", self.collision_action,
                "--collision.check-junctions", str(self.check_junction_collisions).lower(),
                "--collision.mingap-factor", "0",
                "--time-to-teleport", "-1" if self.time_to_teleport_s is None
                else f"{self.time_to_teleport_s:g}",
                "--no-step-log", "true", "--duration-log.disable", "true"]
        if self.quiet:
            args += ["--no-warnings", "true"]
        return args + list(self.extra_sumo_args)


@dataclass(frozen=True)
class EgoStart:
    """Where an ego enters: its vehicle centre pose, its route and its start lane."""

    ego_id: str
    route_edges: tuple[str, ...]
    lane_id: str
    x_m: float
    y_m: float
    yaw_rad: float
    speed_m_s: float

    def __post_init__(self) -> None:
        if not self.ego_id:
            raise ConfigError("ego_id must be non-empty")
        if not self.route_edges:
            raise ConfigError(f"ego {self.ego_id!r} needs at least one route edge")
        if not all(math.isfinite(v) for v in (self.x_m, self.y_m, self.yaw_rad, self.speed_m_s)):
            raise ConfigError(f"ego {self.ego_id!r} has a non-finite start pose or speed")


@dataclass(frozen=True, eq=False)
class Readback:
    """What SUMO reports for a batch of egos after a step; rows follow the requested ids.

    present: `(B,)` SUMO still has the vehicle. xyz_m: `(B, 3)` front bumper (NaN if absent).
    angle_deg: `(B,)` SUMO's angle; `yaw_rad` from it. lane_ids: SUMO lane ("" if off every lane or
    absent). lane_offset_m: `(B,)` lateral position in that lane, positive left (NaN if none).
    collided: `(B,)` involved in a collision this step.
    """

    present: np.ndarray
    xyz_m: np.ndarray
    angle_deg: np.ndarray
    lane_ids: list[str]
    lane_offset_m: np.ndarray
    collided: np.ndarray

    @property
    def yaw_rad(self) -> np.ndarray:
        """`(B,)` heading from SUMO's angle (NaN if absent)."""
        return sumo_angle_deg_to_yaw(self.angle_deg)


class SumoSession:
    """Context manager owning the process's libsumo simulation of `net_path`."""

    def __init__(self, net_path: str | os.PathLike[str], config: SessionConfig | None = None) -> None:
        self.net_path = Path(net_path)
        self.config = config or SessionConfig()
        self._ls: Any = None
        self._tmp: tempfile.TemporaryDirectory[str] | None = None
        self._egos: set[str] = set()
        self._lanes: dict[str, tuple[str, np.ndarray, float]] = {}
        self._starts: dict[tuple[str, float, float, float], tuple[float, float]] = {}
        self._unseen: set[str] = set()   # egos added without a step that no read-back has seen yet
        self._collisions: set[str] = set()
        self._route_count = 0

    # -- lifecycle -------------------------------------------------------------------------------
    def __enter__(self) -> SumoSession:
        self.start()
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    @property
    def is_open(self) -> bool:
        return self._ls is not None

    def start(self) -> None:
        """Start SUMO; SimulationError if another session is open or SUMO refuses to start."""
        global _open_session
        if self._ls is not None:
            raise SimulationError("this session is already started")
        if _open_session is not None:
            raise SimulationError(
                f"a SUMO session for {_open_session.net_path} is already open in this process; "
                "libsumo runs one simulation per process (close it or use worker processes)")
        if not self.net_path.is_file():
            raise SimulationError(f"network file {self.net_path} does not exist")

        self._tmp = temp_directory("session")
        route_path = Path(self._tmp.name) / "session.rou.xml"
        route_path.write_text(self._routes_xml(), encoding="utf-8")
        try:
            libsumo.start(self.config.sumo_args(self.net_path, route_path))
        except libsumo.TraCIException as exc:
            self._tmp.cleanup()
            self._tmp = None
            raise SimulationError(f"SUMO failed to start on {self.net_path}: {exc}") from exc
        self._ls = libsumo
        _open_session = self
        self._edges = set(libsumo.edge.getIDList())

    def close(self) -> None:
        """Close SUMO (idempotent)."""
        global _open_session
        if self._ls is not None:
            try:
                self._ls.close()
            finally:
                self._ls = None
                _open_session = None
                self._egos.clear()
                self._unseen.clear()
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None

    def _require_open(self) -> Any:
        if self._ls is None:
            raise SimulationError("the SUMO session is not started (use it as a context manager)")
        return self._ls

    def _routes_xml(self) -> str:
        b = self.config.body
        lines = ['<routes>',
                 f'  <vType id="{EGO_TYPE_ID}" vClass="passenger" length="{b.length_m:g}" '
                 f'width="{b.width_m:g}" minGap="2.5" color="1,0,0"/>',
                 f'  <vType id="{BACKGROUND_TYPE_ID}" vClass="passenger" length="4.6" width="1.8" '
                 'sigma="0.5" speedDev="0.1" color="0.6,0.6,0.8"/>']
        for k, f in enumerate(self.config.flows):
            via = f' via={quoteattr(" ".join(f.via_edges))}' if f.via_edges else ""
            lines.append(
                f'  <flow id="bg{k}" type="{BACKGROUND_TYPE_ID}" begin="{f.begin_s:g}" '
                f'end="{f.end_s:g}" vehsPerHour="{f.vehicles_per_hour:g}" '
                f'from={quoteattr(f.from_edge)} to={quoteattr(f.to_edge)}{via} '
                f'departLane={quoteattr(f.depart_lane)} departSpeed={quoteattr(f.depart_speed)}/>')
        lines.append('</routes>')
        return "\n".join(lines) + "\n"

    # -- time ------------------------------------------------------------------------------------
    @property
    def time_s(self) -> float:
        return float(self._require_open().simulation.getTime())

    @property
    def step_length_s(self) -> float:
        return self.config.step_length_s

    def step(self) -> None:
        """Advance SUMO by one step and note which vehicles collided in it."""
        ls = self._require_open()
        try:
            ls.simulationStep()
        except ls.TraCIException as exc:
            raise SimulationError(f"SUMO step failed at t={self.time_s:.2f} s: {exc}") from exc
        cols = ls.simulation.getCollisions()
        if cols and not self.config.ego_collisions:
            egos = self._egos
            cols = [c for c in cols if not (c.collider in egos and c.victim in egos)]
        self._collisions = {c.collider for c in cols} | {c.victim for c in cols} if cols else set()

    def vehicle_ids(self) -> tuple[str, ...]:
        """All vehicles SUMO currently simulates (egos and background)."""
        return tuple(self._require_open().vehicle.getIDList())

    # -- egos ------------------------------------------------------------------------------------
    def add_egos(self, starts: Sequence[EgoStart], insert_now: bool = True) -> None:
        """Insert egos at their start poses (one SUMO step); SimulationError if any is refused.

        insert_now False: no SUMO step here; SUMO inserts the egos at the next `step`, where the
        `move_egos` sent before it places them (libsumo takes moves, modes and subscriptions of
        vehicles still waiting to depart). Nothing is read back until then, and an ego SUMO does
        not insert reads back absent (and is taken out of SUMO's queue) instead of raising."""
        ls = self._require_open()

        in_use = set(ls.vehicle.getIDList())
        for st in starts:
            if st.ego_id in self._egos or st.ego_id in in_use:
                raise ConfigError(f"vehicle id {st.ego_id!r} is already in use")
            in_use.add(st.ego_id)
            for e in st.route_edges:
                if e not in self._edges:
                    raise ConfigError(f"ego {st.ego_id!r}: route edge {e!r} is not in the network")
            try:
                lane_edge, shape, lane_len = self._lane(st.lane_id)
            except ls.TraCIException:
                raise ConfigError(f"ego {st.ego_id!r}: start lane {st.lane_id!r} is not in the "
                                  "network") from None
            if lane_edge != st.route_edges[0]:
                raise ConfigError(f"ego {st.ego_id!r}: start lane {st.lane_id!r} is not on the "
                                  f"first route edge {st.route_edges[0]!r}")
            dist, s = self._start_on_lane(st, shape)
            if dist > _MAX_START_OFFSET_M:
                raise ConfigError(f"ego {st.ego_id!r}: its front bumper starts {dist:.2f} m from "
                                  f"lane {st.lane_id!r} (at most {_MAX_START_OFFSET_M} m)")
            route_id = f"pml_route_{self._route_count}"
            self._route_count += 1
            ls.route.add(route_id, list(st.route_edges))
            ls.vehicle.add(st.ego_id, route_id, typeID=EGO_TYPE_ID, depart="now",
                           departLane=st.lane_id.rsplit("_", 1)[1],
                           departPos=f"{min(max(s, 0.0), lane_len):.3f}", departSpeed="0")
        if not insert_now:
            self._configure(starts)
            self._unseen.update(st.ego_id for st in starts)
            return
        self.step()
        present = set(ls.vehicle.getIDList())
        missing = [st.ego_id for st in starts if st.ego_id not in present]
        if missing:
            for st in starts:
                if st.ego_id in present:
                    ls.vehicle.remove(st.ego_id)
            raise SimulationError(
                f"SUMO did not insert ego(s) {missing}: their start is blocked (another vehicle "
                "there, or two egos on the same lane within a car length)")
        self._configure(starts)

    def _configure(self, starts: Sequence[EgoStart]) -> None:
        """Remote control (no speed or lane-change model of SUMO's) and read-back subscriptions."""
        ls = self._ls
        for st in starts:
            ls.vehicle.setSpeedMode(st.ego_id, 0)
            ls.vehicle.setLaneChangeMode(st.ego_id, 0)
            ls.vehicle.subscribe(st.ego_id, [tc.VAR_POSITION3D, tc.VAR_ANGLE, tc.VAR_LANE_ID,
                                             tc.VAR_LANEPOSITION_LAT])
            self._egos.add(st.ego_id)

    def _start_on_lane(self, st: EgoStart, shape: np.ndarray) -> tuple[float, float]:
        """Distance of the start's front bumper from its lane `shape` and its arc length along it
        (kept per start pose: environments start many episodes at the same few poses)."""
        key = (st.lane_id, st.x_m, st.y_m, st.yaw_rad)
        if key not in self._starts:
            if len(self._starts) >= _MAX_STARTS_KEPT:
                self._starts.clear()
            body = self.config.body
            front = offset_along_heading(np.array([st.x_m, st.y_m]), np.array(st.yaw_rad),
                                         body.rear_axle_to_front_m - body.rear_axle_to_centre_m)
            dist, s, _ = project_to_polyline(front[None, :], shape)
            self._starts[key] = (float(dist[0]), float(s[0]))
        return self._starts[key]

    def _lane(self, lane_id: str) -> tuple[str, np.ndarray, float]:
        """A lane's edge, shape `(N, 2)` and length, read from SUMO once per session."""
        if lane_id not in self._lanes:
            ls = self._require_open()
            self._lanes[lane_id] = (ls.lane.getEdgeID(lane_id),
                                    np.asarray(ls.lane.getShape(lane_id), dtype=float)[:, :2],
                                    float(ls.lane.getLength(lane_id)))
        return self._lanes[lane_id]

    def move_egos(self, ego_ids: Sequence[str], rear_axle_xy_m: np.ndarray,
                  yaw_rad: np.ndarray) -> np.ndarray:
        """Place egos by rear-axle position `(B, 2)` and heading `(B,)` with moveToXY; applied
        at the next `step`.

        Returns `(B,)` bool: False where SUMO refused the move (the ego is then removed).
        """
        ls = self._require_open()
        rear = np.asarray(rear_axle_xy_m, dtype=float)
        yaw = np.asarray(yaw_rad, dtype=float)
        if rear.shape != (len(ego_ids), 2) or yaw.shape != (len(ego_ids),):
            raise ConfigError(f"rear_axle_xy_m must have shape ({len(ego_ids)}, 2) and yaw_rad "
                              f"({len(ego_ids)},), got {rear.shape} and {yaw.shape}")
        front = rear_axle_to_front_bumper(rear, yaw, self.config.body)
        angle = yaw_to_sumo_angle_deg(yaw)
        ok = np.ones(len(ego_ids), dtype=bool)
        move, thr = ls.vehicle.moveToXY, self.config.match_threshold_m
        for i, (ego, (x, y), a) in enumerate(zip(ego_ids, front.tolist(), angle.tolist())):
            try:
                move(ego, "", -1, x, y, a, 2, thr)
            except ls.TraCIException:
                ok[i] = False
                self.remove_ego(ego)
        return ok

    def read_egos(self, ego_ids: Sequence[str]) -> Readback:
        """SUMO's view of the egos after the last step."""
        ls = self._require_open()

        results = ls.vehicle.getAllSubscriptionResults()
        n = len(ego_ids)
        invalid = tc.INVALID_DOUBLE_VALUE
        angle_key, pos_key, lane_key, lat_key = (tc.VAR_ANGLE, tc.VAR_POSITION3D, tc.VAR_LANE_ID,
                                                 tc.VAR_LANEPOSITION_LAT)
        rows = [results.get(e) for e in ego_ids]
        # SUMO drops an arrived vehicle's results but keeps invalid ones for a vanished one
        flags = [r is not None and r[angle_key] > invalid for r in rows]
        every = n > 0 and all(flags)
        present = np.ones(n, dtype=bool) if every else np.array(flags, dtype=bool).reshape(n)
        if every:
            values = np.array([(*r[pos_key], r[angle_key], r[lat_key]) for r in rows], dtype=float)   # (B, 5)
            xyz, angle, lat = values[:, :3], values[:, 3], values[:, 4].copy()
            lanes = [r[lane_key] for r in rows]
        else:
            xyz = np.full((n, 3), np.nan)
            angle = np.full(n, np.nan)
            lat = np.full(n, np.nan)
            lanes = [""] * n
            for i in np.flatnonzero(present):
                r = rows[i]
                xyz[i], angle[i], lat[i], lanes[i] = r[pos_key], r[angle_key], r[lat_key], r[lane_key]
            for i in np.flatnonzero(~present):
                if ego_ids[i] in self._egos:
                    self._forget(ego_ids[i])
        if self._unseen:
            self._unseen.difference_update(ego_ids)
        lat[lat <= invalid] = np.nan
        collided = (np.fromiter((e in self._collisions for e in ego_ids), bool, n)
                    if self._collisions else np.zeros(n, dtype=bool))
        return Readback(present=present, xyz_m=xyz, angle_deg=angle, lane_ids=lanes, lane_offset_m=lat,
                        collided=collided)

    def _forget(self, ego_id: str) -> None:
        """Stop tracking an ego SUMO has dropped (or, added without a step, not inserted)."""
        self._egos.discard(ego_id)
        try:
            self._ls.vehicle.unsubscribe(ego_id)
            if ego_id in self._unseen:   # still waiting to depart: it must not enter later, unsteered
                self._ls.vehicle.remove(ego_id)
        except self._ls.TraCIException:
            pass  # already unknown to SUMO: nothing left to unsubscribe

    def remove_ego(self, ego_id: str) -> None:
        """Take an ego out of the simulation (no-op if SUMO already dropped it)."""
        ls = self._require_open()
        if ego_id in self._egos:   # on the road or waiting to depart (a dropped one is forgotten at read-back)
            self._egos.discard(ego_id)
            self._unseen.discard(ego_id)
            try:
                ls.vehicle.unsubscribe(ego_id)
                ls.vehicle.remove(ego_id)
            except ls.TraCIException:
                pass  # SUMO let it go since the last read-back

    @property
    def ego_ids(self) -> tuple[str, ...]:
        """Egos this session still simulates."""
        return tuple(sorted(self._egos))

    # -- background traffic ----------------------------------------------------------------------
    def traffic_boxes(self) -> np.ndarray:
        """Every vehicle but the egos as `(V, 5)` rows `[x_m, y_m, yaw_rad, length_m, width_m]`
        (vehicle centres, world frame): what an ego's camera can see of the traffic."""
        ls = self._require_open()
        ids = [v for v in ls.vehicle.getIDList() if v not in self._egos]
        if not ids:
            return np.zeros((0, 5))
        out = np.empty((len(ids), 5))
        for k, v in enumerate(ids):
            x, y = ls.vehicle.getPosition(v)          # front bumper centre
            yaw = float(sumo_angle_deg_to_yaw(ls.vehicle.getAngle(v)))
            length = float(ls.vehicle.getLength(v))
            out[k] = (x - 0.5 * length * math.cos(yaw), y - 0.5 * length * math.sin(yaw), yaw, length,
                      float(ls.vehicle.getWidth(v)))
        return out

    def add_stopped_vehicle(self, vehicle_id: str, route_edges: Sequence[str], lane_index: int,
                            position_m: float) -> None:
        """A background car standing still at `position_m` along the first route edge's lane
        `lane_index` (an obstacle; SUMO keeps it there); one SUMO step inserts it."""
        ls = self._require_open()
        if vehicle_id in self._egos or vehicle_id in ls.vehicle.getIDList():
            raise ConfigError(f"vehicle id {vehicle_id!r} is already in use")
        route_id = f"pml_route_{self._route_count}"
        self._route_count += 1
        ls.route.add(route_id, list(route_edges))
        ls.vehicle.add(vehicle_id, route_id, typeID=BACKGROUND_TYPE_ID, depart="now",
                       departLane=str(int(lane_index)), departPos=f"{position_m:.3f}", departSpeed="0")
        ls.vehicle.setSpeedMode(vehicle_id, 0)
        ls.vehicle.setSpeed(vehicle_id, 0.0)
        self.step()   # inserted at the next step
        if vehicle_id not in ls.vehicle.getIDList():
            raise SimulationError(f"SUMO did not insert {vehicle_id!r} at {position_m} m on lane "
                                  f"{lane_index} of {route_edges[0]!r}")
