"""Imaginers: what the planner's candidates would show H steps ahead.

`Imaginer` is the protocol the planner takes; `LearnedImaginer` imagines with the forward model
(encoder once per ego, decoder per candidate), `ExactImaginer` with the exact simulator (bicycle
model + renderer: the oracle). `planner_device` checks the torch device a learned imaginer runs on.
"""
from __future__ import annotations

from typing import Any, NamedTuple, Protocol, runtime_checkable

import numpy as np
import torch

from pml_sumo.agents.base import Observation
from pml_sumo.driving.dynamics import BicycleConfig, step
from pml_sumo.errors import ConfigError
from pml_sumo.models.inference import InferenceForwardModel
from pml_sumo.models.precision import resolve_precision, torch_dtype
from pml_sumo.utils.allocator import keep_freed_memory
from pml_sumo.views.ego_view import EgoView


@runtime_checkable
class Imaginer(Protocol):
    """Imagines the view H steps ahead under each covert steering value.

    exact: its futures are the simulator's own (an oracle); the planner then keeps preferences as
    rendered instead of imagining them too. The planner's ladder search also needs
    `encode(obs)` (something with `.select(rows)`, the encoding of those egos alone) and
    `imagine_encoded(encoded, candidates, index)`; both imaginers here have them, and the planner
    then encodes every ego at once.
    """

    exact: bool

    def __call__(self, obs: Observation, candidates: np.ndarray) -> np.ndarray:
        """Futures `(B, K, H, W)` float in [0, 1] of every ego for candidates `(K,)`."""

    def future(self, masks: np.ndarray | None, states: np.ndarray | None, steering: np.ndarray,
               bicycle: BicycleConfig | None) -> np.ndarray:
        """One future `(N, H, W)` float per mask `(N, H, W)` uint8 and/or state `(N, 4)` and steering `(N,)`."""



class EncodedMasks(NamedTuple):
    """The learned imaginer's encoding of B egos' masks: the per-ego terms of the first up block
    `(B, C, b, b)` x 2 (`InferenceForwardModel.feature_terms`)."""

    body: torch.Tensor
    residual: torch.Tensor

    def select(self, rows: slice | np.ndarray) -> EncodedMasks:
        """The encoding of egos `rows` alone."""
        return EncodedMasks(self.body[rows], self.residual[rows])


