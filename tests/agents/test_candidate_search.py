"""The planner's ladder search over covert actions: which candidates it imagines, what it finds."""
from __future__ import annotations

import numpy as np
import pytest
import torch
from support.planner_fixtures import FunctionImaginer
from support.planner_fixtures import straight_obs as _obs

from pml_sumo.agents.candidate_search import coarse_indices, ladder_scores
from pml_sumo.agents.pml import FINE_CANDIDATES, CovertActionPlanner, LearnedImaginer, PlannerConfig
from pml_sumo.errors import ConfigError
from pml_sumo.models.forward import ForwardModel, ForwardModelConfig


def test_coarse_rung_is_symmetric_about_the_middle_and_keeps_both_ends():
    assert coarse_indices(21, 4).tolist() == [0, 2, 6, 10, 14, 18, 20]
    assert coarse_indices(21, 2).tolist() == list(range(0, 21, 2))
    assert coarse_indices(11, 8).tolist() == [0, 5, 10]


@pytest.mark.parametrize("stride", [2, 4, 8])
def test_ladder_finds_the_minimum_of_single_dip_scores_with_about_half_the_futures(stride):
    """Per ego a V-shaped score with its minimum anywhere (ends included): the ladder's best is
    the exhaustive best, and it imagines 11 of 21 futures per ego with stride 4."""
    n, minima = 21, np.arange(21)
    truth = np.abs(np.arange(n)[None, :] - minima[:, None]).astype(np.float32) + 0.1 * minima[:, None]
    calls = []

    def score(index):
        calls.append(index.shape[1])
        return truth[np.arange(len(minima))[:, None], index]

    scores = ladder_scores(score, len(minima), n, stride)
    assert (scores.argmin(axis=1) == minima).all()
    seen = np.isfinite(scores)
    np.testing.assert_allclose(scores[seen], truth[seen], rtol=1e-6)  # what was imagined is scored as is
    if stride == 4:
        assert calls == [7, 2, 2] and sum(calls) == 11


def test_ladder_can_miss_a_narrow_dip_between_coarse_candidates():
    """Not a proof of equality: a minimum that only one unscored candidate reveals is missed."""
    truth = np.full((1, 21), 1.0, np.float32)
    truth[0, 4] = 0.0                                                 # between coarse 2 and 6
    truth[0, 10] = 0.5                                                # a wide second dip
    scores = ladder_scores(lambda idx: truth[np.zeros_like(idx), idx], 1, 21, 4)
    assert scores.argmin() == 10 and np.isinf(scores[0, 4])


def test_bad_ladder_settings_are_rejected():
    with pytest.raises(ConfigError, match="power of two"):
        PlannerConfig(search="ladder", search_stride=3)
    with pytest.raises(ConfigError, match="ascending"):
        PlannerConfig(search="ladder", candidates=(0.5, 0.0, -0.5))
    with pytest.raises(ConfigError, match="search 'binary'"):
        PlannerConfig(search="binary")
    pref = np.zeros((16, 16), np.uint8)
    with pytest.raises(ConfigError, match="imagine_encoded"):
        CovertActionPlanner(FunctionImaginer(lambda o, c: None), {0: pref}, config=PlannerConfig(search="ladder"))


@pytest.mark.parametrize("k", [4, 13, 17])
def test_learned_ladder_decision_scores_its_futures_as_the_full_search_does(k):
    """With a forward model and ego 0's own imagined future under candidate k as preference:
    both searches choose candidate k for ego 0 and agree for the others; per-ego candidate subsets
    decode the same futures as the full set; unimagined candidates score +inf, show blank frames."""
    torch.manual_seed(0)
    model = ForwardModel(ForwardModelConfig(image_size_px=32, width=0.25)).eval()
    model.head.weight.data *= 20.0
    imaginer = LearnedImaginer(model, precision="fp32")
    rng = np.random.default_rng(0)
    obs = _obs(3, (32, 32))
    obs.masks[:] = (rng.random((3, 32, 32)) > 0.5) * 255
    pref = (imaginer(obs, np.array(FINE_CANDIDATES, np.float32))[0, k] * 255).round().astype(np.uint8)
    full = CovertActionPlanner(imaginer, {0: pref}, config=PlannerConfig(candidates="fine"))
    ladder = CovertActionPlanner(imaginer, {0: pref}, config=PlannerConfig(candidates="fine", search="ladder"))
    chosen_full, chosen_ladder = full.act(obs), ladder.act(obs)
    assert chosen_full[0] == chosen_ladder[0] == pytest.approx(FINE_CANDIDATES[k])
    np.testing.assert_array_equal(chosen_ladder, chosen_full)
    seen = np.isfinite(ladder.last.scores)
    assert 7 <= seen.sum(axis=1).min() and seen.sum(axis=1).max() <= 11
    np.testing.assert_allclose(ladder.last.scores[seen], full.last.scores[seen], atol=1e-5)
    assert (ladder.last.imagined[~seen] == 0).all()
    assert np.abs(ladder.last.imagined[seen].astype(int) - full.last.imagined[seen]).max() <= 1


