"""Distillation at more steering values than the demonstrated one: the student's futures pair each
mask with each extra value as the teacher's `imagine` does, and matching them teaches the student
the teacher's response to steering values the data never showed."""
from __future__ import annotations

import numpy as np
import pytest
import torch
from support.cli_checks import run_cli

from pml_sumo.errors import ConfigError
from pml_sumo.models.forward import ForwardModel, ForwardModelConfig
from pml_sumo.models.loading import load_forward_model
from pml_sumo.training.train_forward import TrainConfig, _decode_each, _distill_loss, _extra_steering

TINY = ForwardModelConfig(image_size_px=32, width=0.25)


def _masks(n: int, seed: int) -> torch.Tensor:
    """n road-like masks: a band whose centre and slope differ per mask."""
    rng = np.random.default_rng(seed)
    rows, cols = np.mgrid[0:32, 0:32]
    out = np.zeros((n, 1, 32, 32), np.float32)
    for i in range(n):
        centre = 16 + rng.uniform(-6, 6) + rng.uniform(-0.4, 0.4) * (31 - rows)
        out[i, 0] = np.abs(cols - centre) < rng.uniform(4, 8)
    return torch.from_numpy(out)


def test_extra_futures_pair_each_mask_with_its_values_like_imagine():
    torch.manual_seed(0)
    model = ForwardModel(TINY).eval()
    obs = _masks(3, 0)
    values = torch.tensor([-0.7, 0.1, 0.9])
    with torch.no_grad():
        each = _decode_each(model, model.encode(obs), values.expand(3, 3)).reshape(3, 3, 32, 32)
        imagined = model.imagine(obs, values)
    assert torch.allclose(each, imagined, atol=1e-6)
    assert _decode_each(model, model.encode(obs), None) is None


def test_extra_steering_values_uniform_for_the_batch_and_near_each_demonstration():
    demonstrated = torch.tensor([-0.9, 0.0, 0.95, 0.3])
    cfg = TrainConfig(distill_from="t", distill_weight=0.5, distill_candidates=6, distill_near=0.5)
    extra = _extra_steering(np.random.default_rng(1), demonstrated, cfg)
    assert extra.shape == (4, 6) and float(extra.abs().max()) <= 1.0
    uniform, near = extra[:, :3], extra[:, 3:]
    assert torch.equal(uniform, uniform[:1].expand(4, 3)) and len(set(uniform[0].tolist())) == 3
    assert float((near - demonstrated[:, None]).abs().max()) <= 0.2 + 1e-6
    assert len(set(near.flatten().tolist())) == 12
    assert _extra_steering(np.random.default_rng(1), demonstrated, TrainConfig()) is None
    with pytest.raises(ConfigError, match="distill_near=1.5"):
        TrainConfig(distill_from="t", distill_weight=0.5, distill_candidates=2, distill_near=1.5)


class ShiftingTeacher:
    """A teacher whose future is the mask moved sideways by 8 px per unit of steering: a strong,
    known response to steering (its 'features' are the mask itself)."""

    def encode(self, obs: torch.Tensor) -> torch.Tensor:
        return obs

    def decode(self, features: torch.Tensor, steering: torch.Tensor) -> torch.Tensor:
        return torch.stack([torch.roll(o, int(round(8 * float(s))), dims=-1) for o, s in zip(features, steering)])

    def imagine(self, obs: torch.Tensor, candidates: torch.Tensor) -> torch.Tensor:
        k = len(candidates)
        return self.decode(obs.repeat_interleave(k, 0), candidates.repeat(len(obs))).reshape(len(obs), k, *obs.shape[-2:])


def _teacher_error_at(student: ForwardModel, teacher: ShiftingTeacher, obs: torch.Tensor,
                      steering: float) -> float:
    with torch.no_grad():
        s = torch.tensor([steering])
        return float((student.eval().imagine(obs, s) - teacher.imagine(obs, s)).abs().mean())


def _distilled(n_extra: int) -> tuple[ForwardModel, ShiftingTeacher, torch.Tensor]:
    """A student trained only on the teacher's futures (weight 1), demonstrations all at steering 0."""
    teacher = ShiftingTeacher()
    torch.manual_seed(2)
    student = ForwardModel(TINY)
    cfg = TrainConfig(distill_from="teacher", distill_weight=1.0, distill_candidates=n_extra, distill_near=0.25)
    opt = torch.optim.Adam(student.parameters(), lr=3e-3)
    obs, zero = _masks(16, 3), torch.zeros(16)
    rng = np.random.default_rng(4)
    for _ in range(80):
        student.train()
        extra = _extra_steering(rng, zero, cfg)
        features = student.encode(obs)
        loss = _distill_loss(teacher, obs, zero, student.decode(features, zero), extra,
                             _decode_each(student, features, extra), cfg)
        opt.zero_grad()
        loss.backward()
        opt.step()
    return student, teacher, obs


def test_extra_steering_values_teach_the_teachers_response_away_from_the_demonstrations():
    only_demonstrated, teacher, obs = _distilled(0)
    with_extra, _, _ = _distilled(4)
    # at the demonstrated value both learned the teacher; at a far steering only the one taught there
    assert _teacher_error_at(with_extra, teacher, obs, 0.9) < 0.7 * _teacher_error_at(only_demonstrated, teacher, obs, 0.9)
    assert _teacher_error_at(with_extra, teacher, obs, -0.9) < 0.7 * _teacher_error_at(only_demonstrated, teacher, obs, -0.9)


def test_distill_candidates_are_checked_and_recorded(tiny_dataset, tmp_path):
    with pytest.raises(ConfigError, match="distill_candidates=4"):
        TrainConfig(distill_candidates=4)                                # no teacher to match
    with pytest.raises(ConfigError, match="distill_candidates=22"):
        TrainConfig(distill_from="forward", distill_weight=0.5, distill_candidates=22)
    teacher_out = tmp_path / "teacher"
    assert run_cli("train-forward", "--data", tiny_dataset, "--out", teacher_out, "--image-size", "32",
                   "--width", "0.25", "--epochs", "1", "--threads", "1").code == 0
    out = tmp_path / "student"
    result = run_cli("train-forward", "--data", tiny_dataset, "--out", out, "--image-size", "32", "--width", "0.25",
                     "--distill-from", teacher_out / "best", "--distill-candidates", "3", "--epochs", "1",
                     "--threads", "1")
    assert result.code == 0, result.stderr
    _, card = load_forward_model(out / "best")
    assert card["train"]["distill_candidates"] == 3
    again = run_cli("train-forward", "--data", tiny_dataset, "--out", out, "--image-size", "32", "--width", "0.25",
                    "--distill-from", teacher_out / "best", "--distill-candidates", "5", "--epochs", "2",
                    "--threads", "1")
    assert again.code != 0 and "distill_candidates" in again.stderr
