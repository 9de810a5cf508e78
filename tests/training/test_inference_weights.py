"""The inference model's oneDNN weights: packed once per input shape, never reordered inside a call."""
from __future__ import annotations

import pytest
import torch

from pml_sumo.models import inference
from pml_sumo.models.forward import PRESETS, ForwardModel
from pml_sumo.models.inference import InferenceForwardModel

pytestmark = pytest.mark.skipif(not inference._PACKED, reason="torch without oneDNN weight packing")


def _reorders_in_one_call(fast: InferenceForwardModel, x: torch.Tensor, cands: torch.Tensor, capfd) -> list[str]:
    with torch.inference_mode():
        fast.imagine(x, cands)                                   # packs for these shapes
        capfd.readouterr()
        with torch.backends.mkldnn.verbose(torch.backends.mkldnn.VERBOSE_ON):
            fast.imagine(x, cands)
    lines = capfd.readouterr().out.splitlines()
    return [line for line in lines if ",exec," in line and ",reorder," in line]


def test_no_weight_reorder_inside_a_decision_at_any_batch(capfd):
    """A weight packed for one batch size and used at another is reordered inside every call
    (14 ms for a 128 x 128 x 3 x 3 kernel on AVX2): one ego's 21 candidates, then 3 egos', then
    one ego's again run without any oneDNN reorder once their shapes were seen."""
    torch.manual_seed(0)
    fast = InferenceForwardModel(ForwardModel(PRESETS["cpu"]).eval())
    cands = torch.linspace(-1, 1, 21)
    for egos in (1, 3, 1):
        reorders = _reorders_in_one_call(fast, torch.rand(egos, 1, 64, 64), cands, capfd)
        assert not reorders, f"{len(reorders)} reorders in a decision of {egos} ego(s): {reorders[:2]}"


def test_packed_weights_are_kept_per_input_shape_and_bounded():
    torch.manual_seed(0)
    fast = InferenceForwardModel(ForwardModel(PRESETS["cpu"]).eval())
    cands = torch.linspace(-1, 1, 5)
    with torch.inference_mode():
        for egos in range(1, inference.PACKED_SHAPES_KEPT + 4):
            fast.imagine(torch.rand(egos, 1, 64, 64), cands)
    kept = fast.entry.__dict__["_onednn_cache"][1]
    assert 1 <= len(kept) <= inference.PACKED_SHAPES_KEPT
