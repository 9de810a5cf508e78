"""Training of the forward model: Adam, validation each epoch, resumable, seeded, a card per checkpoint."""
from __future__ import annotations

import json
import math
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F
from tqdm import tqdm

from pml_sumo.data.corpus import corpus_summary, dataset_fingerprint
from pml_sumo.data.pairs import load_pair_splits
from pml_sumo.errors import ConfigError, DatasetError
from pml_sumo.models.checkpoint import resume_inputs, resume_or_start, resumed_inputs_log, save_checkpoint, save_optimizer_state
from pml_sumo.models.forward import ForwardModel, ForwardModelConfig
from pml_sumo.models.loading import FORWARD_MODEL_TYPE as MODEL_TYPE
from pml_sumo.models.loading import checkpoint_dir, load_forward_model
from pml_sumo.models.precision import check_precision_name, onednn_trains, resolve_precision
from pml_sumo.plots.training_curves import plot_forward_history as plot_history
from pml_sumo.training.metrics import forward_metrics
from pml_sumo.utils.numbers import check_lr, check_seed, check_threads
from pml_sumo.utils.run_lock import RunLock
from pml_sumo.utils.ssim import ssim_batch

LOSSES = ("bce", "mse", "bce+ssim")
LR_SCHEDULES = ("constant", "cosine")
COSINE_FLOOR = 0.05  # the cosine schedule ends at this fraction of `lr`
MAX_DISTILL_CANDIDATES = 21
NEAR_STEERING = 0.2   # `distill_near`'s extra steering values lie this close to the demonstrated one


def scheduled_lr(cfg: TrainConfig, step: int, total_steps: int) -> float:
    """The learning rate of batch `step` of `total_steps`: `lr` throughout ('constant'), or a
    half cosine from `lr` down to `COSINE_FLOOR * lr` at the last batch ('cosine')."""
    if cfg.lr_schedule == "constant" or total_steps <= 1:
        return cfg.lr
    frac = 0.5 * (1.0 + math.cos(math.pi * min(step, total_steps - 1) / (total_steps - 1)))
    return cfg.lr * (COSINE_FLOOR + (1.0 - COSINE_FLOOR) * frac)


@dataclass(frozen=True)
class TrainConfig:
    """Optimiser and schedule; defaults are the paper's (Adam, lr 1e-4, batch 128)."""

    epochs: int = 10
    batch_size: int = 128
    lr: float = 1e-4
    loss: str = "bce"
    ssim_weight: float = 0.5
    seed: int = 0
    holdout_fraction: float = 0.15
    val_pairs_max: int = 600
    threads: int = 0  # 0: all cores
    precision: str = "auto"  # "auto": bf16 autocast where the CPU runs bf16 natively (AMX / AVX512-BF16), else fp32
    lr_schedule: str = "constant"  # or "cosine" over `epochs` (see `scheduled_lr`)
    # distillation: the loss is (1 - w) * loss(pred, true future) + w * loss(pred, teacher's future),
    # the teacher a trained forward model (a shipped name or a checkpoint folder); init_from: start
    # from a trained model's tensors wherever name and shape agree (the encoder of a smaller decoder);
    # distill_candidates: the teacher's futures are also matched at this many more steering values per
    # pair (the teacher's response to steering, not only at the demonstrated value: what a planner
    # ranks), a share `distill_near` of them near the demonstrated value, the rest uniform in [-1, 1]
    distill_from: str = ""
    distill_weight: float = 0.0
    init_from: str = ""
    distill_candidates: int = 0
    distill_near: float = 0.0

    def __post_init__(self) -> None:
        check_seed(self.seed)
        check_threads(self.threads)
        check_lr(self.lr)
        if not 0.0 <= self.distill_weight <= 1.0 or (self.distill_weight > 0) != bool(self.distill_from):
            raise ConfigError(f"distill_weight={self.distill_weight!r} must lie in [0, 1], above 0 exactly when "
                              f"distill_from names a teacher (distill_from={self.distill_from!r})")
        if not 0 <= self.distill_candidates <= MAX_DISTILL_CANDIDATES or (self.distill_candidates and not self.distill_from):
            raise ConfigError(f"distill_candidates={self.distill_candidates!r} must be an int in "
                              f"[0, {MAX_DISTILL_CANDIDATES}], and above 0 only with a teacher (distill_from)")
        if not 0.0 <= self.distill_near <= 1.0:
            raise ConfigError(f"distill_near={self.distill_near!r} must lie in [0, 1] (the share of "
                              "distill_candidates drawn near the demonstrated steering)")
        if self.lr_schedule not in LR_SCHEDULES:
            raise ConfigError(f"lr_schedule {self.lr_schedule!r} is not one of {list(LR_SCHEDULES)}")
        check_precision_name(self.precision)
        if self.loss not in LOSSES:
            raise ConfigError(f"loss {self.loss!r} is not one of {list(LOSSES)}")
        if self.epochs < 1 or self.batch_size < 1 or not self.lr > 0:
            raise ConfigError(f"epochs ({self.epochs}), batch_size ({self.batch_size}) and lr ({self.lr}) must be positive")


