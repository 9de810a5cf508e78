"""Write a report folder from a results folder: tables (Markdown and CSV), figures, an index.

    index.md                the entry point, linking everything below
    paper_table.md / .csv   the paper's Table 1 (lane suite, baseline)
    corl2017.md / .csv      CoRL2017-style success rates (if the results hold that suite)
    robustness.md / .csv    per perturbation and agent (if there is more than the baseline)
    lane_width.md / .csv    per lane width and agent (if there are several widths)
    speed.md / .csv         per agent, dynamics and speed (if there are several speeds or dynamics)
    robustness_curves.md / .csv, robustness_summary.md / .csv   the graded suite (if run)
    plots/robustness_<family>[_<dynamics>].png   one curve figure per family
    plots/trajectory_<town>_<track>_<agent>.png, plots/deviation_<town>_<track>.png

Every success rate and average deviation carries its 95 % interval (see `eval.tables`).
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml
from pml_sumo.eval.plots import deviation_figure, robustness_curve_figure, trajectory_figure
from pml_sumo.eval.results import ERROR, check_results_folder, final_rows, read_known_perturbations, read_results
from pml_sumo.eval.scenario import perturbation_from
from pml_sumo.eval.tables import (
    BASELINE,
    PAPER_FLOATS,
    PCT_FLOATS,
    corl_pivot,
    corl_table,
    lane_width_table,
    markdown,
    paper_table,
    robustness_curves,
    robustness_summary,
    robustness_table,
    speed_table,
    with_ci_text,
)
from tqdm.auto import tqdm

from pml_sumo.errors import ConfigError
from pml_sumo.scenario.town_cache import get_town, use_tracks_files

PAPER_NOTE = ("Average deviation: mean over a task's episodes of each episode's mean distance to "
              "the reference lane centre (m). Success: goal reached within 5 m before the "
              "deviation exceeded 2.0 m or the time budget ran out. Overall = mean of the task "
              "rows, as in the paper. Error episodes are left out and counted.")
CORL_NOTE = ("CoRL2017-style: 25 episodes per task and town (lane variants x start offsets, "
             "seeds), success = within 2 m of the goal within the time budget (length at 10 km/h "
             "+ 10 s). Values are success rates in %.")


def limited_note(max_episodes: int) -> str:
    """The line that marks a run cut down by `--max-episodes` (matrix key `max_episodes`)."""
    return (f"A cut-down run: only the first {max_episodes} episodes of the matrix (--max-episodes "
            f"{max_episodes}); not the full matrix's figures.")


def _matrix_record(results_dir: Path) -> dict:
    """The latest run's matrix.yaml in `results_dir` as a mapping ({} where absent or unreadable)."""
    path = results_dir / "matrix.yaml"
    if not path.is_file():
        return {}
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError:
        return {}
    return data if isinstance(data, dict) else {}


def matrix_max_episodes(results_dir: Path) -> int | None:
    """The `max_episodes` of the latest run into `results_dir` (its matrix.yaml), None if unlimited."""
    value = _matrix_record(results_dir).get("max_episodes")
    return value if isinstance(value, int) and not isinstance(value, bool) else None


def _use_run_tracks_files(results_dir: Path) -> None:
    """Load towns with the tracks files the run used (its matrix.yaml's `tracks_files`), where they still exist."""
    files = _matrix_record(results_dir).get("tracks_files") or {}
    if isinstance(files, dict):
        use_tracks_files({str(t): str(f) for t, f in files.items() if isinstance(f, str) and Path(f).is_file()})


