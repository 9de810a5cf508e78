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
