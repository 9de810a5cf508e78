"""Tables computed from the episode rows alone (a results table, see `eval.results`).

Every table uses each episode's final row; episodes whose final row is an `error` are left out
of the averages and counted in an `errors` column.

- `paper_table`: the paper's Table 1, lane suite, baseline perturbation: per town, agent and task
  the average deviation (mean over the task's episodes of each episode's mean deviation over its
  steps) and the success rate; each town's Overall row is the mean of its task rows (as in the
  paper), and an "all towns" Overall row per agent is the mean of the town Overall rows.
- `corl_table`: CoRL2017-style success rates per town, task (straight, one turn) and agent.
- `robustness_table`: per perturbation and agent, success, deviation, lane-departure time and
  steering smoothness, with the change against the baseline perturbation.
- `lane_width_table`: the same metrics per agent and lane width.
"""
from __future__ import annotations

import math
from typing import Any, Sequence

import numpy as np
import pandas as pd
from pml_sumo.eval.results import ERROR, final_rows
from pml_sumo.eval.scenario import DEFAULT_AGENTS, DEFAULT_TOWNS

BASELINE = "none"
TASK_NAMES = {"straight": "Straight", "one_turn": "One-Turn", "two_turns": "Two Turns",
              "junction": "Junction"}
TASK_ORDER = tuple(TASK_NAMES)
ALL_TOWNS = "all towns"
OVERALL = "Overall"


def _order(values: Sequence[str], preferred: Sequence[str]) -> list[str]:
    present = list(dict.fromkeys(values))
    return [v for v in preferred if v in present] + sorted(v for v in present if v not in preferred)


def _stats(group: Any) -> dict[str, Any]:
    ok = group[group["outcome"] != ERROR]
    n = len(ok)
    return {
        "avg_deviation_m": float(ok["mean_deviation_m"].mean()) if n else math.nan,
        "success_pct": 100.0 * float(ok["success"].mean()) if n else math.nan,
        "episodes": n,
        "errors": int(len(group) - n),
    }


def paper_table(rows: Any, suite: str = "lane", baseline: str = BASELINE):
    """Town | agent | task | avg_deviation_m | success_pct | episodes | errors (with Overall rows)."""
    df = final_rows(rows)
    df = df[(df["suite"] == suite) & (df["perturbation"] == baseline)]
    out: list[dict[str, Any]] = []
    town_overall: dict[str, list[dict[str, Any]]] = {}
    for town in _order(df["town"], DEFAULT_TOWNS):
        dt = df[df["town"] == town]
        for agent in _order(dt["agent"], DEFAULT_AGENTS):
            da = dt[dt["agent"] == agent]
            task_rows = []
            for kind in _order(da["track_kind"], TASK_ORDER):
                r = {"town": town, "agent": agent, "task": TASK_NAMES.get(kind, kind),
                     **_stats(da[da["track_kind"] == kind])}
                task_rows.append(r)
            overall = _mean_row(task_rows, town=town, agent=agent, task=OVERALL)
            out += task_rows + [overall]
            town_overall.setdefault(agent, []).append(overall)
    if len(town_overall) and len({r["town"] for r in out}) > 1:
        for agent, rs in town_overall.items():
            out.append(_mean_row(rs, town=ALL_TOWNS, agent=agent, task=OVERALL))
    cols = ["town", "agent", "task", "avg_deviation_m", "success_pct", "episodes", "errors"]
    return pd.DataFrame(out, columns=cols)


def _mean_row(rows: list[dict[str, Any]], **keys: Any) -> dict[str, Any]:
    dev = [r["avg_deviation_m"] for r in rows if not math.isnan(r["avg_deviation_m"])]
    suc = [r["success_pct"] for r in rows if not math.isnan(r["success_pct"])]
    return {**keys, "avg_deviation_m": float(np.mean(dev)) if dev else math.nan,
            "success_pct": float(np.mean(suc)) if suc else math.nan,
            "episodes": int(sum(r["episodes"] for r in rows)),
            "errors": int(sum(r["errors"] for r in rows))}


def corl_table(rows: Any):
    """Town | task | agent | success_pct | avg_deviation_m | episodes | errors (CoRL2017 suite)."""
    df = final_rows(rows)
    df = df[df["suite"] == "corl2017"]
    out = []
    for town in _order(df["town"], DEFAULT_TOWNS):
        dt = df[df["town"] == town]
        for kind in _order(dt["track_kind"], TASK_ORDER):
            dk = dt[dt["track_kind"] == kind]
            for agent in _order(dk["agent"], DEFAULT_AGENTS):
                out.append({"town": town, "task": TASK_NAMES.get(kind, kind), "agent": agent,
                            **_stats(dk[dk["agent"] == agent])})
    cols = ["town", "task", "agent", "success_pct", "avg_deviation_m", "episodes", "errors"]
    return pd.DataFrame(out, columns=cols)


