"""Preferences a camera agent chooses from what it sees: its mask, its speedometer and the navigator's command.

Per ego and step, the key of a synthetic preference (`cross_section_view`): the road's cross-section
and bend estimated from the current mask (`pml_sumo.views.mask_road`), held over steps where the
mask shows too little road edge (a junction's open area). A turn command ('left' / 'right') bends
the preference `turn_curvature_1pm` from `turn_lead_m` before the junction to `turn_hold_m` past
it; the junction's distance is dead-reckoned from the command's onset (the navigator issues it
`COMMAND_ISSUE_M` before the junction) with the speedometer. 'straight' holds the section seen at
the onset, straight. No map, pose or progress is read.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pml_sumo.driving.interface import CAMERA_INPUTS, COMMAND_ISSUE_M, Observation, restricted
from pml_sumo.views.cross_section import CrossSection
from pml_sumo.views.mask_road import MaskRoadConfig, MaskRoadEstimator
from pml_sumo.views.preferences import Bends, as_bends, cross_section_view, quantise_curvature_1pm

# before anything was seen: a two-lane, two-way street of 3.5 m lanes, the ego on the right
DEFAULT_SECTION = CrossSection((3.5, 3.5), (1, -1), (0.0, 0.0), 0)
STRAIGHT_BELOW_1PM = 0.003   # estimated bends below this are straight (pixel quantisation bias)

PreferenceKey = tuple[CrossSection, Bends]


@dataclass
class _EgoMemory:
    section: CrossSection = DEFAULT_SECTION
    bends: Bends = ()
    command: str = "follow"
    since_onset_m: float = 0.0
    onset_section: CrossSection = DEFAULT_SECTION


class CameraPreferences:
    """Chooses every ego's preference key from its observation (inputs mask, speed, command)."""

    def __init__(self, view: object, bends: bool = True, turn_curvature_1pm: float = 1.0 / 15.0,
                 turn_lead_m: float = 12.0, turn_hold_m: float = 25.0, road: MaskRoadConfig | None = None) -> None:
        self.view = view
        camera = view.renderer.camera if getattr(view, "renderer", None) is not None else None
        if camera is None:
            from pml_sumo.renderers.camera import Camera

            camera = Camera(view.camera_config)
        self.estimator = MaskRoadEstimator(camera, road)
        self.bends = bends
        self.turn_curvature_1pm = float(turn_curvature_1pm)
        self.turn_lead_m = float(turn_lead_m)
        self.turn_hold_m = float(turn_hold_m)
        self._memory: list[_EgoMemory] = []

    def reset(self, n_egos: int) -> None:
        self._memory = [_EgoMemory() for _ in range(n_egos)]

    def image(self, key: PreferenceKey) -> np.ndarray:
        """The preference `(H, W)` uint8 of a key."""
        section, bends = key
        return cross_section_view(self.view, section, bends)

    def keys(self, obs: Observation, rows: np.ndarray) -> list[PreferenceKey]:
        """The preference key of each ego of `obs`; `rows`: their indices in the whole batch (memory)."""
        n_total = int(rows.max()) + 1 if len(rows) else 0
        if len(self._memory) < n_total:
            self._memory += [_EgoMemory() for _ in range(n_total - len(self._memory))]
        if obs.speed_m_s is None or obs.commands is None:   # a full observation (a script's): as the driver fills it
            obs = restricted(obs, CAMERA_INPUTS)
        speed = np.asarray(obs.speed_m_s, dtype=float)
        out = []
        for i, b in enumerate(rows):
            mem = self._memory[int(b)]
            estimate = self.estimator.estimate(obs.masks[i])
            if estimate.section is not None:
                mem.section = estimate.section
                k = quantise_curvature_1pm(estimate.curvature_1pm) if abs(estimate.curvature_1pm) >= STRAIGHT_BELOW_1PM else 0.0
                mem.bends = as_bends(k) if self.bends else ()
            command = obs.commands[i]
            if command != mem.command:
                mem.command, mem.since_onset_m, mem.onset_section = command, 0.0, mem.section
            else:
                mem.since_onset_m += speed[i] * obs.dt_s
            out.append(self._key(mem))
        return out

    def _key(self, mem: _EgoMemory) -> PreferenceKey:
        if mem.command in ("left", "right"):
            to_junction_m = COMMAND_ISSUE_M - mem.since_onset_m
            if -self.turn_hold_m <= to_junction_m <= self.turn_lead_m:
                k = self.turn_curvature_1pm if mem.command == "left" else -self.turn_curvature_1pm
                return mem.onset_section, as_bends(k)
        if mem.command == "straight":
            return mem.onset_section, ()
        return mem.section, mem.bends
