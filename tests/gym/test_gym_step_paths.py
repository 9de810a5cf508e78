"""The gym core's fast paths give what the general ones give: a fleet where every row drives (views,
whole-batch arrays; the single environment's case) against the same egos stepped as a subset of a
larger fleet (row selections), and inserting egos without a SUMO step of their own."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from pml_sumo.driving.dynamics import BicycleConfig
from pml_sumo.gym.config import config_from
from pml_sumo.gym.core import INSERTION_ARGS, GymFleet
from pml_sumo.gym.tasks import TaskSampler
from pml_sumo.sim.session import SessionConfig, SumoSession
from pml_sumo.views.ego_view import EgoView

STEPS = 40


def _tasks(sampler, n, tag):
    rng = np.random.default_rng(11)
    return [replace(sampler.draw(rng, "village").task, ego_id=f"{tag}{k}") for k in range(n)]


def _drive(sampler, view, tasks, steering):
    """Per step and row: state, progress, deviation and mask of the rows still driving."""
    town = sampler.towns["village"]
    with SumoSession(town.net_path, SessionConfig(extra_sumo_args=INSERTION_ARGS, ego_collisions=False)) as sess:
        fleet = GymFleet(sess, tasks, bicycle=BicycleConfig(), renderer=view.render)
        out = []
        for k in range(STEPS):
            fleet.sense()
            rows, ending = fleet.sensed
            masks = fleet.masks_of(rows)
            out.append({int(r): (fleet.batch.states[r].copy(), float(fleet.batch.progress_m[r]),
                                 float(fleet.deviation_m[r]), masks[i], bool(ending[i])) for i, r in enumerate(rows)})
            fleet.finish_ended()
            if not fleet.active.any():
                break
            fleet.advance(steering[k, :len(tasks)])
        return out


def test_every_row_path_equals_the_row_subset_path_and_a_single_ego():
    sampler = TaskSampler(config_from(track="A", start_offset_max_m=100.0))   # straight: small steering stays on
    view = EgoView(sampler.towns["village"], image_size_px=32)
    n = 3
    k = np.arange(STEPS)[:, None]
    steering = np.concatenate([0.03 * np.sin(0.2 * k + np.arange(n)), np.ones((STEPS, 1))], axis=1)  # the 4th: hard right
    alone = _drive(sampler, view, _tasks(sampler, n, "a"), steering)             # every row drives throughout
    mixed = _drive(sampler, view, _tasks(sampler, n + 1, "b"), steering)         # row 3 leaves the road early
    single = _drive(sampler, view, _tasks(sampler, 1, "c"), steering)            # the single environment's case
    assert any(3 not in step for step in mixed), "row 3 should have ended, leaving a subset of rows"
    assert len(alone) == STEPS and all(set(step) == set(range(n)) for step in alone[:-1])
    for a, m, s in zip(alone, mixed, single):
        for row in range(n):
            for x, y in zip(a[row], m[row]):
                np.testing.assert_array_equal(x, y)
        for x, y in zip(a[0], s[0]):
            np.testing.assert_array_equal(x, y)


def test_step_reward_is_its_formula_with_and_without_outcomes():
    from pml_sumo.driving.outcomes import Outcome, outcome_array
    from pml_sumo.gym.config import RewardConfig
    from pml_sumo.gym.reward import step_reward

    rng = np.random.default_rng(4)
    cfg = RewardConfig(steering_change_weight=0.3)
    n = 64
    progress = rng.uniform(-0.2, 1.0, n)
    dev = rng.uniform(0.0, 3.0, n)
    change = rng.uniform(0.0, 2.0, n)
    progress[:3], dev[3:6] = np.nan, np.nan
    progress[6], dev[6] = 0.0, 0.0   # a zero reward term
    progress[7], dev[8] = np.inf, -np.inf   # infinities count as the largest finite numbers, as nan_to_num has them
    for outcomes in ([Outcome.ONGOING] * n, [Outcome.SUCCESS, Outcome.OFF_TRACK, Outcome.TIMEOUT, Outcome.DROPPED] * 16):
        out = outcome_array((n,))
        out[:] = outcomes
        got = step_reward(progress, dev, change, out, speed_m_s=8.0, dt_s=0.1, max_deviation_m=2.0, config=cfg)
        p, d = np.nan_to_num(progress), np.nan_to_num(dev, nan=2.0)
        success = np.array([o is Outcome.SUCCESS for o in outcomes])
        failed = np.array([o in (Outcome.OFF_TRACK, Outcome.COLLISION, Outcome.DROPPED) for o in outcomes])
        with np.errstate(over="ignore"):
            want = (p / 0.8 - np.minimum(d / 2.0, 1.0) ** 2 - 0.3 * change) + 10.0 * success - 10.0 * failed
        np.testing.assert_array_equal(got, want)
