"""Training of the BC network: flip augmentation, steering-bin balancing, Adam, resumable, a card.

Data preparation follows the paper: road sections are held out for validation (places, not random
frames); the training part gets an explicit mirrored copy of every sample (mask mirrored
left-right, steering negated); then every steering bin is brought to the same count. The count
per bin defaults to the share the paper kept (47,313 of 61,000 + 32,000 samples) of the
un-mirrored training samples, spread over the non-empty bins: bins above it are drawn down
without replacement, bins below it are filled up by drawing with replacement. The balanced set
is drawn once (seeded) and kept for all epochs. Validation is on the held-out places with their
natural steering distribution, not mirrored.
"""
from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch
from tqdm import tqdm

from pml_sumo.data.corpus import (
    corpus_summary,
    dataset_fingerprint,
    held_out_rows,
    load_dataset_arrays,
    read_dataset_manifest,
    read_dataset_meta,
)
from pml_sumo.data.demos import balance_indices, steering_bins
from pml_sumo.driving.interface import COMMANDS
from pml_sumo.errors import ConfigError, DatasetError
from pml_sumo.models.bc import BCConfig, BCNet
from pml_sumo.models.checkpoint import resume_inputs, resume_or_start, resumed_inputs_log, save_checkpoint, save_optimizer_state
from pml_sumo.models.loading import BC_MODEL_TYPE as MODEL_TYPE
from pml_sumo.models.loading import load_bc_model
from pml_sumo.models.precision import check_precision_name, resolve_precision
from pml_sumo.plots.training_curves import plot_bc_history
from pml_sumo.utils.numbers import check_lr, check_seed, check_threads
from pml_sumo.utils.run_lock import RunLock

PAPER_KEEP_FRACTION = 47_313 / (61_000 + 32_000)   # share of the samples left after the paper's balancing


@dataclass(frozen=True)
class BCTrainConfig:
    """Optimiser, schedule and data preparation; defaults are the paper's (lr 1e-3, batch 64)."""

    epochs: int = 25
    batch_size: int = 64
    lr: float = 1e-3
    seed: int = 0
    holdout_fraction: float = 0.1
    flip: bool = True
    n_bins: int = 21
    per_bin: int | None = None
    keep_fraction: float = PAPER_KEEP_FRACTION
    val_max: int = 4_000
    threads: int = 0          # 0: leave torch's default
    precision: str = "auto"  # "auto": bf16 autocast where the CPU runs bf16 natively (AMX / AVX512-BF16), else fp32

    def __post_init__(self) -> None:
        check_seed(self.seed)
        check_threads(self.threads)
        check_lr(self.lr)
        check_precision_name(self.precision)
        if self.epochs < 1 or self.batch_size < 1 or not self.lr > 0:
            raise ConfigError(f"epochs ({self.epochs}), batch_size ({self.batch_size}) and lr ({self.lr}) "
                              "must be positive")
        if not 0.0 < self.keep_fraction <= 10.0:
            raise ConfigError(f"keep_fraction={self.keep_fraction} must lie in (0, 10]")
        if self.per_bin is not None and self.per_bin < 1:
            raise ConfigError(f"per_bin={self.per_bin} must be at least 1 (or None)")
        if self.n_bins < 2:
            raise ConfigError(f"n_bins={self.n_bins} must be at least 2")


# a mirrored image pairs with the negated steering and the mirrored command (left <-> right)
MIRRORED_COMMAND = np.array([COMMANDS.index({"left": "right", "right": "left"}.get(c, c)) for c in COMMANDS])


