"""Videos of PML decisions: ego view, preference, chosen imagined future and the candidates' scores."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np

from pml_sumo.driving.interface import Observation, agent_inputs


class DecisionRecorder:
    """Wraps a planner agent; after each decision keeps the frames of ego 0 for a video."""

    def __init__(self, agent: Any, ego: int = 0) -> None:
        self.agent = agent
        self.ego = ego
        self.frames: list[dict[str, Any]] = []
        self.needs_masks = agent.needs_masks
        self.inputs = agent_inputs(agent)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.agent, name)

    def reset(self, n_egos: int) -> None:
        self.agent.reset(n_egos)

    def act(self, obs: Observation) -> np.ndarray:
        steering = self.agent.act(obs)
        last = getattr(self.agent, "last", None)
        if obs.masks is not None:
            frame: dict[str, Any] = {"view": obs.masks[self.ego].copy(), "t": obs.time_s,
                                     "steering": float(steering[self.ego])}
            if last is not None:
                best = int(np.argmin(last.scores[self.ego]))
                frame.update(preference=last.preferences[self.ego], imagined=last.imagined[self.ego, best],
                             scores=last.scores[self.ego].copy(), candidates=np.asarray(last.candidates))
            self.frames.append(frame)
        return steering


def _panel(mask: np.ndarray, size: int, title: str) -> np.ndarray:
    img = cv2.resize(mask, (size, size), interpolation=cv2.INTER_NEAREST)
    img = cv2.cvtColor(img, cv2.COLOR_GRAY2BGR)
    cv2.putText(img, title, (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 160, 255), 1, cv2.LINE_AA)
    return img


def _bars(scores: np.ndarray, candidates: np.ndarray, chosen: float, size: int) -> np.ndarray:
    img = np.full((size, size, 3), 255, np.uint8)
    k = len(scores)
    w = (size - 20) / k
    imagined = np.isfinite(scores)   # a window or ladder search leaves the others +inf: no bar
    top = max(float(scores[imagined].max()) if imagined.any() else 0.0, 1e-6)
    for i, (s, c) in enumerate(zip(scores, candidates)):
        if not np.isfinite(s):
            continue
        h = int((size - 40) * s / top)
        x0 = int(10 + i * w)
        colour = (0, 140, 255) if abs(c - chosen) < 1e-6 else (160, 120, 60)
        cv2.rectangle(img, (x0, size - 20 - h), (int(x0 + w - 1), size - 20), colour, -1)
    cv2.putText(img, "1-SSIM per steering", (6, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
    cv2.putText(img, f"{candidates[0]:+.0f}", (4, size - 5), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (0, 0, 0), 1)
    cv2.putText(img, f"{candidates[-1]:+.0f}", (size - 22, size - 5), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (0, 0, 0), 1)
    cv2.putText(img, f"a={chosen:+.2f}", (size // 2 - 24, 30), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1)
    return img


def write_decision_video(frames: list[dict[str, Any]], path: str | Path, fps: float = 10.0,
                         panel_px: int = 192) -> Path:
    """MP4 (or GIF by extension) of the recorded decisions: view | preference | imagined | scores."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    images = []
    for f in frames:
        row = [_panel(f["view"], panel_px, f"ego view t={f['t']:.1f}s")]
        if "preference" in f:
            row += [_panel(f["preference"], panel_px, "preference"),
                    _panel(f["imagined"], panel_px, "chosen imagined"),
                    _bars(f["scores"], f["candidates"], f["steering"], panel_px)]
        images.append(np.hstack(row))
    if not images:
        raise ValueError("no frames were recorded (did the agent see masks?)")
    if path.suffix.lower() == ".gif":
        from PIL import Image  # lazy: GIF writing only (Pillow comes with matplotlib)

        pil = [Image.fromarray(cv2.cvtColor(im, cv2.COLOR_BGR2RGB)) for im in images]
        pil[0].save(path, save_all=True, append_images=pil[1:], duration=int(1000 / fps), loop=0)
        return path
    h, w = images[0].shape[:2]
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, (w, h))
    for im in images:
        writer.write(im)
    writer.release()
    return path
