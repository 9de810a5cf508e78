"""Tables are computed from the episode rows alone: a hand-made results file, known answers."""
from __future__ import annotations

import math

import pytest
from pml_sumo.eval.results import COLUMNS, ResultsStore, final_rows, read_results
from pml_sumo.eval.tables import corl_pivot, corl_table, markdown, paper_table, robustness_table

KINDS = {"A": "straight", "B": "one_turn", "C": "two_turns"}


def _row(i, town, agent, track, lane, dev, success, *, suite="lane", pert="none", outcome=None,
         attempt=1, **extra):
    row = {c: "" for c in COLUMNS}
    row.update(episode_id=f"{suite}-{town}-{track}{lane}-{agent}-{pert}-{i}", suite=suite,
               town=town, track=track, track_kind=KINDS[track], lane=lane, agent=agent, seed=0,
               perturbation=pert, speed_kmh=30.0, steer_noise_std=0.0, delay_s=0.0,
               mask_flip_prob=0.0, mask_blur_sigma_px=0.0, mask_drop_rows_prob=0.0,
               traffic_veh_h=0.0, lane_width_m=3.5, start_offset_m=0.0, step_length_s=0.1,
               outcome=outcome or ("success" if success else "off_track"), reason="r",
               success=success, mean_deviation_m=dev, max_deviation_m=2 * dev,
               lane_departure_s=0.0, steering_change_mean=0.01, steering_change_max=0.1,
               steps=100, duration_s=10.0, progress_m=1.0, length_m=100.0, time_budget_s=46.0,
               wall_s=1.0, session_egos=1, attempt=attempt, worker="w", trace="")
    row.update(extra)
    return row


@pytest.fixture()
def results(tmp_path):
    rows = []
    i = 0
    # town01-like: pml perfect; bc with two lanes per task, one success in task C only
    for track, devs in (("A", (0.4, 0.6)), ("B", (0.5, 0.7)), ("C", (0.3, 0.5))):
        for lane, dev in enumerate(devs):
            rows.append(_row(i, "village", "pml", track, lane, dev, True)); i += 1
            rows.append(_row(i, "village", "bc", track, lane, 3 * dev, track == "C" and lane == 0))
            i += 1
    for track in "ABC":
        rows.append(_row(i, "bridges", "pml", track, 0, 1.0, track != "B")); i += 1
    # an error that was retried successfully, and one that failed twice
    rows.append(_row(90, "bridges", "bc", "A", 0, math.nan, False, outcome="error", attempt=1))
    rows.append(_row(90, "bridges", "bc", "A", 0, 2.0, True, attempt=2))
    rows.append(_row(91, "bridges", "bc", "B", 0, math.nan, False, outcome="error", attempt=1))
    rows.append(_row(91, "bridges", "bc", "B", 0, math.nan, False, outcome="error", attempt=2))
    # perturbations and the CoRL suite must not leak into the paper table
    rows.append(_row(95, "village", "pml", "A", 0, 1.5, False, pert="steer-noise"))
    rows.append(_row(96, "village", "pml", "A", 1, 0.9, True, pert="steer-noise"))
    for k in range(4):
        rows.append(_row(100 + k, "village", "pml", "A", k, 0.2, k != 3, suite="corl2017"))
        rows.append(_row(110 + k, "village", "pml", "B", k, 0.2, True, suite="corl2017"))
    with ResultsStore(tmp_path) as store:
        for r in rows:
            store.append(r)
    return read_results(tmp_path / "results.csv")


def _cell(table, **keys):
    sel = table
    for k, v in keys.items():
        sel = sel[sel[k] == v]
    assert len(sel) == 1, (keys, sel)
    return sel.iloc[0]


def test_final_rows_prefer_the_retry_that_finished(results):
    final = final_rows(results)
    assert len(final) == len(set(results["episode_id"]))
    retried = final[final["episode_id"].str.endswith("-90")].iloc[0]
    assert (retried["outcome"], retried["attempt"]) == ("success", 2)
    failed = final[final["episode_id"].str.endswith("-91")].iloc[0]
    assert (failed["outcome"], failed["attempt"]) == ("error", 2)


def test_paper_table_tasks_and_overall_rows(results):
    t = paper_table(results)
    a = _cell(t, town="village", agent="pml", task="Straight")
    assert a.avg_deviation_m == pytest.approx(0.5) and a.success_pct == 100.0 and a.episodes == 2
    o = _cell(t, town="village", agent="pml", task="Overall")
    assert o.avg_deviation_m == pytest.approx((0.5 + 0.6 + 0.4) / 3)
    bc = _cell(t, town="village", agent="bc", task="Overall")
    assert bc.success_pct == pytest.approx(50.0 / 3)          # 0, 0, 50 % -> 16.67 (paper style)
    assert _cell(t, town="village", agent="bc", task="Two Turns").success_pct == 50.0
    # bridges bc: A retried OK, B failed twice -> left out and counted as an error
    assert _cell(t, town="bridges", agent="bc", task="Straight").avg_deviation_m == 2.0
    b = _cell(t, town="bridges", agent="bc", task="One-Turn")
    assert b.episodes == 0 and b.errors == 1 and math.isnan(b.success_pct)
    allp = _cell(t, town="all towns", agent="pml", task="Overall")
    assert allp.success_pct == pytest.approx((100.0 + 200.0 / 3) / 2)
    assert list(t["town"].unique()) == ["bridges", "village", "all towns"]  # default town order
    assert list(t[t["town"] == "village"]["task"])[:4] == ["Straight", "One-Turn", "Two Turns",
                                                          "Overall"]
    md = markdown(t)
    assert "| village | pml | Overall | 0.500 | 100.000 | 6 | 0 |" in md


def test_corl_and_robustness_tables(results):
    c = corl_table(results)
    assert _cell(c, town="village", task="Straight", agent="pml").success_pct == 75.0
    assert _cell(c, town="village", task="One-Turn", agent="pml").success_pct == 100.0
    p = corl_pivot(c)
    assert list(p.columns) == ["town", "task", "pml"]
    r = robustness_table(results)
    noisy = _cell(r, perturbation="steer-noise", agent="pml")
    assert noisy.success_pct == 50.0
    base = _cell(r, perturbation="none", agent="pml")
    assert noisy.d_success_pp == pytest.approx(50.0 - base.success_pct)
    assert noisy.d_deviation_m == pytest.approx(1.2 - base.avg_deviation_m)
    assert list(r["perturbation"].unique())[0] == "none"


def test_partial_last_line_is_ignored_and_cut(results, tmp_path):
    path = tmp_path / "results.csv"
    n = len(read_results(path))
    with open(path, "a") as fh:
        fh.write("lane-village-A0-half-written,lane,vill")      # a hard kill mid-write
    assert len(read_results(path)) == n
    with ResultsStore(tmp_path) as store:                       # reopening cuts it off
        store.append(_row(500, "village", "mp", "A", 0, 0.1, True))
    again = read_results(path)
    assert len(again) == n + 1 and not again["episode_id"].str.contains("half").any()


def test_report_only_from_a_results_file(results, tmp_path):
    from pml_sumo.cli import main

    report = tmp_path / "report"
    assert main(["evaluate", "--out", str(tmp_path), "--report", str(report), "--report-only",
                 "--no-plots", "--no-progress"]) == 0
    index = (report / "index.md").read_text()
    assert "paper_table.md" in index and "corl2017.md" in index and "robustness.md" in index
    assert (report / "paper_table.csv").read_text().startswith("town,agent,task,avg_deviation_m")
