"""Planner variants for choosing the candidate search on validation networks (`--agent-module`).

`pml-ladder-<S>`: the default `pml` (ROUTE_PLANNER) imagining a ladder of candidates with first
stride S (`pml_sumo.agents.candidate_search`) instead of all 21; `oracle-pml-ladder-<S>`: the
exact imaginer with it; `pml-ladder-<S>-inner`: its first rung without the end candidates (+-1).
Chosen on the validation networks (seeds 2 and 3), never on the suite's.
"""
from __future__ import annotations

from pml_sumo.agents.base import register_agent
from pml_sumo.agents.pml import ROUTE_PLANNER, make_oracle, make_pml, planner_variant

for _stride in (2, 4, 8):
    _extra = {**ROUTE_PLANNER, "search": "ladder", "search_stride": _stride}
    register_agent(f"pml-ladder-{_stride}", planner_variant(make_pml, _extra),
                   f"pml imagining a ladder of candidates (first stride {_stride})",
                   contract_kwargs=lambda: {"town": "village"})
    register_agent(f"oracle-pml-ladder-{_stride}", planner_variant(make_oracle, _extra),
                   f"oracle-pml imagining a ladder of candidates (first stride {_stride})",
                   contract_kwargs=lambda: {"town": "village"})
    register_agent(f"pml-ladder-{_stride}-inner", planner_variant(make_pml, {**_extra, "search_ends": False}),
                   f"pml-ladder-{_stride} without the end candidates in its first rung",
                   contract_kwargs=lambda: {"town": "village"})
