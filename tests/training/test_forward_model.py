"""Forward model: shapes, range, gradients, determinism, overfitting, checkpoints, SSIM."""
from __future__ import annotations

import json

import numpy as np
import pytest
import torch
import torch.nn.functional as F
from support.numeric import requires_bf16

from pml_sumo.errors import CheckpointError, ConfigError
from pml_sumo.models.checkpoint import save_checkpoint
from pml_sumo.models.forward import PRESETS, ForwardModel, ForwardModelConfig
from pml_sumo.models.loading import FORWARD_MODEL_TYPE as MODEL_TYPE
from pml_sumo.models.loading import load_forward_model
from pml_sumo.utils.ssim import ssim_batch

TINY = ForwardModelConfig(image_size_px=32, width=0.25)


def test_output_shape_range_and_backward():
    torch.manual_seed(0)
    model = ForwardModel(TINY)
    x = torch.rand(3, 1, 32, 32)
    a = torch.tensor([-1.0, 0.0, 0.7])
    y = model(x, a)
    assert y.shape == (3, 1, 32, 32) and torch.isfinite(y).all() and (y >= 0).all() and (y <= 1).all()
    y.mean().backward()
    assert all(p.grad is not None and torch.isfinite(p.grad).all() for p in model.parameters() if p.requires_grad)


def test_imagine_equals_per_candidate_forward():
    torch.manual_seed(0)
    model = ForwardModel(TINY).eval()
    x = torch.rand(2, 1, 32, 32)
    c = torch.tensor([-0.5, 0.0, 0.5])
    with torch.no_grad():
        batched = model.imagine(x, c)
        loop = torch.stack([torch.stack([model(x[b:b + 1], c[k:k + 1])[0, 0] for k in range(3)]) for b in range(2)])
    assert batched.shape == (2, 3, 32, 32)
    assert torch.allclose(batched, loop, atol=1e-5)


def test_paper_preset_size():
    model = ForwardModel(PRESETS["paper"])
    n = sum(p.numel() for p in model.parameters())
    assert 1.5e6 < n < 3e6  # the paper-size Xception U-Net has about 2 M parameters


def test_bad_config_rejected():
    with pytest.raises(ConfigError, match="multiple of 16"):
        ForwardModelConfig(image_size_px=40)
    with pytest.raises(ConfigError, match="unknown"):
        ForwardModelConfig.from_dict({"image_size_px": 32, "colour": 1})


def test_determinism_under_seed():
    outs = []
    for _ in range(2):
        torch.manual_seed(123)
        model = ForwardModel(TINY)
        outs.append(model(torch.ones(1, 1, 32, 32), torch.tensor([0.3])).detach())
    assert torch.equal(outs[0], outs[1])


def test_tiny_overfit_learns_action_dependence():
    """A handful of pairs whose future is the input shifted left or right by the action sign."""
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    base = np.zeros((8, 32, 32), np.float32)
    for i in range(8):
        c = rng.integers(10, 22)
        base[i, 8:, c - 4:c + 4] = 1.0
    a = np.array([-1.0, 1.0] * 4, np.float32)
    fut = np.stack([np.roll(base[i], int(4 * a[i]), axis=1) for i in range(8)])
    x, f, at = torch.from_numpy(base)[:, None], torch.from_numpy(fut)[:, None], torch.from_numpy(a)
    model = ForwardModel(TINY)
    opt = torch.optim.Adam(model.parameters(), lr=3e-3)
    for _ in range(150):
        loss = torch.nn.functional.binary_cross_entropy(model(x, at), f)
        opt.zero_grad(); loss.backward(); opt.step()
    model.eval()
    with torch.no_grad():
        right = ssim_batch(model(x, at)[:, 0], f[:, 0]).mean()
        wrong = ssim_batch(model(x, -at)[:, 0], f[:, 0]).mean()
    assert float(loss) < 0.1
    assert right > wrong + 0.1


def test_checkpoint_round_trip_and_rejections(tmp_path):
    torch.manual_seed(0)
    model = ForwardModel(TINY).eval()
    save_checkpoint(model, tmp_path / "ck", MODEL_TYPE, TINY.to_dict(), {"command": "test", "metrics": {}})
    loaded, card = load_forward_model(tmp_path / "ck")
    x, a = torch.rand(1, 1, 32, 32), torch.tensor([0.2])
    with torch.no_grad():
        assert torch.equal(model(x, a), loaded(x, a))
    assert card["config"] == TINY.to_dict() and card["command"] == "test"
    # corrupted weights
    w = tmp_path / "ck" / "model.safetensors"
    data = bytearray(w.read_bytes()); data[-10] ^= 0xFF; w.write_bytes(bytes(data))
    with pytest.raises(CheckpointError, match="corrupted"):
        load_forward_model(tmp_path / "ck")
    # a card describing another architecture than the weights
    save_checkpoint(model, tmp_path / "ck2", MODEL_TYPE, TINY.to_dict(), {})
    card_path = tmp_path / "ck2" / "card.json"
    card = json.loads(card_path.read_text()); card["config"]["width"] = 0.5
    card_path.write_text(json.dumps(card))
    with pytest.raises(CheckpointError, match="does not fit"):
        load_forward_model(tmp_path / "ck2")
    # wrong model type
    save_checkpoint(model, tmp_path / "ck3", "bc", TINY.to_dict(), {})
    with pytest.raises(CheckpointError, match="expected 'pml_forward'"):
        load_forward_model(tmp_path / "ck3")
    with pytest.raises(CheckpointError, match="no model card"):
        load_forward_model(tmp_path / "nothing")


