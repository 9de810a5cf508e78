"""Episode outcome rules, pure and in SUMO with deliberately bad controllers."""
from __future__ import annotations

import numpy as np
import pytest
from support.testnets import TEST_ROUTE, build_test_net, lane_route_centreline

from pml_sumo.agents.base import Observation, make_agent
from pml_sumo.driving.episode import EgoTask, Outcome, OutcomeRules, judge_outcomes, run_egos, run_episodes
from pml_sumo.driving.interface import AgentBase
from pml_sumo.driving.reference import ReferencePath
from pml_sumo.errors import ConfigError
from pml_sumo.sim.records import COLUMNS

RULES = OutcomeRules()


def _judge(**over):
    base = dict(dist_to_end_m=100.0, progress_m=50.0, length_m=150.0, deviation_m=0.1,
                collided=False, dropped=False, elapsed_s=10.0)
    base.update(over)
    return judge_outcomes(**{k: np.atleast_1d(v) for k, v in base.items()}, rules=RULES)[0]


def test_rules_each_and_precedence():
    assert _judge() is Outcome.ONGOING
    assert _judge(dist_to_end_m=4.9, progress_m=146.0) is Outcome.SUCCESS
    assert _judge(dist_to_end_m=5.1, progress_m=146.0) is Outcome.ONGOING
    # near the end point but early on the track (a loop): not a success
    assert _judge(dist_to_end_m=3.0, progress_m=20.0) is Outcome.ONGOING
    assert _judge(deviation_m=2.01) is Outcome.OFF_TRACK
    assert _judge(deviation_m=2.0) is Outcome.ONGOING
    assert _judge(collided=True) is Outcome.COLLISION
    assert _judge(dropped=True) is Outcome.DROPPED
    budget = 150.0 / (10 / 3.6) + 10.0
    assert RULES.time_budget_s(150.0) == pytest.approx(budget)
    assert _judge(elapsed_s=budget + 0.01) is Outcome.TIMEOUT
    assert _judge(elapsed_s=budget - 0.01) is Outcome.ONGOING
    # precedence: collision > off_track > success > dropped > timeout
    assert _judge(collided=True, deviation_m=3.0) is Outcome.COLLISION
    assert _judge(deviation_m=3.0, dist_to_end_m=1.0, progress_m=149.0) is Outcome.OFF_TRACK
    assert _judge(dropped=True, dist_to_end_m=1.0, progress_m=149.0) is Outcome.SUCCESS
    assert _judge(dropped=True, elapsed_s=1e4) is Outcome.DROPPED
    with pytest.raises(ConfigError, match="max_deviation_m"):
        OutcomeRules(max_deviation_m=0.0)


@pytest.fixture(scope="module")
def net_path(tmp_path_factory):
    return build_test_net(tmp_path_factory.mktemp("testnet"))


def _task(net_path, ego_id, lane=0, edges=TEST_ROUTE, start_m=0.0, length_m=None, speed=8.0,
          extend_m=0.0):
    centreline, lanes = lane_route_centreline(net_path, edges, lane)
    path = ReferencePath.from_polyline(centreline)
    xyz = path.xyz_m
    keep = (path.s_m >= start_m) & (path.s_m <= (length_m + start_m if length_m else np.inf))
    pts = xyz[keep]
    if extend_m:
        d = pts[-1] - pts[-2]
        d /= np.linalg.norm(d)
        pts = np.concatenate([pts, pts[-1] + np.arange(1, int(extend_m) + 1)[:, None] * d])
    return EgoTask(ego_id, ReferencePath.from_polyline(pts), tuple(edges), lanes[0],
                   speed_m_s=speed, lane_ids=tuple(lanes))


class ConstantAgent(AgentBase):
    needs_masks = False

    def __init__(self, value: float) -> None:
        self.value = value

    def reset(self, n_egos: int) -> None:
        pass

    def act(self, observation: Observation) -> np.ndarray:
        return np.full(observation.n_egos, self.value)


class FirstRowHardRight(AgentBase):
    """Row 0 steers hard right; the others follow mp."""

    inputs = frozenset({"speed", "map"})    # as mp's

    def __init__(self) -> None:
        self.mp = make_agent("mp")

    def reset(self, n_egos: int) -> None:
        self.mp.reset(n_egos)

    def act(self, observation: Observation) -> np.ndarray:
        out = self.mp.act(observation)
        out[0] = 1.0
        return out


