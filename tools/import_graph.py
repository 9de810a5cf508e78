"""Import graph of the project's modules: lists every cycle, at module level and at package level.

Run `python tools/import_graph.py` (exit 1 when a cycle exists); `tests/architecture/test_architecture.py`
runs the same check. Every `import` counts, also those inside functions; `if TYPE_CHECKING:` imports
are left out (they never run). A package's implicit import by its submodules is not an edge.
"""
from __future__ import annotations

import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Import name prefix -> folder in the checkout (the same mapping as pyproject.toml's package-dir).
PACKAGE_DIRS = {
    "pml_sumo.renderers": ROOT / "renderers",
    "pml_sumo.eval": ROOT / "eval",
    "pml_sumo.networks": ROOT / "networks",
    "pml_sumo": ROOT / "pml_sumo",
}


def project_modules() -> dict[str, Path]:
    """Dotted module name -> source file, for every module of the project."""
    modules: dict[str, Path] = {}
    for prefix, folder in PACKAGE_DIRS.items():
        for path in sorted(folder.rglob("*.py")):
            rel = path.relative_to(folder).with_suffix("")
            parts = [p for p in rel.parts if p != "__init__"]
            name = ".".join([prefix, *parts])
            if any(name.startswith(other + ".") or name == other
                   for other in PACKAGE_DIRS if other != prefix and other.startswith(prefix + ".")):
                continue
            modules[name] = path
    return modules


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _imported_names(tree: ast.AST, module: str, is_package: bool,
                    modules: set[str]) -> list[str]:
    names: list[str] = []
    from_bases: list[tuple[str, list[str]]] = []

    def visit(node: ast.AST) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and _is_type_checking(child):
                for sub in child.orelse:
                    visit(sub)
                continue
            if isinstance(child, ast.Import):
                names.extend(alias.name for alias in child.names)
            elif isinstance(child, ast.ImportFrom):
                base = child.module or ""
                if child.level:
                    anchor = module.split(".")
                    anchor = anchor if is_package else anchor[:-1]
                    anchor = anchor[: len(anchor) - (child.level - 1)]
                    base = ".".join(anchor + ([base] if base else []))
                from_bases.append((base, [f"{base}.{alias.name}" for alias in child.names]))
            visit(child)

    visit(tree)
    # `from pkg import mod` is an edge to the submodule only: running pkg's own code is the
    # implicit parent import, never an edge; `from pkg import name` is an edge to pkg.
    for base, subs in from_bases:
        names.extend(x for x in subs if x in modules)
        if not all(x in modules for x in subs):
            names.append(base)
    return names


def import_graph() -> dict[str, set[str]]:
    """Module -> the project modules it imports."""
    modules = project_modules()
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        tree = ast.parse(path.read_text(), filename=str(path))
        targets = {t for t in _imported_names(tree, name, path.name == "__init__.py", set(modules))
                   if t in modules}
        graph[name] = targets - {name}
    return graph


def package_graph(graph: dict[str, set[str]]) -> dict[str, set[str]]:
    """Subpackage (folder) -> the subpackages its modules import; a top-level module is its own node."""
    modules = project_modules()

    def package_of(name: str) -> str:
        if modules[name].name == "__init__.py":
            return name
        parent = name.rsplit(".", 1)[0]
        return name if parent == "pml_sumo" else parent

    out: dict[str, set[str]] = {}
    for src, targets in graph.items():
        p = package_of(src)
        out.setdefault(p, set())
        for t in targets:
            q = package_of(t)
            # A package importing its own subpackage (re-exports) is containment, not a dependency.
            if q != p and not q.startswith(p + ".") and not p.startswith(q + "."):
                out[p].add(q)
    return out


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one node (Tarjan), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []
    counter = [0]
    sys.setrecursionlimit(10_000)

    def strong(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            strong(v)
    return sorted(found)


def main() -> int:
    graph = import_graph()
    bad = 0
    for label, g in (("module", graph), ("package", package_graph(graph))):
        for comp in cycles(g):
            bad += 1
            print(f"{label} cycle: " + " <-> ".join(comp))
    n_edges = sum(len(v) for v in graph.values())
    print(f"{len(graph)} modules, {n_edges} imports, {bad} cycles")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
