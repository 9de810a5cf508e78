"""The network suites: fixed sets of procedural networks (`pml_sumo.towns.procedural`), evaluated
like any matrix. The report names, per network, how many found track variants `mp` completes
(the feasible ones) and how every other agent does on those.

- `validation` (formerly `generalisation`, its name still accepted): the set settings are chosen
  on. It has been run many times while models and rules were chosen: its figures are validation
  figures.
- `test`: the blind set, defined and committed before it was first run (new seeds, and the
  `bendy` family used nowhere else: random streets whose nodes mostly join two edges, so bends
  without junctions), with its agents fixed (`TEST_AGENTS`). Run it once; a later run for
  another reason is labelled as a rerun.
"""
from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from pml_sumo.eval.api import build_matrix
from pml_sumo.eval.report import limited_note
from pml_sumo.eval.runner import run_matrix
from pml_sumo.eval.scenario import Matrix

from pml_sumo.errors import ConfigError
from pml_sumo.towns.procedural import make_networks
from pml_sumo.utils.env_folders import cache_root

# (family, count, seed): the fixed sets; networks are rebuilt identically from them on any machine
SUITES = {
    "validation": (("grid", 2, 0), ("spider", 1, 0), ("random", 2, 0), ("ramps", 2, 0)),
    # seeds 1 (training), 2 (model validation), 3 and 5 (earlier test sets) and 0 are taken; 7 is new
    "test": (("grid", 2, 7), ("spider", 1, 7), ("random", 2, 7), ("ramps", 1, 7), ("bendy", 3, 7)),
}
SUITE_ALIASES = {"generalisation": "validation"}
SUITE_TRACKS = ("A", "B", "C", "JB", "JC")
# the blind test's agents, fixed with its definition: the reference, the camera agents at equal
# inputs (mask + speed + command), the paper's rule, the privileged upper bound
TEST_AGENTS = ("mp", "pml", "bc", "pml-straight", "pml-map")
REFERENCE_AGENT = "mp"


def suite_name(name: str) -> str:
    """The canonical name of a network suite ('generalisation' is 'validation')."""
    name = SUITE_ALIASES.get(name, name)
    if name not in SUITES:
        raise ConfigError(f"network suite {name!r} is not one of {sorted(SUITES) + sorted(SUITE_ALIASES)}")
    return name


def suite_dir(suite: str = "validation") -> Path:
    folder = "generalisation_networks" if suite_name(suite) == "validation" else f"{suite_name(suite)}_networks"
    return cache_root() / folder


def suite_networks(folder: Path | None = None, suite: str = "validation") -> list[Path]:
    """The suite's net files (built once into `folder`, default `suite_dir(suite)`)."""
    out = []
    for family, count, seed in SUITES[suite_name(suite)]:
        out += [net for _, net, _ in make_networks(family, count, seed, folder or suite_dir(suite))]
    return out


def _on_feasible(g: Any, reference: str, place: tuple[str, ...]) -> tuple[int, int, dict[str, tuple[int, int, float]]]:
    """Episodes `g`: how many `reference` ran and completed (the feasible variants, keyed by the
    columns `place`), and per other agent (completed, episodes, mean deviation) on those."""
    ref = g[g["agent"] == reference]
    feasible = {key for key, ok in zip(ref[list(place)].itertuples(index=False, name=None), ref["success"]) if ok}
    out = {}
    for a in sorted(x for x in g["agent"].unique() if x != reference):
        mine = g[g["agent"] == a]
        rows = mine[[key in feasible for key in mine[list(place)].itertuples(index=False, name=None)]]
        dev = rows["mean_deviation_m"].mean() if len(rows) else float("nan")
        out[a] = (int(rows["success"].sum()), len(rows), dev)
    return len(ref), len(feasible), out


def generalisation_lines(df: Any, reference: str = REFERENCE_AGENT) -> list[str]:
    """Per network: variants, how many `reference` completes, and each agent on those; then per
    family; then per track kind (straight, one turn, junction, ...); then over all networks (each agent's mean deviation over all the feasible variants)."""
    ok = df[df["outcome"] != "error"]
    lines = []
    for town, g in ok.groupby("town", sort=True):
        n_ref, n_feasible, agents = _on_feasible(g, reference, ("track", "lane"))
        name = Path(str(town)).name.removesuffix(".net.xml")
        parts = [f"{name}: {reference} completes {n_feasible} of {n_ref} track variants"]
        for a, (n_ok, n, dev) in agents.items():
            parts.append(f"{a} {n_ok}/{n} on those, mean deviation {dev:.3f} m")
        lines.append("; ".join(parts))
    lines += family_lines(ok, reference)
    lines += kind_lines(ok, reference)
    n_ref, n_feasible, agents = _on_feasible(ok, reference, ("town", "track", "lane"))
    lines.append(f"all networks: {reference} completes {n_feasible} of {n_ref} track variants; "
                 + "; ".join(f"{a} {n_ok}/{n} of the feasible ones ({dev:.3f} m)" for a, (n_ok, n, dev) in agents.items()))
    return lines