def test_ssim_matches_scikit_image():
    from skimage.metrics import structural_similarity

    rng = np.random.default_rng(1)
    a = (rng.random((5, 40, 48)) > 0.5).astype(np.float32)
    b = np.clip(a + 0.4 * rng.standard_normal(a.shape), 0, 1).astype(np.float32)
    ours = ssim_batch(torch.from_numpy(a), torch.from_numpy(b)).numpy()
    ref = np.array([structural_similarity(a[i], b[i], data_range=1.0) for i in range(5)])
    assert np.allclose(ours, ref, atol=1e-5)
    assert np.allclose(ssim_batch(torch.from_numpy(a), torch.from_numpy(a)).numpy(), 1.0)


def _model_with_statistics(preset: str) -> ForwardModel:
    """An untrained model with non-trivial batch-norm statistics (so folding is exercised) and
    outputs spread over (0, 1)."""
    import torch.nn as nn

    torch.manual_seed(0)
    model = ForwardModel(PRESETS[preset]).eval()
    for m in model.modules():
        if isinstance(m, nn.BatchNorm2d):
            m.running_mean.uniform_(-0.2, 0.2)
            m.running_var.uniform_(0.5, 2.0)
            m.weight.data.uniform_(0.5, 1.5)
            m.bias.data.uniform_(-0.1, 0.1)
    model.head.weight.data *= 20.0
    return model


def _model_inputs_and_reference(preset: str):
    """The model of `_model_with_statistics`, two binary masks, 5 candidates and its futures of them."""
    model = _model_with_statistics(preset)
    n = PRESETS[preset].image_size_px
    x = (torch.rand(2, 1, n, n) > 0.5).float()
    cands = torch.linspace(-1, 1, 5)
    with torch.inference_mode():
        return model, x, cands, model.imagine(x, cands)


@pytest.mark.parametrize("preset,fused", [("cpu", True), ("paper", True), ("cpu", False)])
def test_inference_model_equals_trained_model(preset, fused, monkeypatch):
    """Folded batch norms, convs for transposed convs, the sub-pixel forms and the ReLUs and sums
    inside the convolutions (oneDNN post-ops; `fused=False`: the plain operations a GPU runs)
    change nothing on the portable fp32 path (every x86-64 CPU)."""
    from pml_sumo.models import inference
    from pml_sumo.models.inference import InferenceForwardModel

    assert inference._MKLDNN, "this torch build runs no oneDNN post-ops: the fused path goes untested"
    monkeypatch.setattr(inference, "_MKLDNN", fused)
    model, x, cands, ref = _model_inputs_and_reference(preset)
    n = PRESETS[preset].image_size_px
    with torch.inference_mode():
        fp32 = InferenceForwardModel(model).imagine(x, cands)
    assert fp32.shape == ref.shape == (2, 5, n, n)
    assert (fp32 - ref).abs().max() < 1e-5
    monkeypatch.setattr(inference, "_PACKED", False)   # the weights reordered by oneDNN at every call
    with torch.inference_mode():
        assert (InferenceForwardModel(model).imagine(x, cands) - ref).abs().max() < 1e-5
    assert ref.std() > 0.03  # the comparison is not between two constants


@requires_bf16
@pytest.mark.parametrize("preset", ["cpu", "paper"])
def test_bf16_inference_model_is_close_to_trained_model(preset, monkeypatch):
    """The bf16 path (packed oneDNN weights, numba phase kernels) within 0.05 of the trained model,
    and the same values with torch's copies or per-call reorders in place of its fast parts."""
    from pml_sumo.models import inference
    from pml_sumo.models.inference import InferenceForwardModel

    model, x, cands, ref = _model_inputs_and_reference(preset)
    with torch.inference_mode():
        bf16 = InferenceForwardModel(model, torch.bfloat16).imagine(x, cands).float()
    assert (bf16 - ref).abs().max() < 0.05
    monkeypatch.setattr(inference, "NUMBA_GATHERS", False)   # torch's copies put the phases in place
    with torch.inference_mode():
        assert torch.equal(InferenceForwardModel(model, torch.bfloat16).imagine(x, cands).float(), bf16)
    monkeypatch.setattr(inference, "_PACKED", False)   # the weights reordered by oneDNN at every call
    with torch.inference_mode():
        assert torch.equal(InferenceForwardModel(model, torch.bfloat16).imagine(x, cands).float(), bf16)


