"""Planner variants for tuning bent lane preferences on validation networks (`--agent-module`).

`pml-bend-<N>`: `pml` with `bend_ahead_m=N`; `pml-tuned-bend-<N>`: `pml-tuned` with it;
`oracle-pml-bend-<N>`: the exact imaginer with it (the ceiling of the rule).
Tune on networks generated for validation (make-networks seed 2), never on the suite's.
"""
from __future__ import annotations

from pml_sumo.agents.base import register_agent
from pml_sumo.agents.pml import ROAD_PLANNER, TUNED_PLANNER, make_oracle, make_pml, planner_variant

for _m in (5, 7, 10, 15, 20, 30):
    register_agent(f"pml-bend-{_m}", planner_variant(make_pml, {"bend_ahead_m": float(_m)}),
                   f"pml, lane preferences bent over {_m} m", contract_kwargs=lambda: {"town": "village"})
    register_agent(f"pml-tuned-bend-{_m}", planner_variant(make_pml, {**TUNED_PLANNER, "bend_ahead_m": float(_m)}),
                   f"pml-tuned, lane preferences bent over {_m} m", contract_kwargs=lambda: {"town": "village"})
    register_agent(f"oracle-pml-bend-{_m}", planner_variant(make_oracle, {"bend_ahead_m": float(_m)}),
                   f"oracle-pml, lane preferences bent over {_m} m", contract_kwargs=lambda: {"town": "village"})

for _name, _extra in (("fine", {"candidates": "fine"}), ("refine", {"refine": True})):
    register_agent(f"pml-{_name}-bend-10", planner_variant(make_pml, {**_extra, "bend_ahead_m": 10.0}),
                   f"pml-bend-10 with {_extra}", contract_kwargs=lambda: {"town": "village"})

for _name, _edges in (("w5", (0.0, 5.0, 10.0, 20.0)), ("w3", (0.0, 3.0, 6.0, 10.0, 15.0, 25.0))):
    register_agent(f"pml-bend-{_name}", planner_variant(make_pml, {"bend_windows_m": _edges}),
                   f"pml, preferences bent piece by piece over windows {_edges}",
                   contract_kwargs=lambda: {"town": "village"})
    register_agent(f"pml-fine-bend-{_name}", planner_variant(make_pml, {"bend_windows_m": _edges, "candidates": "fine"}),
                   f"pml-fine, preferences bent piece by piece over windows {_edges}",
                   contract_kwargs=lambda: {"town": "village"})

# `pml-road`'s rule (ROAD_PLANNER) with the SSIM on the near field, or bends seen less far ahead;
# compared on the validation networks of seeds 2 and 3 (`git show 836f29d:docs/generalisation.md`)
for _name, _extra in (("near30", {"crop_top_frac": 0.3}), ("near45", {"crop_top_frac": 0.45}),
                      ("w15", {"bend_windows_m": (0.0, 3.0, 6.0, 10.0, 15.0)})):
    register_agent(f"pml-road-{_name}", planner_variant(make_pml, {**ROAD_PLANNER, **_extra}),
                   f"pml with {_extra}", contract_kwargs=lambda: {"town": "village"})
    register_agent(f"oracle-pml-road-{_name}", planner_variant(make_oracle, {**ROAD_PLANNER, **_extra}),
                   f"oracle-pml with {_extra}", contract_kwargs=lambda: {"town": "village"})
