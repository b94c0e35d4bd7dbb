"""The import rules of docs/architecture.md, checked on the source: who may import libsumo, no
import circles between cosim's modules, the world and the observation importing nothing
downstream of them, and validation running without libsumo."""

from __future__ import annotations

import ast
import os
import subprocess
import sys
from pathlib import Path

from cosim.paths import REPO_ROOT

COSIM = REPO_ROOT / "cosim"


def _module_name(path: Path) -> str:
    parts = path.relative_to(REPO_ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in sorted(COSIM.rglob("*.py"))}


def _imports(path: Path) -> set[str]:
    """Every module a file imports, at the top or inside a function (`from a import b` counts
    as `a.b` where that is a module)."""
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            for alias in node.names:
                sub = f"{node.module}.{alias.name}"
                out.add(sub if sub in MODULES else node.module)
    return out


GRAPH = {name: _imports(path) for name, path in MODULES.items()}


def test_only_the_session_imports_libsumo():
    importers = {name for name, deps in GRAPH.items() if "libsumo" in deps}
    assert importers, "the session imports libsumo"
    assert all(name.startswith("cosim.sumo.session.") for name in importers), importers


def test_no_import_circle_between_cosim_modules():
    edges = {m: {d for d in deps if d in MODULES and d != m} for m, deps in GRAPH.items()}
    # Tarjan's strongly connected components: a component of two or more modules is a circle.
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    circles: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in edges[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                circles.append(sorted(component))

    for module in edges:
        if module not in index:
            visit(module)
    assert circles == []


def test_world_and_observe_import_nothing_downstream():
    # The world is pure data and geometry; the observation step reads the world and the
    # scenario's perception settings, never the raster, the policy or the loop. The world may
    # read where the checkout keeps its networks (cosim.paths: constants, itself importing
    # nothing of cosim; episode files made in another checkout name its sumo_nets/).
    assert not {d for d in GRAPH["cosim.paths"] if d == "cosim" or d.startswith("cosim.")}
    allowed = {
        "cosim.world": ("cosim.world", "cosim.paths"),
        "cosim.observe": ("cosim.world", "cosim.scenario.config", "cosim.observe"),
    }
    for package, prefixes in allowed.items():
        for name, deps in GRAPH.items():
            if name != package and not name.startswith(package + "."):
                continue
            inner = {d for d in deps if d == "cosim" or d.startswith("cosim.")}
            assert all(d.startswith(prefixes) for d in inner), (name, sorted(inner))


def test_validation_loads_no_libsumo():
    # `cosim run` validates every variation before SUMO starts: in a fresh interpreter,
    # importing the validation must not load libsumo (nor the learned agent's torch).
    code = (
        "import sys, cosim.scenario.validate; "
        "print(sorted({'libsumo', 'torch'} & set(sys.modules)))"
    )
    done = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        cwd=REPO_ROOT,
        env={**os.environ, "PYTHONPATH": str(REPO_ROOT)},
        check=True,
    )
    assert done.stdout.strip() == "[]"
