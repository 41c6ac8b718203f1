"""Structural checks of a graph (run at load time and after editing).

Every problem raises a :class:`BagelError` whose message is one line:
``file:line: node 'name' (id 3): what is wrong`` (or ``edge 4 ('a' -> 'b')``), using the
location remembered at load time, or the graph's source (``<graph>`` for a graph built in
memory) for items created later.
"""

from __future__ import annotations

import math
import numbers

from .errors import BagelError, did_you_mean
from .limits import MAX_GRAPH_NODES, MAX_NAME_LENGTH, MAX_NODE_ID, MAX_SUBGRAPH_DEPTH
from .model import Edge, Graph, Node
from .nodetypes import MERGE_TYPES, NODE_TYPES

__all__ = ["validate", "validate_level", "check_declarations"]


def _where(graph: Graph, item) -> str:
    loc = getattr(item, "location", None)
    if loc is not None:
        return str(loc)
    return graph.source or "<graph>"


def _is_number(x) -> bool:
    return isinstance(x, numbers.Real) and not isinstance(x, bool)


def _check_name(graph: Graph, node: Node, name, what: str) -> None:
    if not isinstance(name, str) or not name:
        raise BagelError(f"{_where(graph, node)}: {node.describe()}: {what} must be a non-empty "
                         f"string, got {name!r}")
    if len(name) > MAX_NAME_LENGTH:
        raise BagelError(f"{_where(graph, node)}: {node.describe()}: {what} is {len(name)} "
                         f"characters long; c_bagel keeps only {MAX_NAME_LENGTH} "
                         "(bagel.limits.MAX_NAME_LENGTH)")
    if any(ord(c) < 32 for c in name):
        raise BagelError(f"{_where(graph, node)}: {node.describe()}: {what} {name!r} contains "
                         "control characters")


def _expected_ports(graph: Graph, node: Node) -> tuple[list[str] | int, list[str] | int]:
    n_in, n_out = NODE_TYPES[node.type]
    if node.type == "SUBGRAPH":
        if node.subgraph is None:
            raise BagelError(f"{_where(graph, node)}: {node.describe()}: SUBGRAPH node "
                             f"{node.subgraph_name!r} has no loaded child graph")
        return len(node.subgraph.input_nodes), len(node.subgraph.output_nodes)
    if node.type == "EXTERN":
        from .externs import lookup_extern

        try:
            cls = lookup_extern(node.extern_name or "")
        except BagelError as exc:
            raise BagelError(f"{_where(graph, node)}: {node.describe()}: {exc}") from None
        declared = getattr(cls, "parameter_defaults", {})
        for key, value in node.extern_parameters.items():
            if key not in declared:
                raise BagelError(f"{_where(graph, node)}: {node.describe()}: unknown parameter "
                                 f"{key!r} of extern {node.extern_name!r}"
                                 f"{did_you_mean(key, declared)}")
            if not _is_number(value):
                raise BagelError(f"{_where(graph, node)}: {node.describe()}: parameter {key!r} "
                                 f"must be a number, got {value!r}")
        return len(cls.input_names), len(cls.output_names)
    return n_in, n_out  # type: ignore[return-value]


def _check_node(graph: Graph, node: Node) -> None:
    where = _where(graph, node)
    if not isinstance(node.id, int) or isinstance(node.id, bool) or not 1 <= node.id <= MAX_NODE_ID:
        raise BagelError(f"{where}: {node.describe()}: node id must be an integer from 1 to "
                         f"{MAX_NODE_ID} (c_bagel stops evaluating at an id 0 and reads ids "
                         "with atol)")
    _check_name(graph, node, node.name, "node name")
    if node.type not in NODE_TYPES:
        raise BagelError(f"{where}: {node.describe()}: unknown node type {node.type!r}"
                         f"{did_you_mean(node.type, NODE_TYPES)}")
    n_in, n_out = _expected_ports(graph, node)
    if len(node.inputs) != n_in:
        raise BagelError(f"{where}: {node.describe()}: a {node.type} node has {n_in} input "
                         f"port(s), this one has {len(node.inputs)}")
    if len(node.outputs) != n_out:
        raise BagelError(f"{where}: {node.describe()}: a {node.type} node has {n_out} output "
                         f"port(s), this one has {len(node.outputs)}")
    for kind, ports in (("input", node.inputs), ("output", node.outputs)):
        seen = set()
        for i, p in enumerate(ports):
            _check_name(graph, node, p.name, f"{kind} port {i} name")
            if p.name in seen:
                raise BagelError(f"{_where(graph, p) if p.location else where}: "
                                 f"{node.describe()}: duplicate {kind} port name {p.name!r}")
            seen.add(p.name)
    for p in node.inputs:
        pwhere = _where(graph, p) if p.location else where
        if p.merge not in MERGE_TYPES:
            raise BagelError(f"{pwhere}: {node.describe()}: input port {p.name!r}: unknown merge "
                             f"type {p.merge!r}{did_you_mean(str(p.merge), MERGE_TYPES)}")
        for attr in ("bias", "default"):
            if not _is_number(getattr(p, attr)):
                raise BagelError(f"{pwhere}: {node.describe()}: input port {p.name!r}: {attr} "
                                 f"must be a number, got {getattr(p, attr)!r}")


def _describe_edge(k: int, e: Edge, nodes: dict[int, Node]) -> str:
    a = nodes[e.from_id].name if e.from_id in nodes else f"id {e.from_id}"
    b = nodes[e.to_id].name if e.to_id in nodes else f"id {e.to_id}"
    return f"edge {k} ({a!r} -> {b!r})"


