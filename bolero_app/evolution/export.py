"""Export a graph for DFKI's c_bagel: flattened, c_bagel's node types and keys only.

c_bagel loads one YAML file of ``nodes:`` and ``edges:``; it knows the atomic node
types, INPUT and OUTPUT, and SUBGRAPH nodes through files on its own search path.
The export therefore inlines every sub-graph (``bagel.flatten``, which keeps the
numbers and the unit delays, see ``docs/graph-format.md``), drops pybolero's
extensions (the ``parameters:`` section, other top-level keys, unknown node, port
and edge keys) and writes every key explicitly (``bagel.save_graph``). A graph with
an EXTERN node (a Python extension) cannot be exported.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bolero_core.errors import BoleroError

__all__ = ["C_BAGEL_NODE_TYPES", "ExportError", "to_c_bagel", "export_c_bagel", "check_c_bagel"]

#: Node types c_bagel computes (DESIGN.md section 3), besides SUBGRAPH and EXTERN.
C_BAGEL_NODE_TYPES = ("INPUT", "OUTPUT", "PIPE", "DIVIDE", "SIN", "COS", "TAN", "ASIN", "ACOS",
                      "TANH", "ABS", "SQRT", "FSIGMOID", "ATAN2", "POW", "MOD", ">0", "==0")


class ExportError(BoleroError):
    """A graph cannot be written in c_bagel's format."""


def check_c_bagel(graph: Any) -> None:
    """Check that a flat graph holds only what c_bagel reads.

    Raises
    ------
    ExportError
        Naming the first node of another type, or the first pybolero extension.
    """
    from bagel import MERGE_TYPES

    for node in graph.nodes:
        if node.type not in C_BAGEL_NODE_TYPES:
            what = (f"extern {node.extern_name!r} is a Python extension that c_bagel cannot run"
                    if node.type == "EXTERN" else f"type {node.type!r} is not a c_bagel node type")
            raise ExportError(f"node {node.name!r} (id {node.id}): {what}")
        for port in node.inputs:
            if port.merge not in MERGE_TYPES:
                raise ExportError(f"node {node.name!r}: merge type {port.merge!r} of port "
                                  f"{port.name!r} is not one of c_bagel's")
        if node.extra or node.extern_parameters or any(p.extra for p in node.inputs + node.outputs):
            raise ExportError(f"node {node.name!r} has keys c_bagel does not read")
    if graph.parameters or graph.extra or any(e.extra for e in graph.edges):
        raise ExportError("the graph has keys c_bagel does not read (parameters or extra keys)")


def to_c_bagel(graph: Any) -> Any:
    """The c_bagel version of ``graph``: flattened, extensions removed (a new Graph).

    Parameters
    ----------
    graph : bagel.Graph

    Returns
    -------
    flat : bagel.Graph
        Only atomic, INPUT and OUTPUT nodes with c_bagel's keys; computes the same
        outputs as ``graph`` step for step.

    Raises
    ------
    ExportError
        If the graph has an EXTERN node, or anything else c_bagel would not load or would
        compute differently (:func:`bagel.portability.c_bagel_problems`); a MEDIAN merge
        (c_bagel's median with a NaN differs) is a warning.
    """
    import bagel

    for path, node in [("", n) for n in graph.nodes] + [
            (p, n) for p, s in graph.iter_subgraphs() for n in s.subgraph.nodes]:
        if node.type == "EXTERN":
            where = f"{path}/" if path else ""
            raise ExportError(f"node {where}{node.name!r}: extern {node.extern_name!r} is a "
                              "Python extension that c_bagel cannot run")
    flat = bagel.flatten(graph)
    flat.parameters = {}
    flat.extra = {}
    for node in flat.nodes:
        node.extra = {}
        node.extern_parameters = {}
        for port in node.inputs + node.outputs:
            port.extra = {}
    for edge in flat.edges:
        edge.extra = {}
    check_c_bagel(flat)
    _check_portable(flat)
    return flat


def _check_portable(flat: Any) -> None:
    """Refuse what c_bagel would not load or would compute differently; warn about the
    documented differences (MEDIAN with a NaN), see :mod:`bagel.portability`."""
    import warnings

    from bagel import BagelWarning
    from bagel.portability import c_bagel_problems

    problems = c_bagel_problems(flat)
    for problem in problems:
        if problem.fatal:
            raise ExportError(f"c_bagel cannot run this graph: {problem.text}")
    for problem in problems:
        warnings.warn(f"c_bagel differs here: {problem.text}", BagelWarning, stacklevel=3)


def export_c_bagel(source: str | Path | Any, output: str | Path,
                   allowed_dirs: list[str | Path] | None = None) -> Path:
    """Write the c_bagel version of a graph file, a Graph, or a run folder's best graph.

    Parameters
    ----------
    source : path or bagel.Graph
        A graph file, a results folder of ``bolero evolve`` (its ``best.yml``), or a graph.
    output : path
        The YAML file to write.
    allowed_dirs : list of path, optional
        Extra folders sub-graph files may be read from (:func:`bagel.load_graph`).

    Returns
    -------
    output : Path
    """
    import bagel

    from .layout import resolve_graph

    graph = source if hasattr(source, "nodes") else bagel.load_graph(
        resolve_graph(source), allowed_dirs=list(allowed_dirs or []) or None)
    output = Path(output)
    if output.suffix.lower() not in (".yml", ".yaml"):
        raise ExportError(f"{output}: the output must be a .yml file")
    output.parent.mkdir(parents=True, exist_ok=True)
    bagel.save_graph(to_c_bagel(graph), output)
    return output
