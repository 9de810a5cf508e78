"""Evaluation of a forward model on datasets: prediction SSIM, copy baseline, identifiability, and the
same identifiability with the exact simulator (bicycle model + renderer) as the ceiling."""
from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import torch
from matplotlib.figure import Figure  # not pyplot: no global registry to leak figures into
from tqdm import tqdm

from pml_sumo.data.corpus import is_corpus, member_dirs
from pml_sumo.data.shards import load_arrays, read_manifest, read_meta
from pml_sumo.driving.dynamics import BicycleConfig, step
from pml_sumo.errors import CheckpointError, ConfigError
from pml_sumo.models.precision import numeric_support
from pml_sumo.towns.town import BUILTIN_TOWNS, load_town
from pml_sumo.training.metrics import DEFAULT_CANDIDATES, forward_metrics
from pml_sumo.utils.ssim import ssim_batch
from pml_sumo.views.ego_view import ego_view_from_description


def exact_identifiability(data_dir: Path, manifest: pd.DataFrame, future: np.ndarray,
                          candidates: np.ndarray = DEFAULT_CANDIDATES) -> float:
    """Identifiability with the exact simulator: re-simulate every candidate from the recorded pose."""
    meta = read_meta(data_dir)
    town = load_town(meta["config"]["town"])
    view = ego_view_from_description(town, meta["camera"])
    bicycle = BicycleConfig(**meta["bicycle"])
    H, dt = int(meta["horizon_steps"]), float(meta["control_period_s"])
    K = len(candidates)
    hits = []
    step_size = float(np.min(np.diff(np.sort(candidates)))) + 1e-6
    for i in range(0, len(manifest), 64):
        rows = manifest.iloc[i:i + 64]
        st = rows[["x", "y", "yaw", "speed"]].to_numpy(float)
        s = np.repeat(st, K, axis=0)
        a = np.tile(candidates, len(rows))
        for _ in range(H):
            s, _m = step(s, a, bicycle, dt)
        masks = view.render(s).reshape(len(rows), K, *future.shape[1:]).astype(np.float32) / 255.0
        f = torch.from_numpy(future[i:i + 64].astype(np.float32) / 255.0)[:, None]
        sim = ssim_batch(torch.from_numpy(masks), f).numpy()              # (B, K)
        best = candidates[sim.argmax(axis=1)]
        hits.append(np.abs(best - rows["steering"].to_numpy()) <= step_size)
    return float(np.concatenate(hits).mean())


def expand_datasets(data_dirs: list[Path]) -> dict[Path, str]:
    """Dataset folders (a corpus stands for its members) -> network family (`builtin` for the built-in
    towns, `town` for others without a family)."""
    out: dict[Path, str] = {}
    for d in map(Path, data_dirs):
        if is_corpus(d):
            out.update({folder: m.family for m, folder in member_dirs(d)})
        else:
            town = str(read_meta(d)["config"].get("town"))
            out[d] = "builtin" if town in BUILTIN_TOWNS else "town"
    return out


def family_table(table: pd.DataFrame) -> pd.DataFrame:
    """Mean metrics per network family (and per model, if the table has a `model` column), weighting
    every dataset by its scored pairs."""
    keys = [k for k in ("model", "family") if k in table.columns]
    metrics = [c for c in ("pred_ssim", "copy_ssim", "identifiability", "identifiability_exact_sim",
                           "steering_abs_err") if c in table.columns]
    rows = []
    for key, g in table.groupby(keys, sort=True):
        w = g["n_pairs"].to_numpy(float)
        rows.append({**dict(zip(keys, key if isinstance(key, tuple) else (key,))), "networks": len(g),
                     "n_pairs": int(w.sum()), **{m: float(np.average(g[m], weights=w)) for m in metrics}})
    return pd.DataFrame(rows)


def evaluate_forward(model: torch.nn.Module, card: dict[str, Any], data_dirs: list[Path],
                     max_pairs: int = 1000, seed: int = 0, ceiling: bool = True,
                     progress: bool = False) -> pd.DataFrame:
    """One row per dataset: the training town is scored on its held-out places only (`progress`: a
    bar over the datasets on stderr)."""
    if isinstance(max_pairs, bool) or not isinstance(max_pairs, int) or max_pairs < 1:
        raise ConfigError(f"max_pairs={max_pairs!r} must be a positive integer")
    size = int(model.config.image_size_px)
    families = expand_datasets(data_dirs)
    data_dirs = list(families)
    held = set((card.get("data") or {}).get("held_out_sections") or [])
    # read and check every dataset before scoring any (a bad file fails before the progress bar):
    # the scored pairs of each, at most `max_pairs`
    scored = [_scored_pairs(Path(d), size, card, held, max_pairs, seed) for d in data_dirs]
    rows = []
    for d, meta, manifest, arrays, same_data in tqdm(scored, desc=f"eval-forward {model_name(card)}",
                                                     unit="dataset", disable=not progress):
        to = lambda x: torch.from_numpy(x.astype(np.float32) / 255.0)[:, None]  # noqa: E731
        m = forward_metrics(model, to(arrays["obs"]), torch.from_numpy(arrays["steering"]), to(arrays["future"]))
        _check_finite_metrics(m, card, d)
        row = {"dataset": d.name, "town": load_town(meta["config"]["town"]).name, "family": families[d],
               "split": "held-out places" if same_data else "all (unseen town)" if meta["config"]["town"] !=
               (card.get("data") or {}).get("town", "highway") else "all", **m}
        if ceiling:
            row["identifiability_exact_sim"] = exact_identifiability(d, manifest, arrays["future"])
        rows.append(row)
    return pd.DataFrame(rows)


