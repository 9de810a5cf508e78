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
