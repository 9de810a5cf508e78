"""Perturbations applied while driving: mask noise and steering noise, per ego and seeded.

`PerturbedAgent` wraps any agent: before it acts, each active ego's mask is corrupted with its own
generator; after, each ego's steering gets its own Gaussian noise. Every ego owns independent
streams (from its seed and episode id), so an episode's noise does not depend on which other
egos share its SUMO session. Actuation delay and speed are set on the bicycle and the task;
traffic on the session (see `eval.worker`).

Mask noise reaches the agent's observation only: `oracle-pml` imagines from the exact state, so
mask noise leaves it unchanged by construction; `mp` ignores masks.
"""
from __future__ import annotations

import hashlib
from dataclasses import replace
from typing import Any, Sequence

import cv2
import numpy as np

from pml_sumo.driving.interface import Agent, Observation, agent_inputs

BLOB_RADIUS_FRACTION = 0.08   # occluding blob radius, as a fraction of the mask width


def noise_generators(seed: int, episode_key: str) -> tuple[np.random.Generator, np.random.Generator]:
    """Two independent generators (mask, steering) for one episode (`Scenario.noise_key`)."""
    tag = int.from_bytes(hashlib.sha1(episode_key.encode()).digest()[:8], "little")
    mask_ss, steer_ss = np.random.SeedSequence([int(seed), tag]).spawn(2)
    return np.random.default_rng(mask_ss), np.random.default_rng(steer_ss)


def corrupt_mask(mask: np.ndarray, pert: Any, rng: np.random.Generator) -> np.ndarray:
    """One `(H, W)` uint8 mask with the perturbation's blur, dropped rows, pixel flips and
    occluding blobs (discs of road hidden, each drawn after the previous one: for one generator
    state, n + 1 blobs cover the n blobs' pixels and more)."""
    out = mask
    if pert.mask_blur_sigma_px > 0.0:
        out = cv2.GaussianBlur(out, (0, 0), sigmaX=pert.mask_blur_sigma_px,
                               borderType=cv2.BORDER_REPLICATE)
    if pert.mask_drop_rows_prob > 0.0:
        drop = rng.random(out.shape[0]) < pert.mask_drop_rows_prob
        if drop.any():
            out = out.copy()
            out[drop] = 0
    if pert.mask_flip_prob > 0.0:
        flip = rng.random(out.shape) < pert.mask_flip_prob
        out = np.where(flip, 255 - out, out).astype(np.uint8)
    n_blobs = int(getattr(pert, "mask_blobs", 0))
    if n_blobs > 0:
        h, w = out.shape
        radius = BLOB_RADIUS_FRACTION * w
        rows, cols = np.mgrid[0:h, 0:w]
        hidden = np.zeros((h, w), dtype=bool)
        for _ in range(n_blobs):
            cy, cx = rng.uniform(0, h), rng.uniform(0, w)
            hidden |= (rows - cy) ** 2 + (cols - cx) ** 2 <= radius ** 2
        out = np.where(hidden, 0, out).astype(np.uint8)
    return out


class PerturbedAgent:
    """An agent whose masks and steering are perturbed per ego (rows follow the tasks)."""

    def __init__(self, inner: Agent, perturbations: Sequence[Any], seeds: Sequence[int],
                 episode_keys: Sequence[str]) -> None:
        if not (len(perturbations) == len(seeds) == len(episode_keys)):
            raise ValueError("one perturbation, seed and episode key per ego")
        self.inner = inner
        self.needs_masks = inner.needs_masks
        self.inputs = agent_inputs(inner)
        self.ego_view = inner.ego_view
        self.mask_size_px = inner.mask_size_px
        self.markings = inner.markings
        self.perturbations = list(perturbations)
        gens = [noise_generators(s, e) for s, e in zip(seeds, episode_keys)]
        self._mask_rng = [g[0] for g in gens]
        self._steer_rng = [g[1] for g in gens]
        self._mask_rows = [i for i, p in enumerate(perturbations) if p.has_mask_noise]
        self._steer_rows = [i for i, p in enumerate(perturbations) if p.steer_noise_std > 0.0]

    @property
    def is_identity(self) -> bool:
        return not (self._mask_rows or self._steer_rows)

    def reset(self, n_egos: int) -> None:
        self.inner.reset(n_egos)

    def act(self, observation: Observation) -> np.ndarray:
        active = np.asarray(observation.active, dtype=bool)
        if self._mask_rows and observation.masks is not None:
            masks = observation.masks.copy()
            for i in self._mask_rows:
                if active[i]:
                    masks[i] = corrupt_mask(masks[i], self.perturbations[i], self._mask_rng[i])
            observation = replace(observation, masks=masks)
        steering = np.array(self.inner.act(observation), dtype=float)
        for i in self._steer_rows:
            if active[i]:
                noise = self._steer_rng[i].normal(0.0, self.perturbations[i].steer_noise_std)
                steering[i] = float(np.clip(steering[i] + noise, -1.0, 1.0))
        return steering