def agent_input_lines(agents: list[str]) -> list[str]:
    """Per agent, the inputs it reads (privileged ones named so)."""
    from pml_sumo.eval.agents import agent_inputs_of, inputs_label

    return [f"{name}: {inputs_label(agent_inputs_of(name))}" for name in agents]


def family_of(town: str) -> str:
    """A procedural network's family from its name (`grid00_s0` -> `grid`); other towns: their name."""
    name = Path(str(town)).name.removesuffix(".net.xml")
    match = re.fullmatch(r"([a-z]+)\d+_s\d+", name)
    return match.group(1) if match else name


def family_lines(ok: Any, reference: str = REFERENCE_AGENT) -> list[str]:
    """Per network family: each agent's success on the variants `reference` completes, and its mean deviation."""
    lines = []
    families = ok["town"].map(family_of)
    for family in sorted(families.unique()):
        n_ref, n_feasible, agents = _on_feasible(ok[families == family], reference, ("town", "track", "lane"))
        lines.append(f"family {family}: {reference} completes {n_feasible} of {n_ref}; "
                     + ", ".join(f"{a} {n_ok}/{n} ({dev:.3f} m)" for a, (n_ok, n, dev) in agents.items()))
    return lines


def kind_lines(ok: Any, reference: str = REFERENCE_AGENT) -> list[str]:
    """Per track kind (column `track_kind`: straight, one_turn, two_turns, junction): each agent's
    success on the variants `reference` completes, and its mean deviation; none without the column."""
    if "track_kind" not in ok.columns:
        return []
    lines = []
    for kind in sorted(ok["track_kind"].dropna().unique()):
        n_ref, n_feasible, agents = _on_feasible(ok[ok["track_kind"] == kind], reference, ("town", "track", "lane"))
        lines.append(f"kind {kind}: {reference} completes {n_feasible} of {n_ref}; "
                     + ", ".join(f"{a} {n_ok}/{n} ({dev:.3f} m)" for a, (n_ok, n, dev) in agents.items()))
    return lines


def suite_agents(suite: str, agents: list[str] | None = None) -> list[str]:
    """The agents a suite runs: `agents`, or its defaults; the reference `mp` must be among them."""
    suite = suite_name(suite)
    agents = list(agents or (TEST_AGENTS if suite == "test" else [REFERENCE_AGENT, "pml"]))
    if REFERENCE_AGENT not in agents:
        raise ConfigError(f"the {suite} suite needs agent {REFERENCE_AGENT!r} (it decides which "
                          f"tracks are feasible); got {agents}")
    return agents


def suite_matrix(suite: str, agents: list[str] | None = None, config: str | None = None,
                 tracks: list[str] | None = None, **matrix_options: Any) -> Matrix:
    """The matrix of network suite `suite` ('validation' or 'test'): its networks (built once into
    the cache), its tracks (`SUITE_TRACKS` unless `tracks`), its agents (`suite_agents`) and any
    other matrix keys (`lanes`, `seeds`, `max_egos_per_session`, agent options, perturbations, ...)."""
    nets = suite_networks(suite=suite)
    return build_matrix(config, towns=[str(p) for p in nets], tracks=tracks or list(SUITE_TRACKS),
                        agents=suite_agents(suite, agents), **matrix_options)


def suite_report(df: Any, suite: str, matrix: Matrix) -> tuple[list[str], str]:
    """The report of a suite run's rows `df`: its lines (per network, family and overall, then
    each agent's inputs) and the markdown text of `OUT/<suite>.md`."""
    suite = suite_name(suite)
    lines = generalisation_lines(df)
    inputs = agent_input_lines(list(matrix.agents))
    label = ("blind test suite (run once; a rerun for another reason is labelled so)" if suite == "test"
             else "validation suite (settings are chosen on it: validation figures)")
    if matrix.max_episodes is not None:
        lines.append(limited_note(matrix.max_episodes))
    text = (f"# {suite.capitalize()} networks: {label}\n\n" + "\n".join(f"- {line}" for line in lines)
            + "\n\nInputs:\n" + "\n".join(f"- {line}" for line in inputs) + "\n")
    return lines + inputs, text


def run_suite(matrix: Matrix, suite: str, out_dir: str | Path, **run_options: Any) -> tuple[Any, list[str], Path]:
    """Run a suite's `matrix` (`suite_matrix`) into `out_dir` (`run_matrix`'s `run_options`: backend,
    workers, progress, ...): its rows, its report lines, and the report file `out_dir/<suite>.md`."""
    df = run_matrix(matrix, out_dir, **run_options)
    lines, text = suite_report(df, suite, matrix)
    report = Path(out_dir) / f"{suite_name(suite)}.md"
    report.write_text(text)
    return df, lines, report