def _check_edge(graph: Graph, k: int, e: Edge, nodes: dict[int, Node]) -> None:
    where = f"{_where(graph, e)}: {_describe_edge(k, e, nodes)}"
    for end, node_id in (("source", e.from_id), ("sink", e.to_id)):
        if node_id not in nodes:
            raise BagelError(f"{where}: dangling edge: {end} node id {node_id} does not exist")
    src, dst = nodes[e.from_id], nodes[e.to_id]
    if not (isinstance(e.from_output, int) and 0 <= e.from_output < len(src.outputs)):
        raise BagelError(f"{where}: output index {e.from_output} out of range: "
                         f"{src.describe()} has {len(src.outputs)} output port(s)")
    if not (isinstance(e.to_input, int) and 0 <= e.to_input < len(dst.inputs)):
        raise BagelError(f"{where}: input index {e.to_input} out of range: "
                         f"{dst.describe()} has {len(dst.inputs)} input port(s)")
    if src.type == "OUTPUT":
        raise BagelError(f"{where}: invalid connection: an edge cannot start at OUTPUT node "
                         f"{src.name!r} (c_bagel cannot create it and crashes)")
    if dst.type == "INPUT":
        raise BagelError(f"{where}: invalid connection: an edge cannot end at INPUT node "
                         f"{dst.name!r} (c_bagel cannot create it and crashes)")
    if not _is_number(e.weight):
        raise BagelError(f"{where}: weight must be a number, got {e.weight!r}")


def validate_level(graph: Graph) -> None:
    """Check one graph level: its nodes, ports and edges (not its sub-graphs' contents).

    Raises
    ------
    BagelError
        On the first problem found.
    """
    ids: dict[int, Node] = {}
    names: dict[str, Node] = {}
    for node in graph.nodes:
        _check_node(graph, node)
        if node.id in ids:
            raise BagelError(f"{_where(graph, node)}: {node.describe()}: duplicate node id "
                             f"{node.id} (also {ids[node.id].describe()})")
        if node.name in names:
            raise BagelError(f"{_where(graph, node)}: {node.describe()}: duplicate node name "
                             f"{node.name!r}")
        ids[node.id] = node
        names[node.name] = node
    for k, e in enumerate(graph.edges):
        _check_edge(graph, k, e, ids)
    for name, spec in graph.parameters.items():
        for attr in ("lower", "upper"):
            if not _is_number(getattr(spec, attr)) or math.isnan(getattr(spec, attr)):
                where = f"{spec.location}: " if spec.location else ""
                raise BagelError(f"{where}parameter {name!r}: {attr} must be a number")


def _validate(graph: Graph, active: list[int], depth: int) -> int:
    """Check ``graph`` and its sub-graphs; return its node count with instances expanded."""
    if id(graph) in active:
        raise BagelError(f"{graph.source or '<graph>'}: graph contains itself as a sub-graph")
    if depth > MAX_SUBGRAPH_DEPTH:
        raise BagelError(f"{graph.source or '<graph>'}: sub-graphs nested more than "
                         f"{MAX_SUBGRAPH_DEPTH} levels deep (bagel.limits.MAX_SUBGRAPH_DEPTH)")
    active.append(id(graph))
    validate_level(graph)
    count = 0
    for node in graph.nodes:
        count += 1
        if node.type == "SUBGRAPH":
            count += _validate(node.subgraph, active, depth + 1)  # type: ignore[arg-type]
        if count > MAX_GRAPH_NODES:
            raise BagelError(f"{_where(graph, node)}: {node.describe()}: the graph expands to "
                             f"more than {MAX_GRAPH_NODES} nodes with its sub-graph instances "
                             "(bagel.limits.MAX_GRAPH_NODES)")
    active.pop()
    return count


def check_declarations(graph: Graph) -> None:
    """Check the ``parameters:`` declarations of ``graph`` and its sub-graphs.

    Every declared name must exist, lower <= upper, and the value the graph holds must lie
    within the bounds (a NaN never does); the error names where the value was written.

    Raises
    ------
    BagelError
        On the first problem found.
    """
    if not (graph.parameters or any(n.subgraph is not None and n.subgraph.parameters
                                    for _, n in graph.iter_subgraphs())):
        return
    from .parameters import ParameterView

    view = ParameterView(graph, declared_only=True)
    for slot, value, lo, hi in zip(view.slots, view.get().tolist(), view.lower.tolist(),
                                   view.upper.tolist(), strict=True):
        if lo <= value <= hi:
            continue
        raise BagelError(f"{view.where(slot)}: parameter {slot.name!r}: value {value} is "
                         f"outside its declared bounds [{lo}, {hi}]")


def validate(graph: Graph) -> None:
    """Check ``graph`` and raise a one-line :class:`BagelError` on the first problem.

    Checks: known node and merge types; port counts (fixed for atomic types, from the child
    graph for SUBGRAPH, from the registered class for EXTERN); node ids from 1 to
    :data:`bagel.limits.MAX_NODE_ID`, unique ids and names, unique port names, names of at
    most :data:`bagel.limits.MAX_NAME_LENGTH` characters; numbers where numbers belong;
    edges whose ends exist, whose port indices are in range, that neither start at an
    OUTPUT nor end at an INPUT node; sub-graphs (recursively, not containing themselves,
    at most :data:`bagel.limits.MAX_SUBGRAPH_DEPTH` levels, at most
    :data:`bagel.limits.MAX_GRAPH_NODES` nodes in all); registered extern names and their
    parameters; the ``parameters:`` declarations (names that exist, lower <= upper, the
    current value within the bounds).

    Parameters
    ----------
    graph : Graph
        The graph to check.

    Raises
    ------
    BagelError
        On the first problem found.
    """
    _validate(graph, [], 0)
    check_declarations(graph)
