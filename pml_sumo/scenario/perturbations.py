"""Perturbations: the robustness conditions an episode runs under (`Perturbation`), the named
presets (`PRESET_PERTURBATIONS`), the graded robustness suite (`ROBUSTNESS_FAMILIES`, five
severities each; `robustness_perturbations`) and `perturbation_from` for specs on the command line
or in a matrix file (applied by `pml_sumo.scenario.perturb` and the worker; `pml_sumo.eval.scenario`
re-exports them)."""
from __future__ import annotations

import math
import re
from dataclasses import asdict, dataclass, fields
from typing import Any, Mapping, Sequence

from pml_sumo.driving.starts import DEFAULT_HEADING_MAX_DEG, DEFAULT_LATERAL_MAX_M, StartSpread
from pml_sumo.errors import ConfigError

_NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.+-]*$")


def _check_range(obj: Any, name: str, lo: float, hi: float) -> None:
    v = getattr(obj, name)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and lo <= v <= hi):
        raise ConfigError(f"{type(obj).__name__} {getattr(obj, 'name', '')!r}: {name} must be in "
                          f"[{lo:g}, {hi:g}], got {v!r}")
    object.__setattr__(obj, name, float(v))



@dataclass(frozen=True)
class Perturbation:
    """A named robustness condition; the defaults are the unperturbed baseline.

    speed_kmh: constant speed. steer_noise_std: Gaussian noise added to the steering command
    (units of the [-1, 1] command), clipped. delay_s: actuation delay (a multiple of the step).
    mask_flip_prob: per-pixel probability of inverting the road mask. mask_blur_sigma_px:
    Gaussian blur of the mask. mask_drop_rows_prob: per-row probability of blanking a mask row.
    traffic_veh_h: SUMO background traffic along the ego's route (vehicles per hour).
    lane_width_m: drive a copy of the town rebuilt with this lane width (None: as built).
    mask_blobs: occluding blobs (road hidden) per mask, each `BLOB_RADIUS_FRACTION` of the width.
    camera_height_delta_m / camera_pitch_delta_deg: the masks come from a camera moved from the
    agent's training camera by this much (higher, pitched further down).
    start_lateral_max_m / start_heading_max_deg: half-widths of the random start distribution
    (`pml_sumo.driving.starts`; a scenario with `start="ideal"` ignores them).
    family / severity: the robustness family and level (1..5) this condition belongs to, if any.
    """

    name: str = "none"
    speed_kmh: float = 30.0
    steer_noise_std: float = 0.0
    delay_s: float = 0.0
    mask_flip_prob: float = 0.0
    mask_blur_sigma_px: float = 0.0
    mask_drop_rows_prob: float = 0.0
    traffic_veh_h: float = 0.0
    lane_width_m: float | None = None
    mask_blobs: float = 0.0
    camera_height_delta_m: float = 0.0
    camera_pitch_delta_deg: float = 0.0
    start_lateral_max_m: float = DEFAULT_LATERAL_MAX_M
    start_heading_max_deg: float = DEFAULT_HEADING_MAX_DEG
    family: str = ""
    severity: int = 0

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not _NAME_RE.fullmatch(self.name):
            raise ConfigError(f"perturbation name {self.name!r} must be letters, digits, '_', "
                              "'-', '.', '+' (starting with a letter or digit)")
        _check_range(self, "speed_kmh", 1.0, 130.0)
        _check_range(self, "steer_noise_std", 0.0, 2.0)
        _check_range(self, "delay_s", 0.0, 2.0)
        _check_range(self, "mask_flip_prob", 0.0, 1.0)
        _check_range(self, "mask_blur_sigma_px", 0.0, 20.0)
        _check_range(self, "mask_drop_rows_prob", 0.0, 1.0)
        _check_range(self, "traffic_veh_h", 0.0, 5000.0)
        if self.lane_width_m is not None:
            _check_range(self, "lane_width_m", 2.0, 6.0)
        _check_range(self, "mask_blobs", 0.0, 20.0)
        if self.mask_blobs != int(self.mask_blobs):
            raise ConfigError(f"perturbation {self.name!r}: mask_blobs must be a whole number, got {self.mask_blobs!r}")
        _check_range(self, "camera_height_delta_m", -1.0, 2.0)
        _check_range(self, "camera_pitch_delta_deg", -10.0, 10.0)
        _check_range(self, "start_lateral_max_m", 0.0, 3.0)
        _check_range(self, "start_heading_max_deg", 0.0, 25.0)
        if not isinstance(self.family, str) or not (self.family == "" or _NAME_RE.fullmatch(self.family)):
            raise ConfigError(f"perturbation {self.name!r}: family {self.family!r} must be a name")
        if isinstance(self.severity, bool) or not isinstance(self.severity, int) or not 0 <= self.severity <= 10:
            raise ConfigError(f"perturbation {self.name!r}: severity must be an int in 0..10, got {self.severity!r}")

    @property
    def has_mask_noise(self) -> bool:
        return bool(self.mask_flip_prob or self.mask_blur_sigma_px or self.mask_drop_rows_prob
                    or self.mask_blobs)

    @property
    def moves_camera(self) -> bool:
        return bool(self.camera_height_delta_m or self.camera_pitch_delta_deg)

    @property
    def start_spread(self) -> StartSpread:
        return StartSpread(self.start_lateral_max_m, self.start_heading_max_deg)

    def params(self) -> dict[str, Any]:
        """Every field but the name (and the family labels)."""
        d = asdict(self)
        for k in ("name", "family", "severity"):
            d.pop(k)
        return d

    def describe(self) -> str:
        """The fields that differ from the baseline, e.g. `speed_kmh=60`."""
        base = Perturbation()
        diff = [f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
                for k, v in self.params().items() if v != getattr(base, k)]
        return ", ".join(diff) or "baseline"


