"""What DFKI's c_bagel would not load, or would compute differently, in a graph or file.

bagel computes exactly c_bagel's numbers on every file both load (DESIGN.md section 3);
these are the places where a file bagel accepts leaves that common ground. Each is one
:class:`Problem` line, ``file:line: node ...: what``:

- *the file* (from reading it, :func:`c_bagel_problems` of a path): a YAML alias, an empty
  ``inputs: []`` / ``{}`` or a ``{}`` port entry (c_bagel's parser stops there); a listed
  input port without ``type``, ``bias`` or ``default`` (c_bagel reads uninitialised memory);
  a port named in an edge by a name c_bagel does not know, where c_bagel's fallback (port 0)
  is another port; a sub-graph file found along the search path or in the shipped library
  (c_bagel looks only next to the including file);
- *the graph*: an EXTERN node (c_bagel needs its own C implementation); a sub-graph level
  whose only sorted edges are self-loops (c_bagel's sort then reads freed memory and crashes,
  the parent level having been sorted before it); more than 256 edges at one port or more
  than 510 INPUT or OUTPUT nodes (c_bagel's fixed arrays: it fails to create an edge and
  crashes);
- *notes* (``fatal=False``): a MEDIAN merge, whose median of values with a NaN among them is
  an arbitrary value in c_bagel and NaN in bagel; a top-level graph whose only sorted edges
  are self-loops (it crashes c_bagel only in a process that has sorted another graph).

``bolero graph validate --c-bagel`` prints them; ``bolero graph export --c-bagel`` refuses
a graph with a fatal one and warns about the others. The export writes a flat file with
every key and no aliases, so the file-level problems never reach it.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

from .model import Graph, Node
from .order import unevaluated_nodes

__all__ = ["Problem", "c_bagel_problems", "C_BAGEL_MAX_EDGES", "C_BAGEL_MAX_PORTS"]

#: Most edges c_bagel keeps at one input or output port (``bg_MAX_EDGES``).
C_BAGEL_MAX_EDGES = 256
#: Most INPUT (and most OUTPUT) nodes of one c_bagel graph (``bg_MAX_PORTS - 2``).
C_BAGEL_MAX_PORTS = 510


@dataclass(frozen=True)
class Problem:
    """One thing c_bagel would not load or would compute differently.

    Attributes
    ----------
    text : str
        One line: ``file:line: node 'n' (id 3): what``.
    fatal : bool
        False for a documented difference that shows only with some values (MEDIAN and NaN).
    """

    text: str
    fatal: bool = True

    def __str__(self) -> str:
        return self.text


def c_bagel_problems(source: Graph | str | os.PathLike, search_path=None,
                     allowed_dirs=None) -> list[Problem]:
    """Everything in a graph file (or a loaded graph) that c_bagel reads differently.

    Parameters
    ----------
    source : Graph or path
        A graph file (then the file-level problems are found too) or a graph.
    search_path, allowed_dirs : list of path, optional
        As for :func:`bagel.load_graph`.

    Returns
    -------
    problems : list of Problem
        In file order; empty if c_bagel computes exactly what bagel computes.

    Raises
    ------
    BagelError
        If the file does not load in bagel either.
    """
    if isinstance(source, Graph):
        graph, notes = source, []
    else:
        from .io import load_with_notes

        graph, notes = load_with_notes(source, search_path, allowed_dirs)
    problems = [Problem(n) for n in notes]
    _graph_problems(graph, "", problems)
    return problems


def _where(graph: Graph, node: Node | None, path: str) -> str:
    loc = node.location if node is not None else None
    head = str(loc) if loc is not None else (graph.source or "<graph>")
    if node is None:
        return head
    inside = f"in sub-graph {path.rstrip('/')}: " if path else ""
    return f"{head}: {inside}{node.describe()}"


def _graph_problems(graph: Graph, path: str, out: list[Problem], sorted_: bool = True) -> None:
    """Problems of one level and its sub-graphs; ``sorted_`` is False inside a SUBGRAPH node
    that is never evaluated (c_bagel never sorts that level)."""
    for kind in ("INPUT", "OUTPUT"):
        count = sum(n.type == kind for n in graph.nodes)
        if count > C_BAGEL_MAX_PORTS:
            out.append(Problem(f"{_where(graph, None, path)}: {count} {kind} nodes; c_bagel "
                               f"creates at most {C_BAGEL_MAX_PORTS}"))
    for node in graph.nodes:
        if node.type == "EXTERN":
            out.append(Problem(f"{_where(graph, node, path)}: extern {node.extern_name!r} is a "
                               "Python node; c_bagel needs its own C implementation of it"))
        for port in node.inputs:
            if port.merge == "MEDIAN":
                out.append(Problem(f"{_where(graph, node, path)}: input port {port.name!r} is "
                                   "a MEDIAN merge: with a NaN among its values c_bagel's "
                                   "median is an arbitrary one of them, bagel's is NaN",
                                   fatal=False))
    relations = [e for e in graph.edges if not e.ignore_for_sort]
    if sorted_ and relations and all(e.from_id == e.to_id for e in relations):
        node = graph.node(relations[0].from_id)
        # a sub-graph level is always sorted after its parent; the top one crashes only in a
        # process that has sorted another graph before
        when = "" if path else " if it has sorted another graph before in the same process"
        out.append(Problem(f"{_where(graph, node, path)}: the only sorted edges of this graph "
                           "level are self-loops; c_bagel's sort then reads freed memory and "
                           f"crashes{when}; mark them ignore_for_sort: 1", fatal=bool(path)))
    counts: dict[tuple, int] = {}
    for e in graph.edges:
        for key in (("input", e.to_id, e.to_input), ("output", e.from_id, e.from_output)):
            counts[key] = counts.get(key, 0) + 1
    nodes = graph.node_map()
    for (kind, node_id, port), count in counts.items():
        if count > C_BAGEL_MAX_EDGES:
            node = nodes[node_id]
            ports = node.inputs if kind == "input" else node.outputs
            out.append(Problem(f"{_where(graph, node, path)}: {count} edges at {kind} port "
                               f"{ports[port].name!r}; c_bagel keeps at most "
                               f"{C_BAGEL_MAX_EDGES} and fails to create the rest"))
    never = {n.id for n in unevaluated_nodes(graph)}
    for node in graph.nodes:
        if node.type == "SUBGRAPH" and node.subgraph is not None:
            _graph_problems(node.subgraph, f"{path}{node.name}/", out,
                            sorted_ and node.id not in never)
