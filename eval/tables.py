"""Tables computed from the episode rows alone (a results table, see `eval.results`).

Every table uses each episode's final row; episodes whose final row is an `error` are left out
of the averages and counted in an `errors` column. Every success rate comes with a 95 % Wilson
interval (`success_lo_pct`, `success_hi_pct`) and every average deviation with a 95 % seeded
bootstrap interval (`deviation_lo_m`, `deviation_hi_m`). Rows that average other rows (Overall)
get a stratified bootstrap interval for the deviation (episodes resampled within each averaged
row) and the Wilson interval of their pooled episodes for success (exact when the averaged rows
hold equally many episodes). Tables that mix
dynamics (kinematic, single-track) carry a `dynamics` column.

- `paper_table`: the paper's Table 1, lane suite, baseline perturbation: per town, agent and task
  the average deviation (mean over the task's episodes of each episode's mean deviation over its
  steps) and the success rate; each town's Overall row is the mean of its task rows (as in the
  paper), and an "all towns" Overall row per agent is the mean of the town Overall rows.
- `corl_table`: CoRL2017-style success rates per town, task (straight, one turn) and agent.
- `robustness_table`: per perturbation and agent, success, deviation, lane-departure time and
  steering smoothness, with the change against the baseline perturbation.
- `lane_width_table`: the same metrics per agent and lane width.
- `speed_table`: success and deviation per agent, dynamics and speed (baseline otherwise).
- `robustness_curves` / `robustness_summary`: the graded suite per family and severity, and one
  summary per agent (mean over families and severities, and relative to `mp`).
"""
from __future__ import annotations

import math
from typing import Any, Sequence

import numpy as np
import pandas as pd
from pml_sumo.eval.intervals import bootstrap_group_mean_interval, bootstrap_mean_interval, wilson_interval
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


CI_COLUMNS = ("success_lo_pct", "success_hi_pct", "deviation_lo_m", "deviation_hi_m")


def _stats(group: Any) -> dict[str, Any]:
    ok = group[group["outcome"] != ERROR]
    n = len(ok)
    k = int(ok["success"].sum())
    s_lo, s_hi = wilson_interval(k, n)
    d_lo, d_hi = bootstrap_mean_interval(ok["mean_deviation_m"].to_numpy(dtype=float))
    return {
        "avg_deviation_m": float(ok["mean_deviation_m"].mean()) if n else math.nan,
        "success_pct": 100.0 * float(ok["success"].mean()) if n else math.nan,
        "episodes": n,
        "errors": int(len(group) - n),
        "success_lo_pct": 100.0 * s_lo, "success_hi_pct": 100.0 * s_hi,
        "deviation_lo_m": d_lo, "deviation_hi_m": d_hi,
        "_dev": ok["mean_deviation_m"].to_numpy(dtype=float),
        "_suc": ok["success"].to_numpy(dtype=float),
    }