PRESET_PERTURBATIONS: dict[str, Perturbation] = {p.name: p for p in (
    Perturbation("none"),
    Perturbation("mask-flip", mask_flip_prob=0.05),
    Perturbation("mask-blur", mask_blur_sigma_px=2.0),
    Perturbation("mask-drop", mask_drop_rows_prob=0.1),
    Perturbation("steer-noise", steer_noise_std=0.1),
    Perturbation("delay", delay_s=0.2),
    Perturbation("speed-20", speed_kmh=20.0),
    Perturbation("speed-45", speed_kmh=45.0),
    Perturbation("speed-60", speed_kmh=60.0),
    Perturbation("traffic", traffic_veh_h=600.0),
    Perturbation("lanes-3.0m", lane_width_m=3.0),
    Perturbation("lanes-4.5m", lane_width_m=4.5),
)}
ROBUSTNESS_SET = tuple(PRESET_PERTURBATIONS)

# The graded robustness suite: each family changes one field, at five severities (1 = mildest).
ROBUSTNESS_FAMILIES: dict[str, tuple[str, tuple[float, ...]]] = {
    "mask-flip": ("mask_flip_prob", (0.01, 0.02, 0.05, 0.1, 0.2)),
    "mask-blur": ("mask_blur_sigma_px", (0.5, 1.0, 2.0, 3.0, 4.0)),
    "mask-drop": ("mask_drop_rows_prob", (0.05, 0.1, 0.2, 0.3, 0.5)),
    "mask-blobs": ("mask_blobs", (1, 2, 3, 4, 6)),
    "steer-noise": ("steer_noise_std", (0.05, 0.1, 0.2, 0.3, 0.5)),
    "delay": ("delay_s", (0.1, 0.2, 0.3, 0.4, 0.5)),
    "speed": ("speed_kmh", (40.0, 50.0, 60.0, 70.0, 90.0)),
    "lane-width": ("lane_width_m", (3.25, 3.0, 2.75, 2.5, 2.25)),
    "camera-height": ("camera_height_delta_m", (0.1, 0.2, 0.3, 0.4, 0.5)),
    "camera-pitch": ("camera_pitch_delta_deg", (1.0, 2.0, 3.0, 4.0, 5.0)),
    "start-offset": ("start_lateral_max_m", (0.75, 1.0, 1.25, 1.5, 2.0)),
    "traffic": ("traffic_veh_h", (200.0, 400.0, 600.0, 900.0, 1200.0)),
}
ROBUSTNESS_TOWNS = ("village", "bridges")
ROBUSTNESS_TRACKS = ("B",)
ROBUSTNESS_SEEDS = (0, 1)          # x 4 lanes x 2 towns = 16 episodes per agent and condition


