"""PyTorch view of an exploration-pair dataset: (o_t, a, o_{t+H}) with optional flip augmentation."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch.utils.data import Dataset

from pml_sumo.data.corpus import held_out_rows, load_dataset_arrays, read_dataset_manifest, read_dataset_meta


class PairDataset(Dataset):
    """Pairs held in memory as uint8; items are float32 `(1, H, W)` masks in [0, 1] and steering.

    flip: add mirrored copies (both masks mirrored left-right, steering negated), doubling the size.
    """

    def __init__(self, obs: np.ndarray, future: np.ndarray, steering: np.ndarray, flip: bool = False) -> None:
        self.obs, self.future = obs, future                      # (N, H, W) uint8
        self.steering = steering.astype(np.float32)              # (N,)
        self.flip = flip

    def __len__(self) -> int:
        return len(self.steering) * (2 if self.flip else 1)

    def __getitem__(self, i: int) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        n = len(self.steering)
        mirrored, j = divmod(i, n)
        o, f, a = self.obs[j], self.future[j], self.steering[j]
        if mirrored:
            o, f, a = o[:, ::-1], f[:, ::-1], -a
        return (torch.from_numpy(np.ascontiguousarray(o)).float().div_(255.0)[None],
                torch.tensor(a, dtype=torch.float32),
                torch.from_numpy(np.ascontiguousarray(f)).float().div_(255.0)[None])

    def batch(self, idx: np.ndarray) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """A whole batch at once (much faster than item-by-item collation)."""
        n = len(self.steering)
        mirrored, j = np.divmod(np.asarray(idx), n)
        o, f = self.obs[j].copy(), self.future[j].copy()
        a = self.steering[j].copy()
        m = mirrored.astype(bool)
        o[m], f[m], a[m] = o[m][:, :, ::-1], f[m][:, :, ::-1], -a[m]
        to = lambda x: torch.from_numpy(x).float().div_(255.0)[:, None]  # noqa: E731  (B, 1, H, W)
        return to(o), torch.from_numpy(a), to(f)


def load_pair_splits(data_dir: Path, holdout_fraction: float = 0.15, seed: int = 0,
                     flip: bool = True) -> tuple[PairDataset, PairDataset, dict]:
    """Train/validation datasets of a dataset or corpus (`pml_sumo.data.corpus.held_out_rows`: a
    corpus' validation networks, else whole places); the validation set is not flipped."""
    meta = read_dataset_meta(data_dir)
    arrays = load_dataset_arrays(data_dir, ("obs", "future", "steering"))
    manifest = read_dataset_manifest(data_dir)
    held = held_out_rows(manifest, holdout_fraction, seed)
    train = PairDataset(arrays["obs"][~held], arrays["future"][~held], arrays["steering"][~held], flip=flip)
    val = PairDataset(arrays["obs"][held], arrays["future"][held], arrays["steering"][held], flip=False)
    info = {"meta": meta, "n_train": len(train), "n_val": len(val),
            "held_out_sections": sorted(set(manifest["section"].astype(str)[held])),
            "held_out_towns": sorted(set(manifest["town"].astype(str)[held]))}
    return train, val, info