def test_hard_steering_goes_off_track_others_succeed(net_path):
    tasks = [_task(net_path, "bad", 0, start_m=10.0, length_m=120.0),
             _task(net_path, "good", 1, start_m=10.0, length_m=120.0)]
    run = run_egos(net_path, tasks, FirstRowHardRight())
    bad, good = run.results
    assert bad.outcome == "off_track" and not bad.success
    assert "deviation" in bad.reason and bad.max_deviation_m > RULES.max_deviation_m
    assert good.outcome == "success" and good.mean_deviation_m < 0.05
    assert good.duration_s > bad.duration_s + 5.0  # the good one kept going
    rec = run.records
    assert list(rec.columns) == list(COLUMNS)
    last_bad = rec[rec.ego_id == "bad"].iloc[-1]
    assert last_bad.deviation_m > 2.0 and np.isnan(last_bad.steering)
    g = rec[rec.ego_id == "good"]
    assert (np.diff(g.time_s) > 0).all() and (np.diff(g.progress_m) > 0).all()
    assert g.lane_id.iloc[0] == "ab_1" and (g.speed_m_s == 8.0).all()
    assert g.progress_m.iloc[-1] > 120.0 - RULES.goal_radius_m - 0.5


def test_slow_ego_times_out(net_path):
    task = _task(net_path, "slow", 0, start_m=5.0, length_m=40.0, speed=1.0)
    (res,) = run_egos(net_path, [task], make_agent("mp"), record=False).results
    assert res.outcome == "timeout" and "budget" in res.reason
    assert res.duration_s == pytest.approx(RULES.time_budget_s(task.path.length_m), abs=0.11)
    assert res.progress_m < 40.0


def test_rear_end_collision_is_detected(net_path):
    front = _task(net_path, "front", 0, start_m=30.0, length_m=150.0, speed=2.0)
    rear = _task(net_path, "rear", 0, start_m=5.0, length_m=150.0, speed=12.0)
    run = run_egos(net_path, [front, rear], make_agent("mp"), record=False)
    outcomes = {r.ego_id: r.outcome for r in run.results}
    assert outcomes == {"front": "collision", "rear": "collision"}
    # 25 m gap (centre to centre) minus one car length closes at 10 m/s in about 2 s
    assert all(1.5 < r.duration_s < 2.5 for r in run.results)


def test_past_a_dead_end_the_ego_stays_off_lane(net_path):
    """moveToXY every step keeps an ego beyond the road's end; records show no lane there."""
    task = _task(net_path, "past", 0, edges=("fg",), start_m=150.0, extend_m=40.0)
    run = run_egos(net_path, [task], make_agent("mp"))
    (res,) = run.results
    assert res.outcome == "success" and res.max_deviation_m < 0.05
    rec = run.records
    beyond = rec[rec.x_m > 400.0 + 1.0]  # vehicle centre past the dead end at x = 400
    assert len(beyond) > 10
    assert (beyond.lane_id == "").all() and beyond.lane_offset_m.isna().all()


def test_ego_dropped_by_sumo_fails_others_continue(net_path):
    class RemovesFirstEgo(AgentBase):
        """At step 5 takes ego 'gone' out of SUMO behind the session's back, as SUMO may."""

        inputs = frozenset({"speed", "map"})    # as mp's

        def __init__(self) -> None:
            self.mp, self.calls = make_agent("mp"), 0

        def reset(self, n_egos: int) -> None:
            self.mp.reset(n_egos)

        def act(self, observation: Observation) -> np.ndarray:
            self.calls += 1
            if self.calls == 5:
                import libsumo

                libsumo.vehicle.unsubscribe("gone")
                libsumo.vehicle.remove("gone")
            return self.mp.act(observation)

    tasks = [_task(net_path, "gone", 0, start_m=5.0, length_m=60.0),
             _task(net_path, "stays", 1, start_m=5.0, length_m=60.0)]
    gone, stays = run_egos(net_path, tasks, RemovesFirstEgo(), record=False).results
    assert gone.outcome == "dropped" and "dropped" in gone.reason
    assert gone.duration_s == pytest.approx(0.5)
    assert stays.outcome == "success"


