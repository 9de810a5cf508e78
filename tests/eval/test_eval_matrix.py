"""Scenario matrix, config files, perturbation specs, noise and batching (no SUMO runs)."""
from __future__ import annotations

import numpy as np
import pytest
from pml_sumo.eval.plan import MIN_START_GAP_M, plan_batches, start_xy
from pml_sumo.eval.scenario import (
    PRESET_PERTURBATIONS,
    Matrix,
    Perturbation,
    Scenario,
    load_matrix_config,
    matrix_from_dict,
    perturbation_from,
)
from support.paths import REPO_ROOT

from pml_sumo.driving.interface import AgentBase
from pml_sumo.errors import ConfigError, PmlSumoError
from pml_sumo.scenario.perturb import PerturbedAgent, corrupt_mask, noise_generators
from pml_sumo.scenario.town_cache import get_town


def test_config_file_expands_and_rejects_unknown_keys(tmp_path):
    cfg = tmp_path / "m.yaml"
    cfg.write_text("towns: [village]\ntracks: [A, B]\nlanes: [0, 2]\nagents: [mp]\n"
                   "seeds: [0, 1]\nperturbations: [none, 'fast:speed_kmh=60', "
                   "{name: noisy, steer_noise_std: 0.2}]\n")
    m = load_matrix_config(cfg)
    sc = m.scenarios()
    assert len(sc) == 2 * 2 * 1 * 2 * 3
    assert {s.perturbation.name for s in sc} == {"none", "fast", "noisy"}
    assert {s.perturbation.speed_kmh for s in sc if s.perturbation.name == "fast"} == {60.0}
    assert len({s.episode_id for s in sc}) == len(sc)
    cfg.write_text("towns: [village]\ntrack: [A]\n")
    with pytest.raises(ConfigError, match=r"unknown key\(s\) \['track'\].*valid keys"):
        load_matrix_config(cfg)
    m = matrix_from_dict({"towns": ["village"], "tracks": ["A"], "agents": ["oracle-pml"],
                          "agent_options": {"oracle-pml": {"candidates": [-0.5, 0.0, 0.5]}}})
    (first, *_rest) = m.scenarios()
    assert dict(first.agent_options) == {"candidates": (-0.5, 0.0, 0.5)}
    hash(first)      # option values are hashable, so scenarios can be grouped into sessions
    with pytest.raises(ConfigError, match="unknown perturbation key"):
        matrix_from_dict({"perturbations": [{"name": "x", "speed": 3}]})
    with pytest.raises(PmlSumoError, match=r"lane variant\(s\) \[7\] exist on none"):
        Matrix(towns=("village",), tracks=("A",), lanes=(7,), agents=("mp",)).scenarios()
    # a lane one town's track lacks but another's has: that cell is skipped, with a line
    lanes = {t: len(get_town(t).track("J").variants) for t in ("mountain", "highway")}
    assert lanes["highway"] > lanes["mountain"]
    extra = lanes["mountain"]
    with pytest.warns(UserWarning, match=f"skipping mountain track J lane {extra}"):
        mixed = Matrix(towns=("mountain", "highway"), tracks=("J",), lanes=(0, extra), agents=("mp",)).scenarios()
    assert sorted((s.town, s.lane) for s in mixed) == [("highway", 0), ("highway", extra), ("mountain", 0)]


def test_perturbation_specs_validate():
    assert perturbation_from("mask-flip") is PRESET_PERTURBATIONS["mask-flip"]
    p = perturbation_from("slow:speed_kmh=20,delay_s=0.1")
    assert (p.name, p.speed_kmh, p.delay_s) == ("slow", 20.0, 0.1)
    assert p.describe() == "speed_kmh=20, delay_s=0.1"
    with pytest.raises(ConfigError, match="unknown perturbation preset 'nope'"):
        perturbation_from("nope")
    with pytest.raises(ConfigError, match=r"mask_flip_prob must be in \[0, 1\], got 1.5"):
        Perturbation("bad", mask_flip_prob=1.5)


def test_episode_id_is_stable_and_covers_every_field():
    a = Scenario("village", "A", 0, "mp")
    assert a.episode_id == Scenario("village", "A", 0, "mp").episode_id
    assert a.episode_id.startswith("lane-village-A0-mp-s0-none-")
    changed = [Scenario("village", "A", 0, "mp", perturbation=Perturbation("none", speed_kmh=31)),
               Scenario("village", "A", 0, "mp", agent_options=(("k", 1),)),
               Scenario("village", "A", 0, "mp", step_length_s=0.05)]
    assert len({a.episode_id, *(c.episode_id for c in changed)}) == 4


def test_corl_suite_has_25_episodes_per_task_and_town():
    m = Matrix(lane_suite=False, corl2017=True, corl_towns=("village",), agents=("mp",))
    sc = m.scenarios()
    assert len(sc) == 2 * 25
    assert {s.suite for s in sc} == {"corl2017"}
    straight = [s for s in sc if s.track == "A"]
    assert sorted({s.lane for s in straight}) == [0, 1, 2, 3]
    assert max(s.start_offset_m for s in straight) == 30.0
    assert len({(s.lane, s.start_offset_m) for s in straight}) == 25