def test_ladder_size_counts_the_futures_of_every_rung():
    from pml_sumo.agents.candidate_search import ladder_size

    assert ladder_size(21, 4) == 11 and ladder_size(21, 2) == 13 and ladder_size(21, 8) == 11


def test_a_ladder_without_ends_still_reaches_them_from_a_coarse_neighbour():
    from pml_sumo.agents.candidate_search import ladder_size

    assert coarse_indices(21, 4, ends=False).tolist() == [2, 6, 10, 14, 18] and ladder_size(21, 4, False) == 9
    for end in (0, 20):
        truth = np.abs(np.arange(21) - end)[None].astype(np.float32)
        scores = ladder_scores(lambda idx, t=truth: t[np.zeros_like(idx), idx], 1, 21, 4, ends=False)
        assert scores.argmin() == end and np.isfinite(scores).sum() <= 9


def test_refining_keeps_the_best_candidate_where_a_neighbour_was_not_imagined():
    from pml_sumo.agents.pml import refine_minimum

    cands = np.linspace(-1, 1, 5)
    scores = np.array([[np.inf, 0.5, 0.1, np.inf, 0.9], [0.9, 0.5, 0.1, 0.2, 0.9]], np.float32)
    out = refine_minimum(cands, scores, scores.argmin(axis=1))
    assert out[0] == cands[2] and np.isfinite(out).all() and cands[2] < out[1] < cands[3]


def test_window_indices_centre_on_the_previous_choice_and_shift_inside_at_the_ends():
    from pml_sumo.agents.candidate_search import window_indices
    idx = window_indices(np.array([10, 0, 20, 2, 17]), 21, 4)
    assert idx.shape == (5, 9)
    np.testing.assert_array_equal(idx[0], np.arange(6, 15))
    np.testing.assert_array_equal(idx[1], np.arange(0, 9))
    np.testing.assert_array_equal(idx[2], np.arange(12, 21))
    np.testing.assert_array_equal(idx[3], np.arange(0, 9))
    np.testing.assert_array_equal(idx[4], np.arange(12, 21))
    with pytest.raises(ConfigError, match="search_window"):
        PlannerConfig(search="window", search_window=11)
    with pytest.raises(ConfigError, match="ascending"):
        PlannerConfig(search="window", search_window=1, candidates=(0.5, 0.0, -0.5))


def test_window_search_follows_the_best_candidate_over_decisions():
    """Ego 0's preference is its own future under candidate 19: the window (half 3) starts at the
    middle, cannot see 19 at first, walks towards it by up to 3 candidates a decision and then
    holds it; the window's scores equal the full search's on the candidates it imagined."""
    torch.manual_seed(0)
    model = ForwardModel(ForwardModelConfig(image_size_px=32, width=0.25)).eval()
    model.head.weight.data *= 20.0
    imaginer = LearnedImaginer(model, precision="fp32")
    rng = np.random.default_rng(1)
    obs = _obs(2, (32, 32))
    obs.masks[:] = (rng.random((2, 32, 32)) > 0.5) * 255
    cands = np.array(FINE_CANDIDATES, np.float32)
    pref = (imaginer(obs, cands)[0, 19] * 255).round().astype(np.uint8)
    full = CovertActionPlanner(imaginer, {0: pref}, config=PlannerConfig(candidates="fine"))
    window = CovertActionPlanner(imaginer, {0: pref}, config=PlannerConfig(candidates="fine", search="window",
                                                                           search_window=3))
    window.reset(2)
    full.act(obs)
    picks = []
    for _ in range(5):
        picks.append(int(np.argmin(np.abs(cands - window.act(obs)[0]))))
        seen = np.isfinite(window.last.scores)
        assert (seen.sum(axis=1) == 7).all()
        np.testing.assert_allclose(window.last.scores[seen], full.last.scores[seen], atol=1e-5)
    assert picks[0] <= 13 and picks == sorted(picks) and picks[-1] == 19


def test_decision_video_draws_scores_a_window_search_left_unimagined(tmp_path):
    """Unimagined candidates score +inf; the decision video draws bars for the others only."""
    from pml_sumo.plots.decision_video import _bars

    scores = np.full(21, np.inf, np.float32)
    scores[6:15] = np.linspace(0.2, 0.6, 9)
    img = _bars(scores, np.array(FINE_CANDIDATES, np.float32), FINE_CANDIDATES[6], 192)
    assert img.shape == (192, 192, 3) and (img != 255).any()
    assert _bars(np.full(21, np.inf, np.float32), np.array(FINE_CANDIDATES), 0.0, 64).shape == (64, 64, 3)
