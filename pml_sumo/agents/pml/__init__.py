"""`pml` and `oracle-pml` (and their `-road`, `-paper`, `-straight` and `-tuned` variants):
covert-action selection against preference images.

Per decision and ego: imagine the mask H control steps ahead for each of K covert steering values,
score each by 1 - SSIM (scikit-image's definition, optionally on the bottom rows only) against
the ego's preference, and apply the argmin. `pml` imagines with the learned forward model (its
encoder runs once per ego, its decoder once per candidate, all egos batched); `oracle-pml`
imagines with the exact simulator (bicycle model + renderer), the ceiling that separates planner
limits from model limits. The last decision's scores and imagined masks are kept for inspection.
Lane preferences come from the road's cross-section at the ego (`CrossSectionPreferences`: valid
on any lane of any network, following the route's lanes), or from hand-picked PNG images chosen by
the ego's lane position.
On junction tracks, route commands switch the preference near each junction (`PlannerConfig`).
The registered agents are the same planner with settings: `pml` with `CAMERA_PLANNER` on the
`forward-small` model (preferences from what the ego's mask shows, imagined; fine candidates;
`pml-fast` the same with a ladder search over the candidates), `pml-straight` and `pml-paper` with
`STRAIGHT_PLANNER` (the paper's rule from the camera), and, reading the map, `pml-map` with
`ROUTE_PLANNER` (the road's own view along the route, imagined; fine candidates), `pml-road` with
`ROAD_PLANNER` (cross-section preferences bent as the lane bends) and `pml-tuned` with
`TUNED_PLANNER` (imagined lane preferences, fine candidates, near-field SSIM).

The package's modules: `config` (candidate sets, `PlannerConfig`, the route commands' constants),
`decision` (`Decision`, `refine_minimum`), `imaginers` (`Imaginer`, `LearnedImaginer`,
`ExactImaginer`), `planner` (`CovertActionPlanner`) and `presets` (the factories, the presets and
the registration of the agents, done on importing this package).
"""
from __future__ import annotations

from pml_sumo.agents.pml.config import (
    CANDIDATE_SETS,
    COMMAND_HOLD_M,
    COMMAND_LEAD_M,
    COMMAND_MODES,
    FINE_CANDIDATES,
    PREFERENCE_MODES,
    ROUTE_VIEW_HOLD_M,
    SYMMETRIC_CANDIDATES,
    PlannerConfig,
)
from pml_sumo.agents.pml.decision import Decision, refine_minimum
from pml_sumo.agents.pml.imaginers import EncodedMasks, ExactImaginer, Imaginer, LearnedImaginer, planner_device
from pml_sumo.agents.pml.planner import CovertActionPlanner, median_filtered
from pml_sumo.agents.pml.presets import (
    CAMERA_MODEL,
    CAMERA_PLANNER,
    FAST_PLANNER,
    LANE_PREFERENCE_SOURCES,
    ROAD_PLANNER,
    ROUTE_PLANNER,
    STRAIGHT_PLANNER,
    TUNED_PLANNER,
    make_camera_oracle,
    make_camera_pml,
    make_oracle,
    make_pml,
    planner_variant,
    track_commands_of,
)

__all__ = ["CAMERA_MODEL", "CAMERA_PLANNER", "CANDIDATE_SETS", "COMMAND_HOLD_M", "COMMAND_LEAD_M", "COMMAND_MODES",
           "FAST_PLANNER", "FINE_CANDIDATES", "LANE_PREFERENCE_SOURCES", "PREFERENCE_MODES", "ROAD_PLANNER",
           "ROUTE_PLANNER", "ROUTE_VIEW_HOLD_M", "STRAIGHT_PLANNER", "SYMMETRIC_CANDIDATES", "TUNED_PLANNER",
           "CovertActionPlanner", "Decision", "EncodedMasks", "ExactImaginer", "Imaginer", "LearnedImaginer",
           "PlannerConfig", "make_camera_oracle", "make_camera_pml", "make_oracle", "make_pml", "median_filtered",
           "planner_device", "planner_variant", "refine_minimum", "track_commands_of"]