def write_report(results_dir: str | os.PathLike[str], report_dir: str | os.PathLike[str], *,
                 plots: bool = True, progress: bool = True, dpi: int = 90) -> Path:
    """Write the report of `results_dir` into `report_dir`; returns the index path."""

    results_dir, report_dir = Path(results_dir), Path(report_dir)
    if not (results_dir / "results.csv").is_file():
        raise ConfigError(f"{results_dir} holds no results.csv; run `pml-sumo evaluate --out {results_dir}` first")
    rows = read_results(results_dir / "results.csv")
    if not len(rows):
        raise ConfigError(f"{results_dir / 'results.csv'} holds no episodes yet; nothing to report")
    check_results_folder(results_dir)   # before the report folder is made
    _use_run_tracks_files(results_dir)
    final = final_rows(rows)
    report_dir.mkdir(parents=True, exist_ok=True)
    limit = matrix_max_episodes(results_dir)
    sections: list[str] = [f"# Evaluation report\n\nResults: `{results_dir}` — {len(final)} "
                           f"episodes ({int((final['outcome'] == ERROR).sum())} errors), "
                           f"agents: {', '.join(sorted(set(final['agent'])))}.\n"
                           + ("" if limit is None else f"\n**{limited_note(limit)}**\n"),
                           _inputs_section(sorted(set(final["agent"])))]

    paper = paper_table(rows)
    if len(paper):
        _write(report_dir, "paper_table", paper, PAPER_FLOATS)
        sections.append(f"## Lane keeping (paper Table 1)\n\n{PAPER_NOTE}\n\n"
                        f"{markdown(with_ci_text(paper, '{:.2f}', '{:.4f}'), PAPER_FLOATS)}\n"
                        "[Markdown](paper_table.md) · [CSV](paper_table.csv)\n")
    corl = corl_table(rows)
    if len(corl):
        _write(report_dir, "corl2017", corl, PCT_FLOATS)
        pivot = corl_pivot(corl)
        sections.append(f"## CoRL2017-style benchmark\n\n{CORL_NOTE} Brackets: 95 % Wilson interval.\n\n"
                        f"{markdown(pivot, default_float='{:.0f}')}\n"
                        "[Markdown](corl2017.md) · [CSV](corl2017.csv)\n")
    robust = robustness_table(rows)
    if len(robust) and robust["perturbation"].nunique() > 1:
        _write(report_dir, "robustness", robust, PCT_FLOATS)
        desc = _perturbation_descriptions(results_dir)
        legend = "".join(f"- `{k}`: {v}\n" for k, v in desc.items()
                         if k in set(robust["perturbation"]))
        sections.append(f"## Robustness per perturbation\n\nChanges are against `{BASELINE}`. "
                        "Mask noise reaches only agents that read their masks (input `mask`): `mp` "
                        "steers on the map and the oracles imagine from the exact state."
                        f"\n\n{legend}\n{markdown(with_ci_text(robust), PCT_FLOATS)}\n"
                        "[Markdown](robustness.md) · [CSV](robustness.csv)\n")
    widths = lane_width_table(rows)
    if len(widths) and widths["lane_width_m"].nunique() > 1:
        _write(report_dir, "lane_width", widths, PCT_FLOATS)
        sections.append(f"## Lane width\n\n{markdown(with_ci_text(widths), PCT_FLOATS)}\n"
                        "[Markdown](lane_width.md) · [CSV](lane_width.csv)\n")
    speeds = speed_table(rows)
    if len(speeds) and (speeds["speed_kmh"].nunique() > 1 or speeds["dynamics"].nunique() > 1):
        _write(report_dir, "speed", speeds, PCT_FLOATS)
        sections.append("## Speed and dynamics\n\nEvery agent imagines with the kinematic bicycle; "
                        "`single-track` moves the egos with tyre slip and a rate-limited steering actuator."
                        f"\n\n{markdown(with_ci_text(speeds), PCT_FLOATS)}\n"
                        "[Markdown](speed.md) · [CSV](speed.csv)\n")
    curves = robustness_curves(rows)
    if len(curves) and (curves["severity"] >= 1).any():
        sections.append(_robustness_section(curves, report_dir, plots, dpi))
    if plots:
        sections.append(_figures(final, results_dir, report_dir, progress, dpi))
    index = report_dir / "index.md"
    index.write_text("\n".join(sections), encoding="utf-8")
    return index


