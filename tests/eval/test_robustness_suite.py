"""The graded robustness suite: families scale monotonically in what they change, starts are
seeded, intervals are right, and curves and summaries come from the rows alone."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from pml_sumo.eval.agents import camera_moved_renderer, mask_renderer_for
from pml_sumo.eval.intervals import bootstrap_group_mean_interval, bootstrap_mean_interval, wilson_interval
from pml_sumo.eval.results import COLUMNS
from pml_sumo.eval.scenario import (
    ROBUSTNESS_FAMILIES,
    Matrix,
    Perturbation,
    Scenario,
    matrix_from_dict,
    robustness_perturbations,
    suite_defaults,
)
from pml_sumo.eval.tables import robustness_curves, robustness_summary

from pml_sumo.agents.base import make_agent
from pml_sumo.driving.dynamics import BicycleConfig, make_state
from pml_sumo.driving.interface import Observation
from pml_sumo.errors import ConfigError
from pml_sumo.scenario.perturb import PerturbedAgent, corrupt_mask, noise_generators
from pml_sumo.scenario.traffic import traffic_flows

PERTS = robustness_perturbations()


def family(name):
    return [p for p in PERTS if p.family == name]


def test_every_family_has_five_graded_severities():
    assert PERTS[0].name == "none" and len(PERTS) == 1 + 5 * len(ROBUSTNESS_FAMILIES)
    assert {"mask-flip", "mask-blur", "mask-drop", "mask-blobs", "steer-noise", "delay", "speed", "lane-width",
            "camera-height", "camera-pitch", "start-offset", "traffic"} == set(ROBUSTNESS_FAMILIES)
    for fam, (field, levels) in ROBUSTNESS_FAMILIES.items():
        ps = family(fam)
        assert [p.severity for p in ps] == [1, 2, 3, 4, 5] and ps[2].name == f"{fam}-3"
        base = getattr(Perturbation(), field)
        base = {"lane_width_m": 3.5}.get(field, base)   # the small towns' lanes (village 3.5 m)
        distance = [abs(getattr(p, field) - base) for p in ps]
        assert all(a < b for a, b in zip(distance, distance[1:])), fam
    with pytest.raises(ConfigError, match="unknown robustness families"):
        robustness_perturbations(["fog"])


def _road_mask(h=64, w=64):
    m = np.zeros((h, w), np.uint8)
    rows = np.arange(h)[:, None]
    cols = np.arange(w)[None, :]
    m[(np.abs(cols - w / 2) < 4 + rows * 0.4) & (rows > 20)] = 255
    return m


@pytest.mark.parametrize("fam", ["mask-flip", "mask-blur", "mask-drop", "mask-blobs"])
def test_mask_families_change_more_pixels_with_severity(fam):
    # blobs hide road: measured on a mask that is road everywhere, they hide more with each level
    clean = np.full((64, 64), 255, np.uint8) if fam == "mask-blobs" else _road_mask()
    changes, changed = [], []
    for p in family(fam):
        rng, _ = noise_generators(7, "episode")
        out = corrupt_mask(clean, p, rng)
        changes.append(np.abs(out.astype(float) - clean).mean())
        changed.append(out != clean)
    assert all(a < b for a, b in zip(changes, changes[1:])), (fam, changes)
    assert changes[0] > 0
    if fam != "mask-blur":   # for one generator state, each level changes the pixels of the last and more
        assert all(np.all(b[a]) for a, b in zip(changed, changed[1:]))


class Straight:
    needs_masks, ego_view, mask_size_px, markings = False, None, 64, False

    def reset(self, n):
        pass

    def act(self, obs):
        return np.zeros(obs.n_egos)


def test_steering_noise_grows_with_severity():
    obs = Observation(time_s=0.0, dt_s=0.1, states=np.zeros((1, 4)), z_m=np.zeros(1), progress_m=np.zeros(1),
                      deviation_m=np.zeros(1), active=np.ones(1, bool), tracks=(), bicycle=BicycleConfig())
    sizes = []
    for p in family("steer-noise"):
        agent = PerturbedAgent(Straight(), [p], [3], ["ep"])
        sizes.append(np.mean([abs(agent.act(obs)[0]) for _ in range(50)]))
    assert all(a < b for a, b in zip(sizes, sizes[1:]))


def test_camera_families_move_the_view_further_from_the_training_camera(village):
    agent = make_agent("pml")
    state = make_state(*village.variant("A", 0).start_xy_yaw[:2], village.variant("A", 0).start_xy_yaw[2], 8.0)
    trained = mask_renderer_for(agent, village)(state)[0].astype(float)
    for fam, key in (("camera-height", "camera_height_delta_m"), ("camera-pitch", "camera_pitch_delta_deg")):
        diffs = []
        for p in family(fam):
            kw = {"height_delta_m": p.camera_height_delta_m, "pitch_delta_deg": p.camera_pitch_delta_deg}
            moved = camera_moved_renderer(agent, village, **kw)(state)[0].astype(float)
            diffs.append(np.abs(moved - trained).mean())
        assert all(a < b for a, b in zip(diffs, diffs[1:])), (fam, diffs)


def test_traffic_and_start_families_scale():
    variant = type("V", (), {"edges": ("a", "b", "c")})()
    flows = [traffic_flows(variant, p.traffic_veh_h)[0].vehicles_per_hour for p in family("traffic")]
    assert flows == sorted(flows) and len(set(flows)) == 5
    offsets = [abs(Scenario("village", "B", 1, "mp", 3, p).start_errors()[0]) for p in family("start-offset")]
    assert all(a < b for a, b in zip(offsets, offsets[1:]))


def test_starts_are_seeded_reproducible_and_shared_by_agents():
    a = Scenario("village", "B", 1, "mp", seed=3)
    assert a.start_errors() == Scenario("village", "B", 1, "mp", seed=3).start_errors()
    assert a.start_errors() == Scenario("village", "B", 1, "pml", seed=3).start_errors()
    assert a.start_errors() != Scenario("village", "B", 2, "mp", seed=3).start_errors()
    assert a.start_errors() != Scenario("village", "B", 1, "mp", seed=4).start_errors()
    lat, head = a.start_errors()
    assert 0 < abs(lat) <= 0.5 and 0 < abs(head) <= math.radians(3)
    assert Scenario("village", "B", 1, "mp", seed=3, start="ideal").start_errors() == (0.0, 0.0)
    assert a.episode_id != Scenario("village", "B", 1, "mp", seed=3, start="ideal").episode_id
    with pytest.raises(ConfigError, match="start 'perfect'"):
        Scenario("village", "B", 1, "mp", start="perfect")


def test_robustness_suite_matrix_has_sixteen_episodes_per_condition():
    data = suite_defaults("robustness")
    m = matrix_from_dict({**data, "agents": ["mp"]})
    assert isinstance(m, Matrix) and m.tracks == ("B",)
    scen = m.scenarios()
    per = {}
    for s in scen:
        per[s.perturbation.name] = per.get(s.perturbation.name, 0) + 1
    assert len(per) == len(PERTS) and set(per.values()) == {16}
    m2 = matrix_from_dict({"towns": ["village"], "tracks": ["A"], "agents": ["mp"], "dynamics": ["kinematic", "single-track"]})
    assert {s.dynamics for s in m2.scenarios()} == {"kinematic", "single-track"}
    with pytest.raises(ConfigError, match="dynamics must list"):
        matrix_from_dict({"dynamics": ["tyres"]})


def test_wilson_and_bootstrap_intervals():
    lo, hi = wilson_interval(0, 10)
    assert lo == 0.0 and hi == pytest.approx(0.2775, abs=1e-4)
    lo, hi = wilson_interval(5, 10)
    assert (lo, hi) == pytest.approx((0.2366, 0.7634), abs=1e-4)
    assert wilson_interval(16, 16)[0] == pytest.approx(0.8063, abs=1e-4)
    assert all(math.isnan(v) for v in wilson_interval(0, 0))
    vals = np.random.default_rng(0).normal(1.0, 0.2, 40)
    ci = bootstrap_mean_interval(vals)
    assert ci == bootstrap_mean_interval(vals) and ci[0] < vals.mean() < ci[1]
    assert ci[1] - ci[0] == pytest.approx(2 * 1.96 * vals.std() / math.sqrt(40), rel=0.25)
    g = bootstrap_group_mean_interval([vals[:20], vals[20:] + 1.0])
    assert g[0] < (vals[:20].mean() + vals[20:].mean() + 1.0) / 2 < g[1]


def _row(i, agent, pert, success, dev):
    row = {c: "" for c in COLUMNS}
    row.update(episode_id=f"e{i}", suite="lane", town="village", track="B", track_kind="one_turn", lane=0,
               agent=agent, perturbation=pert.name, family=pert.family, severity=pert.severity,
               dynamics="kinematic", outcome="success" if success else "off_track", success=success,
               mean_deviation_m=dev, max_deviation_m=dev, lane_departure_s=0.0, steering_change_mean=0.0)
    return row


def test_curves_and_summary_from_rows():


    rows, i = [], 0
    flips = [Perturbation("none")] + family("mask-flip")
    # mp fails once at every severity >= 1 of 4 episodes; pml fails twice; pml's deviation is double
    for p in flips:
        for k in range(4):
            for agent, fails in (("mp", 1), ("pml", 2)):
                ok = p.severity == 0 or k >= fails
                rows.append(_row(i, agent, p, ok, 0.1 * (1 + p.severity) * (2 if agent == "pml" else 1)))
                i += 1
    df = pd.DataFrame(rows)
    curves = robustness_curves(df)
    assert set(curves["severity"]) == {0, 1, 2, 3, 4, 5} and len(curves) == 12
    pml1 = curves[(curves.agent == "pml") & (curves.severity == 1)].iloc[0]
    assert pml1.success_pct == 50.0 and pml1.success_lo_pct < 50.0 < pml1.success_hi_pct
    summary = robustness_summary(curves).set_index("agent")
    assert summary.loc["mp", "mean_success_pct"] == 75.0 and summary.loc["pml", "mean_success_pct"] == 50.0
    assert summary.loc["pml", "rel_error"] == pytest.approx(2.0) and summary.loc["mp", "rel_error"] == pytest.approx(1.0)
    assert summary.loc["pml", "rel_deviation"] == pytest.approx(2.0)


def test_a_network_draws_the_same_starts_and_noise_from_any_folder():
    """The suite's networks lie under each user's cache folder: their random starts and noise
    must not depend on it (the episode id, which names result files, still may)."""
    here = Scenario("/home/a/.cache/nets/random00_s0/random00_s0.net.xml", "B", 1, "mp", seed=3)
    there = Scenario("nets/random00_s0/random00_s0.net.xml", "B", 1, "mp", seed=3)
    other = Scenario("nets/random01_s1/random01_s1.net.xml", "B", 1, "mp", seed=3)
    assert here.start_errors() == there.start_errors() != other.start_errors()
    assert here.noise_key == there.noise_key != other.noise_key
    assert here.episode_id != there.episode_id
    assert Scenario("village", "B", 1, "mp", seed=3).noise_key != here.noise_key