def test_max_steps_caps_the_episode_and_inputs_are_checked(net_path):
    task = _task(net_path, "capped", 0, start_m=5.0, length_m=100.0)
    (res,) = run_egos(net_path, [task], make_agent("mp"), max_steps=10).results
    assert res.outcome == "timeout" and res.n_steps == 11 and "max_steps=10" in res.reason
    with pytest.raises(ConfigError, match="unique"):
        run_egos(net_path, [task, task], make_agent("mp"))
    with pytest.raises(ConfigError, match="outside"):
        run_egos(net_path, [task], ConstantAgent(2.0))

    class NeedsMasks(ConstantAgent):
        needs_masks = True

    with pytest.raises(ConfigError, match="renderer"):
        run_egos(net_path, [task], NeedsMasks(0.0))


def test_renderer_masks_reach_the_agent(net_path):
    seen = []

    class MaskAgent(ConstantAgent):
        needs_masks = True

        def act(self, observation):
            seen.append((observation.masks.copy(), observation.active.copy()))
            return np.zeros(observation.n_egos)

    def renderer(states):
        assert states.ndim == 2 and states.shape[1] == 4  # rear-axle bicycle states
        return np.full((len(states), 8, 6), 200, dtype=np.uint8)

    task = _task(net_path, "m", 0, start_m=5.0, length_m=30.0)
    run_egos(net_path, [task], MaskAgent(0.0), renderer=renderer, max_steps=3)
    assert len(seen) == 3 and seen[0][0].shape == (1, 8, 6) and (seen[0][0] == 200).all()


def test_run_episodes_on_a_town(village):
    town = village
    variant = town.variant("A", 0)
    run = run_episodes(town, [variant], make_agent("mp"), speed_kmh=36.0)
    (res,) = run.results
    assert res.success and res.mean_deviation_m < 0.15
    assert res.speed_m_s == pytest.approx(10.0)
    assert set(run.records.lane_id) - {""} <= set(variant.lane_ids)


def test_drive_command_prints_outcome_and_saves_plot(tmp_path, capsys):
    import argparse

    from pml_sumo.commands import drive

    parser = argparse.ArgumentParser()
    drive.add_arguments(parser)
    png, csv = tmp_path / "drive.png", tmp_path / "drive.csv"
    args = parser.parse_args(["--town", "village", "--track", "J", "--lane", "1", "--agent", "mp",
                              "--agent-option", "lookahead_time_s=0.5", "--plot", str(png),
                              "--records", str(csv)])
    assert drive.run(args) == 0
    out = capsys.readouterr().out
    assert "village J1" in out and "success" in out and "mean deviation" in out
    assert png.stat().st_size > 10_000 and png.read_bytes()[:4] == b"\x89PNG"
    import pandas as pd

    assert list(pd.read_csv(csv).columns) == list(COLUMNS)
    bad = parser.parse_args(["--town", "village", "--track", "J", "--agent", "nope"])
    with pytest.raises(ConfigError, match="known agents"):
        drive.run(bad)


def test_step_recorder_rows_sorted_by_ego_then_step():
    from pml_sumo.sim.records import StepRecorder

    rec = StepRecorder(["a", "b", "c"])
    assert list(rec.to_frame().columns) == list(COLUMNS) and len(rec.to_frame()) == 0
    for step in range(3):
        rows = np.array([0, 2]) if step < 2 else np.array([2])
        k = len(rows)
        rec.append(step, rows, time_s=0.1 * step, x_m=rows * 10.0 + step, y_m=np.zeros(k),
                   z_m=np.zeros(k), yaw_rad=np.zeros(k), steering=np.full(k, 0.5),
                   speed_m_s=np.full(k, 8.0), lane_id=[f"l{r}" for r in rows],
                   lane_offset_m=np.full(k, np.nan), deviation_m=np.zeros(k),
                   progress_m=np.full(k, float(step)))
    frame = rec.to_frame()
    assert len(rec) == 5
    assert list(frame.ego_id) == ["a", "a", "c", "c", "c"]
    assert list(frame.step) == [0, 1, 0, 1, 2]
    assert list(frame.x_m) == [0.0, 1.0, 20.0, 21.0, 22.0]
    assert list(frame.lane_id) == ["l0", "l0", "l2", "l2", "l2"]
    with pytest.raises(ValueError, match="entries"):
        rec.append(3, np.array([1]), time_s=0.3, x_m=np.zeros(2), y_m=np.zeros(1), z_m=np.zeros(1),
                   yaw_rad=np.zeros(1), steering=np.zeros(1), speed_m_s=np.zeros(1),
                   lane_id=["x"], lane_offset_m=np.zeros(1), deviation_m=np.zeros(1),
                   progress_m=np.zeros(1))