def _public(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return [{k: v for k, v in r.items() if not k.startswith("_")} for r in rows]


def _split_dynamics(df: Any) -> list[tuple[str | None, Any]]:
    """`[(dynamics, rows)]`: one group per dynamics, or `[(None, df)]` when there is only one."""
    if "dynamics" not in df.columns or df["dynamics"].nunique() <= 1:
        return [(None, df)]
    return [(d, df[df["dynamics"] == d]) for d in _order(df["dynamics"], ("kinematic", "single-track"))]


def paper_table(rows: Any, suite: str = "lane", baseline: str = BASELINE):
    """Town | agent | task | avg_deviation_m | success_pct | episodes | errors (with Overall rows)."""
    df = final_rows(rows)
    df = df[(df["suite"] == suite) & (df["perturbation"] == baseline)]
    out: list[dict[str, Any]] = []
    split = _split_dynamics(df)
    for dyn, dd in split:
        lead = {} if dyn is None else {"dynamics": dyn}
        town_overall: dict[str, list[dict[str, Any]]] = {}
        towns_seen = set()
        for town in _order(dd["town"], DEFAULT_TOWNS):
            towns_seen.add(town)
            dt = dd[dd["town"] == town]
            for agent in _order(dt["agent"], DEFAULT_AGENTS):
                da = dt[dt["agent"] == agent]
                task_rows = []
                for kind in _order(da["track_kind"], TASK_ORDER):
                    r = {**lead, "town": town, "agent": agent, "task": TASK_NAMES.get(kind, kind),
                         **_stats(da[da["track_kind"] == kind])}
                    task_rows.append(r)
                overall = _mean_row(task_rows, **lead, town=town, agent=agent, task=OVERALL)
                out += task_rows + [overall]
                town_overall.setdefault(agent, []).append(overall)
        if len(town_overall) and len(towns_seen) > 1:
            for agent, rs in town_overall.items():
                out.append(_mean_row(rs, **lead, town=ALL_TOWNS, agent=agent, task=OVERALL))
    cols = (["dynamics"] if split[0][0] is not None else []) + [
        "town", "agent", "task", "avg_deviation_m", "success_pct", "episodes", "errors", *CI_COLUMNS]
    return pd.DataFrame(_public(out), columns=cols)


def _mean_row(rows: list[dict[str, Any]], **keys: Any) -> dict[str, Any]:
    """The mean of rows (each a mean over its episodes), with stratified bootstrap intervals."""
    dev = [r["avg_deviation_m"] for r in rows if not math.isnan(r["avg_deviation_m"])]
    suc = [r["success_pct"] for r in rows if not math.isnan(r["success_pct"])]
    d_lo, d_hi = bootstrap_group_mean_interval([r["_dev"] for r in rows])
    pooled = np.concatenate([r["_suc"] for r in rows]) if rows else np.zeros(0)
    s_lo, s_hi = wilson_interval(int(pooled.sum()), len(pooled))
    return {**keys, "avg_deviation_m": float(np.mean(dev)) if dev else math.nan,
            "success_pct": float(np.mean(suc)) if suc else math.nan,
            "episodes": int(sum(r["episodes"] for r in rows)),
            "errors": int(sum(r["errors"] for r in rows)),
            "success_lo_pct": 100.0 * s_lo, "success_hi_pct": 100.0 * s_hi,
            "deviation_lo_m": d_lo, "deviation_hi_m": d_hi,
            "_dev": np.concatenate([r["_dev"] for r in rows]) if rows else np.zeros(0),
            "_suc": np.concatenate([r["_suc"] for r in rows]) if rows else np.zeros(0)}


def corl_table(rows: Any):
    """[Dynamics |] town | task | agent | success_pct | avg_deviation_m | episodes | errors | CIs."""
    df = final_rows(rows)
    df = df[df["suite"] == "corl2017"]
    out = []
    split = _split_dynamics(df)
    for dyn, dd in split:
        lead = {} if dyn is None else {"dynamics": dyn}
        for town in _order(dd["town"], DEFAULT_TOWNS):
            dt = dd[dd["town"] == town]
            for kind in _order(dt["track_kind"], TASK_ORDER):
                dk = dt[dt["track_kind"] == kind]
                for agent in _order(dk["agent"], DEFAULT_AGENTS):
                    out.append({**lead, "town": town, "task": TASK_NAMES.get(kind, kind), "agent": agent,
                                **_stats(dk[dk["agent"] == agent])})
    cols = (["dynamics"] if split[0][0] is not None else []) + [
        "town", "task", "agent", "success_pct", "avg_deviation_m", "episodes", "errors", *CI_COLUMNS]
    return pd.DataFrame(_public(out), columns=cols)


def corl_pivot(table: Any):
    """The CoRL table as in the paper: one row per town and task, one success column per agent
    (as `"96.0 [80.5, 99.3]"` text when the table has intervals)."""
    if not len(table):
        return table
    index = [c for c in ("dynamics", "town", "task") if c in table.columns]
    table = table.copy()
    if "success_lo_pct" in table.columns:
        table["cell"] = [_with_ci(r.success_pct, r.success_lo_pct, r.success_hi_pct, "{:.0f}")
                         for r in table.itertuples()]
        p = table.pivot(index=index, columns="agent", values="cell")
    else:
        p = table.pivot_table(index=index, columns="agent", values="success_pct", sort=False)
    agents = _order(list(table["agent"]), DEFAULT_AGENTS)
    return p[agents].reset_index()


def _metric_stats(group: Any) -> dict[str, Any]:
    s = _stats(group)
    ok = group[group["outcome"] != ERROR]
    s.update(max_deviation_m=float(ok["max_deviation_m"].mean()) if len(ok) else math.nan,
             lane_departure_s=float(ok["lane_departure_s"].mean()) if len(ok) else math.nan,
             steering_change_mean=float(ok["steering_change_mean"].mean()) if len(ok) else math.nan)
    return s


METRIC_COLUMNS = ("avg_deviation_m", "success_pct", "episodes", "errors", "max_deviation_m",
                  "lane_departure_s", "steering_change_mean", *CI_COLUMNS)


def robustness_table(rows: Any, suite: str = "lane", baseline: str = BASELINE):
    """[Dynamics |] perturbation | agent | metrics | CIs | d_success_pp | d_deviation_m (against
    the baseline of the same agent and dynamics)."""
    df = final_rows(rows)
    df = df[df["suite"] == suite]
    out = []
    split = _split_dynamics(df)
    for dyn, dd in split:
        lead = {} if dyn is None else {"dynamics": dyn}
        for pert in _order(dd["perturbation"], [baseline]):
            dp = dd[dd["perturbation"] == pert]
            for agent in _order(dp["agent"], DEFAULT_AGENTS):
                out.append({**lead, "perturbation": pert, "agent": agent,
                            **_metric_stats(dp[dp["agent"] == agent])})
    keys = ["dynamics"] if split[0][0] is not None else []
    table = pd.DataFrame(_public(out), columns=keys + ["perturbation", "agent", *METRIC_COLUMNS])
    base = table[table["perturbation"] == baseline].set_index(keys + ["agent"])

    def delta(r: Any, col: str) -> float:
        k = tuple(getattr(r, c) for c in keys + ["agent"])
        k = k if len(k) > 1 else k[0]
        return getattr(r, col) - base[col][k] if k in base.index else math.nan

    table["d_success_pp"] = [delta(r, "success_pct") for r in table.itertuples()]
    table["d_deviation_m"] = [delta(r, "avg_deviation_m") for r in table.itertuples()]
    return table


def lane_width_table(rows: Any, suite: str = "lane"):
    """Agent | lane_width_m | metrics | CIs: every perturbation that leaves the rest at baseline."""
    df = final_rows(rows)
    df = df[(df["suite"] == suite) & (df["outcome"] != ERROR)]
    df = df[_plain(df, but="lane_width_m")].assign(lane_width_m=df["lane_width_m"].round(2))
    out = []
    for agent in _order(df["agent"], DEFAULT_AGENTS):
        da = df[df["agent"] == agent]
        for width in sorted(da["lane_width_m"].dropna().unique()):
            out.append({"agent": agent, "lane_width_m": float(width),
                        **_metric_stats(da[da["lane_width_m"] == width])})
    return pd.DataFrame(_public(out), columns=["agent", "lane_width_m", *METRIC_COLUMNS])


_PLAIN = {"speed_kmh": 30.0, "steer_noise_std": 0.0, "delay_s": 0.0, "mask_flip_prob": 0.0,
          "mask_blur_sigma_px": 0.0, "mask_drop_rows_prob": 0.0, "traffic_veh_h": 0.0, "mask_blobs": 0.0,
          "camera_height_delta_m": 0.0, "camera_pitch_delta_deg": 0.0}


def _plain(df: Any, but: str) -> Any:
    """Rows whose perturbation fields are all at baseline except `but` (lane width: any)."""
    keep = np.ones(len(df), dtype=bool)
    for col, v in _PLAIN.items():
        if col != but and col in df.columns:
            keep &= (df[col].astype(float) == v).to_numpy()
    return keep


def speed_table(rows: Any, suite: str = "lane"):
    """Agent | dynamics | speed_kmh | metrics | CIs: the speed sweep, everything else at baseline."""

    df = final_rows(rows)
    df = df[(df["suite"] == suite) & (df["outcome"] != ERROR)]
    df = df[_plain(df, but="speed_kmh") & df["lane_width_m"].notna()]
    if "perturbation" in df.columns:
        df = df[~df["perturbation"].str.startswith("lane")]   # lane-width copies are another net
    out = []
    for agent in _order(df["agent"], DEFAULT_AGENTS):
        da = df[df["agent"] == agent]
        for dyn in _order(da["dynamics"], ("kinematic", "single-track")):
            dd = da[da["dynamics"] == dyn]
            for v in sorted(dd["speed_kmh"].unique()):
                out.append({"agent": agent, "dynamics": dyn, "speed_kmh": float(v),
                            **_metric_stats(dd[dd["speed_kmh"] == v])})
    return pd.DataFrame(_public(out), columns=["agent", "dynamics", "speed_kmh", *METRIC_COLUMNS])


REFERENCE_AGENT = "mp"


def robustness_curves(rows: Any, suite: str = "lane", baseline: str = BASELINE):
    """[Dynamics |] family | severity | agent | metrics | CIs: the graded suite, severity 0 being
    the baseline (repeated for every family)."""

    df = final_rows(rows)
    df = df[df["suite"] == suite]
    if "family" not in df.columns:
        return pd.DataFrame(columns=["family", "severity", "agent", *METRIC_COLUMNS])
    df = df.assign(family=df["family"].fillna("").astype(str), severity=df["severity"].fillna(0).astype(int))
    out = []
    split = _split_dynamics(df)
    families = [f for f in dict.fromkeys(df["family"]) if f]
    for dyn, dd in split:
        lead = {} if dyn is None else {"dynamics": dyn}
        base = dd[dd["perturbation"] == baseline]
        for fam in families:
            df_f = dd[dd["family"] == fam]
            for agent in _order(df_f["agent"], DEFAULT_AGENTS):
                levels = [(0, base[base["agent"] == agent])] + [
                    (k, g[g["agent"] == agent]) for k, g in sorted(df_f.groupby("severity"))]
                for k, g in levels:
                    if len(g):
                        out.append({**lead, "family": fam, "severity": int(k), "agent": agent,
                                    **_metric_stats(g)})
    keys = ["dynamics"] if split[0][0] is not None else []
    return pd.DataFrame(_public(out), columns=keys + ["family", "severity", "agent", *METRIC_COLUMNS])


def robustness_summary(curves: Any, reference: str = REFERENCE_AGENT):
    """One row per agent [and dynamics] over the graded suite (severities >= 1):

    mean_success_pct: mean success over families and severities; mean_deviation_m likewise.
    rel_error: in the spirit of ImageNet-C's mCE, the mean over families of
    sum_s(100 - success) / sum_s(100 - success of `reference`), over the families where the
    reference fails at all (`rel_error_families` of them); rel_deviation: the same ratio for the
    average deviation, over every family (the reference's deviation is never zero).
    """

    keys = ["dynamics"] if "dynamics" in curves.columns else []
    graded = curves[curves["severity"] >= 1]
    out = []
    for key, g in graded.groupby(keys + ["agent"], sort=False):
        key = key if isinstance(key, tuple) else (key,)
        row = dict(zip(keys + ["agent"], key))
        ref = graded[(graded["agent"] == reference)]
        for k, v in zip(keys, key[:-1]):
            ref = ref[ref[k] == v]
        err_ratios, dev_ratios = [], []
        for fam, gf in g.groupby("family"):
            rf = ref[ref["family"] == fam].set_index("severity")
            gf = gf.set_index("severity")
            common = gf.index.intersection(rf.index)
            if not len(common):
                continue
            ref_err = float((100.0 - rf.loc[common, "success_pct"]).sum())
            if ref_err > 0:
                err_ratios.append(float((100.0 - gf.loc[common, "success_pct"]).sum()) / ref_err)
            ref_dev = float(rf.loc[common, "avg_deviation_m"].sum())
            if ref_dev > 0:
                dev_ratios.append(float(gf.loc[common, "avg_deviation_m"].sum()) / ref_dev)
        row.update(mean_success_pct=float(g["success_pct"].mean()),
                   mean_deviation_m=float(g["avg_deviation_m"].mean()),
                   families=int(g["family"].nunique()), conditions=int(len(g)),
                   episodes=int(g["episodes"].sum()),
                   rel_error=float(np.mean(err_ratios)) if err_ratios else math.nan,
                   rel_error_families=len(err_ratios),
                   rel_deviation=float(np.mean(dev_ratios)) if dev_ratios else math.nan)
        out.append(row)
    cols = keys + ["agent", "mean_success_pct", "mean_deviation_m", "families", "conditions", "episodes",
                   "rel_error", "rel_error_families", "rel_deviation"]
    return pd.DataFrame(out, columns=cols)


def _with_ci(value: float, lo: float, hi: float, fmt: str) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    if lo is None or (isinstance(lo, float) and math.isnan(lo)):
        return fmt.format(value)
    return f"{fmt.format(value)} [{fmt.format(lo)}, {fmt.format(hi)}]"


def with_ci_text(table: Any, success_fmt: str = "{:.1f}", deviation_fmt: str = "{:.3f}"):
    """The table for reading: success and deviation as `value [lo, hi]` text, CI columns dropped."""
    if "success_lo_pct" not in table.columns:
        return table
    t = table.copy()
    t["success_pct"] = [_with_ci(r.success_pct, r.success_lo_pct, r.success_hi_pct, success_fmt)
                        for r in t.itertuples()]
    t["avg_deviation_m"] = [_with_ci(r.avg_deviation_m, r.deviation_lo_m, r.deviation_hi_m, deviation_fmt)
                            for r in t.itertuples()]
    t = t.rename(columns={"success_pct": "success_pct [95% CI]", "avg_deviation_m": "avg_deviation_m [95% CI]"})
    return t.drop(columns=list(CI_COLUMNS))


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