@dataclass
class BCData:
    """Masks `(N, H, W)` uint8 with steering `(N,)` and navigator commands `(N,)` (codes of
    `COMMANDS`); `mirrored (N,)` flips a row at batch time."""

    obs: np.ndarray
    steering: np.ndarray
    rows: np.ndarray
    mirrored: np.ndarray
    command: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.rows)

    def targets(self) -> np.ndarray:
        """Steering of every item `(len,)` (negated where mirrored)."""
        a = self.steering[self.rows]
        return np.where(self.mirrored, -a, a).astype(np.float32)

    def batch(self, idx: np.ndarray) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Masks `(B, 1, H, W)` float in [0, 1], steering `(B,)` and command codes `(B,)` for items `idx`."""
        rows, m = self.rows[idx], self.mirrored[idx]
        o = self.obs[rows].copy()                                   # (B, H, W)
        o[m] = o[m][:, :, ::-1]
        a = self.steering[rows].copy()
        a[m] = -a[m]
        c = np.zeros(len(rows), np.int64) if self.command is None else self.command[rows].astype(np.int64)
        c[m] = MIRRORED_COMMAND[c[m]]
        return (torch.from_numpy(o).float().div_(255.0)[:, None], torch.from_numpy(a.astype(np.float32)),
                torch.from_numpy(c))

    def subset(self, idx: np.ndarray) -> BCData:
        return BCData(self.obs, self.steering, self.rows[idx], self.mirrored[idx], self.command)


def prepare_data(data_dir: Path, cfg: BCTrainConfig, commands: bool = False) -> tuple[BCData, BCData, dict[str, Any]]:
    """Place split, mirrored copies and bin balancing of a demonstration dataset (with its
    navigator commands where `commands`: a dataset collected before they were recorded is refused)."""
    meta = read_dataset_meta(data_dir)
    if meta.get("kind") != "bc_demonstrations":
        raise ConfigError(f"{data_dir} holds {meta.get('kind')!r} data, not demonstrations; "
                          "collect them with `pml-sumo collect-demos`")
    try:
        arrays = load_dataset_arrays(data_dir, ("obs", "steering", "command") if commands else ("obs", "steering"))
    except DatasetError as exc:
        if not commands:
            raise
        raise ConfigError(f"{data_dir} holds no navigator commands ({exc}); collect it again with this version's "
                          "`pml-sumo collect-demos` to train a command-conditioned BC") from exc
    command = arrays.get("command")
    manifest = read_dataset_manifest(data_dir)
    if len(manifest) != len(arrays["steering"]):
        raise ConfigError(f"{data_dir}: manifest has {len(manifest)} rows but the arrays {len(arrays['steering'])}")
    held = held_out_rows(manifest, cfg.holdout_fraction, cfg.seed)
    if held.all():
        raise ConfigError(f"holdout_fraction={cfg.holdout_fraction} leaves no training sample")
    train_rows = np.flatnonzero(~held)
    rows = np.concatenate([train_rows, train_rows]) if cfg.flip else train_rows
    mirrored = np.concatenate([np.zeros(len(train_rows), bool), np.ones(len(train_rows), bool)]) if cfg.flip \
        else np.zeros(len(train_rows), bool)
    full = BCData(arrays["obs"], arrays["steering"], rows, mirrored, command)
    a = full.targets()
    before = np.bincount(steering_bins(a, cfg.n_bins), minlength=cfg.n_bins)
    per_bin = cfg.per_bin or max(1, int(round(cfg.keep_fraction * len(train_rows) / int((before > 0).sum()))))
    rng = np.random.default_rng([cfg.seed, 7])
    keep = balance_indices(a, cfg.n_bins, rng, per_bin=per_bin)
    train = full.subset(keep)
    after = np.bincount(steering_bins(train.targets(), cfg.n_bins), minlength=cfg.n_bins)
    val_rows = np.flatnonzero(held)
    val_rows = np.sort(np.random.default_rng([cfg.seed, 8]).permutation(val_rows)[:cfg.val_max])
    val = BCData(arrays["obs"], arrays["steering"], val_rows, np.zeros(len(val_rows), bool), command)
    kinds = manifest["kind"].astype(str).to_numpy()
    info = {"meta": meta, "n_samples": int(len(manifest)),
            "by_kind": {k: int(v) for k, v in manifest["kind"].value_counts().items()},
            "n_train_raw": int(len(train_rows)), "n_train_mirrored": int(len(full)),
            "n_train_balanced": int(len(train)), "per_bin": per_bin,
            "unique_train_items": int(len(np.unique(keep))),
            "bin_counts_before": before.tolist(), "bin_counts_after": after.tolist(),
            "n_val": int(len(val)), "val_kinds": kinds[val_rows],
            "held_out_sections": sorted(set(manifest["section"].astype(str)[held])),
            "held_out_towns": sorted(set(manifest["town"].astype(str)[held]))}
    return train, val, info


def evaluate_bc(model: BCNet, data: BCData, kinds: np.ndarray | None = None, batch: int = 512) -> dict[str, float]:
    """MSE, MAE and mean signed error of the steering on `data` (and MAE per sample kind)."""
    model.eval()
    preds = []
    with torch.no_grad():
        for i in range(0, len(data), batch):
            x, _, c = data.batch(np.arange(i, min(i + batch, len(data))))
            preds.append(model(x.contiguous(memory_format=torch.channels_last), c).float().numpy())
    p = np.clip(np.concatenate(preds), -1.0, 1.0) if preds else np.zeros(0)
    y = data.targets()
    err = p - y
    out = {"val_mse": float(np.mean(err ** 2)), "val_mae": float(np.mean(np.abs(err))),
           "val_bias": float(np.mean(err)),
           "val_mae_steer_gt_0.2": float(np.mean(np.abs(err[np.abs(y) > 0.2]))) if np.any(np.abs(y) > 0.2)
           else float("nan")}
    if kinds is not None:
        for k in sorted(set(kinds.tolist())):
            out[f"val_mae_{k}"] = float(np.mean(np.abs(err[kinds == k])))
    return out


def train_bc(data_dir: Path, out_dir: Path, model_cfg: BCConfig, cfg: BCTrainConfig, command: str = "",
             progress: bool = True, force_resume: bool = False) -> dict[str, Any]:
    """Train (or resume) the BC network; writes `out_dir/{last,best}` and `training_curve.png`.

    A resume refuses other data or options, or a missing optimizer state, unless `force_resume`;
    `out_dir` is locked while the run owns it.
    """
    cfg = replace(cfg, precision=resolve_precision(cfg.precision, "training"))   # the card records the path taken
    with RunLock(out_dir):
        return _train_bc_locked(data_dir, out_dir, model_cfg, cfg, command, progress, force_resume)


def _train_bc_locked(data_dir: Path, out_dir: Path, model_cfg: BCConfig, cfg: BCTrainConfig, command: str = "",
             progress: bool = True, force_resume: bool = False) -> dict[str, Any]:
    """Train (or resume) the BC network; writes `out_dir/{last,best}` and `training_curve.png`."""

    out_dir = Path(out_dir)
    if cfg.threads:
        torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed)
    t_start = time.time()
    train, val, info = prepare_data(Path(data_dir), cfg, commands=model_cfg.commands > 0)
    size = info["meta"].get("image_size_px")
    if size != model_cfg.image_size_px:
        raise ConfigError(f"dataset masks are {size} px but the model expects {model_cfg.image_size_px} px; "
                          f"pass --image-size {size}")
    if progress:
        print(f"data: {info['n_samples']} samples {info['by_kind']}; train {info['n_train_raw']} "
              f"-> mirrored {info['n_train_mirrored']} -> balanced {info['n_train_balanced']} "
              f"({info['per_bin']} per bin, {info['unique_train_items']} distinct); "
              f"validation {info['n_val']} from {len(info['held_out_sections'])} held-out sections", flush=True)
    last = out_dir / "last"
    fingerprint = dataset_fingerprint(Path(data_dir))
    inputs = resume_inputs(fingerprint, cfg)
    model, opt, history, previous = resume_or_start(last, lambda: BCNet(model_cfg), load_bc_model,
                                                    model_cfg.to_dict(), cfg.lr, inputs, force_resume)
    start_epoch = len(history)
    if start_epoch > cfg.epochs:
        raise ConfigError(f"{out_dir} already holds {start_epoch} trained epochs, more than --epochs {cfg.epochs}: "
                          f"pass --epochs {start_epoch + 1} or more to continue, or another --out")
    if previous is not None and progress:
        print(f"resuming {out_dir} after epoch {start_epoch} of {cfg.epochs}", flush=True)
    resumed_with = resumed_inputs_log(previous, inputs, start_epoch)
    rng = np.random.default_rng(cfg.seed)
    for _ in range(start_epoch):  # keep the batch order of an uninterrupted run
        rng.permutation(len(train))
    best = min((h["val_mse"] for h in history), default=np.inf)
    data_card = {"dir": str(data_dir), "fingerprint": fingerprint, "town": info["meta"]["config"].get("town"),
                 "n_samples": info["n_samples"], "by_kind": info["by_kind"], "n_train_raw": info["n_train_raw"],
                 "n_train_mirrored": info["n_train_mirrored"], "n_train_balanced": info["n_train_balanced"],
                 "per_bin": info["per_bin"], "unique_train_items": info["unique_train_items"],
                 "bin_centres": np.linspace(-1, 1, cfg.n_bins).round(3).tolist(),
                 "bin_counts_before": info["bin_counts_before"], "bin_counts_after": info["bin_counts_after"],
                 "n_val": info["n_val"], "held_out_sections": info["held_out_sections"][:50],
                 "held_out_towns": info["held_out_towns"], **corpus_summary(Path(data_dir)),
                 "control_period_s": info["meta"].get("control_period_s"),
                 "speed_kmh": info["meta"].get("speed_kmh"), "camera": info["meta"].get("camera")}
    for epoch in range(start_epoch, cfg.epochs):
        model.train()
        order = rng.permutation(len(train))
        t0, losses = time.time(), []
        bar = tqdm(range(0, len(order), cfg.batch_size), desc=f"epoch {epoch + 1}/{cfg.epochs}",
                   disable=not progress, unit="batch")
        for i in bar:
            x, y, c = train.batch(order[i:i + cfg.batch_size])
            x = x.contiguous(memory_format=torch.channels_last)
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=cfg.precision == "bf16"):
                pred = model(x, c)
            loss = torch.mean((pred.float() - y) ** 2)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            losses.append(loss.item())
            if len(losses) % 20 == 0:
                bar.set_postfix(mse=f"{np.mean(losses[-20:]):.4f}")
        metrics = evaluate_bc(model, val, info["val_kinds"])
        entry = {"epoch": epoch + 1, "train_mse": float(np.mean(losses)), **metrics,
                 "epoch_time_s": time.time() - t0}
        history.append(entry)
        if progress:
            print(json.dumps({k: round(v, 4) if isinstance(v, float) else v for k, v in entry.items()}), flush=True)
        card = {"command": command, "train": asdict(cfg), "history": history, "data": data_card,
                "image_size_px": model_cfg.image_size_px, "metrics": metrics,
                "train_time_s": sum(h["epoch_time_s"] for h in history), "inputs": inputs,
                **({"resumed_with": resumed_with} if resumed_with else {})}
        save_checkpoint(model, last, MODEL_TYPE, model_cfg.to_dict(), dict(card))
        save_optimizer_state(opt, last / "optimizer.safetensors")
        if metrics["val_mse"] <= best:
            best = metrics["val_mse"]
            save_checkpoint(model, out_dir / "best", MODEL_TYPE, model_cfg.to_dict(),
                            {**card, "selected": f"epoch {epoch + 1} of {cfg.epochs} (lowest validation MSE)"})
    plot_bc_history(history, out_dir / "training_curve.png")
    return {"history": history, "out_dir": str(out_dir), "info": {k: v for k, v in info.items() if k != "val_kinds"},
            "seconds": time.time() - t_start, "best_val_mse": float(best)}