def _inputs_section(agents: list[str]) -> str:
    """What each agent reads: compare agents of equal inputs; the privileged ones are named so."""
    from pml_sumo.eval.agents import agent_inputs_of, inputs_label

    from pml_sumo.agents.base import known_agents

    known = set(known_agents())
    rows = "".join(f"| {a} | {inputs_label(agent_inputs_of(a)) if a in known else 'not registered here'} |\n"
                   for a in agents)
    return ("## Agents and their inputs\n\nCompare agents of equal inputs; `map` (route, exact pose, progress) and "
            f"`simulator` are privileged.\n\n| agent | inputs |\n|---|---|\n{rows}")


def _write(report_dir: Path, name: str, table: Any, floats: dict[str, str]) -> None:
    table.to_csv(report_dir / f"{name}.csv", index=False)
    (report_dir / f"{name}.md").write_text(markdown(with_ci_text(table), floats), encoding="utf-8")


SUMMARY_NOTE = ("Over severities 1..5 of every family: mean success and deviation; `rel_error` = mean "
                "over families of the summed failure rate relative to `mp`'s (ImageNet-C mCE style; "
                "only families where `mp` fails at all, counted in `rel_error_families`); "
                "`rel_deviation` = the same ratio for the average deviation (below 1: closer to the "
                "centre than `mp`).")


def _robustness_section(curves: Any, report_dir: Path, plots: bool, dpi: int) -> str:
    summary = robustness_summary(curves)
    _write(report_dir, "robustness_curves", curves, PCT_FLOATS)
    _write(report_dir, "robustness_summary", summary, {"mean_success_pct": "{:.1f}"})
    lines = [f"## Graded robustness\n\n{SUMMARY_NOTE}\n\n{markdown(summary, {'mean_success_pct': '{:.1f}'})}",
             "[summary CSV](robustness_summary.csv) · [curves Markdown](robustness_curves.md) · "
             "[curves CSV](robustness_curves.csv)\n"]
    if plots:
        groups = [(None, curves)] if "dynamics" not in curves.columns else list(curves.groupby("dynamics"))
        for dyn, g in groups:
            for fam in dict.fromkeys(g["family"]):
                tag = "" if dyn is None else f"_{dyn}"
                png = robustness_curve_figure(g, fam, report_dir / "plots" / f"robustness_{fam}{tag}.png",
                                              title=f"{fam}" + ("" if dyn is None else f" ({dyn})"), dpi=dpi)
                lines.append(f"![{fam}]({png.relative_to(report_dir)})")
    return "\n".join(lines) + "\n"


def _perturbation_descriptions(results_dir: Path) -> dict[str, str]:
    data = read_known_perturbations(results_dir)
    out = {}
    for name, params in data.items():
        try:
            out[name] = perturbation_from({"name": name, **params}).describe()
        except Exception:  # a hand-edited provenance file: skip what does not parse
            continue
    return out


def _figures(final: Any, results_dir: Path, report_dir: Path, progress: bool, dpi: int) -> str:

    base = final[(final["suite"] == "lane") & (final["perturbation"] == BASELINE)
                 & (final["outcome"] != ERROR)]
    groups = list(base.groupby(["town", "track"], sort=True))
    jobs = sum(g["agent"].nunique() + 1 for _, g in groups)
    lines = ["## Figures\n"]
    with tqdm(total=jobs, desc="figures", unit="fig", disable=not progress) as bar:
        for (town_name, track), g in groups:
            town = get_town(town_name)
            kind = town.track(track).kind
            lines.append(f"### {town_name} track {track} ({kind})\n")
            dev_png = deviation_figure(town_name, track, g, results_dir,
                                       report_dir / "plots" / f"deviation_{town_name}_{track}.png",
                                       dpi=dpi)
            bar.update(1)
            lines.append(f"- [deviation along the track]({dev_png.relative_to(report_dir)})")
            for agent, ga in g.groupby("agent", sort=True):
                png = trajectory_figure(town, track, agent, ga, results_dir,
                                        report_dir / "plots" /
                                        f"trajectory_{town_name}_{track}_{agent}.png", dpi=dpi)
                bar.update(1)
                lines.append(f"- [trajectories of {agent}]({png.relative_to(report_dir)}): "
                             f"{int(ga['success'].sum())}/{len(ga)} success")
            lines.append("")
    return "\n".join(lines)
