"""Per-step records of every ego, collected as column arrays and returned as one pandas table.

One row per ego and step: `ego_id, step, time_s, x_m, y_m, z_m, yaw_rad, steering, speed_m_s,
lane_id, lane_offset_m, deviation_m, progress_m`. `x_m, y_m` are the vehicle centre; `z_m` is
SUMO's elevation of the vehicle; `steering` is the command applied from this step to the next
(NaN on an episode's last row); `lane_id` / `lane_offset_m` are SUMO's lane and the lateral position
in it of SUMO's reference point, the front bumper, positive left ("" / NaN when off every lane); `deviation_m` and `progress_m` refer to the ego's track.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
import pandas as pd

COLUMNS = ("ego_id", "step", "time_s", "x_m", "y_m", "z_m", "yaw_rad", "steering", "speed_m_s",
           "lane_id", "lane_offset_m", "deviation_m", "progress_m")
_FLOAT_COLUMNS = COLUMNS[2:9] + COLUMNS[10:]


class StepRecorder:
    """Accumulates rows for a fixed batch of egos; `rows` select which egos a call covers."""

    def __init__(self, ego_ids: Sequence[str]) -> None:
        self.ego_ids = np.asarray(list(ego_ids), dtype=object)
        self._rows: list[np.ndarray] = []
        self._steps: list[np.ndarray] = []
        self._lanes: list[list[str]] = []
        self._floats: list[np.ndarray] = []  # per call (len(_FLOAT_COLUMNS), K)

    def append(self, step: int, rows: np.ndarray, *, time_s: np.ndarray | float,
               x_m: np.ndarray, y_m: np.ndarray, z_m: np.ndarray, yaw_rad: np.ndarray,
               steering: np.ndarray, speed_m_s: np.ndarray, lane_id: Sequence[str],
               lane_offset_m: np.ndarray, deviation_m: np.ndarray,
               progress_m: np.ndarray) -> None:
        """Add one row per index in `rows (K,)`; every value array is `(K,)` (time may be scalar)."""
        rows = np.asarray(rows, dtype=np.intp)
        k = len(rows)
        if k == 0:
            return
        if len(lane_id) != k:
            raise ValueError(f"lane_id has {len(lane_id)} entries for {k} rows")
        time_col = np.full(k, time_s, dtype=float) if np.ndim(time_s) == 0 else time_s
        # order of _FLOAT_COLUMNS
        try:
            block = np.array([time_col, x_m, y_m, z_m, yaw_rad, steering, speed_m_s,
                              lane_offset_m, deviation_m, progress_m], dtype=float)
        except ValueError as exc:  # ragged lengths
            raise ValueError(f"record values must each have {k} entries: {exc}") from None
        if block.shape != (len(_FLOAT_COLUMNS), k):
            raise ValueError(f"record values must each have {k} entries, got {block.shape}")
        self._floats.append(block)
        self._rows.append(rows.copy())
        self._steps.append(np.full(k, step, dtype=np.int64))
        self._lanes.append(list(lane_id))

    def __len__(self) -> int:
        return int(sum(len(r) for r in self._rows))

    def to_frame(self):  # -> pandas.DataFrame
        """All rows, sorted by ego then step."""
        if not self._rows:
            return pd.DataFrame({c: pd.Series(dtype=object if c in ("ego_id", "lane_id")
                                               else "int64" if c == "step" else float)
                                 for c in COLUMNS})
        rows = np.concatenate(self._rows)
        data = {"ego_id": self.ego_ids[rows], "step": np.concatenate(self._steps)}
        floats = np.concatenate(self._floats, axis=1)
        for i, c in enumerate(_FLOAT_COLUMNS):
            data[c] = floats[i]
        data["lane_id"] = np.array([s for lanes in self._lanes for s in lanes], dtype=object)
        frame = pd.DataFrame(data)[list(COLUMNS)]
        order = np.lexsort((frame["step"].to_numpy(), rows))
        return frame.iloc[order].reset_index(drop=True)
