"""Traffic that matters: SUMO's other vehicles drawn in the ego masks, contact with them a failure."""
from __future__ import annotations

import numpy as np

from pml_sumo.agents.base import make_agent
from pml_sumo.driving.episode import run_egos, tasks_from_variants
from pml_sumo.driving.interface import AgentBase, Observation
from pml_sumo.sim.session import SumoSession
from pml_sumo.views.ego_view import EgoView


class RecordingMp(AgentBase):
    """mp steering, remembering the masks and states it was shown."""

    inputs = frozenset({"mask", "speed", "map"})

    def __init__(self) -> None:
        self.mp = make_agent("mp")
        self.seen: list[tuple[np.ndarray, np.ndarray]] = []

    def reset(self, n_egos: int) -> None:
        self.mp.reset(n_egos)

    def act(self, observation: Observation) -> np.ndarray:
        self.seen.append((observation.masks[0].copy(), observation.states[0].copy()))
        return self.mp.act(observation)


def test_a_stopped_car_shows_in_the_mask_and_ends_the_episode(village):
    (task,) = tasks_from_variants([village.variant("A", 0)])
    lane_index = int(task.start_lane_id.rsplit("_", 1)[1])
    drawn, plain = EgoView(village, image_size_px=64, vehicles=True), EgoView(village, image_size_px=64)
    agent = RecordingMp()
    with SumoSession(village.net_path) as session:
        session.add_stopped_vehicle("parked", task.route_edges[2:], lane_index, 10.0)
        boxes = session.traffic_boxes()
        assert boxes.shape == (1, 5) and boxes[0, 3] == 4.6
        (res,) = run_egos(village.net_path, [task], agent, renderer=drawn.render, session=session,
                          draw_traffic=True, record=False).results
    assert res.outcome == "collision" and not res.success and res.progress_m < task.path.length_m - 50
    differs = [int((m != plain.render(s[None])[0]).sum()) for m, s in agent.seen]
    assert differs[-1] > 20                  # close to the car, it covers part of the view
    assert max(differs[:5]) < differs[-1]    # and it grows as the ego comes nearer