def _check_finite_metrics(metrics: dict[str, Any], card: dict[str, Any], data_dir: Path) -> None:
    """A model whose predictions are NaN (e.g. weights of 1e38) scores NaN: an error, not a table row."""
    bad = sorted(k for k, v in metrics.items() if isinstance(v, float) and not np.isfinite(v))
    if bad:
        raise CheckpointError(f"model {model_name(card)} predicts non-finite masks on {data_dir.name} "
                              f"({', '.join(bad)} = NaN): its weights are unusable (retrain or restore it)")


def _scored_pairs(d: Path, size: int, card: dict[str, Any], held: set[str], max_pairs: int,
                  seed: int) -> tuple[Path, dict[str, Any], pd.DataFrame, dict[str, np.ndarray], bool]:
    """A dataset's pairs to score (its held-out places if it is the model's training data), read
    and checked: `(folder, meta, manifest rows, arrays, same_data)`."""
    meta = read_meta(d)
    if meta["image_size_px"] != size:
        raise ConfigError(f"dataset {d} holds {meta['image_size_px']} px masks but the model "
                          f"expects {size} px; collect it with --image-size {size}")
    arrays = load_arrays(d, ("obs", "future", "steering"))
    manifest = read_manifest(d)
    same_data = str(Path((card.get("data") or {}).get("dir", ""))) == str(d)
    mask = manifest["section"].astype(str).isin(held).to_numpy() if same_data else np.ones(len(manifest), bool)
    idx = np.sort(np.random.default_rng(seed).permutation(np.flatnonzero(mask))[:max_pairs])
    if not len(idx):
        raise ConfigError(f"dataset {d} has no pairs to score (held-out places of the training data: {len(held)})")
    return d, meta, manifest.iloc[idx], {k: v[idx] for k, v in arrays.items()}, same_data


def model_name(card: dict[str, Any]) -> str:
    """A short name for progress lines: the training command's --out, else the model type."""
    command = str(card.get("command", "")).split()
    return command[command.index("--out") + 1] if "--out" in command[:-1] else str(card.get("model_type", "model"))


def time_per_candidate_ms(model: torch.nn.Module, candidates: int = 21, repeats: int = 20) -> dict[str, Any]:
    """Median time of one decision's imagination (one ego, all candidates) per candidate, fp32 and
    (where this CPU runs it natively) bf16 autocast; `numeric_path` names this CPU's support."""
    n = model.config.image_size_px
    x = torch.rand(1, 1, n, n)
    c = torch.linspace(-1, 1, candidates)
    support = numeric_support()
    out: dict[str, Any] = {"threads": torch.get_num_threads(), "candidates": candidates, "numeric_path": support.label()}
    for name, enabled in (("fp32", False), ("bf16_channels_last", True)):
        if enabled and not support.bf16_native:
            continue   # emulated bf16 would time the emulation
        m = model.to(memory_format=torch.channels_last) if enabled else model
        xi = x.contiguous(memory_format=torch.channels_last) if enabled else x
        times = []
        with torch.inference_mode(), torch.autocast("cpu", dtype=torch.bfloat16, enabled=enabled):
            m.imagine(xi, c)
            for _ in range(repeats):
                t = time.perf_counter()
                m.imagine(xi, c)
                times.append(time.perf_counter() - t)
        out[f"{name}_ms_per_candidate"] = float(np.median(times) * 1000 / candidates)
    model.to(memory_format=torch.contiguous_format)
    return out


def save_prediction_grid(model: torch.nn.Module, data_dir: Path, path: Path, n_rows: int = 4,
                         steerings: tuple[float, ...] = (-0.5, -0.2, 0.0, 0.2, 0.5), seed: int = 0) -> Path:
    """PNG grid: current mask, true future (with its steering), predictions for several steering values."""


    arrays = load_arrays(data_dir, ("obs", "future", "steering"))
    idx = np.random.default_rng(seed).choice(len(arrays["steering"]), size=n_rows, replace=False)
    cols = 2 + len(steerings)
    fig = Figure(figsize=(1.6 * cols, 1.7 * n_rows))
    axes = fig.subplots(n_rows, cols)
    with torch.no_grad():
        for r, i in enumerate(idx):
            o = torch.from_numpy(arrays["obs"][i:i + 1].astype(np.float32) / 255.0)[:, None]
            pred = model.imagine(o, torch.tensor(steerings, dtype=torch.float32))[0].numpy()
            panels = [(arrays["obs"][i], "o_t"), (arrays["future"][i], f"true a={arrays['steering'][i]:+.2f}")]
            panels += [(pred[k], f"pred a={a:+.1f}") for k, a in enumerate(steerings)]
            for c, (img, title) in enumerate(panels):
                ax = axes[r, c]
                ax.imshow(img, cmap="gray", vmin=0, vmax=255 if img.dtype == np.uint8 else 1)
                ax.set_xticks([]); ax.set_yticks([])
                if r == 0 or c == 1:
                    ax.set_title(title, fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return Path(path)
