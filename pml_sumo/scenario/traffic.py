"""Background traffic of an episode: SUMO flows along the ego's own route."""
from __future__ import annotations

from typing import Any

from pml_sumo.sim.session import FlowSpec

TRAFFIC_BEGIN_S = 3.0   # background flows start after the egos are inserted


def traffic_flows(variant: Any, vehicles_per_hour: float) -> tuple[FlowSpec, ...]:
    """One flow of `vehicles_per_hour` over the edges of track variant `variant` (none at <= 0)."""
    if vehicles_per_hour <= 0:
        return ()
    edges = tuple(variant.edges)
    return (FlowSpec(from_edge=edges[0], to_edge=edges[-1], vehicles_per_hour=vehicles_per_hour,
                     begin_s=TRAFFIC_BEGIN_S, via_edges=edges[1:-1]),)
