"""The layers hold: which of robolang's packages may import which (read from every module's AST).

The pipeline runs one way — source → syntax → check → IR → runtime → backends — with the
leaf libraries (units, spatial math, kinematics) knowing nothing of the language, and the
application layer, the session, the REPL and the CLI on top. A new import that crosses a
layer the wrong way fails here, with the module and the line.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from tests.conftest import REPO

LEAVES = {"units", "source", "spatial", "resources", "tomlfile", "reserved", "display", "diagnostics",
          "registry"}
SYNTAX = {"frontend"}
GEOMETRY = {"kinematics", "motion", "gdp"}
FRONT_ENDS = {"checking", "al", "aml", "ir"}
WORLD = {"workcell", "backends", "recording"}

#: package → the robolang packages it may import (besides itself).
ALLOWED: dict[str, set[str]] = {
    "units": set(),
    "source": set(),
    "spatial": set(),
    "resources": set(),
    "registry": set(),
    "tomlfile": {"source"},
    "reserved": {"units"},
    "display": {"spatial"},
    "diagnostics": {"source"},
    "frontend": {"diagnostics", "resources", "source"},
    "ir": {"source", "units", "registry"},
    "kinematics": {"spatial", "resources", "tomlfile", "units"},
    "motion": {"kinematics", "spatial"},
    "gdp": LEAVES | SYNTAX,
    "checking": LEAVES | SYNTAX | {"ir"},
    "al": LEAVES | SYNTAX | {"ir", "checking"},
    "aml": LEAVES | SYNTAX | {"ir", "checking", "al", "kinematics"},
    "workcell": LEAVES | {"kinematics", "gdp"},
    "backends": LEAVES | {"kinematics", "gdp", "workcell"},
    "recording": LEAVES | {"kinematics", "workcell", "backends"},
    # the runtime executes IR on a backend: it knows no front end, no task, no application
    "runtime": LEAVES | {"ir", "kinematics", "motion", "workcell", "backends", "recording"},
    # task synthesis writes AL from a world model, planning with a backend's collision probe
    "task": LEAVES | SYNTAX | GEOMETRY | {"al", "ir", "workcell", "backends"},
    "app": LEAVES | GEOMETRY | FRONT_ENDS | WORLD | {"runtime", "task"},
    # robolang sweep: many runs of the application layer over cell and program variations
    "sweep": LEAVES | FRONT_ENDS | WORLD | GEOMETRY | {"runtime", "app"},
    # robolang lsp: the checkers (AL, AML, task, GDP) and the session's incremental checking over the protocol
    "lsp": LEAVES | SYNTAX | FRONT_ENDS | WORLD | GEOMETRY | {"runtime", "app", "session", "task"},
    "session": LEAVES | SYNTAX | GEOMETRY | FRONT_ENDS | WORLD | {"runtime", "app"},
    "repl": LEAVES | FRONT_ENDS | WORLD | GEOMETRY | {"runtime", "session", "app"},
    "cli": LEAVES | SYNTAX | GEOMETRY | FRONT_ENDS | WORLD | {"runtime", "task", "app", "session", "repl",
                                                                "sweep", "lsp"},
    "__init__": {"app", "kinematics", "runtime"},
    "__main__": {"cli"},
}


def _imports() -> list[tuple[str, str, str, int]]:
    """(importing package, imported package, module file, line) for every robolang import."""
    found = []
    for path in sorted((REPO / "robolang").rglob("*.py")):
        parts = path.relative_to(REPO / "robolang").parts
        package = parts[0].removesuffix(".py")
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names: list[str] = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                names = [node.module]
                if node.module == "robolang":  # a module of the root, or a name of its __init__
                    names = [f"robolang.{a.name}" if (REPO / "robolang" / a.name).exists()
                             or (REPO / "robolang" / f"{a.name}.py").exists() else "robolang.__init__"
                             for a in node.names]
            for name in names:
                if name.startswith("robolang."):
                    target = name.split(".")[1]
                    if target not in (package, "__init__"):  # the root holds only the version
                        found.append((package, target, str(path.relative_to(REPO)), node.lineno))
    return found


def test_every_package_has_a_row() -> None:
    packages = {p.name.removesuffix(".py") for p in (REPO / "robolang").iterdir()
                if (p.is_dir() and (p / "__init__.py").exists()) or p.suffix == ".py"}
    assert packages - set(ALLOWED) == set(), "a new package needs its row in ALLOWED"
    assert set(ALLOWED) - packages == set(), "ALLOWED names a package that is gone"


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_imports_follow_the_layers(package: str) -> None:
    wrong = [f"{where}:{line} imports robolang.{target}"
             for source, target, where, line in _imports()
             if source == package and target not in ALLOWED[package]]
    assert wrong == [], f"robolang.{package} may import only {sorted(ALLOWED[package])}"


def test_the_table_has_no_cycle() -> None:
    """The allowed edges form a DAG, so the layers are an order, not a tangle."""
    seen: dict[str, int] = {}

    def visit(name: str, trail: tuple[str, ...]) -> None:
        if seen.get(name) == 2:
            return
        assert seen.get(name) != 1, f"cycle: {' → '.join((*trail, name))}"
        seen[name] = 1
        for target in sorted(ALLOWED.get(name, set())):
            visit(target, (*trail, name))
        seen[name] = 2

    for name in sorted(ALLOWED):
        visit(name, ())


def test_a_leaf_reads_no_language() -> None:
    """Units, spatial math and kinematics know nothing of AL, AML or the IR."""
    language = FRONT_ENDS | SYNTAX | {"runtime", "task", "app", "session", "repl", "cli"}
    for leaf in ("units", "spatial", "kinematics", "motion"):
        assert not ALLOWED[leaf] & language, leaf


def test_the_table_is_read_from_real_imports() -> None:
    """The scanner sees imports (it would otherwise pass vacuously)."""
    edges = {(s, t) for s, t, _, _ in _imports()}
    assert ("cli", "app") in edges and ("runtime", "backends") in edges and ("al", "checking") in edges
    assert all(isinstance(x, str) for x in Path(REPO).parts)
