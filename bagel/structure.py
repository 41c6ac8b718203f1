"""A graph's structure and its numbers, read apart and fast.

:func:`structure_key` summarises everything but the numbers (weights, biases, defaults and
extern parameter values): two graphs with equal keys compile to the same code and differ only
in their parameter vectors, so one (batched) evaluator serves both. :func:`parameter_table`
reads the numbers in :class:`bagel.ParameterView` order without building a view.
"""

from __future__ import annotations

import numbers
from collections.abc import Hashable

import numpy as np

from .errors import BagelError
from .model import Graph

__all__ = ["structure_key", "parameter_table"]


class _Unkeyable(Exception):
    """A value whose type validation would reject (no key: the caller validates)."""


def _key(graph: Graph, active: list[int]) -> tuple:
    if id(graph) in active:
        raise _Unkeyable
    active.append(id(graph))
    nodes = []
    strings = []  # every name and type, checked at once below
    for n in graph.nodes:
        if n.type == "EXTERN":
            raise _Unkeyable  # extern classes are looked up by name: never cached
        if type(n.id) is not int:
            raise _Unkeyable
        ins = tuple([(p.name, p.merge) for p in n.inputs])
        outs = tuple([p.name for p in n.outputs])
        strings.append(n.type)
        strings.append(n.name)
        strings.extend(outs)
        for pair in ins:
            strings.extend(pair)
        child = None if n.subgraph is None else _key(n.subgraph, active)
        nodes.append((n.id, n.type, n.name, ins, outs, child))
    if not all(type(x) is str for x in strings):
        raise _Unkeyable
    edges = tuple([(e.from_id, e.from_output, e.to_id, e.to_input, bool(e.ignore_for_sort))
                   for e in graph.edges])
    if not all(type(x) is int for e in edges for x in e[:4]):
        raise _Unkeyable
    declared = tuple(sorted((k, _number(v.lower), _number(v.upper))
                            for k, v in graph.parameters.items()))
    if not all(type(d[0]) is str for d in declared):
        raise _Unkeyable
    active.pop()
    return tuple(nodes), edges, declared


def structure_key(graph: Graph) -> Hashable | None:
    """A hashable summary of ``graph`` without its numbers, or None.

    Equal keys mean: the same nodes (ids, types, names, ports and merges, in file order),
    edges (ends, ports, ``ignore_for_sort``, in file order), sub-graphs (recursively) and
    ``parameters:`` declarations (names and bounds). So the graphs compile to the same code, and
    one of them is valid (:func:`bagel.validate`) exactly when the other is and its numbers are
    numbers. None for a graph with extern nodes (their classes are looked up by name) and for
    one with values of the wrong type (not a key to share: validate it).
    """
    try:
        key = _key(graph, [])
        hash(key)
    except (_Unkeyable, TypeError, ValueError, AttributeError):
        return None
    return key


def _number(x) -> float:
    if type(x) is float:
        return x
    if not isinstance(x, numbers.Real) or isinstance(x, bool):
        raise _Unkeyable
    return float(x)


def _append(graph: Graph, out: list, skip_inputs: bool) -> None:
    from .parameters import _extern_parameters

    for node in graph.nodes:
        if not (skip_inputs and node.type == "INPUT"):
            for port in node.inputs:
                out.append(port.bias)
                out.append(port.default)
        if node.type == "EXTERN":
            out.extend(_extern_parameters(node).values())
    out.extend([e.weight for e in graph.edges])
    for node in graph.nodes:
        if node.type == "SUBGRAPH" and node.subgraph is not None:
            _append(node.subgraph, out, skip_inputs=True)


def parameter_table(graph: Graph) -> np.ndarray:
    """Every weight, bias, default and extern parameter of ``graph``, in view order.

    The same numbers as ``ParameterView(graph).get()`` (see :mod:`bagel.parameters`), read
    in one pass.

    Parameters
    ----------
    graph : Graph
        A graph whose structure is valid.

    Returns
    -------
    values : array, shape (n_params,)

    Raises
    ------
    BagelError
        For a value that is not a number (the error of :func:`bagel.validate`).
    """
    out: list = []
    _append(graph, out, skip_inputs=False)
    try:
        if not all(type(x) is float for x in out):
            out = [_number(x) for x in out]
    except _Unkeyable:
        from .validate import validate

        validate(graph)  # raises with the file, line and node
        raise BagelError(f"{graph.source or '<graph>'}: a parameter value is not a number") from None
    return np.array(out, dtype=float)