class LearnedImaginer:
    """Futures from the forward model: encoder once per ego, decoder per candidate (all egos batched).

    The model runs as an `InferenceForwardModel` (batch norms folded, transposed convolutions as
    convolutions); precision 'bf16' gives it bfloat16 weights in channels-last layout (several
    times faster than fp32 on CPUs with AMX / AVX-512 BF16; `benchmarks/bench_planner.py`), 'fp32'
    keeps float32 (same outputs as the trained model up to rounding), 'auto' (the default) takes
    bf16 where this CPU runs it and fp32 elsewhere (`pml_sumo.models.precision`). Making one raises glibc's
    thresholds for the process (`keep_freed_memory`), as evaluation workers do: the feature maps of
    every decision then reuse freed memory instead of page-faulting fresh pages (part of session
    10's one-ego speed-up, `benchmarks/README.md`).
    """

    exact = False

    def __init__(self, model: Any, precision: str = "auto", device: str = "cpu") -> None:
        self.device = planner_device(device)
        self.precision = resolve_precision(precision, "inference", self.device)   # 'bf16' or 'fp32'
        keep_freed_memory()
        self.model = InferenceForwardModel(model, torch_dtype(self.precision))
        self.model.to(self.device)

    def __call__(self, obs: Observation, candidates: np.ndarray) -> np.ndarray:
        return self.imagine_encoded(self.encode(obs), candidates)

    def encode(self, obs: Observation) -> EncodedMasks:
        """What every candidate's future of these egos shares: the encoder's terms."""
        return self.encode_masks(obs.masks)

    def encode_masks(self, masks: np.ndarray) -> EncodedMasks:
        """The encoder's terms of masks `(B, H, W)` uint8."""
        with torch.inference_mode():
            return EncodedMasks(*self.model.feature_terms(self._masks_tensor(masks)))

    def _masks_tensor(self, masks: np.ndarray) -> torch.Tensor:
        """Masks `(B, H, W)` uint8 as the model's input `(B, 1, H, W)` in [0, 1] on its device."""
        return torch.from_numpy(np.ascontiguousarray(masks)).to(self.device).float().div_(255.0)[:, None]

    def _index_tensor(self, index: np.ndarray | None) -> torch.Tensor | None:
        return None if index is None else torch.from_numpy(np.asarray(index, dtype=np.int64)).to(self.device)

    def imagine_encoded(self, encoded: EncodedMasks, candidates: np.ndarray,
                        index: np.ndarray | None = None) -> np.ndarray:
        """Futures `(B, M, H, W)` of `encode`d egos: all candidates `(K,)`, or `index (B, M)` into them."""
        with torch.inference_mode():
            out = self.model.decode_candidates(encoded, torch.from_numpy(candidates).to(self.device),
                                               self._index_tensor(index))
        return out.float().cpu().numpy()

    def imagine_encoded_with(self, encoded: EncodedMasks, candidates: np.ndarray, index: np.ndarray | None,
                             other: EncodedMasks, other_steering: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """`imagine_encoded` and, in the same decoder pass, the futures `(E, H, W)` of `other`
        encoded masks under one steering each (what `future` gives for them)."""
        with torch.inference_mode():
            steering = torch.as_tensor(np.asarray(other_steering, dtype=np.float32), device=self.device)
            futures, others = self.model.decode_candidates_with(
                encoded, torch.from_numpy(candidates).to(self.device), self._index_tensor(index), other, steering)
        return futures.float().cpu().numpy(), others.float().cpu().numpy()

    def future(self, masks: np.ndarray, states: np.ndarray | None, steering: np.ndarray,
               bicycle: Any) -> np.ndarray:
        """The imagined future `(B, H, W)` float of masks `(B, H, W)` uint8, one steering per mask
        (`states` and `bicycle` are not needed: the model sees only the masks)."""
        with torch.inference_mode():
            out = self.model(self._masks_tensor(masks),
                             torch.as_tensor(np.asarray(steering, dtype=np.float32), device=self.device))
        return out.float().cpu().numpy()[:, 0]


def planner_device(name: str) -> torch.device:
    """The torch device the learned imaginer runs on: 'cpu' or an available 'cuda[:N]'."""
    try:
        device = torch.device(name)
    except (RuntimeError, TypeError) as exc:
        raise ConfigError(f"device {name!r} is not a torch device (valid: 'cpu', 'cuda', 'cuda:N')") from exc
    if device.type not in ("cpu", "cuda"):
        raise ConfigError(f"device {name!r} is not supported (valid: 'cpu', 'cuda', 'cuda:N')")
    if device.type == "cuda" and not torch.cuda.is_available():
        raise ConfigError(f"device {name!r} asked for, but torch sees no CUDA GPU here "
                          f"(torch {torch.__version__}; valid here: 'cpu')")
    if device.type == "cuda" and (device.index or 0) >= torch.cuda.device_count():
        raise ConfigError(f"device {name!r}: only {torch.cuda.device_count()} CUDA device(s) here")
    return device


class ExactImaginer:
    """Futures from the exact simulator: hold each candidate H steps with the bicycle, render."""

    exact = True

    def __init__(self, view: EgoView, horizon_steps: int, control_period_s: float) -> None:
        self.view = view
        self.horizon_steps = horizon_steps
        self.control_period_s = control_period_s

    def __call__(self, obs: Observation, candidates: np.ndarray) -> np.ndarray:
        return self.imagine_encoded(self.encode(obs), candidates)

    def encode(self, obs: Observation) -> Observation:
        """The exact simulator needs the egos' states: the observation itself."""
        return obs

    def imagine_encoded(self, obs: Observation, candidates: np.ndarray, index: np.ndarray | None = None) -> np.ndarray:
        """Futures `(B, M, H, W)`: all candidates `(K,)`, or `index (B, M)` into them."""
        B = obs.n_egos
        steering = (np.broadcast_to(candidates, (B, len(candidates))) if index is None
                    else np.asarray(candidates)[np.asarray(index)]).astype(float)
        M = steering.shape[1]
        futures = self.future(None, np.repeat(obs.states, M, axis=0), steering.reshape(-1), obs.bicycle)
        return futures.reshape(B, M, *futures.shape[1:])

    def future(self, masks: np.ndarray | None, states: np.ndarray, steering: np.ndarray, bicycle: Any) -> np.ndarray:
        """The exact future `(B, H, W)` float of poses `states (B, 4)` under one steering each."""
        state = np.asarray(states, dtype=float)
        for _ in range(self.horizon_steps):
            state, _ = step(state, np.asarray(steering, dtype=float), bicycle, self.control_period_s)
        return self.view.render(state).astype(np.float32) / 255.0
