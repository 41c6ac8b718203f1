"""Execution plan: a graph (with sub-graphs expanded) as a flat list of operations.

The compiled back-ends generate code from this plan. Each operation computes one node: it
merges its input ports from *value slots* (one per node output port) and writes its output
slots. Operations are listed in the exact order of a step (INPUT nodes, hidden nodes in
c_bagel's order, OUTPUT nodes; a SUBGRAPH node expands in place into one PIPE operation per
child input, carrying the SUBGRAPH port's merge, the child's own operations, and one PIPE
operation per child OUTPUT node). A slot read before it is written in a step holds the
previous step's value: that is how delays appear in a plan. A node that is never evaluated
(:func:`bagel.order.unevaluated_nodes`) has one ``ZERO`` operation per output slot instead,
placed first: its outputs stay 0, as in c_bagel.

Numbers are referenced by their index into the parameter table (full
:class:`bagel.ParameterView` order), never copied, so parameters can change after compiling.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .externs import lookup_extern
from .model import Graph
from .order import step_order, unevaluated_nodes
from .parameters import iter_slots

__all__ = ["PortPlan", "OpPlan", "Plan", "build_plan"]


@dataclass
class PortPlan:
    """One input port of an operation.

    Attributes
    ----------
    merge : str
        Merge type.
    bias, default : int
        Parameter table indices.
    edges : list of (int, int)
        ``(value slot, weight table index)`` of the incoming edges, in edge-list order.
    external : int or None
        For a top-level INPUT node: index of the external input (an edge of weight 1).
    """

    merge: str
    bias: int
    default: int
    edges: list[tuple[int, int]] = field(default_factory=list)
    external: int | None = None


@dataclass
class OpPlan:
    """One operation: ``kind`` is a node type (``PIPE`` for expanded sub-graph ports,
    ``ZERO`` for an output of a node that is never evaluated: no ports, value 0)."""

    kind: str
    ports: list[PortPlan]
    outs: list[int]
    extern: tuple[type, dict[str, int]] | None = None
    top_output: bool = False

    def reads(self) -> set[int]:
        """Slots this operation reads."""
        return {s for p in self.ports for s, _ in p.edges}


@dataclass
class Plan:
    """A whole step.

    Attributes
    ----------
    ops : list of OpPlan
        In step order.
    n_slots : int
        Number of value slots; the top-level outputs use the last ``len(outputs)`` slots.
    outputs : list of int
        Slots of the graph outputs, in output order.
    n_inputs : int
        Number of external inputs.
    n_params : int
        Length of the parameter table.
    """

    ops: list[OpPlan]
    n_slots: int
    outputs: list[int]
    n_inputs: int
    n_params: int

    def live_ops(self) -> list[OpPlan]:
        """Operations that can influence an output (or are extern nodes, which have state)."""
        writer = {s: i for i, op in enumerate(self.ops) for s in op.outs}
        live = [op.top_output or op.extern is not None for op in self.ops]
        work = [i for i, is_live in enumerate(live) if is_live]
        while work:
            for s in self.ops[work.pop()].reads():
                i = writer[s]
                if not live[i]:
                    live[i] = True
                    work.append(i)
        return [op for op, is_live in zip(self.ops, live, strict=True) if is_live]


class _Level:
    """Slot assignment of one graph level (an instance)."""

    def __init__(self, graph: Graph, path: tuple[str, ...]) -> None:
        self.graph = graph
        self.path = path
        self.slots: dict[tuple[int, int], int] = {}
        self.children: dict[int, tuple[list[int], _Level]] = {}
        self.incoming: dict[tuple[int, int], list[int]] = {}
        for k, e in enumerate(graph.edges):
            self.incoming.setdefault((e.to_id, e.to_input), []).append(k)


class _Builder:
    def __init__(self, graph: Graph) -> None:
        self.index = {slot.key: i for i, (slot, _) in enumerate(iter_slots(graph))}
        self.n_slots = 0
        self.ops: list[OpPlan] = []
        self.zeros: list[OpPlan] = []  # outputs of nodes never evaluated

    def new_slot(self) -> int:
        self.n_slots += 1
        return self.n_slots - 1

    def allocate(self, graph: Graph, path: tuple[str, ...], input_slots: list[int] | None,
                 top: bool) -> _Level:
        level = _Level(graph, path)
        k = 0
        for node in graph.nodes:
            if node.type == "INPUT":
                level.slots[(node.id, 0)] = self.new_slot() if top else input_slots[k]  # type: ignore[index]
                k += 1
            elif node.type == "OUTPUT":
                if not top:  # top-level outputs get the last slots (see build_plan)
                    level.slots[(node.id, 0)] = self.new_slot()
            elif node.type == "SUBGRAPH":
                child = node.subgraph
                pins = [self.new_slot() for _ in child.input_nodes]  # type: ignore[union-attr]
                sub = self.allocate(child, (*path, node.name), pins, top=False)  # type: ignore[arg-type]
                level.children[node.id] = (pins, sub)
                for j, out in enumerate(child.output_nodes):  # type: ignore[union-attr]
                    level.slots[(node.id, j)] = sub.slots[(out.id, 0)]
            else:
                for j in range(len(node.outputs)):
                    level.slots[(node.id, j)] = self.new_slot()
        return level

    def port(self, level: _Level, node_id: int, port: int, merge: str) -> PortPlan:
        p = self.index
        plan = PortPlan(merge, p[(level.path, "bias", node_id, port)],
                        p[(level.path, "default", node_id, port)])
        for k in level.incoming.get((node_id, port), []):
            e = level.graph.edges[k]
            plan.edges.append((level.slots[(e.from_id, e.from_output)],
                               p[(level.path, "weight", k, None)]))
        return plan

    def emit(self, level: _Level, top: bool) -> None:
        for node in unevaluated_nodes(level.graph):
            for j in range(len(node.outputs)):
                self.zeros.append(OpPlan("ZERO", [], [level.slots[(node.id, j)]]))
        k_in = 0
        for node in step_order(level.graph):
            if node.type == "INPUT":
                if top:
                    pp = self.port(level, node.id, 0, node.inputs[0].merge)
                    pp.external = k_in
                    self.ops.append(OpPlan("INPUT", [pp], [level.slots[(node.id, 0)]]))
                k_in += 1
                continue
            ports = [self.port(level, node.id, i, p.merge) for i, p in enumerate(node.inputs)]
            if node.type == "SUBGRAPH":
                pins, sub = level.children[node.id]
                for pp, slot in zip(ports, pins, strict=True):
                    self.ops.append(OpPlan("PIPE", [pp], [slot]))
                self.emit(sub, top=False)
                continue
            outs = [level.slots[(node.id, j)] for j in range(len(node.outputs))]
            if node.type == "OUTPUT":
                self.ops.append(OpPlan("OUTPUT" if top else "PIPE", ports, outs, top_output=top))
            elif node.type == "EXTERN":
                cls = lookup_extern(node.extern_name or "")
                params = {key: i for (path, kind, nid, key), i in self.index.items()
                          if path == level.path and kind == "extern" and nid == node.id}
                self.ops.append(OpPlan("EXTERN", ports, outs, extern=(cls, params)))
            else:
                self.ops.append(OpPlan(node.type, ports, outs))


def build_plan(graph: Graph) -> Plan:
    """Expand ``graph`` (valid) into a :class:`Plan`."""
    b = _Builder(graph)
    level = b.allocate(graph, (), None, top=True)
    outputs = []
    for node in graph.output_nodes:
        level.slots[(node.id, 0)] = s = b.new_slot()
        outputs.append(s)
    b.emit(level, top=True)
    return Plan(b.zeros + b.ops, b.n_slots, outputs, len(graph.input_nodes), len(b.index))
