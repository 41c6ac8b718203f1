"""Imports point one way only (DESIGN.md section 2, docs/architecture.md).

Every module of our packages is parsed (no import is executed): ``import x`` and
``from x import y``, at module level and inside functions, relative imports resolved.

- **Layers**: a module may import its own package and the layers below it, never one
  above nor one beside it::

      bolero_data < bagel < bolero_core < {sabre, locomotion_env} < bolero_app

  ``bolero``, the BOLeRo-compatible namespace, sits beside ``bolero_app`` and may import
  ``bolero_core`` only.
- **Cycles**: inside a package the module graph (every import, except those under
  ``if TYPE_CHECKING:``, which never run) has no cycle but the edges listed by name in
  :data:`ALLOWED_CYCLE_EDGES`. An allowed edge that no longer exists is an error too, so the
  list cannot go stale.

Imports by computed name (``importlib.import_module(name)``, entry points) are not seen here;
the registry's entry points are checked in ``tests/core/test_registered_components.py``.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

import networkx as nx
import pytest

ROOT = Path(__file__).resolve().parent.parent

#: Layers from the bottom up; a package may import the layers below its own.
LAYERS: tuple[frozenset[str], ...] = (
    frozenset({"bolero_data"}),
    frozenset({"bagel"}),
    frozenset({"bolero_core"}),
    frozenset({"sabre", "locomotion_env"}),
    frozenset({"bolero_app"}),
)
#: Packages outside the stack, with what they may import besides themselves.
BESIDE: dict[str, frozenset[str]] = {"bolero": frozenset({"bolero_core"})}

#: (importer, imported) -> why this edge of a cycle is accepted.
ALLOWED_CYCLE_EDGES: dict[tuple[str, str], str] = {
    ("bagel.model", "bagel.evaluator"): "Graph.compile(), the data model's way to the engine",
    ("bagel.model", "bagel.validate"): "Graph.validate()",
    ("bagel.model", "bagel.io"): "Graph.to_yaml_string()",
}


def may_import() -> dict[str, frozenset[str]]:
    """Package -> the first-party packages it may import (itself included)."""
    allowed: dict[str, frozenset[str]] = {}
    below: frozenset[str] = frozenset()
    for layer in LAYERS:
        for package in layer:
            allowed[package] = below | {package}
        below = below | layer
    for package, others in BESIDE.items():
        allowed[package] = others | {package}
    return allowed


@dataclass(frozen=True)
class Import:
    """One imported module name, as written in one module."""

    module: str  # the importing module, dotted
    where: str  # file:line, the file relative to the tree's root
    target: str  # the imported module, absolute and dotted
    type_checking: bool  # under ``if TYPE_CHECKING:`` (never executed)


def find_modules(root: Path, packages) -> dict[str, tuple[Path, bool]]:
    """Dotted module name -> (file, is a package's ``__init__``) for every ``*.py`` file."""
    modules = {}
    for package in packages:
        for path in sorted((root / package).rglob("*.py")):
            parts = list(path.relative_to(root).with_suffix("").parts)
            is_init = parts[-1] == "__init__"
            modules[".".join(parts[:-1] if is_init else parts)] = (path, is_init)
    return modules


def _type_checking_nodes(tree: ast.AST) -> set[int]:
    """ids of the nodes inside ``if TYPE_CHECKING:`` blocks."""
    inside: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            for statement in node.body:
                inside.update(id(n) for n in ast.walk(statement))
    return inside


def parse_imports(root: Path, name: str, path: Path, is_init: bool, modules) -> list[Import]:
    """Every import in one module, resolved to absolute module names.

    ``from a import b`` names ``a.b`` when that is a module of ours, else ``a``.
    """
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    guarded = _type_checking_nodes(tree)
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = name.split(".") if is_init else name.split(".")[:-1]
                base = base[:len(base) - (node.level - 1)]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            targets = [f"{source}.{a.name}" if f"{source}.{a.name}" in modules else source
                       for a in node.names]
        else:
            continue
        where = f"{path.relative_to(root).as_posix()}:{node.lineno}"
        found.extend(Import(name, where, t, id(node) in guarded)
                     for t in dict.fromkeys(targets))
    return found


def all_imports(root: Path, packages) -> list[Import]:
    modules = find_modules(root, packages)
    return [imp for name, (path, is_init) in modules.items()
            for imp in parse_imports(root, name, path, is_init, modules)]


def layer_violations(imports: list[Import], allowed: dict[str, frozenset[str]]) -> list[str]:
    """One line per import that points up or sideways."""
    lines = []
    for imp in imports:
        package, imported = imp.module.split(".")[0], imp.target.split(".")[0]
        if imported in allowed and imported not in allowed[package]:
            others = sorted(allowed[package] - {package})
            lines.append(f"{imp.where}: {imp.module} imports {imp.target} ({package} may import "
                         f"{', '.join(others) or 'nothing of ours'})")
    return lines


def module_graph(imports: list[Import]) -> nx.DiGraph:
    """Edges between modules of the same package, from the imports that run."""
    graph = nx.DiGraph()
    for imp in imports:
        graph.add_node(imp.module)
        same_package = imp.target.split(".")[0] == imp.module.split(".")[0]
        if same_package and imp.target != imp.module and not imp.type_checking:
            graph.add_edge(imp.module, imp.target, where=imp.where)
    return graph


def cycles(graph: nx.DiGraph, allowed_edges) -> list[str]:
    """One line per cycle left after removing the allowed edges, naming its imports."""
    rest = graph.copy()
    rest.remove_edges_from(allowed_edges)
    lines = []
    for component in nx.strongly_connected_components(rest):
        if len(component) > 1:
            sub = rest.subgraph(component)
            edges = "".join(f"\n    {d['where']} {a} -> {b}"
                            for a, b, d in sorted(sub.edges(data=True)))
            lines.append(f"cycle of {len(component)} modules:{edges}")
    return sorted(lines)


def _our_packages(root: Path) -> list[str]:
    stack = [p for layer in LAYERS for p in sorted(layer)]
    return stack + [p for p in BESIDE if (root / p / "__init__.py").is_file()]


@pytest.fixture(scope="module")
def imports() -> list[Import]:
    return all_imports(ROOT, _our_packages(ROOT))


# ------------------------------------------------------------------------------ the checks
def test_no_import_points_up_or_sideways(imports):
    assert len({imp.module for imp in imports}) > 100  # the whole tree was read
    problems = layer_violations(imports, may_import())
    assert not problems, "imports against the layers:\n" + "\n".join(problems)


def test_no_cycle_inside_a_package_but_the_listed_ones(imports):
    problems = cycles(module_graph(imports), ALLOWED_CYCLE_EDGES)
    assert not problems, "import cycles:\n" + "\n".join(problems)


def test_every_allowed_cycle_edge_still_exists(imports):
    graph = module_graph(imports)
    stale = [edge for edge in ALLOWED_CYCLE_EDGES if not graph.has_edge(*edge)]
    assert not stale, f"ALLOWED_CYCLE_EDGES lists imports that are gone: {stale}"


# ------------------------------------------------------- the checker itself, on a planted tree
def _plant(root: Path, files: dict[str, str]) -> None:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")


def test_checker_finds_function_level_relative_and_sideways_imports(tmp_path):
    _plant(tmp_path, {
        "bagel/__init__.py": "",
        "bagel/model.py": "def f():\n    import sabre.genome\n",
        "bolero_core/__init__.py": "",
        "bolero_core/sub/__init__.py": "from .. import config\n",
        "bolero_core/config.py": "",
        "sabre/__init__.py": "",
        "sabre/genome.py": "if True:\n    from locomotion_env import robot\n",
        "locomotion_env/__init__.py": "from bolero_core import config\n",
        "bolero/__init__.py": "from bagel import model\n",
    })
    packages = ["bagel", "bolero_core", "sabre", "locomotion_env", "bolero"]
    problems = layer_violations(all_imports(tmp_path, packages), may_import())
    assert [p.split(": ")[0] for p in problems] == [
        "bagel/model.py:2", "sabre/genome.py:2", "bolero/__init__.py:1"]
    assert "bagel.model imports sabre.genome (bagel may import bolero_data)" in problems[0]
    imports = all_imports(tmp_path, packages)
    relative = [i for i in imports if i.module == "bolero_core.sub"]
    assert [i.target for i in relative] == ["bolero_core.config"]


def test_checker_finds_a_cycle_through_a_function_level_import(tmp_path):
    _plant(tmp_path, {
        "bagel/__init__.py": "",
        "bagel/a.py": "from .b import x\n",
        "bagel/b.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from . import c\n"
                      "def g():\n    from bagel import a\n",
        "bagel/c.py": "from . import b\n",
    })
    graph = module_graph(all_imports(tmp_path, ["bagel"]))
    found = cycles(graph, {})
    assert len(found) == 1 and "\n    bagel/b.py:5 bagel.b -> bagel.a" in found[0]
    assert not graph.has_edge("bagel.b", "bagel.c")  # TYPE_CHECKING only
    assert cycles(graph, {("bagel.b", "bagel.a"): "listed"}) == []
