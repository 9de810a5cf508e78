"""Training-curve PNGs of the forward model and the BC network, one figure of two panels each."""
from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

from matplotlib.figure import Figure  # not pyplot: no global registry to leak figures into


def _two_panels(history: list[dict[str, Any]], path: Path, dpi: int,
                draw: Callable[[Any, Any, list[int]], None]) -> None:
    if not history:
        return
    ep = [h["epoch"] for h in history]
    fig = Figure(figsize=(9, 3.2))
    a1, a2 = fig.subplots(1, 2)
    draw(a1, a2, ep)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)


def plot_forward_history(history: list[dict[str, Any]], path: Path) -> None:
    """Losses and validation SSIM / identifiability per epoch."""
    def draw(a1: Any, a2: Any, ep: list[int]) -> None:
        a1.plot(ep, [h["train_loss"] for h in history], label="train")
        a1.plot(ep, [h["val_loss"] for h in history], label="validation (held-out places)")
        a1.set_xlabel("epoch"); a1.set_ylabel("loss"); a1.legend()
        a2.plot(ep, [h["pred_ssim"] for h in history], label="prediction SSIM")
        a2.plot(ep, [h["copy_ssim"] for h in history], "--", label="copy-current-frame SSIM")
        a2.plot(ep, [h["identifiability"] for h in history], label="action identifiability")
        a2.set_xlabel("epoch"); a2.set_ylim(0, 1); a2.legend(fontsize=7)

    _two_panels(history, path, 120, draw)


def plot_bc_history(history: list[dict[str, Any]], path: Path) -> None:
    """Train / validation MSE and validation MAE per epoch."""
    def draw(a1: Any, a2: Any, ep: list[int]) -> None:
        a1.plot(ep, [h["train_mse"] for h in history], label="train (balanced, mirrored)")
        a1.plot(ep, [h["val_mse"] for h in history], label="validation (held-out places)")
        a1.set_xlabel("epoch"); a1.set_ylabel("steering MSE"); a1.set_yscale("log")
        a1.legend(fontsize=7)
        a2.plot(ep, [h["val_mae"] for h in history], label="validation MAE")
        for key, label in (("val_mae_demo", "MAE on demonstrations"),
                           ("val_mae_recovery", "MAE on recoveries")):
            if key in history[0]:
                a2.plot(ep, [h[key] for h in history], "--", label=label)
        a2.set_xlabel("epoch"); a2.set_ylabel("steering MAE"); a2.legend(fontsize=7)

    _two_panels(history, path, 110, draw)