def robustness_perturbations(families: Sequence[str] | None = None) -> tuple[Perturbation, ...]:
    """The baseline and every family at its five severities, named `<family>-<severity>`."""
    names = list(ROBUSTNESS_FAMILIES) if families is None else list(families)
    unknown = [f for f in names if f not in ROBUSTNESS_FAMILIES]
    if unknown:
        raise ConfigError(f"unknown robustness families {unknown}; valid: {', '.join(ROBUSTNESS_FAMILIES)}")
    out = [Perturbation("none")]
    for fam in names:
        field_name, levels = ROBUSTNESS_FAMILIES[fam]
        for k, value in enumerate(levels, start=1):
            out.append(Perturbation(f"{fam}-{k}", family=fam, severity=k, **{field_name: value}))
    return tuple(out)


def perturbation_from(spec: str | Mapping[str, Any] | Perturbation) -> Perturbation:
    """A perturbation from a preset name, `NAME:key=value,key=value`, or a mapping of fields."""
    if isinstance(spec, Perturbation):
        return spec
    if isinstance(spec, Mapping):
        return _dataclass_from(Perturbation, dict(spec), "perturbation")
    if not isinstance(spec, str) or not spec:
        raise ConfigError(f"a perturbation is a preset name, NAME:key=value,... or a mapping; "
                          f"got {spec!r}")
    name, sep, rest = spec.partition(":")
    if not sep:
        if name not in PRESET_PERTURBATIONS:
            raise ConfigError(f"unknown perturbation preset {name!r}; presets: "
                              f"{', '.join(PRESET_PERTURBATIONS)} (or NAME:key=value,...)")
        return PRESET_PERTURBATIONS[name]
    values: dict[str, Any] = {"name": name}
    for item in filter(None, rest.split(",")):
        key, eq, value = item.partition("=")
        if not eq:
            raise ConfigError(f"perturbation {spec!r}: {item!r} is not key=value")
        values[key.strip()] = _parse_scalar(value.strip())
    return _dataclass_from(Perturbation, values, "perturbation")


def _dataclass_from(cls: type, values: dict[str, Any], what: str) -> Any:
    valid = {f.name for f in fields(cls)}
    unknown = sorted(set(values) - valid)
    if unknown:
        raise ConfigError(f"unknown {what} key(s) {unknown}; valid: {sorted(valid)}")
    return cls(**values)


def _parse_scalar(text: str) -> Any:
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return None if text.lower() in ("none", "null") else text


def check_delay_in_steps(pert: Perturbation, step_length_s: float) -> None:
    """A perturbation's actuation delay is a whole number of simulation steps (checked before any episode)."""
    steps = round(pert.delay_s / step_length_s)
    if abs(steps * step_length_s - pert.delay_s) > 1e-6:
        nearby = sorted({max(steps - 1, 0) * step_length_s, steps * step_length_s, (steps + 1) * step_length_s})
        raise ConfigError(f"perturbation {pert.name!r}: delay_s={pert.delay_s:g} is not a whole number of "
                          f"{step_length_s:g} s steps; give e.g. {' or '.join(f'{v:g}' for v in nearby)}")
