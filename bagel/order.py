"""Evaluation order of a graph, reproducing c_bagel's ``tsort.c`` exactly.

c_bagel orders the nodes of one graph level like this (DESIGN.md section 3):

1. Every edge that is not ``ignore_for_sort`` and not a self-loop adds a relation
   ``source -> sink``, in edge-list order. A node becomes an *item* when it first appears in a
   relation (source before sink); the DFS roots are the items in that order.
2. Each item keeps its successors in a list to which new relations are *prepended*, so a
   node's successors are visited in reverse edge-list order.
3. A depth-first search marks the nodes on its current path; a relation to a node on the path
   is removed (a back edge). The remaining relations form a DAG.
4. A sweep topological sort: pass over the items in item order and emit every item without
   remaining incoming relations (decrementing its successors at once), then repeat over the
   items left over, until none is left.

The step then evaluates the INPUT nodes (file order), the hidden nodes in this order and the
OUTPUT nodes (file order). Nodes reading an edge whose source runs later in the step (or is
the node itself) see the previous step's value: such edges are *delays*.

A hidden node that is in no relation (connected only through ignored edges or self-loops, or
not at all) is never evaluated, as in c_bagel: its outputs keep their initial value 0 (after
a reset too), and the edges leaving it carry 0. A warning names such a node if it has edges,
since that is rarely meant (:func:`unevaluated_nodes` lists them).
"""

from __future__ import annotations

import warnings

from .errors import BagelError, BagelWarning
from .model import Graph, Node

__all__ = ["sorted_relation_ids", "evaluation_order", "step_order", "delay_edges",
           "unevaluated_nodes"]


def sorted_relation_ids(graph: Graph) -> tuple[list[int], set[int]]:
    """Run c_bagel's loop detection and topological sort on ``graph``'s edges.

    Parameters
    ----------
    graph : Graph
        A valid graph (edge ends must exist).

    Returns
    -------
    ids : list of int
        Ids of the nodes that take part in a relation, in c_bagel's sorted order (INPUT and
        OUTPUT nodes included).
    back_edges : set of int
        Indices into ``graph.edges`` of the relations the DFS removed.
    """
    index: dict[int, int] = {}
    item_ids: list[int] = []
    succ: list[list[tuple[int, int]]] = []  # per item: (target item, edge index), in insertion order
    incoming: list[int] = []

    def item(node_id: int) -> int:
        i = index.get(node_id)
        if i is None:
            i = index[node_id] = len(item_ids)
            item_ids.append(node_id)
            succ.append([])
            incoming.append(0)
        return i

    for k, e in enumerate(graph.edges):
        if e.ignore_for_sort or e.from_id == e.to_id:
            continue
        j = item(e.from_id)
        t = item(e.to_id)
        succ[j].append((t, k))
        incoming[t] += 1

    n = len(item_ids)
    visited = [False] * n
    on_path = [False] * n
    removed: set[int] = set()
    for root in range(n):
        if visited[root]:
            continue
        # iterative DFS; successors in reverse insertion order (c_bagel prepends them)
        visited[root] = on_path[root] = True
        stack = [(root, len(succ[root]) - 1)]
        while stack:
            node, pos = stack[-1]
            if pos < 0:
                on_path[node] = False
                stack.pop()
                continue
            stack[-1] = (node, pos - 1)
            target, k = succ[node][pos]
            if on_path[target]:
                removed.add(k)
                incoming[target] -= 1
            elif not visited[target]:
                visited[target] = on_path[target] = True
                stack.append((target, len(succ[target]) - 1))

    ids: list[int] = []

    def emit(i: int) -> None:
        ids.append(item_ids[i])
        for t, k in succ[i]:
            if k not in removed:
                incoming[t] -= 1

    pending = []
    for i in range(n):
        if incoming[i] == 0:
            emit(i)
        else:
            pending.append(i)
    while pending:
        left = []
        for i in pending:
            if incoming[i] == 0:
                emit(i)
            else:
                left.append(i)
        if len(left) == len(pending):  # cannot happen for a DAG
            raise BagelError("internal error: cycle left after loop removal")
        pending = left
    return ids, removed


def evaluation_order(graph: Graph, warn: bool = True) -> list[Node]:
    """Hidden nodes (neither INPUT nor OUTPUT) in the order a step evaluates them.

    Parameters
    ----------
    graph : Graph
        A valid graph.
    warn : bool
        Warn (BagelWarning) about hidden nodes with edges that are never evaluated
        (:func:`unevaluated_nodes`).

    Returns
    -------
    nodes : list of Node
        c_bagel's sorted order; hidden nodes in no relation are left out.
    """
    nodes = graph.node_map()
    ids, _ = sorted_relation_ids(graph)
    order = [nodes[i] for i in ids if nodes[i].type not in ("INPUT", "OUTPUT")]
    if warn:
        touched = {e.from_id for e in graph.edges} | {e.to_id for e in graph.edges}
        for n in unevaluated_nodes(graph, ids):
            if n.id in touched:
                where = f"{n.location}: " if n.location else ""
                warnings.warn(
                    f"{where}{n.describe()} is connected only through ignored edges or "
                    "self-loops, so it is never evaluated (as in c_bagel) and its outputs stay 0",
                    BagelWarning, stacklevel=3)
    return order


def unevaluated_nodes(graph: Graph, sorted_ids: list[int] | None = None) -> list[Node]:
    """Hidden nodes that a step never evaluates (they take part in no relation), file order.

    Parameters
    ----------
    graph : Graph
        A valid graph.
    sorted_ids : list of int, optional
        :func:`sorted_relation_ids` of ``graph``, if the caller has them.
    """
    ids = sorted_relation_ids(graph)[0] if sorted_ids is None else sorted_ids
    in_relation = set(ids)
    return [n for n in graph.nodes
            if n.type not in ("INPUT", "OUTPUT") and n.id not in in_relation]


def step_order(graph: Graph, warn: bool = True) -> list[Node]:
    """All nodes in step order: INPUT nodes, hidden nodes (:func:`evaluation_order`), OUTPUT nodes."""
    return graph.input_nodes + evaluation_order(graph, warn=warn) + graph.output_nodes


def delay_edges(graph: Graph) -> list[int]:
    """Indices into ``graph.edges`` of the edges that act as unit delays.

    An edge is a delay when its sink is evaluated before its source within a step, or when it
    is a self-loop: it then delivers the value its source produced in the previous step (0
    after a reset). These are the DFS back edges, the self-loops, and the ignored edges whose
    ends happen to be evaluated in that order. Edges from or to a node that is never
    evaluated (:func:`unevaluated_nodes`) carry nothing and are not listed. Only this graph
    level is considered (a sub-graph has its own delays).

    Parameters
    ----------
    graph : Graph
        A valid graph.

    Returns
    -------
    indices : list of int
        Increasing edge indices.
    """
    position = {n.id: i for i, n in enumerate(step_order(graph, warn=False))}
    return [k for k, e in enumerate(graph.edges)
            if e.to_id in position and e.from_id in position
            and position[e.to_id] <= position[e.from_id]]