def test_mask_noise_is_seeded_and_does_what_it_says():
    mask = np.zeros((64, 64), np.uint8)
    mask[32:, 20:44] = 255
    pert = Perturbation("f", mask_flip_prob=0.1)
    a = corrupt_mask(mask, pert, noise_generators(3, "ep")[0])
    b = corrupt_mask(mask, pert, noise_generators(3, "ep")[0])
    assert np.array_equal(a, b) and a.dtype == np.uint8
    assert 0.07 < np.mean(a != mask) < 0.13
    dropped = corrupt_mask(mask, Perturbation("d", mask_drop_rows_prob=0.5),
                           noise_generators(0, "ep")[0])
    blank = (dropped == 0).all(axis=1) & (mask != 0).any(axis=1)
    assert 10 < blank.sum() < 30     # about half of the 32 road rows blanked
    blurred = corrupt_mask(mask, Perturbation("b", mask_blur_sigma_px=2.0), np.random.default_rng(0))
    assert 0 < blurred[40, 19] < 255   # the road edge is now grey


class _Const(AgentBase):
    needs_masks = False

    def reset(self, n):
        pass

    def act(self, obs):
        return np.zeros(len(obs.active))


class _Obs:
    def __init__(self, n):
        self.active = np.ones(n, bool)
        self.masks = None


def test_steering_noise_per_ego_independent_of_batch_mates():
    noisy, clean = Perturbation("n", steer_noise_std=0.2), Perturbation()
    alone = PerturbedAgent(_Const(), [noisy], [5], ["e1"])
    mixed = PerturbedAgent(_Const(), [clean, noisy, noisy], [0, 5, 5], ["e0", "e1", "e2"])
    s_alone = [alone.act(_Obs(1))[0] for _ in range(20)]
    s_mixed = [mixed.act(_Obs(3)) for _ in range(20)]
    assert np.allclose(s_alone, [s[1] for s in s_mixed])
    assert all(s[0] == 0.0 for s in s_mixed)
    assert not np.allclose([s[1] for s in s_mixed], [s[2] for s in s_mixed])


def test_batches_respect_start_gap_traffic_and_session_keys():
    lanes = Matrix(towns=("village",), tracks=("A", "B", "C"), agents=("mp",),
                   perturbations=(Perturbation(), PRESET_PERTURBATIONS["traffic"],
                                  PRESET_PERTURBATIONS["delay"]))
    work = [(s, 1) for s in lanes.scenarios()]
    batches = plan_batches(work, max_egos=16, n_workers=1)
    assert sorted(s.episode_id for b in batches for s in b.scenarios) == \
        sorted(s.episode_id for s, _ in work)
    for b in batches:
        assert len({s.perturbation.delay_s for s in b.scenarios}) == 1
        if any(s.perturbation.traffic_veh_h for s in b.scenarios):
            assert len(b.scenarios) == 1
        pts = [start_xy(s) for s in b.scenarios]
        for i in range(len(pts)):
            for j in range(i):
                assert np.hypot(*(pts[i] - pts[j])) >= MIN_START_GAP_M
    # B0 and C0 start at the same point: never in one session
    assert any(len(b.scenarios) > 1 for b in batches)


def test_default_agents_skip_the_unavailable_explicit_ones_fail():
    from pml_sumo.eval.agents import available_agents

    from pml_sumo.scenario.town_cache import get_town

    town = get_town("village")
    with pytest.warns(UserWarning, match="'no-such-agent' is not registered"):
        assert available_agents(["mp", "no-such-agent"], town, explicit=False) == ["mp"]
    with pytest.raises(ConfigError, match="unknown agent 'no-such-agent'; registered agents: .*mp"):
        available_agents(["mp", "no-such-agent"], town, explicit=True)
    with pytest.warns(UserWarning, match="'mp' cannot be built"):
        assert available_agents(["mp"], town, explicit=False, options={"mp": {"bogus": 1}}) == []


def test_cli_reports_a_bad_config_and_a_bad_perturbation(tmp_path, capsys):
    from pml_sumo.cli import main

    cfg = tmp_path / "bad.yaml"
    cfg.write_text("towns: [village]\nspeeds: [30]\n")
    assert main(["evaluate", "--config", str(cfg), "--out", str(tmp_path / "o")]) == 2
    assert "unknown key(s) ['speeds']" in capsys.readouterr().err
    assert main(["evaluate", "--town", "village", "--perturbation", "fast:speed_kmh=900",
                 "--out", str(tmp_path / "o")]) == 2
    assert "speed_kmh must be in [1, 130], got 900" in capsys.readouterr().err


def test_the_example_config_parses():

    m = load_matrix_config(REPO_ROOT / "eval" / "matrix_example.yaml")
    assert m.corl2017 and m.lanes is None and len(m.perturbations) == 6
    assert dict(m.options_for("oracle-pml")) == {"horizon_steps": 4}


def test_lane_width_copy_is_a_town_with_narrower_lanes(tmp_path):
    from pml_sumo.scenario.town_cache import build_lane_width_copy, lane_width_of
    from pml_sumo.towns.town import load_town

    village = load_town("village")
    net = build_lane_width_copy(village, 3.0, folder=tmp_path)
    narrow = load_town(net)
    assert narrow.name == "village_w3"
    for track in ("A", "B"):
        v = narrow.variant(track, 1)
        assert lane_width_of(narrow, v) == pytest.approx(3.0)
        assert lane_width_of(village, village.variant(track, 1)) == pytest.approx(3.5)
        assert v.length_m == pytest.approx(village.variant(track, 1).length_m, rel=0.05)
    assert build_lane_width_copy(village, 3.0, folder=tmp_path) == net     # built once
