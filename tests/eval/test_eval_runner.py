"""The runner end to end on tiny matrices (mp on the village's short tracks, 2 workers):
resume after an interruption, a worker killed mid-episode, batch independence, the Ray backend.
"""
from __future__ import annotations

import os
import signal

import numpy as np
import pandas as pd
import pytest
from pml_sumo.eval.results import read_results
from pml_sumo.eval.runner import run_matrix
from pml_sumo.eval.scenario import Matrix, Perturbation, Scenario
from pml_sumo.eval.tables import paper_table
from pml_sumo.eval.worker import Batch, run_batch

import pml_sumo
from pml_sumo.agents.base import make_agent, register_agent
from pml_sumo.driving.interface import AgentBase

CRASH_MARKER_ENV = "PML_SUMO_TEST_CRASH_MARKER"
CRASH_AT_STEP = 30
THIS_MODULE = __name__      # workers import it to register the crashing agent
SMALL = dict(towns=("village",), tracks=("A", "B"), agents=("mp",), max_egos_per_session=4)
KEY = ["episode_id", "outcome", "success", "mean_deviation_m", "max_deviation_m", "steps",
       "lane_departure_s", "steering_change_mean", "progress_m"]


class CrashOnce(AgentBase):
    """Drives like mp; the first instance anywhere to reach step 30 SIGKILLs its own process."""

    inputs = frozenset({"speed", "map"})    # as mp's

    def __init__(self) -> None:
        self.inner = make_agent("mp")
        self.steps = 0

    def reset(self, n_egos: int) -> None:
        self.inner.reset(n_egos)
        self.steps = 0

    def act(self, obs):
        self.steps += 1
        marker = os.environ.get(CRASH_MARKER_ENV)
        if marker and self.steps == CRASH_AT_STEP:
            try:
                os.close(os.open(marker, os.O_CREAT | os.O_EXCL | os.O_WRONLY))
            except FileExistsError:
                pass
            else:
                os.kill(os.getpid(), signal.SIGKILL)
        return self.inner.act(obs)


register_agent("crash-once", CrashOnce, "test agent: mp that kills its worker once",
               replace=True)


def _key(df: pd.DataFrame) -> pd.DataFrame:
    return df[KEY].sort_values("episode_id").reset_index(drop=True)


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    out = tmp_path_factory.mktemp("full")
    df = pml_sumo.evaluate(**{k: list(v) if isinstance(v, tuple) else v for k, v in SMALL.items()},
                           out_dir=out, workers=2, progress=False)
    return out, df


def test_api_rows_and_traces(uninterrupted):
    out, df = uninterrupted
    assert len(df) == 8 and set(df["outcome"]) == {"success"}
    assert df.attrs["results_dir"] == str(out)
    assert (df["mean_deviation_m"] < 0.05).all() and (df["steps"] > 100).all()
    assert set(df["track_kind"]) == {"straight", "one_turn"}
    assert df["worker"].str.startswith("local:").all()
    for rel in df["trace"]:
        trace = pd.read_csv(out / rel)
        assert {"x_m", "y_m", "deviation_m", "steering", "progress_m"} <= set(trace.columns)
    row = df.iloc[0]
    trace = pd.read_csv(out / row["trace"])
    assert len(trace) == row["steps"]
    assert trace["deviation_m"].mean() == pytest.approx(row["mean_deviation_m"], rel=1e-5, abs=1e-9)


def test_resume_after_interruption_gives_the_same_table(uninterrupted, tmp_path):
    _, full = uninterrupted
    seen = []

    def stop_after_three(row):
        seen.append(row["episode_id"])
        if len(seen) == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_matrix(Matrix(**SMALL), tmp_path, workers=2, progress=False, on_row=stop_after_three)
    partial = read_results(tmp_path / "results.csv")
    assert 3 <= len(partial) < 8
    resumed_rows = []
    df = run_matrix(Matrix(**SMALL), tmp_path, workers=2, progress=False,
                    on_row=lambda r: resumed_rows.append(r["episode_id"]))
    assert not set(resumed_rows) & set(partial["episode_id"])       # finished ones skipped
    assert len(read_results(tmp_path / "results.csv")) == 8          # nothing run twice
    pd.testing.assert_frame_equal(_key(df), _key(full), rtol=1e-9)
    pd.testing.assert_frame_equal(paper_table(read_results(tmp_path / "results.csv")),
                                  paper_table(full))
    again = []
    run_matrix(Matrix(**SMALL), tmp_path, workers=2, progress=False, on_row=again.append)
    assert again == []


def test_killed_worker_costs_only_its_episode(uninterrupted, tmp_path, monkeypatch):
    _, full = uninterrupted
    monkeypatch.setenv(CRASH_MARKER_ENV, str(tmp_path / "crashed"))
    m = Matrix(towns=("village",), tracks=("A",), agents=("crash-once",), max_egos_per_session=1,
               agent_modules=(THIS_MODULE,))
    df = run_matrix(m, tmp_path / "out", workers=2, progress=False)
    assert (tmp_path / "crashed").exists()
    rows = read_results(tmp_path / "out" / "results.csv")
    errors = rows[rows["outcome"] == "error"]
    assert len(errors) == 1 and "killed by signal 9" in errors.iloc[0]["reason"]
    assert len(rows) == 5                                   # 4 episodes + 1 error row
    assert set(df["outcome"]) == {"success"}
    crashed_id = errors.iloc[0]["episode_id"]
    assert df.set_index("episode_id").loc[crashed_id, "attempt"] == 2
    assert (df[df["episode_id"] != crashed_id]["attempt"] == 1).all()
    assert (tmp_path / "out" / "errors" / f"{crashed_id}-1.txt").exists()
    # the same driving as mp: identical deviations lane by lane
    mp = full[full["track"] == "A"].set_index("lane")["mean_deviation_m"]
    np.testing.assert_allclose(df.set_index("lane").loc[mp.index, "mean_deviation_m"], mp,
                               rtol=1e-9, atol=1e-15)


def test_episode_results_do_not_depend_on_batch_mates():
    noisy = Perturbation("steer-noise", steer_noise_std=0.15)
    target = Scenario("village", "A", 2, "mp", seed=4, perturbation=noisy)
    mates = (Scenario("village", "A", 0, "mp"), Scenario("village", "B", 3, "mp", seed=1,
                                                          perturbation=noisy))
    alone = run_batch(Batch("alone", (target,), (1,)))[0].row
    together = run_batch(Batch("together", (mates[0], target, mates[1]), (1, 1, 1)))[1].row
    assert alone["outcome"] == together["outcome"]
    for col in ("steps", "mean_deviation_m", "max_deviation_m", "steering_change_mean"):
        assert alone[col] == pytest.approx(together[col], rel=1e-9, abs=1e-12), col
    assert together["session_egos"] == 3
    assert alone["steering_change_mean"] > 0.05       # the noise was applied


def test_ray_backend_gives_the_same_rows(uninterrupted, tmp_path):
    pytest.importorskip("ray")
    _, full = uninterrupted
    df = run_matrix(Matrix(**SMALL), tmp_path, backend="ray", workers=2, progress=False)
    pd.testing.assert_frame_equal(_key(df), _key(full), rtol=1e-9)
    assert df["worker"].str.startswith("ray:").all()
