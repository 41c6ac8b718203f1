"""A small engine-independent builder of BAGEL graph dictionaries (the YAML structure).

Ports are addressed by name while building; :meth:`GraphBuilder.to_dict` writes every key
explicitly (ids, port indices, merge, bias, default, weight, ignore_for_sort), so the result is
safe for c_bagel, which reads uninitialised memory for a missing key.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..errors import BagelError

__all__ = ["GraphBuilder", "Port"]

#: Default port names of atomic node types (c_bagel's in1, in2, ... convention).
_N_INPUTS = {
    "INPUT": 1, "OUTPUT": 1, "PIPE": 1, "DIVIDE": 1, "SIN": 1, "COS": 1, "TAN": 1, "ASIN": 1,
    "ACOS": 1, "TANH": 1, "ABS": 1, "SQRT": 1, "FSIGMOID": 1, "ATAN2": 2, "POW": 2, "MOD": 2,
    ">0": 3, "==0": 3,
}


@dataclass
class Port:
    """An input port: merge type, bias and default."""

    name: str
    merge: str = "SUM"
    bias: float = 0.0
    default: float = 0.0


@dataclass
class _Node:
    id: int
    type: str
    name: str
    inputs: list[Port]
    outputs: list[str]
    subgraph_name: str | None = None


@dataclass
class GraphBuilder:
    """Collects nodes and edges of one graph level.

    Attributes
    ----------
    nodes : list
        Nodes in file order.
    edges : list of tuple
        ``(from_node, from_port, to_node, to_port, weight, ignore_for_sort)`` by names.
    """

    nodes: list[_Node] = field(default_factory=list)
    edges: list[tuple[str, str, str, str, float, bool]] = field(default_factory=list)
    _by_name: dict[str, _Node] = field(default_factory=dict)

    def node(self, type_: str, name: str, inputs: list[Port] | dict[str, Any] | None = None,
             outputs: list[str] | None = None, subgraph_name: str | None = None) -> str:
        """Add a node and return its name.

        Parameters
        ----------
        type_ : str
            BAGEL node type.
        name : str
            Unique node name.
        inputs : list of Port, or dict of keyword arguments of Port for every default port
            Input ports; by default those of the type (``in1``, ``in2``, ...).
        outputs : list of str
            Output port names; default ``["out1"]``.
        subgraph_name : str
            Path of the child file of a SUBGRAPH node.
        """
        if name in self._by_name:
            raise BagelError(f"node name {name!r} used twice")
        if inputs is None or isinstance(inputs, dict):
            kw = inputs or {}
            n_in = _N_INPUTS.get(type_)
            if n_in is None:
                raise BagelError(f"node {name!r} of type {type_} needs explicit input ports")
            inputs = [Port(f"in{i + 1}", **kw) for i in range(n_in)]
        if outputs is None:
            outputs = ["out1"]
        node = _Node(len(self.nodes) + 1, type_, name, list(inputs), list(outputs), subgraph_name)
        self.nodes.append(node)
        self._by_name[name] = node
        return name

    def port(self, node: str, port: str) -> Port:
        """The input port ``port`` of ``node`` (to change its merge, bias or default)."""
        for p in self._by_name[node].inputs:
            if p.name == port:
                return p
        raise BagelError(f"node {node!r} has no input port {port!r}")

    def edge(self, from_node: str, to_node: str, to_port: str | None = None,
             from_port: str | None = None, weight: float = 1.0,
             ignore_for_sort: bool = False) -> None:
        """Add an edge; ports default to the first output / first input of the nodes."""
        src, dst = self._by_name[from_node], self._by_name[to_node]
        from_port = src.outputs[0] if from_port is None else from_port
        to_port = dst.inputs[0].name if to_port is None else to_port
        if from_port not in src.outputs:
            raise BagelError(f"node {from_node!r} has no output port {from_port!r}")
        self.port(to_node, to_port)
        self.edges.append((from_node, from_port, to_node, to_port, float(weight),
                           bool(ignore_for_sort)))

    def to_dict(self, descriptions: Any = None, parameters: dict | None = None) -> dict:
        """The graph as a YAML-ready dictionary with every key explicit (id-style edges)."""
        nodes = []
        for n in self.nodes:
            d: dict[str, Any] = {
                "id": n.id, "type": n.type, "name": n.name,
                "inputs": [{"name": p.name, "type": p.merge, "bias": float(p.bias),
                            "default": float(p.default)} for p in n.inputs],
                "outputs": [{"name": o} for o in n.outputs],
            }
            if n.subgraph_name is not None:
                d["subgraph_name"] = n.subgraph_name
            nodes.append(d)
        edges = []
        for fn, fp, tn, tp, w, ign in self.edges:
            src, dst = self._by_name[fn], self._by_name[tn]
            edges.append({
                "fromNodeId": src.id, "fromNodeOutputIdx": src.outputs.index(fp),
                "toNodeId": dst.id,
                "toNodeInputIdx": [p.name for p in dst.inputs].index(tp),
                "weight": w, "ignore_for_sort": int(ign),
            })
        out: dict[str, Any] = {"nodes": nodes, "edges": edges}
        if parameters:
            out["parameters"] = parameters
        if descriptions is not None:
            out["descriptions"] = descriptions
        return out
