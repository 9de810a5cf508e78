"""The driving core of the environments: one SUMO session and one `EgoFleet` of `B` rows.

Both environments step egos through `pml_sumo.driving.stepper.EgoFleet` (the same core as
`run_egos` and the evaluation): `advance` (dynamics, `moveToXY`, one SUMO step), `sense`
(projection, outcome rules), `observation` (masks), `restart` (a new episode in a finished row).
This module adds what a learner needs on top: episodes drawn from a generator, the reward, the
per-row step output and perturbations (steering and mask noise). SUMO runs with
`--insertion-checks none`, so an ego starts even where another one drives; a new episode's ego
gets no SUMO step of its own (`GymFleet.INSERT_AT_ONCE`): SUMO inserts it at the next step, where
its first `moveToXY` places it, so the other egos and the traffic are not stepped for a restart.

Egos of one session never collide with each other (`SessionConfig(ego_collisions=False)`), so rows
are independent episodes; SUMO background traffic (single environment only) does collide.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from pml_sumo.driving.dynamics import BicycleConfig
from pml_sumo.driving.interface import Observation, command_index, navigator_commands
from pml_sumo.driving.outcomes import Outcome
from pml_sumo.driving.stepper import EgoFleet, _track_info
from pml_sumo.errors import ConfigError, SimulationError
from pml_sumo.gym.config import LaneKeepingConfig
from pml_sumo.gym.reward import step_reward
from pml_sumo.gym.spaces import steering_from
from pml_sumo.gym.tasks import Episode, TaskSampler
from pml_sumo.scenario.perturb import corrupt_mask
from pml_sumo.scenario.traffic import traffic_flows
from pml_sumo.sim.session import SessionConfig, SumoSession
from pml_sumo.views.ego_view import EgoView

TERMINAL = (Outcome.SUCCESS, Outcome.OFF_TRACK, Outcome.COLLISION, Outcome.DROPPED)
# egos may start on (or just behind) another: SUMO's insertion checks would refuse them
INSERTION_ARGS = ("--insertion-checks", "none")

_holder: LaneKeepingCore | None = None  # the core whose SUMO session is open in this process


class GymFleet(EgoFleet):
    """An `EgoFleet` that restarts several finished rows at once and inserts new egos without a SUMO
    step of their own (SUMO inserts them at the next step, where their first move places them)."""

    INSERT_AT_ONCE = False

    def restart_rows(self, rows: np.ndarray, tasks: list[Any]) -> None:
        """`EgoFleet.restart` for many rows: one tracker update instead of one each (autoreset of a
        64-ego batch ends several rows in most steps)."""
        rows = np.asarray(rows, dtype=np.intp)
        if len(rows) == 1:
            self.restart(int(rows[0]), tasks[0])
            return
        tracks = list(self.tracks)
        for row, task in zip(rows.tolist(), tasks):
            if self.active[row]:
                raise ConfigError(f"row {row} (ego {self.ids[row]!r}) is still driving; only a finished row restarts")
            self._assign_task(row, task)
            self.ids[row] = task.ego_id
            self.end_xy_m[row] = task.path.end_xy_m
            self.tally.clear(row)
            tracks[row] = _track_info(task)
        self.tracks = tuple(tracks)
        self.batch.respawn(rows, [t.path for t in tasks], np.zeros((len(rows), 4)), np.zeros(len(rows)))
        self.lengths_m = self.batch.tracker.lengths_m
        self.tally.start_step[rows] = self.step_index
        self.active[rows] = True
        self._place(rows)


@dataclass
class StepOutput:
    """One step of every row: masks `(B, H, W)` uint8 and `(B,)` arrays; `ended`: rows that ended."""

    masks: np.ndarray
    reward: np.ndarray
    terminated: np.ndarray
    truncated: np.ndarray
    ended: np.ndarray


class LaneKeepingCore:
    """`n_rows` egos of one configuration in one SUMO session (one town at a time)."""

    def __init__(self, config: LaneKeepingConfig, n_rows: int = 1) -> None:
        if not (isinstance(n_rows, int) and 1 <= n_rows <= 4096):
            raise ConfigError(f"the number of egos must be an int in 1..4096, got {n_rows!r}")
        if config.perturbation.traffic_veh_h > 0 and n_rows > 1:
            raise ConfigError("background traffic (traffic_veh_h > 0) needs the single environment: "
                              "the vector env's egos share one session")
        self.config = config
        self.n = n_rows
        self.sampler = TaskSampler(config)
        self.bicycle = BicycleConfig(delay_s=config.perturbation.delay_s)
        self.bicycle.delay_steps(config.step_length_s)  # a delay that is no whole number of steps fails now
        self.session: Any = None
        self._session_key: tuple[Any, ...] | None = None
        self._views: dict[str, EgoView] = {}
        self.fleet: GymFleet | None = None
        self.taken_over = False
        self.town: str | None = None
        self.episodes: list[Episode | None] = [None] * n_rows
        self._episode_info: dict[str, np.ndarray] | None = None   # per-episode info arrays; None when rows changed
        h = w = config.observation.image_size_px
        self.masks = np.zeros((n_rows, h, w), dtype=np.uint8)
        self.last_steering = np.zeros(n_rows)
        self.deviation_m = np.zeros(n_rows)
        self.step_progress_m = np.zeros(n_rows)

    # -- views and session -----------------------------------------------------------------------
    def view(self, town: str | None = None) -> EgoView:
        """The observation format's ego view of `town` (default: the current one), built once."""
        name = town or self.town
        if name is None:
            raise ConfigError("no town yet: reset the environment first")
        if name not in self._views:
            self._views[name] = self.config.observation.make_view(self.sampler.towns[name])
        return self._views[name]

    def _open(self, town: str, episode: Episode, rng: np.random.Generator) -> None:
        """Have a session of `town` open (a new one with traffic: its flows follow the episode)."""
        p = self.config.perturbation
        flows = traffic_flows(episode.variant, p.traffic_veh_h) if p.traffic_veh_h > 0 else ()
        seed = int(rng.integers(2**31 - 1)) if flows else 0
        key = (town, flows, seed)
        if self.session is not None and key == self._session_key:
            return
        self.close()
        global _holder
        other = _holder
        if other is not None and other is not self:
            other.close()  # libsumo runs one simulation per process: the latest reset takes it over
            other.taken_over = True
        sc = SessionConfig(step_length_s=self.config.step_length_s, seed=seed, flows=flows,
                           extra_sumo_args=INSERTION_ARGS, ego_collisions=False)
        session = SumoSession(self.sampler.towns[town].net_path, sc)
        session.start()
        self.session, self._session_key, self.town = session, key, town
        self.taken_over = False
        _holder = self

    def close(self) -> None:
        global _holder
        if self.session is not None:
            self.session.close()
        if _holder is self:
            _holder = None
        self.session, self._session_key, self.fleet = None, None, None

    # -- episodes ---------------------------------------------------------------------------------
    def reset_all(self, rng: np.random.Generator) -> np.ndarray:
        """Every row starts a new episode (one town drawn for all); returns masks `(B, H, W)`."""
        town = self.sampler.draw_town(rng)
        episodes = [self.sampler.draw(rng, town) for _ in range(self.n)]
        if self.fleet is not None and self.session is not None:
            for ego, active in zip(self.fleet.ids, self.fleet.active):
                if active:
                    self.session.remove_ego(ego)
        old = self.fleet
        self._open(town, episodes[0], rng)
        tasks = [e.task for e in episodes]
        if old is not None and self.fleet is old:   # the same session: its fleet starts every row anew
            old.active[:] = False
            old.restart_rows(np.arange(self.n), tasks)
        else:   # the previous fleet's tracker has this sampler's paths packed already
            tracker = old.batch.tracker if old is not None else None
            self.fleet = GymFleet(self.session, tasks, bicycle=self.bicycle, rules=self.config.rules,
                                  renderer=self.view().render, tracker=tracker)
        self.episodes = list(episodes)
        self._episode_info = None
        self.fleet.sense()
        live, ending = self.fleet.sensed
        live = live[~ending]
        h, w = self.masks.shape[1:]
        masks = np.zeros((self.n, h, w), dtype=np.uint8)
        if len(live):
            masks[live] = self.fleet.masks_of(live)
        self.deviation_m = np.nan_to_num(self.fleet.deviation_m)
        self.step_progress_m[:] = 0.0
        self.last_steering[:] = 0.0
        self.masks = self._perturbed(masks, rng)
        return self.masks

    def restart(self, rows: np.ndarray, rng: np.random.Generator) -> None:
        """Finished `rows` start new episodes in the same session (their masks are updated)."""
        fleet = self._fleet()
        if len(rows):
            rows = np.asarray(rows)
            episodes = [self.sampler.draw(rng, self.town) for _ in rows]
            fleet.restart_rows(rows, [e.task for e in episodes])
            for row, ep in zip(rows, episodes):
                self.episodes[row] = ep
            self._episode_info = None
            self.masks[rows] = self._perturbed(self.view().render(fleet.batch.states[rows]), rng)
            self.deviation_m[rows] = 0.0
            self.step_progress_m[rows] = 0.0
            self.last_steering[rows] = 0.0

    def _fleet(self) -> GymFleet:
        if self.taken_over:
            raise SimulationError("another pml_sumo environment in this process has reset since and taken over "
                                  "its SUMO session (libsumo runs one simulation per process): reset this one "
                                  "again, or run environments in separate processes (AsyncVectorEnv)")
        if self.fleet is None:
            raise ConfigError("the environment must be reset before it is stepped")
        return self.fleet

    def _perturbed(self, masks: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Masks `(K, H, W)` with the perturbation's mask noise (drawn from `rng`)."""
        p = self.config.perturbation
        if not p.has_mask_noise or len(masks) == 0:
            return masks
        return np.stack([corrupt_mask(m, p, rng) for m in masks])

    # -- one step ---------------------------------------------------------------------------------
    def step(self, steering: np.ndarray, rng: np.random.Generator, *, checked: bool = False) -> StepOutput:
        """Move every active row with `steering` `(B,)` in [-1, 1]; rows already finished are left.
        checked: `steering` comes from `steering_from` already (not checked again)."""
        fleet = self._fleet()
        if not checked:
            steering = steering_from(steering, self.n)
        was_active = fleet.active.copy()
        every = bool(was_active.all())
        p = self.config.perturbation
        applied = steering
        if p.steer_noise_std > 0.0:
            applied = np.clip(applied + rng.normal(0.0, p.steer_noise_std, self.n), -1.0, 1.0)
        before_m = fleet.batch.progress_m.copy()
        fleet.advance(applied)
        ended = fleet.sense()
        moved, ending = fleet.sensed   # the rows that were driving (all sensed), and which of them ended
        if len(moved):   # one render call for the rows driving on and those that ended
            rendered = fleet.masks_of(moved)
            if p.has_mask_noise:   # noise drawn for the rows driving on first, then for those that ended
                self.masks[moved[~ending]] = self._perturbed(rendered[~ending], rng)
                self.masks[ended] = self._perturbed(rendered[ending], rng)
            elif every:
                self.masks[:] = rendered
            else:
                self.masks[moved] = rendered
        if every:   # every row moved: whole arrays, no row selections (the same values)
            np.subtract(fleet.batch.progress_m, before_m, out=self.step_progress_m)
            self.deviation_m[:] = fleet.deviation_m
        else:
            self.step_progress_m[:] = 0.0
            self.step_progress_m[moved] = fleet.batch.progress_m[moved] - before_m[moved]
            self.deviation_m[moved] = fleet.deviation_m[moved]
        if every:
            outcome = fleet.tally.outcome
            change = np.abs(steering - self.last_steering)
            self.last_steering = steering
        else:
            outcome = np.where(was_active, fleet.tally.outcome, Outcome.ONGOING)
            change = np.where(was_active, np.abs(steering - self.last_steering), 0.0)
            self.last_steering = np.where(was_active, steering, self.last_steering)
        reward = step_reward(self.step_progress_m, self.deviation_m, change, outcome,
                             speed_m_s=self.config.speed_m_s, dt_s=self.config.step_length_s,
                             max_deviation_m=self.config.rules.max_deviation_m, config=self.config.reward)
        if not every:
            reward[~was_active] = 0.0
        terminated = np.zeros(self.n, dtype=bool)
        truncated = np.zeros(self.n, dtype=bool)
        for row in ended.tolist():
            terminated[row] = outcome[row] in TERMINAL
            truncated[row] = not terminated[row]
        fleet.finish_ended()
        return StepOutput(masks=self.masks, reward=reward, terminated=terminated, truncated=truncated,
                          ended=ended)

    # -- what the rows report ---------------------------------------------------------------------
    def row_info(self, row: int) -> dict[str, Any]:
        """The info of one row: deviation, progress, outcome and where it drives."""
        fleet, ep = self._fleet(), self.episodes[row]
        assert ep is not None
        outcome = fleet.tally.outcome[row]
        return {"deviation_m": float(self.deviation_m[row]), "progress_m": float(fleet.batch.progress_m[row]),
                "outcome": outcome.value, "is_success": outcome == Outcome.SUCCESS,
                "reason": fleet.tally.reason[row], "elapsed_s": float(fleet.elapsed_s[row]),
                "length_m": float(fleet.lengths_m[row]), "town": ep.town, "track": ep.track, "lane": ep.lane,
                "start_offset_m": ep.start_offset_m}

    def info_arrays(self) -> dict[str, np.ndarray]:
        """`row_info` of every row as `(B,)` arrays."""
        fleet = self._fleet()
        if self._episode_info is None:
            eps = self.episodes
            self._episode_info = {"town": np.array([e.town for e in eps], dtype=object),
                                  "track": np.array([e.track for e in eps], dtype=object),
                                  "lane": np.array([e.lane for e in eps], dtype=np.int64),
                                  "start_offset_m": np.array([e.start_offset_m for e in eps], dtype=float)}
        outcome = np.array([o.value for o in fleet.tally.outcome], dtype=object)
        return {"deviation_m": self.deviation_m.copy(), "progress_m": fleet.batch.progress_m.copy(),
                "outcome": outcome, "is_success": outcome == Outcome.SUCCESS.value,
                "reason": np.array(fleet.tally.reason, dtype=object), "elapsed_s": fleet.elapsed_s.astype(float),
                "length_m": np.asarray(fleet.lengths_m, dtype=float).copy(),
                **{k: v.copy() for k, v in self._episode_info.items()}}

    def speeds_m_s(self) -> np.ndarray:
        return self._fleet().batch.states[:, 3].copy()

    def commands(self) -> np.ndarray:
        """The navigator's command per row now (`navigator_commands`), as observation integers."""
        fleet = self._fleet()
        return np.array([command_index(c) for c in navigator_commands(fleet.tracks, fleet.batch.progress_m)],
                        dtype=np.int64)

    def agent_observation(self) -> Observation:
        """The driver's `Observation` of every row now (no masks): what an `Agent` acts on."""
        fleet = self._fleet()
        return fleet.batch.observation(float(fleet.step_index * fleet.batch.dt_s), self.deviation_m.copy(),
                                       fleet.tracks, z_m=fleet.tally.z_m.copy(), active=fleet.active.copy(),
                                       snapshot=True)
