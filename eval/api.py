"""`pml_sumo.evaluate(...)`: run a scenario matrix and get one row per episode as a DataFrame."""
from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path
from typing import Any, Mapping, Sequence

from pml_sumo.eval.backends import check_backend_args
from pml_sumo.eval.report import write_report
from pml_sumo.eval.results import ERROR
from pml_sumo.eval.runner import run_matrix
from pml_sumo.eval.scenario import Matrix, load_matrix_config, matrix_from_dict, perturbation_from

from pml_sumo.errors import EvaluationError
from pml_sumo.utils.output_paths import check_output_dir


def build_matrix(config: str | os.PathLike[str] | Mapping[str, Any] | Matrix | None = None,
                 **overrides: Any) -> Matrix:
    """A matrix from a YAML path, a mapping or a Matrix, with non-None keyword overrides
    (same names as the YAML keys; lists for tuples, perturbations as presets/specs/mappings).

    `agent_options` are added to the config's options of each agent (a key given wins), not put in
    their place; `towns` restrict the CoRL2017 suite's towns too (unless `corl_towns` is given)."""
    if config is None:
        matrix = Matrix()
    elif isinstance(config, Matrix):
        matrix = config
    elif isinstance(config, Mapping):
        matrix = matrix_from_dict(config, "config mapping")
    else:
        matrix = load_matrix_config(config)
    given = {k: v for k, v in overrides.items() if v is not None}
    if not given:
        return matrix
    data = matrix.to_dict()
    if "agent_options" in given:
        given["agent_options"] = merged_agent_options(data["agent_options"], given["agent_options"])
    if "towns" in given and "corl_towns" not in given:
        given["corl_towns"] = given["towns"]
    data.update({k: (list(v) if isinstance(v, (tuple, list)) else v) for k, v in given.items()})
    if "perturbations" in given:
        data["perturbations"] = [perturbation_from(p) for p in _listify(given["perturbations"])]
    return matrix_from_dict(data, "evaluate() arguments")


def merged_agent_options(base: Mapping[str, Mapping[str, Any]], extra: Any) -> Any:
    """`base`'s options per agent updated with `extra`'s (a mapping of agent -> options)."""
    if not isinstance(extra, Mapping) or not all(isinstance(v, Mapping) for v in extra.values()):
        return extra   # matrix_from_dict names what is wrong with it
    merged = {agent: dict(options) for agent, options in base.items()}
    for agent, options in extra.items():
        merged.setdefault(str(agent), {}).update(options)
    return merged


def _listify(v: Any) -> list[Any]:
    return [v] if isinstance(v, (str, Mapping)) else list(v)


def evaluate(towns: Sequence[str] | None = None, tracks: Sequence[str] | None = None,
             lanes: Sequence[int] | None = None, agents: Sequence[str] | None = None,
             seeds: Sequence[int] | None = None, perturbations: Sequence[Any] | None = None, *,
             config: str | os.PathLike[str] | Mapping[str, Any] | Matrix | None = None,
             corl2017: bool | None = None, lane_suite: bool | None = None,
             agent_options: Mapping[str, Mapping[str, Any]] | None = None,
             agent_modules: Sequence[str] | None = None,
             max_egos_per_session: int | None = None,
             dynamics: Sequence[str] | None = None, speed_profile: str | None = None,
             start: str | None = None,
             out_dir: str | os.PathLike[str] | None = None,
             report_dir: str | os.PathLike[str] | None = None, backend: str = "local",
             workers: int | None = None, address: str | None = None, progress: bool = True):
    """Run the matrix and return its episodes' final rows (`pandas.DataFrame`, columns
    `pml_sumo.eval.results.COLUMNS`).

    Results go to `out_dir` (default: a new temporary folder, kept after a successful run; its
    path is in `df.attrs["results_dir"]`; removed if the run fails); a rerun into the same folder
    skips finished episodes. Raises `EvaluationError` when every episode failed. Safe to call from
    a script without an `if __name__ == "__main__":` guard: workers do not re-run the script
    (agents defined in the script must live in a module named in `agent_modules`).
    report_dir: also write the report there. backend: `local` (process pool, `workers`
    processes, default every core) or `ray` (`address` of a cluster, default a local instance).
    dynamics ("kinematic" | "single-track", or a list of both), speed_profile ("constant" |
    "curvature-limited"), start ("random" | "ideal"): see docs/evaluation.md.
    """
    matrix = build_matrix(config, towns=towns, tracks=tracks, lanes=lanes, agents=agents,
                          seeds=seeds, perturbations=perturbations, corl2017=corl2017,
                          lane_suite=lane_suite, agent_options=agent_options,
                          agent_modules=agent_modules,
                          max_egos_per_session=max_egos_per_session,
                          dynamics=[dynamics] if isinstance(dynamics, str) else dynamics,
                          speed_profile=speed_profile, start=start)
    check_backend_args(backend, workers, address)
    if out_dir is not None:
        check_output_dir(out_dir, "out_dir")
    if report_dir is not None:
        check_output_dir(report_dir, "report_dir")
    temporary = out_dir is None
    out = Path(tempfile.mkdtemp(prefix="pml_sumo_eval_")) if temporary else Path(out_dir)
    try:
        df = run_matrix(matrix, out, backend=backend, workers=workers, address=address,
                        progress=progress)
        if len(df) and bool((df["outcome"] == ERROR).all()):
            first = df["reason"].iloc[0]
            where = "" if temporary else f"; tracebacks in {out / 'errors'}"
            raise EvaluationError(f"all {len(df)} episodes failed (first: {first}){where}")
        if report_dir is not None:
            write_report(out, report_dir, progress=progress)
    except BaseException:
        if temporary:   # nothing worth keeping: a failed run leaves no temporary folder behind
            shutil.rmtree(out, ignore_errors=True)
        raise
    df.attrs["results_dir"] = str(out)
    return df


__all__ = ["evaluate", "build_matrix"]