MIN_TRAIN_PAIRS = 2   # batch norm needs two samples in a batch; validation at least one


def check_split_sizes(data_dir: Path, n_train: int, n_val: int) -> None:
    """Enough pairs on both sides of the held-out split to train and validate."""
    if n_train < MIN_TRAIN_PAIRS or n_val < 1:
        raise DatasetError(f"{data_dir}: {n_train} training and {n_val} validation pairs after holding out "
                           f"road sections; train-forward needs at least {MIN_TRAIN_PAIRS} and 1 "
                           "(collect more pairs, e.g. `pml-sumo collect --pairs 1000`)")


def _teacher(cfg: TrainConfig, image_size_px: int) -> Any:
    """The distillation teacher as a fast fp32 inference model (or None), checked to take masks
    of the student's size."""
    if not cfg.distill_from:
        return None
    from pml_sumo.models.inference import InferenceForwardModel

    teacher, _ = load_forward_model(checkpoint_dir(cfg.distill_from, "distill_from"))
    if teacher.config.image_size_px != image_size_px:
        raise ConfigError(f"distill_from {cfg.distill_from!r} takes {teacher.config.image_size_px} px masks, "
                          f"the model {image_size_px} px")
    return InferenceForwardModel(teacher, torch.float32)


def _initialised(model: ForwardModel, cfg: TrainConfig) -> ForwardModel:
    """model with the tensors of `cfg.init_from` wherever name and shape agree (at least one)."""
    if not cfg.init_from:
        return model
    source, _ = load_forward_model(checkpoint_dir(cfg.init_from, "init_from"))
    theirs = source.state_dict()
    ours = model.state_dict()
    shared = {k: v for k, v in theirs.items() if k in ours and ours[k].shape == v.shape}
    if not shared:
        raise ConfigError(f"init_from {cfg.init_from!r} shares no tensor of equal name and shape with this model")
    model.load_state_dict({**ours, **shared})
    return model


def _extra_steering(rng: np.random.Generator, steering: torch.Tensor, cfg: TrainConfig) -> torch.Tensor | None:
    """Each pair's `distill_candidates` extra steering values `(B, K)` (None for K = 0): a share
    `distill_near` of them within `NEAR_STEERING` of the pair's demonstrated steering (where the
    futures of neighbouring candidates must still differ), drawn for each pair; the rest uniform
    in [-1, 1], the same for the whole batch."""
    k = cfg.distill_candidates
    if not k:
        return None
    n_near = int(round(cfg.distill_near * k))
    b = len(steering)
    shared = np.broadcast_to(rng.uniform(-1.0, 1.0, k - n_near), (b, k - n_near))
    near = steering.numpy()[:, None] + rng.uniform(-NEAR_STEERING, NEAR_STEERING, (b, n_near))
    values = np.concatenate([shared, np.clip(near, -1.0, 1.0)], axis=1)
    return torch.from_numpy(values.astype(np.float32))