def corl_pivot(table: Any):
    """The CoRL table as in the paper: one row per town and task, one success column per agent."""
    if not len(table):
        return table
    p = table.pivot_table(index=["town", "task"], columns="agent", values="success_pct",
                          sort=False)
    agents = _order(list(table["agent"]), DEFAULT_AGENTS)
    return p[agents].reset_index()


def _metric_stats(group: Any) -> dict[str, Any]:
    s = _stats(group)
    ok = group[group["outcome"] != ERROR]
    s.update(max_deviation_m=float(ok["max_deviation_m"].mean()) if len(ok) else math.nan,
             lane_departure_s=float(ok["lane_departure_s"].mean()) if len(ok) else math.nan,
             steering_change_mean=float(ok["steering_change_mean"].mean()) if len(ok) else math.nan)
    return s


def robustness_table(rows: Any, suite: str = "lane", baseline: str = BASELINE):
    """Perturbation | agent | metrics | d_success_pp | d_deviation_m (against the baseline)."""
    df = final_rows(rows)
    df = df[df["suite"] == suite]
    out = []
    perts = _order(df["perturbation"], [baseline])
    for pert in perts:
        dp = df[df["perturbation"] == pert]
        for agent in _order(dp["agent"], DEFAULT_AGENTS):
            out.append({"perturbation": pert, "agent": agent,
                        **_metric_stats(dp[dp["agent"] == agent])})
    table = pd.DataFrame(out, columns=["perturbation", "agent", "avg_deviation_m", "success_pct",
                                       "episodes", "errors", "max_deviation_m",
                                       "lane_departure_s", "steering_change_mean"])
    base = table[table["perturbation"] == baseline].set_index("agent")
    table["d_success_pp"] = [r.success_pct - base.success_pct[r.agent] if r.agent in base.index
                             else math.nan for r in table.itertuples()]
    table["d_deviation_m"] = [r.avg_deviation_m - base.avg_deviation_m[r.agent]
                              if r.agent in base.index else math.nan for r in table.itertuples()]
    return table


def lane_width_table(rows: Any, suite: str = "lane"):
    """Agent | lane_width_m | metrics: every perturbation that leaves the rest at baseline."""
    df = final_rows(rows)
    df = df[(df["suite"] == suite) & (df["outcome"] != ERROR)]
    plain = ((df["speed_kmh"] == 30.0) & (df["steer_noise_std"] == 0) & (df["delay_s"] == 0)
             & (df["mask_flip_prob"] == 0) & (df["mask_blur_sigma_px"] == 0)
             & (df["mask_drop_rows_prob"] == 0) & (df["traffic_veh_h"] == 0))
    df = df[plain].assign(lane_width_m=df["lane_width_m"].round(2))
    out = []
    for agent in _order(df["agent"], DEFAULT_AGENTS):
        da = df[df["agent"] == agent]
        for width in sorted(da["lane_width_m"].dropna().unique()):
            out.append({"agent": agent, "lane_width_m": float(width),
                        **_metric_stats(da[da["lane_width_m"] == width])})
    return pd.DataFrame(out, columns=["agent", "lane_width_m", "avg_deviation_m", "success_pct",
                                      "episodes", "errors", "max_deviation_m",
                                      "lane_departure_s", "steering_change_mean"])


def markdown(table: Any, floats: dict[str, str] | None = None, default_float: str = "{:.3f}") -> str:
    """A GitHub Markdown table; NaN prints as a dash."""
    floats = floats or {}
    cols = list(table.columns)

    def fmt(col: str, v: Any) -> str:
        if isinstance(v, (float, np.floating)):
            return "–" if math.isnan(v) else floats.get(col, default_float).format(v)
        return str(v)

    lines = ["| " + " | ".join(str(c) for c in cols) + " |",
             "|" + "|".join("---:" if table[c].dtype.kind in "fiu" else ":---" for c in cols) + "|"]
    for row in table.itertuples(index=False):
        lines.append("| " + " | ".join(fmt(c, v) for c, v in zip(cols, row)) + " |")
    return "\n".join(lines) + "\n"


PAPER_FLOATS = {"avg_deviation_m": "{:.4f}", "success_pct": "{:.2f}"}
PCT_FLOATS = {"success_pct": "{:.1f}", "d_success_pp": "{:+.1f}", "d_deviation_m": "{:+.3f}",
              "lane_width_m": "{:.2f}"}
