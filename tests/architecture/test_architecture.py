"""The project's import graph has no cycle, at module level or between packages (tools/import_graph.py)."""
from __future__ import annotations

import sys

from support.paths import REPO_ROOT

sys.path.insert(0, str(REPO_ROOT / "tools"))
import import_graph  # noqa: E402


def test_no_import_cycle_between_modules_or_packages():
    graph = import_graph.import_graph()
    assert len(graph) > 50  # the whole project was read
    assert import_graph.cycles(graph) == []
    assert import_graph.cycles(import_graph.package_graph(graph)) == []


def test_cycle_finder_sees_a_cycle():
    assert import_graph.cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_layers_run_one_way():
    pkg = import_graph.package_graph(import_graph.import_graph())
    # the renderer knows nothing of towns, SUMO or agents; only the bridge imports libsumo's layer
    assert pkg["pml_sumo.renderers"] <= {"pml_sumo.errors"}
    assert "pml_sumo.agents" not in pkg["pml_sumo.data"]
    assert "pml_sumo.training" not in pkg["pml_sumo.agents"]
    # the planner's subpackage is a node of its own: held to the same rules as the agents
    assert "pml_sumo.agents.pml" not in pkg["pml_sumo.data"]
    assert "pml_sumo.training" not in pkg["pml_sumo.agents.pml"]
    assert "pml_sumo.driving" not in pkg["pml_sumo.sim"]


# the whole layer order, lowest first: a package imports only packages of lower layers
LAYERS = (
    ("pml_sumo.errors", "pml_sumo.networks"),
    ("pml_sumo.utils", "pml_sumo.renderers"),
    ("pml_sumo.sim", "pml_sumo.models", "pml_sumo.towns"),
    ("pml_sumo.views",),
    ("pml_sumo.driving",),
    ("pml_sumo.scenario",),
    ("pml_sumo.plots", "pml_sumo.data"),
    ("pml_sumo.agents", "pml_sumo.agents.pml"),
    ("pml_sumo.training", "pml_sumo.eval"),
    ("pml_sumo.gym",),
    ("pml_sumo.rl",),
    ("pml_sumo.commands",),
    ("pml_sumo.cli", "pml_sumo"),
)
SAME_LAYER_ALLOWED = {("pml_sumo.agents.pml", "pml_sumo.agents"), ("pml_sumo", "pml_sumo.cli")}


def layer_violations(pkg: dict[str, set[str]]) -> list[str]:
    layer = {name: i for i, names in enumerate(LAYERS) for name in names}
    out = [f"{p} is in no layer: add it to LAYERS" for p in sorted(pkg) if p not in layer]
    for p, deps in sorted(pkg.items()):
        for d in sorted(deps - {p}):
            if p in layer and d in layer and layer[d] >= layer[p] and (p, d) not in SAME_LAYER_ALLOWED:
                out.append(f"{p} (layer {layer[p]}) imports {d} (layer {layer[d]})")
    return out


def test_every_package_imports_only_lower_layers():
    pkg = import_graph.package_graph(import_graph.import_graph())
    assert layer_violations(pkg) == []


def test_the_layer_check_sees_an_upward_import_and_an_unplaced_package():
    assert layer_violations({"pml_sumo.sim": {"pml_sumo.gym"}, "pml_sumo.gym": set(), "pml_sumo.new": set()}) == [
        "pml_sumo.new is in no layer: add it to LAYERS", "pml_sumo.sim (layer 2) imports pml_sumo.gym (layer 9)"]