@pytest.mark.parametrize("shape", [(2, 16, 8, 8), (3, 32, 9, 7), (1, 64, 1, 2)])
def test_encoder_max_pooling_kernel_equals_torchs(shape):
    """The numba max pooling (bfloat16 bit patterns compared as integers) gives torch's maxima
    exactly: negative and positive values, signed zeros, infinities, odd and tiny maps."""
    from pml_sumo.models._pool_kernel import max_pool_3x3_s2

    torch.manual_seed(1)
    x = (torch.randn(*shape) * 3).to(torch.bfloat16)
    flat = x.view(-1)
    flat[::7], flat[3::11], flat[5::13] = -0.0, float("-inf"), float("inf")
    flat[1::17] = 0.0
    x = x.contiguous(memory_format=torch.channels_last)
    n, c, h, w = x.shape
    out = torch.empty((n, (h + 1) // 2, (w + 1) // 2, c), dtype=torch.bfloat16)
    max_pool_3x3_s2(x.permute(0, 2, 3, 1).view(torch.int16).numpy(), out.view(torch.int16).numpy())
    ref = F.max_pool2d(x, 3, stride=2, padding=1)
    assert torch.equal(out.permute(0, 3, 1, 2), ref)


def test_ssim_broadcasts_one_reference_over_candidates():
    rng = np.random.default_rng(2)
    x = torch.from_numpy(rng.random((3, 4, 20, 24)).astype(np.float32))
    y = torch.from_numpy(rng.random((3, 1, 20, 24)).astype(np.float32))
    pairwise = torch.stack([ssim_batch(x[:, k], y[:, 0]) for k in range(4)], dim=1)
    assert torch.allclose(ssim_batch(x, y), pairwise, atol=1e-6)
    with pytest.raises(ValueError, match="at least 7"):
        ssim_batch(torch.zeros(5, 5), torch.zeros(5, 5))


@pytest.mark.parametrize("rows_px", [64, 35, 7])
def test_planner_ssim_equals_scikit_image_and_the_torch_version(rows_px):
    """The planner's OpenCV SSIM (candidates against one reference per ego) is scikit-image's
    SSIM, also for images cropped from the top (as `crop_top_frac` does) down to the window."""
    from skimage.metrics import structural_similarity

    from pml_sumo.utils.ssim import ssim_to_references

    rng = np.random.default_rng(3)
    x = rng.random((3, 5, 64, 48)).astype(np.float32)
    y = rng.random((3, 64, 48)).astype(np.float32)
    x[0, 0] = y[0]                                  # one identical pair: SSIM 1
    x[1, 2] = (x[1, 2] > 0.5) * 1.0                 # and a binary mask, as the models' masks are
    x, y = x[..., -rows_px:, :], y[..., -rows_px:, :]
    ours = ssim_to_references(x, y)
    ref = np.array([[structural_similarity(x[b, k], y[b], data_range=1.0) for k in range(5)] for b in range(3)])
    assert ours.shape == (3, 5)
    assert np.allclose(ours, ref, atol=1e-5)
    assert ours[0, 0] == pytest.approx(1.0, abs=1e-6)
    assert np.allclose(ours, ssim_batch(torch.from_numpy(x), torch.from_numpy(y[:, None])).numpy(), atol=1e-5)
    with pytest.raises(ValueError, match="references"):
        ssim_to_references(x, y[:2])


def test_cosine_schedule_falls_from_lr_to_its_floor_and_constant_stays():
    from pml_sumo.training.train_forward import COSINE_FLOOR, TrainConfig, scheduled_lr

    cosine = TrainConfig(lr=1e-3, lr_schedule="cosine")
    rates = [scheduled_lr(cosine, s, 50) for s in range(50)]
    assert rates[0] == pytest.approx(1e-3) and rates[-1] == pytest.approx(COSINE_FLOOR * 1e-3)
    assert all(a > b for a, b in zip(rates, rates[1:]))               # strictly falling
    assert rates[25] == pytest.approx(1e-3 * (COSINE_FLOOR + (1 - COSINE_FLOOR) * 0.5), rel=0.05)
    assert {scheduled_lr(TrainConfig(lr=1e-3), s, 50) for s in range(50)} == {1e-3}
    with pytest.raises(ConfigError, match="lr_schedule 'step'"):
        TrainConfig(lr_schedule="step")


def test_runs_from_before_the_schedule_option_still_resume():
    """A constant-schedule run's inputs carry no `lr_schedule` (as cards written before it), a
    cosine one's do (so a resume across schedules is refused)."""
    from pml_sumo.models.checkpoint import resume_inputs
    from pml_sumo.training.train_forward import TrainConfig

    assert "lr_schedule" not in resume_inputs("f", TrainConfig())["train"]
    assert resume_inputs("f", TrainConfig(lr_schedule="cosine"))["train"]["lr_schedule"] == "cosine"


def test_ssim_reference_terms_computed_once_score_as_the_references_themselves():
    from pml_sumo.utils.ssim import references, ssim_to_references

    rng = np.random.default_rng(5)
    x, y = rng.random((3, 4, 20, 20), dtype=np.float32), rng.random((3, 20, 20), dtype=np.float32)
    refs = references(y)
    assert np.array_equal(ssim_to_references(x, refs), ssim_to_references(x, y))
    assert np.array_equal(ssim_to_references(x[:, :2], refs), ssim_to_references(x, y)[:, :2])