def _decode_each(model: Any, features: torch.Tensor, steering: torch.Tensor | None) -> torch.Tensor | None:
    """The futures `(B * K, 1, H, W)` of every mask's features at its own K steering values
    `(B, K)` (ego-major), or None."""
    if steering is None:
        return None
    return model.decode(features.repeat_interleave(steering.shape[1], dim=0), steering.reshape(-1))


def _distill_loss(teacher: Any, obs: torch.Tensor, steering: torch.Tensor, pred: torch.Tensor,
                  extra: torch.Tensor | None, pred_extra: torch.Tensor | None, cfg: TrainConfig) -> torch.Tensor:
    """The loss against the teacher's futures: at the demonstrated steering, and averaged with
    those at the extra steering values `(B, K)` when there are any."""
    with torch.inference_mode():
        features = teacher.encode(obs)
        taught = teacher.decode(features, steering)
        taught_extra = _decode_each(teacher, features, extra)
    loss = loss_fn(pred, taught.clone(), cfg)
    if extra is None:
        return loss
    k = extra.shape[1]
    return (loss + k * loss_fn(pred_extra.float(), taught_extra.clone(), cfg)) / (k + 1)


def loss_fn(pred: torch.Tensor, target: torch.Tensor, cfg: TrainConfig) -> torch.Tensor:
    if cfg.loss == "mse":
        return F.mse_loss(pred, target)
    bce = F.binary_cross_entropy(pred.clamp(1e-6, 1 - 1e-6), target)
    if cfg.loss == "bce":
        return bce
    return bce + cfg.ssim_weight * (1.0 - ssim_batch(pred[:, 0], target[:, 0]).mean())


def train_forward(data_dir: Path, out_dir: Path, model_cfg: ForwardModelConfig, cfg: TrainConfig,
                  command: str = "", progress: bool = True, force_resume: bool = False) -> dict[str, Any]:
    """Train (or resume) a forward model on a pair dataset; writes `out_dir/{last,best}` and a curve.

    A resume refuses other data or training options, or a missing optimizer state, unless `force_resume`.
    `out_dir` is locked (`pml_sumo.utils.run_lock`) while the run owns it.
    """
    cfg = replace(cfg, precision=resolve_precision(cfg.precision, "training"))   # the card records the path taken
    # a oneDNN bug on AVX2 CPUs corrupts the heap training models of few channels (`onednn_trains`)
    with RunLock(out_dir), torch.backends.mkldnn.flags(enabled=onednn_trains(ForwardModel(model_cfg))):
        return _train_forward_locked(data_dir, out_dir, model_cfg, cfg, command, progress, force_resume)


