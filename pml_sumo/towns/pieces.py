"""Names of the pieces netconvert splits a long edge into: `E`, `E.<pos>`, ... (pos in metres)."""
from __future__ import annotations


def is_piece_of(edge_id: str, base_id: str) -> bool:
    """True for `E.<pos>`, a piece netconvert split off edge `E` at `pos` metres."""
    head, dot, tail = edge_id.rpartition(".")
    if not dot or head != base_id:
        return False
    try:
        float(tail)
    except ValueError:
        return False
    return True


def base_edge_of(edge_id: str) -> str:
    """The edge a piece was split off (`E` for `E.<pos>`), else the id itself."""
    head = edge_id.rpartition(".")[0]
    return head if is_piece_of(edge_id, head) else edge_id


SECTION_LENGTH_M = 150.0


def section_label(lane_id: str, lane_pos_m: float) -> str:
    """The place a dataset sample is grouped by: `<edge>@<k>` for the k-th 150 m of an edge, or
    `junction<id>` inside a junction (held-out splits are drawn by place, never by frame)."""
    edge = lane_id.rsplit("_", 1)[0]
    if edge.startswith(":"):
        return f"junction{edge.split('_')[0]}"
    return f"{edge}@{int(lane_pos_m // SECTION_LENGTH_M)}"