def test_stepper_outcome_kernel_matches_the_rules():
    from pml_sumo.driving._step_kernels import outcome_codes as kernel
    from pml_sumo.driving.outcomes import outcome_codes

    rng = np.random.default_rng(3)
    n = 5000
    kw = dict(dist_to_end_m=rng.uniform(0.0, 10.0, n), progress_m=rng.uniform(140.0, 150.0, n),
              length_m=rng.choice([150.0, 300.0], n), deviation_m=rng.uniform(0.0, 3.0, n),
              collided=rng.random(n) < 0.1, dropped=rng.random(n) < 0.1, elapsed_s=rng.uniform(0.0, 130.0, n))
    kw["deviation_m"][:20] = np.nan
    kw["elapsed_s"][20:40] = 150.0 / RULES.budget_speed_m_s + RULES.budget_margin_s   # on the budget: no timeout
    want = outcome_codes(**kw, rules=RULES)
    got = kernel(*kw.values(), RULES.goal_radius_m, RULES.max_deviation_m, RULES.budget_speed_m_s, RULES.budget_margin_s)
    assert len(set(want.tolist())) == 6   # every outcome occurs
    np.testing.assert_array_equal(got, want)


def test_stepper_judge_kernel_is_the_array_bookkeeping():
    from pml_sumo.driving._step_kernels import judge_rows
    from pml_sumo.driving.outcomes import outcome_codes

    rng = np.random.default_rng(8)
    n = 300
    rows = np.sort(rng.choice(n, 200, replace=False))
    centre, end = rng.uniform(0, 20, (len(rows), 2)), rng.uniform(0, 20, (n, 2))
    s, dev = rng.uniform(140, 150, len(rows)), rng.uniform(0, 3, len(rows))
    dev[:5] = [np.nan, 0.0, -0.0, 2.0, 5.0]
    length, start = rng.choice([150.0, 300.0], n), rng.integers(0, 900, n)
    collided, dropped = rng.random(n) < 0.1, rng.random(n) < 0.1
    dsum, dmax, done = rng.uniform(0, 9, n), rng.uniform(0, 3, n), rng.integers(0, 50, n)
    dmax[rows[:3]] = [np.nan, -0.0, 0.0]
    want_sum, want_max, want_done = dsum.copy(), dmax.copy(), done.copy()
    want_sum[rows] += dev
    want_max[rows] = np.maximum(want_max[rows], dev)
    want_done[rows] += 1
    elapsed = (1000 - start[rows]) * 0.1
    want = outcome_codes(dist_to_end_m=np.hypot(*(centre - end[rows]).T), progress_m=s, length_m=length[rows],
                         deviation_m=dev, collided=collided[rows], dropped=dropped[rows], elapsed_s=elapsed, rules=RULES)
    codes, got_elapsed = judge_rows(rows, centre, s, dev, end, length, collided, dropped, start, 1000, 0.1, dsum, dmax,
                                    done, RULES.goal_radius_m, RULES.max_deviation_m, RULES.budget_speed_m_s,
                                    RULES.budget_margin_s)
    np.testing.assert_array_equal(codes, want)
    np.testing.assert_array_equal(got_elapsed, elapsed)
    for got, ref in ((dsum, want_sum), (dmax, want_max), (done, want_done)):
        np.testing.assert_array_equal(got, ref)
    assert np.signbit(dmax[rows[1]]) == np.signbit(want_max[rows[1]])   # numpy.maximum's choice between zeros
