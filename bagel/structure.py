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


def _name(x) -> str:
    if type(x) is not str:
        raise _Unkeyable
    return x


def _index(x) -> int:
    if type(x) is not int:
        raise _Unkeyable
    return x


def _key(graph: Graph, active: list[int]) -> tuple:
    if id(graph) in active:
        raise _Unkeyable
    active.append(id(graph))
    nodes = []
    for n in graph.nodes:
        if n.type == "EXTERN":
            raise _Unkeyable  # extern classes are looked up by name: never cached
        child = None
        if n.subgraph is not None:
            child = _key(n.subgraph, active)
        nodes.append((_index(n.id), _name(n.type), _name(n.name),
                      tuple((_name(p.name), _name(p.merge)) for p in n.inputs),
                      tuple(_name(p.name) for p in n.outputs), child))
    edges = tuple((_index(e.from_id), _index(e.from_output), _index(e.to_id),
                   _index(e.to_input), bool(e.ignore_for_sort)) for e in graph.edges)
    declared = tuple(sorted((_name(k), _number(v.lower), _number(v.upper))
                            for k, v in graph.parameters.items()))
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
    if not isinstance(x, numbers.Real) or isinstance(x, bool):
        raise _Unkeyable
    return float(x)


def _append(graph: Graph, out: list[float], skip_inputs: bool) -> None:
    from .parameters import _extern_parameters

    for node in graph.nodes:
        if not (skip_inputs and node.type == "INPUT"):
            for port in node.inputs:
                out.append(_number(port.bias))
                out.append(_number(port.default))
        if node.type == "EXTERN":
            out.extend(_number(v) for v in _extern_parameters(node).values())
    out.extend(_number(e.weight) for e in graph.edges)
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
    out: list[float] = []
    try:
        _append(graph, out, skip_inputs=False)
    except _Unkeyable:
        from .validate import validate

        validate(graph)  # raises with the file, line and node
        raise BagelError(f"{graph.source or '<graph>'}: a parameter value is not a number") from None
    return np.array(out, dtype=float)
