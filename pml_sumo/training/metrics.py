"""Forward-model metrics: prediction SSIM, copy-the-current-frame baseline, action identifiability."""
from __future__ import annotations

import numpy as np
import torch

from pml_sumo.models.forward import ForwardModel
from pml_sumo.models.inference import InferenceForwardModel
from pml_sumo.utils.ssim import ssim_batch

DEFAULT_CANDIDATES = np.round(np.linspace(-1.0, 1.0, 21), 2)


@torch.no_grad()
def forward_metrics(model: torch.nn.Module, obs: torch.Tensor, steering: torch.Tensor, future: torch.Tensor,
                    candidates: np.ndarray = DEFAULT_CANDIDATES, batch: int = 64,
                    crop_rows: slice | None = None) -> dict[str, float]:
    """SSIM of predictions and of the copy baseline against the true future, and identifiability.

    Identifiability: the fraction of pairs whose best-matching candidate (by SSIM of its prediction
    to the true future) lies within one grid step of the true steering. A `ForwardModel` is scored
    through its fp32 inference form (the planner's; equal within 1e-5, several times faster).
    """
    model.eval()
    if isinstance(model, ForwardModel):
        model = InferenceForwardModel(model)
    cands = torch.as_tensor(candidates, dtype=torch.float32)
    step = float(np.min(np.diff(np.sort(candidates)))) + 1e-6
    crop = crop_rows or slice(None)
    pred_ssim, copy_ssim, hits, err = [], [], [], []
    for i in range(0, len(steering), batch):
        o, a, f = obs[i:i + batch], steering[i:i + batch], future[i:i + batch]
        p = model(o, a)
        pred_ssim.append(ssim_batch(p[:, 0, crop], f[:, 0, crop]))
        copy_ssim.append(ssim_batch(o[:, 0, crop], f[:, 0, crop]))
        imag = model.imagine(o, cands)                                   # (B, K, H, W)
        s = ssim_batch(imag[:, :, crop], f[:, :, crop])                  # (B, K)
        best = cands[s.argmax(dim=1)]
        hits.append((best - a).abs() <= step)
        err.append((best - a).abs())
    return {
        "pred_ssim": float(torch.cat(pred_ssim).mean()),
        "copy_ssim": float(torch.cat(copy_ssim).mean()),
        "identifiability": float(torch.cat(hits).float().mean()),
        "steering_abs_err": float(torch.cat(err).mean()),
        "n_pairs": int(len(steering)),
    }
