"""The data model of a BAGEL graph: nodes with ports, weighted edges, sub-graphs.

The model is plain mutable data (dataclasses and lists) so that tools such as a genetic
algorithm can edit it directly; :meth:`Graph.copy` gives an independent deep copy and
:func:`bagel.validate` checks a graph after editing. Semantics follow DESIGN.md section 3.

Conventions
-----------
* Nodes are kept in file order; INPUT and OUTPUT nodes are numbered in that order.
* ``Edge.from_output`` / ``Edge.to_input`` are 0-based port indices.
* A SUBGRAPH node holds its own loaded child :class:`Graph` (one per node, so that each
  instance has its own state and parameters); its ``inputs`` are the ports the parent sees
  (they replace the child INPUT nodes' own port settings), its ``outputs`` name the child's
  OUTPUT nodes.
* ``location`` fields remember where an item came from (file and YAML line) for error
  messages; they take no part in equality.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from .errors import BagelError, did_you_mean
from .nodetypes import NODE_TYPES

if TYPE_CHECKING:
    from .evaluator import GraphEvaluator
    from .parameters import ParameterView

__all__ = [
    "Location",
    "InputPort",
    "OutputPort",
    "Node",
    "Edge",
    "ParameterSpec",
    "Graph",
    "default_input_name",
    "default_output_name",
]


def default_input_name(index: int) -> str:
    """Name of input port ``index`` (0-based) of a node without an ``inputs`` list: ``in1``..."""
    return f"in{index + 1}"


def default_output_name(index: int) -> str:
    """Name of output port ``index`` (0-based) of a node without an ``outputs`` list."""
    return f"out{index + 1}"


@dataclass(frozen=True)
class Location:
    """Where an item was read: file name (as given to the loader) and 1-based line."""

    file: str
    line: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}"


@dataclass
class InputPort:
    """An input port: its merge combines the values of the incoming edges.

    Attributes
    ----------
    name : str
        Port name (unique within the node's inputs).
    merge : str
        One of :data:`bagel.MERGE_TYPES`.
    bias : float
        Bias of the merge (an offset for most merges, a factor for PRODUCT, the first
        comparand for MIN and MAX).
    default : float
        Value used in place of the edges when the port has no edges.
    extra : dict
        Unknown keys of the port's YAML entry, kept for the round trip.
    """

    name: str
    merge: str = "SUM"
    bias: float = 0.0
    default: float = 0.0
    extra: dict[str, Any] = field(default_factory=dict)
    location: Location | None = field(default=None, compare=False, repr=False)

    def copy(self) -> InputPort:
        """Independent copy."""
        return InputPort(self.name, self.merge, self.bias, self.default, dict(self.extra),
                         self.location)


@dataclass
class OutputPort:
    """An output port, known by name."""

    name: str
    extra: dict[str, Any] = field(default_factory=dict)
    location: Location | None = field(default=None, compare=False, repr=False)

    def copy(self) -> OutputPort:
        """Independent copy."""
        return OutputPort(self.name, dict(self.extra), self.location)


@dataclass
class Node:
    """A node of a graph.

    Attributes
    ----------
    id : int
        Identifier, unique within the graph (not across sub-graphs).
    type : str
        One of :data:`bagel.NODE_TYPES`.
    name : str
        Name, unique within the graph.
    inputs : list of InputPort
        Input ports, in index order.
    outputs : list of OutputPort
        Output ports, in index order.
    subgraph_name : str or None
        For SUBGRAPH nodes: the file name as written in the graph file.
    subgraph : Graph or None
        For SUBGRAPH nodes: the loaded child graph (owned by this node).
    extern_name : str or None
        For EXTERN nodes: the registered name of the Python implementation.
    extern_parameters : dict of str to float
        For EXTERN nodes: parameter values set in the file (others keep the class defaults).
    extra : dict
        Unknown keys of the node's YAML entry, kept for the round trip.
    """

    id: int
    type: str
    name: str
    inputs: list[InputPort] = field(default_factory=list)
    outputs: list[OutputPort] = field(default_factory=list)
    subgraph_name: str | None = None
    subgraph: Graph | None = None
    extern_name: str | None = None
    extern_parameters: dict[str, float] = field(default_factory=dict)
    extra: dict[str, Any] = field(default_factory=dict)
    location: Location | None = field(default=None, compare=False, repr=False)

    def copy(self) -> Node:
        """Deep copy (the child graph of a SUBGRAPH node is copied too)."""
        return Node(
            self.id,
            self.type,
            self.name,
            [p.copy() for p in self.inputs],
            [p.copy() for p in self.outputs],
            self.subgraph_name,
            None if self.subgraph is None else self.subgraph.copy(),
            self.extern_name,
            dict(self.extern_parameters),
            dict(self.extra),
            self.location,
        )

    def input_index(self, port: int | str) -> int:
        """Index of input port ``port`` (an index or a name); BagelError if there is none."""
        return _port_index(self, port, self.inputs, "input")

    def output_index(self, port: int | str) -> int:
        """Index of output port ``port`` (an index or a name); BagelError if there is none."""
        return _port_index(self, port, self.outputs, "output")

    def describe(self) -> str:
        """``node 'name' (id 3)``, as used in error messages."""
        return f"node {self.name!r} (id {self.id})"


def _port_index(node: Node, port: int | str, ports: list, kind: str) -> int:
    if isinstance(port, str):
        for i, p in enumerate(ports):
            if p.name == port:
                return i
        raise BagelError(
            f"{node.describe()}: no {kind} port {port!r}"
            f"{did_you_mean(port, [p.name for p in ports])}"
        )
    index = int(port)
    if not 0 <= index < len(ports):
        raise BagelError(
            f"{node.describe()}: {kind} port index {index} out of range "
            f"(node has {len(ports)} {kind} port(s))"
        )
    return index


@dataclass
class Edge:
    """A weighted connection from an output port to an input port.

    Attributes
    ----------
    from_id, from_output : int
        Source node id and output port index.
    to_id, to_input : int
        Sink node id and input port index.
    weight : float
        Factor applied to the carried value before the sink's merge.
    ignore_for_sort : bool
        Leave this edge out of the evaluation ordering (it then acts as a delay when its
        sink happens to run before its source).
    extra : dict
        Unknown keys of the edge's YAML entry, kept for the round trip.
    """

    from_id: int
    from_output: int
    to_id: int
    to_input: int
    weight: float = 1.0
    ignore_for_sort: bool = False
    extra: dict[str, Any] = field(default_factory=dict)
    location: Location | None = field(default=None, compare=False, repr=False)

    def copy(self) -> Edge:
        """Independent copy."""
        return Edge(self.from_id, self.from_output, self.to_id, self.to_input, self.weight,
                    self.ignore_for_sort, dict(self.extra), self.location)

    @property
    def is_self_loop(self) -> bool:
        """True if the edge connects a node to itself."""
        return self.from_id == self.to_id


@dataclass
class ParameterSpec:
    """Bounds and description of a tunable parameter (the ``parameters:`` section).

    Attributes
    ----------
    lower, upper : float
        Bounds (inclusive); default -inf and inf.
    description : str
        Free text.
    """

    lower: float = -math.inf
    upper: float = math.inf
    description: str = ""
    location: Location | None = field(default=None, compare=False, repr=False)

    def copy(self) -> ParameterSpec:
        """Independent copy."""
        return ParameterSpec(self.lower, self.upper, self.description, self.location)


class Graph:
    """A BAGEL graph: nodes, edges, optional parameter declarations and extra keys.

    Parameters
    ----------
    nodes : list of Node, optional
        Nodes in file order.
    edges : list of Edge, optional
        Edges in file order (the order matters: it decides which edges of a cycle act as
        delays, and the summation order of merges).
    parameters : dict of str to ParameterSpec, optional
        The pybolero ``parameters:`` section (bounds of named parameters, see
        :class:`bagel.ParameterView`).
    extra : dict, optional
        Unknown top-level keys, kept for the round trip.
    source : str, optional
        File the graph was loaded from (used in error messages and to resolve
        sub-graph files when saving).

    Attributes
    ----------
    nodes, edges, parameters, extra, source
        As above; edit them freely, then call :func:`bagel.validate`.
    """

    def __init__(
        self,
        nodes: list[Node] | None = None,
        edges: list[Edge] | None = None,
        parameters: dict[str, ParameterSpec] | None = None,
        extra: dict[str, Any] | None = None,
        source: str | None = None,
    ) -> None:
        self.nodes: list[Node] = list(nodes or [])
        self.edges: list[Edge] = list(edges or [])
        self.parameters: dict[str, ParameterSpec] = dict(parameters or {})
        self.extra: dict[str, Any] = dict(extra or {})
        self.source: str | None = source

    # ------------------------------------------------------------------ basics
    def __repr__(self) -> str:
        src = f", source={self.source!r}" if self.source else ""
        return (f"Graph({len(self.nodes)} nodes, {len(self.edges)} edges, "
                f"inputs={self.input_names}, outputs={self.output_names}{src})")

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Graph):
            return NotImplemented
        return (self.nodes == other.nodes and self.edges == other.edges
                and self.parameters == other.parameters and self.extra == other.extra)

    __hash__ = None  # type: ignore[assignment]  # mutable

    def copy(self) -> Graph:
        """Deep copy: nodes, ports, edges, child graphs and declarations."""
        import copy as _copy

        return Graph(
            [n.copy() for n in self.nodes],
            [e.copy() for e in self.edges],
            {k: v.copy() for k, v in self.parameters.items()},
            _copy.deepcopy(self.extra) if self.extra else None,
            self.source,
        )

    # ----------------------------------------------------------------- lookups
    @property
    def input_nodes(self) -> list[Node]:
        """INPUT nodes in file order."""
        return [n for n in self.nodes if n.type == "INPUT"]

    @property
    def output_nodes(self) -> list[Node]:
        """OUTPUT nodes in file order."""
        return [n for n in self.nodes if n.type == "OUTPUT"]

    @property
    def hidden_nodes(self) -> list[Node]:
        """All other nodes, in file order."""
        return [n for n in self.nodes if n.type not in ("INPUT", "OUTPUT")]

    @property
    def input_names(self) -> list[str]:
        """Names of the INPUT nodes in file order (the graph's inputs)."""
        return [n.name for n in self.nodes if n.type == "INPUT"]

    @property
    def output_names(self) -> list[str]:
        """Names of the OUTPUT nodes in file order (the graph's outputs)."""
        return [n.name for n in self.nodes if n.type == "OUTPUT"]

    def node_map(self) -> dict[int, Node]:
        """A fresh ``id -> node`` dict (first node wins if ids are duplicated)."""
        out: dict[int, Node] = {}
        for n in self.nodes:
            out.setdefault(n.id, n)
        return out

    def has_node(self, node_id: int) -> bool:
        """True if a node has id ``node_id``."""
        return any(n.id == node_id for n in self.nodes)

    def node(self, node_id: int) -> Node:
        """The node with id ``node_id``; BagelError if there is none."""
        for n in self.nodes:
            if n.id == node_id:
                return n
        raise BagelError(f"no node with id {node_id}")

    def node_by_name(self, name: str) -> Node:
        """The node called ``name``; BagelError (with close matches) if there is none."""
        for n in self.nodes:
            if n.name == name:
                return n
        raise BagelError(f"no node named {name!r}{did_you_mean(name, [n.name for n in self.nodes])}")

    def edges_into(self, node_id: int, port: int | None = None) -> list[Edge]:
        """Edges ending at node ``node_id`` (and input ``port`` if given), in list order."""
        return [e for e in self.edges
                if e.to_id == node_id and (port is None or e.to_input == port)]

    def edges_from(self, node_id: int, port: int | None = None) -> list[Edge]:
        """Edges starting at node ``node_id`` (and output ``port`` if given), in list order."""
        return [e for e in self.edges
                if e.from_id == node_id and (port is None or e.from_output == port)]

    def next_id(self) -> int:
        """An unused node id: one more than the largest id (1 for an empty graph)."""
        return max((n.id for n in self.nodes), default=0) + 1

    def iter_subgraphs(self, prefix: str = "") -> Iterator[tuple[str, Node]]:
        """Yield ``(path, node)`` for every SUBGRAPH node, recursively (path ``a/b``)."""
        for n in self.nodes:
            if n.type == "SUBGRAPH" and n.subgraph is not None:
                path = f"{prefix}{n.name}"
                yield path, n
                yield from n.subgraph.iter_subgraphs(path + "/")

    # ----------------------------------------------------------------- editing
    def add_node(
        self,
        type: str,
        name: str | None = None,
        *,
        id: int | None = None,
        inputs: list[InputPort] | None = None,
        outputs: list[OutputPort] | None = None,
        subgraph: Graph | None = None,
        subgraph_name: str | None = None,
        extern_name: str | None = None,
        extern_parameters: dict[str, float] | None = None,
        index: int | None = None,
    ) -> Node:
        """Create a node, append it (or insert it at position ``index``) and return it.

        Ports default as in c_bagel: ``in1, in2, ...`` with SUM, bias 0, default 0 for atomic
        types; the child's INPUT/OUTPUT node names (with the child INPUT nodes' port
        settings) for SUBGRAPH; the declared names for EXTERN.

        Parameters
        ----------
        type : str
            Node type (see :data:`bagel.NODE_TYPES`).
        name : str, optional
            Node name; default ``node_<id>`` (as c_bagel names unnamed nodes).
        id : int, optional
            Node id; default :meth:`next_id`.
        index : int, optional
            Position in :attr:`nodes` (default: append).

        Returns
        -------
        node : Node
            The new node (already part of the graph).
        """
        if type not in NODE_TYPES:
            raise BagelError(f"unknown node type {type!r}{did_you_mean(type, NODE_TYPES)}")
        node_id = self.next_id() if id is None else int(id)
        if self.has_node(node_id):
            raise BagelError(f"duplicate node id {node_id}")
        node_name = f"node_{node_id}" if name is None else name
        if any(n.name == node_name for n in self.nodes):
            raise BagelError(f"duplicate node name {node_name!r}")
        node = Node(node_id, type, node_name, subgraph_name=subgraph_name, subgraph=subgraph,
                    extern_name=extern_name, extern_parameters=dict(extern_parameters or {}))
        default_in, default_out = default_ports(node)
        node.inputs = default_in if inputs is None else list(inputs)
        node.outputs = default_out if outputs is None else list(outputs)
        if index is None:
            self.nodes.append(node)
        else:
            self.nodes.insert(index, node)
        return node

    def remove_node(self, node_id: int) -> list[Edge]:
        """Remove node ``node_id`` and every edge touching it; return the removed edges."""
        node = self.node(node_id)
        self.nodes.remove(node)
        removed = [e for e in self.edges if e.from_id == node_id or e.to_id == node_id]
        self.edges = [e for e in self.edges if e.from_id != node_id and e.to_id != node_id]
        return removed

    def add_edge(
        self,
        from_id: int,
        from_output: int | str,
        to_id: int,
        to_input: int | str,
        weight: float = 1.0,
        ignore_for_sort: bool = False,
        index: int | None = None,
    ) -> Edge:
        """Create an edge (ports by index or name), append it (or insert at ``index``).

        Returns
        -------
        edge : Edge
            The new edge (already part of the graph).
        """
        src, dst = self.node(from_id), self.node(to_id)
        edge = Edge(from_id, src.output_index(from_output), to_id, dst.input_index(to_input),
                    float(weight), bool(ignore_for_sort))
        if index is None:
            self.edges.append(edge)
        else:
            self.edges.insert(index, edge)
        return edge

    def remove_edge(self, edge: Edge | int) -> Edge:
        """Remove an edge given as object (identity) or as index into :attr:`edges`."""
        if isinstance(edge, int):
            return self.edges.pop(edge)
        for i, e in enumerate(self.edges):
            if e is edge:
                return self.edges.pop(i)
        raise BagelError("edge is not part of this graph")

    # ------------------------------------------------------------- conveniences
    def validate(self) -> None:
        """Check the graph (see :func:`bagel.validate`)."""
        from .validate import validate

        validate(self)

    def compile(self, batch: int | None = None, backend: str = "compiled",
                parameters: ParameterView | None = None) -> GraphEvaluator:
        """Build an evaluator (see :class:`bagel.GraphEvaluator`)."""
        from .evaluator import GraphEvaluator

        return GraphEvaluator(self, batch=batch, backend=backend, parameters=parameters)

    def to_yaml_string(self) -> str:
        """The graph as YAML text (every key explicit, stable order)."""
        from .io import graph_to_yaml_string

        return graph_to_yaml_string(self)

    @classmethod
    def from_yaml_string(cls, text: str, base_dir: str | None = None, source: str = "<string>",
                         search_path: list[str] | None = None) -> Graph:
        """Parse YAML text (sub-graph files are resolved in ``base_dir``, then the search path)."""
        from .io import graph_from_yaml_string

        return graph_from_yaml_string(text, base_dir=base_dir, source=source,
                                      search_path=search_path)


def default_ports(node: Node) -> tuple[list[InputPort], list[OutputPort]]:
    """The ports a node of ``node.type`` gets when its file lists none (c_bagel's defaults)."""
    n_in, n_out = NODE_TYPES[node.type]
    if node.type == "SUBGRAPH":
        if node.subgraph is None:
            return [], []
        ins = []
        for child_in in node.subgraph.input_nodes:
            spec = child_in.inputs[0] if child_in.inputs else InputPort("in1")
            ins.append(InputPort(child_in.name, spec.merge, spec.bias, spec.default))
        outs = [OutputPort(o.name) for o in node.subgraph.output_nodes]
        return ins, outs
    if node.type == "EXTERN":
        from .externs import lookup_extern

        cls = lookup_extern(node.extern_name or "")
        return ([InputPort(n) for n in cls.input_names], [OutputPort(n) for n in cls.output_names])
    assert n_in is not None and n_out is not None
    return ([InputPort(default_input_name(i)) for i in range(n_in)],
            [OutputPort(default_output_name(i)) for i in range(n_out)])
