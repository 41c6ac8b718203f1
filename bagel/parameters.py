"""A graph's numbers as a named, bounded parameter vector (what optimizers need).

Naming scheme (``node`` and ``port`` are node and port names):

==========================================  ==========================================
parameter                                   name
==========================================  ==========================================
bias of an input port                       ``node.port.bias``
default of an input port                    ``node.port.default``
weight of an edge                           ``src.out_port->dst.in_port.weight``
second, third, ... edge between the same    ``src.out_port->dst.in_port.weight#2``, ...
ports
parameter ``p`` of an EXTERN node           ``node.p``
any of these inside sub-graph instance      the name prefixed ``S/`` once (``S/T/`` for
``S`` (the SUBGRAPH node's name)            nested instances): ``S/n.p.bias``,
                                            ``S/a.out1->b.in1.weight``
==========================================  ==========================================

:func:`bagel.flattening.flatten_with_names` maps these names to those of the flat graph
(whose nodes are called ``S/n``; the SUBGRAPH node's own ports ``S.port.bias`` belong to the
PIPE nodes ``S/<port>`` there).

Order: for each graph level, the nodes in file order (per node its input ports, bias then
default, then its extern parameters), then the edges in file order, then the sub-graph
instances in file order (recursively). The port settings of a child's INPUT nodes are not
parameters of an instance: the SUBGRAPH node's own ports replace them.

Bounds come from the ``parameters:`` section of the graph file (names as above); a sub-graph
file's own section applies to its instances (prefixed), and the including file's section
wins. Undeclared parameters have bounds (-inf, inf). :meth:`ParameterView.set` raises a
BagelError naming the first value that is NaN or outside its bounds (it never clips).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from .errors import BagelError, did_you_mean
from .externs import lookup_extern
from .model import Graph, ParameterSpec

__all__ = ["ParameterView", "ParamSlot", "iter_slots"]


@dataclass(frozen=True)
class ParamSlot:
    """Where one parameter lives.

    Attributes
    ----------
    name : str
        Public name (see the module docstring).
    path : tuple of str
        SUBGRAPH node names from the top graph down to the graph level holding it.
    kind : str
        ``"bias"``, ``"default"``, ``"weight"`` or ``"extern"``.
    a : int
        Node id (bias, default, extern) or edge index (weight).
    b : int or str or None
        Input port index (bias, default), parameter name (extern) or None (weight).
    """

    name: str
    path: tuple[str, ...]
    kind: str
    a: int
    b: int | str | None

    @property
    def key(self) -> tuple:
        """Hashable identity ``(path, kind, a, b)``."""
        return (self.path, self.kind, self.a, self.b)


def _extern_parameters(node) -> dict[str, float]:
    cls = lookup_extern(node.extern_name or "")
    values = {k: float(v) for k, v in getattr(cls, "parameter_defaults", {}).items()}
    values.update(node.extern_parameters)
    return values


def iter_slots(graph: Graph, path: tuple[str, ...] = (), prefix: str = "",
               skip_inputs: bool = False) -> Iterator[tuple[ParamSlot, Graph]]:
    """Yield ``(slot, graph level)`` for every parameter of ``graph`` in view order."""
    for node in graph.nodes:
        if not (skip_inputs and node.type == "INPUT"):
            for i, port in enumerate(node.inputs):
                base = f"{prefix}{node.name}.{port.name}"
                yield ParamSlot(f"{base}.bias", path, "bias", node.id, i), graph
                yield ParamSlot(f"{base}.default", path, "default", node.id, i), graph
        if node.type == "EXTERN":
            for key in _extern_parameters(node):
                yield ParamSlot(f"{prefix}{node.name}.{key}", path, "extern", node.id, key), graph
    nodes = graph.node_map()
    seen: dict[str, int] = {}
    for k, e in enumerate(graph.edges):
        src, dst = nodes[e.from_id], nodes[e.to_id]
        base = (f"{prefix}{src.name}.{src.outputs[e.from_output].name}->"
                f"{dst.name}.{dst.inputs[e.to_input].name}.weight")
        count = seen[base] = seen.get(base, 0) + 1
        yield ParamSlot(base if count == 1 else f"{base}#{count}", path, "weight", k, None), graph
    for node in graph.nodes:
        if node.type == "SUBGRAPH" and node.subgraph is not None:
            yield from iter_slots(node.subgraph, (*path, node.name), f"{prefix}{node.name}/",
                                  skip_inputs=True)


def _declarations(graph: Graph, prefix: str = "") -> dict[str, ParameterSpec]:
    """All ``parameters:`` sections, children first so that the including file wins."""
    out: dict[str, ParameterSpec] = {}
    for node in graph.nodes:
        if node.type == "SUBGRAPH" and node.subgraph is not None:
            out.update(_declarations(node.subgraph, f"{prefix}{node.name}/"))
    out.update({prefix + k: v for k, v in graph.parameters.items()})
    return out


def _level(graph: Graph, path: tuple[str, ...]) -> Graph:
    g = graph
    for name in path:
        g = g.node_by_name(name).subgraph  # type: ignore[assignment]
    return g


def _node(graph: Graph, node_id: int, cache: dict | None):
    """Node lookup with a per-call cache of id maps (views of big graphs stay linear)."""
    if cache is None:
        return graph.node(node_id)
    nodes = cache.get(id(graph))
    if nodes is None:
        nodes = cache[id(graph)] = graph.node_map()
    return nodes[node_id]


class ParameterView:
    """Every weight, bias, default and extern parameter of a graph as a float vector.

    Parameters
    ----------
    graph : Graph
        A valid graph; the view reads and writes it in place.
    declared_only : bool
        Only the parameters listed in a ``parameters:`` section (the tunable set of a
        controller), in view order.

    Attributes
    ----------
    names : list of str
        Parameter names (see the module docstring for the scheme).
    lower, upper : array, shape (n_params,)
        Bounds (-inf / inf where not declared).
    descriptions : list of str
        Declared descriptions ("" where not declared).
    slots : list of ParamSlot
        Where each parameter lives.
    """

    def __init__(self, graph: Graph, declared_only: bool = False) -> None:
        self.graph = graph
        self.declared_only = declared_only
        declared = _declarations(graph)
        slots = [s for s, _ in iter_slots(graph)]
        names = [s.name for s in slots]
        if len(set(names)) != len(names):
            dup = next(n for n in names if names.count(n) > 1)
            raise BagelError(f"parameter name {dup!r} is ambiguous (node or port names "
                             "contain '.', '/' or '->')")
        unknown = [k for k in declared if k not in set(names)]
        if unknown:
            spec = declared[unknown[0]]
            where = f"{spec.location}: " if spec.location else ""
            raise BagelError(f"{where}declared parameter {unknown[0]!r} does not exist"
                             f"{did_you_mean(unknown[0], names)}")
        if declared_only:
            slots = [s for s in slots if s.name in declared]
        self.slots: list[ParamSlot] = slots
        self.names: list[str] = [s.name for s in slots]
        self._index = {n: i for i, n in enumerate(self.names)}
        specs = [declared.get(n, ParameterSpec()) for n in self.names]
        self.lower = np.array([s.lower for s in specs], dtype=float)
        self.upper = np.array([s.upper for s in specs], dtype=float)
        self.descriptions = [s.description for s in specs]
        for name, s in zip(self.names, specs, strict=True):
            if not s.lower <= s.upper:
                where = f"{s.location}: " if s.location else ""
                raise BagelError(f"{where}parameter {name!r}: lower bound {s.lower} is above "
                                 f"upper bound {s.upper}")

    def __len__(self) -> int:
        return len(self.slots)

    def __repr__(self) -> str:
        return f"ParameterView({len(self)} parameters, declared_only={self.declared_only})"

    def index(self, name: str) -> int:
        """Position of parameter ``name``; BagelError with close matches if unknown."""
        try:
            return self._index[name]
        except KeyError:
            raise BagelError(f"unknown parameter {name!r}{did_you_mean(name, self.names)}") from None

    def where(self, slot: ParamSlot) -> str:
        """``file:line: node 'n' (id 3)`` (or ``edge 4 ('a' -> 'b')``): where ``slot``'s value
        was written (the node's line for a port the file does not list)."""
        g = _level(self.graph, slot.path)
        source = g.source or "<graph>"
        if slot.kind == "weight":
            e = g.edges[slot.a]
            nodes = g.node_map()
            what = f"edge {slot.a} ({nodes[e.from_id].name!r} -> {nodes[e.to_id].name!r})"
            return f"{e.location or source}: {what}"
        node = g.node(slot.a)
        loc = node.location
        if slot.kind != "extern":
            loc = node.inputs[slot.b].location or loc  # type: ignore[index]
        return f"{loc or source}: {node.describe()}"

    def _read(self, slot: ParamSlot, cache: dict | None = None) -> float:
        g = _level(self.graph, slot.path)
        if slot.kind == "weight":
            return float(g.edges[slot.a].weight)
        node = _node(g, slot.a, cache)
        if slot.kind == "extern":
            return float(_extern_parameters(node)[slot.b])  # type: ignore[index]
        return float(getattr(node.inputs[slot.b], slot.kind))  # type: ignore[index]

    def _write(self, slot: ParamSlot, value: float, cache: dict | None = None) -> None:
        g = _level(self.graph, slot.path)
        if slot.kind == "weight":
            g.edges[slot.a].weight = value
            return
        node = _node(g, slot.a, cache)
        if slot.kind == "extern":
            node.extern_parameters[slot.b] = value  # type: ignore[index]
        else:
            setattr(node.inputs[slot.b], slot.kind, value)  # type: ignore[index]

    def get(self) -> np.ndarray:
        """Current values.

        Returns
        -------
        values : array, shape (n_params,)
        """
        cache: dict = {}
        return np.array([self._read(s, cache) for s in self.slots], dtype=float)

    def check(self, values) -> np.ndarray:
        """Coerce ``values`` to shape (n_params,) and check them against the bounds.

        Raises
        ------
        BagelError
            For a wrong shape, a NaN, or a value outside its bounds (naming the parameter).
        """
        v = np.asarray(values, dtype=float)
        if v.shape != (len(self),):
            raise BagelError(f"expected parameter values of shape ({len(self)},), got {v.shape}")
        bad = ~((self.lower <= v) & (v <= self.upper))
        if bad.any():
            i = int(np.argmax(bad))
            raise BagelError(f"parameter {self.names[i]!r}: value {v[i]} is outside its bounds "
                             f"[{self.lower[i]}, {self.upper[i]}]")
        return v

    def set(self, values) -> None:
        """Write ``values`` (shape (n_params,)) into the graph, after :meth:`check`."""
        v = self.check(values)
        cache: dict = {}
        for slot, x in zip(self.slots, v.tolist(), strict=True):
            self._write(slot, x, cache)
