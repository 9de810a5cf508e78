"""Planner variants for choosing the candidate search on validation networks (`--agent-module`).

`pml-ladder-<S>`: `pml-map`'s rule (ROUTE_PLANNER) imagining a ladder of candidates with first
stride S (`pml_sumo.agents.candidate_search`) instead of all 21 (`pml-ladder-4` is `pml-map` with
`pml-fast`'s search); `oracle-pml-ladder-<S>`: the exact imaginer with it; `-inner`: the first rung
without the end candidates (+-1; the setting of `pml` and `oracle-pml-ladder` at commit 772bf1f,
`git show 836f29d:docs/generalisation.md`).
Chosen on the validation networks (seeds 2 and 3), never on the suite's.
"""
from __future__ import annotations

from pml_sumo.agents.base import register_agent
from pml_sumo.agents.pml import ROUTE_PLANNER, make_oracle, make_pml, planner_variant

for _stride in (2, 4, 8):
    for _suffix, _ends in (("", True), ("-inner", False)):
        _extra = {**ROUTE_PLANNER, "search": "ladder", "search_stride": _stride, "search_ends": _ends}
        _what = f"a ladder of candidates (first stride {_stride}{'' if _ends else ', no end candidates'})"
        register_agent(f"pml-ladder-{_stride}{_suffix}", planner_variant(make_pml, _extra), f"pml imagining {_what}",
                       contract_kwargs=lambda: {"town": "village"})
        register_agent(f"oracle-pml-ladder-{_stride}{_suffix}", planner_variant(make_oracle, _extra),
                       f"oracle-pml imagining {_what}", contract_kwargs=lambda: {"town": "village"})