def _train_forward_locked(data_dir: Path, out_dir: Path, model_cfg: ForwardModelConfig, cfg: TrainConfig,
                  command: str = "", progress: bool = True, force_resume: bool = False) -> dict[str, Any]:
    """Train (or resume) a forward model on a pair dataset; writes `out_dir/{last,best}` and a curve.

    A resume refuses other data or training options, or a missing optimizer state, unless `force_resume`.
    """

    out_dir = Path(out_dir)
    if cfg.threads:
        torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed)
    train, val, info = load_pair_splits(data_dir, cfg.holdout_fraction, cfg.seed, flip=True)
    check_split_sizes(data_dir, info["n_train"], info["n_val"])
    size = info["meta"].get("image_size_px")
    if size != model_cfg.image_size_px:
        raise ConfigError(f"dataset masks are {size} px but the model expects {model_cfg.image_size_px} px; "
                          f"pass --image-size {size}")
    last = out_dir / "last"
    fingerprint = dataset_fingerprint(data_dir)
    inputs = resume_inputs(fingerprint, cfg)
    teacher = _teacher(cfg, model_cfg.image_size_px)
    model, opt, history, previous = resume_or_start(last, lambda: _initialised(ForwardModel(model_cfg), cfg),
                                                    load_forward_model,
                                                    model_cfg.to_dict(), cfg.lr, inputs, force_resume)
    start_epoch = len(history)
    if start_epoch > cfg.epochs:
        raise ConfigError(f"{out_dir} already holds {start_epoch} trained epochs, more than --epochs {cfg.epochs}: "
                          f"pass --epochs {start_epoch + 1} or more to continue, or another --out")
    if previous is not None and progress:
        print(f"resuming {out_dir} after epoch {start_epoch} of {cfg.epochs}", flush=True)
    resumed_with = resumed_inputs_log(previous, inputs, start_epoch)
    rng = np.random.default_rng(cfg.seed)
    steer_rng = np.random.default_rng([cfg.seed, start_epoch])   # the extra distillation steering values
    for _ in range(start_epoch):  # keep the batch order of an uninterrupted run
        rng.permutation(len(train))
    n_val = min(len(val), cfg.val_pairs_max)
    val_idx = np.random.default_rng(cfg.seed + 1).permutation(len(val))[:n_val]
    vo, va, vf = val.batch(val_idx)
    best = min((h["val_loss"] for h in history), default=np.inf)
    for epoch in range(start_epoch, cfg.epochs):
        model.train()
        order = rng.permutation(len(train))
        t0, losses = time.time(), []
        bar = tqdm(range(0, len(order), cfg.batch_size), desc=f"epoch {epoch + 1}/{cfg.epochs}",
                   disable=not progress, unit="batch")
        n_batches = len(bar)
        for j, i in enumerate(bar):
            for group in opt.param_groups:
                group["lr"] = scheduled_lr(cfg, epoch * n_batches + j, cfg.epochs * n_batches)
            o, a, f = train.batch(order[i:i + cfg.batch_size])
            o = o.contiguous(memory_format=torch.channels_last)
            extra = _extra_steering(steer_rng, a, cfg)
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=cfg.precision == "bf16"):
                features = model.encode(o)
                pred = model.decode(features, a)
                pred_extra = _decode_each(model, features, extra)
            pred = pred.float()
            loss = loss_fn(pred, f, cfg)
            if teacher is not None:
                loss = (1.0 - cfg.distill_weight) * loss + cfg.distill_weight * _distill_loss(
                    teacher, o, a, pred, extra, pred_extra, cfg)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            losses.append(float(loss.detach()))
            bar.set_postfix(loss=f"{np.mean(losses[-20:]):.4f}")
        model.eval()
        with torch.no_grad():
            val_loss = float(np.mean([float(loss_fn(model(vo[j:j + 256], va[j:j + 256]), vf[j:j + 256], cfg))
                                      for j in range(0, n_val, 256)]))
        metrics = forward_metrics(model, vo, va, vf)
        entry = {"epoch": epoch + 1, "train_loss": float(np.mean(losses)), "val_loss": val_loss,
                 "epoch_time_s": time.time() - t0, **metrics}
        history.append(entry)
        if progress:
            print(json.dumps({k: round(v, 4) if isinstance(v, float) else v for k, v in entry.items()}), flush=True)
        card = {"command": command, "train": asdict(cfg), "history": history,
                "data": {"dir": str(data_dir), "fingerprint": fingerprint, "n_train": info["n_train"],
                         "n_val": info["n_val"], "held_out_sections": info["held_out_sections"][:50],
                         "held_out_towns": info["held_out_towns"], **corpus_summary(data_dir),
                         "horizon_steps": info["meta"].get("horizon_steps"),
                         "control_period_s": info["meta"].get("control_period_s"),
                         "camera": info["meta"].get("camera")},
                 "image_size_px": model_cfg.image_size_px, "metrics": metrics, "inputs": inputs,
                **({"resumed_with": resumed_with} if resumed_with else {})}
        save_checkpoint(model, last, MODEL_TYPE, model_cfg.to_dict(), dict(card))
        save_optimizer_state(opt, last / "optimizer.safetensors")
        if val_loss <= best:
            best = val_loss
            save_checkpoint(model, out_dir / "best", MODEL_TYPE, model_cfg.to_dict(), dict(card))
    plot_history(history, out_dir / "training_curve.png")
    return {"history": history, "out_dir": str(out_dir)}
