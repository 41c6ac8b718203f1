"""Flattening: inline every sub-graph into one graph that computes the same outputs.

A SUBGRAPH node ``S`` is replaced by

* one PIPE node ``S/<input>`` per child INPUT node, carrying the merge, bias and default of
  ``S``'s input port (the parent's edges into ``S`` now end there),
* copies of the child's hidden nodes, named ``S/<name>`` (recursively ``S/T/<name>``),
* one PIPE node ``S/<output>`` per child OUTPUT node, carrying that node's merge (the
  parent's edges out of ``S`` now start there).

The delicate part is time. In the hierarchical graph each level has its own order, and an
edge is a delay when its sink runs before its source at that level. The flat graph must
reproduce exactly those delays under c_bagel's ordering rule (:mod:`bagel.order`). So the
flat graph is built to evaluate in the *expanded order* of the original (each sub-graph run
contiguously at its node's place):

* every delay edge (other than a self-loop) gets ``ignore_for_sort: 1``, every other edge
  ``0``, so the relations form a DAG and the DFS removes nothing;
* edges are listed sink by sink in the expanded order (each sink's edges in their original
  order, which also keeps every merge's summation order), so nodes first appear in the
  relation list in that order, and c_bagel's sweep sort then emits them in that order;
* a hidden node with no same-step input would not appear early enough (or at all), so it
  gets an edge to one extra PIPE node, ``__flatten_order__``, whose output is unused (a
  second one, ``__flatten_order___2``, ... after every 256 such edges, c_bagel's limit per
  port);
* a node that is never evaluated (:func:`bagel.order.unevaluated_nodes`), and everything
  inside a SUBGRAPH node that is never evaluated, is copied with all its edges marked
  ``ignore_for_sort: 1``, so it stays outside every relation and is not evaluated in the
  flat graph either (its outputs stay 0).

The result is a graph file c_bagel runs with the same numbers.
"""

from __future__ import annotations

from .errors import BagelError
from .model import Edge, Graph, InputPort, Node, OutputPort
from .order import step_order, unevaluated_nodes
from .parameters import _declarations, iter_slots
from .portability import C_BAGEL_MAX_EDGES

__all__ = ["flatten_graph", "flatten_with_names", "ORDER_NODE_NAME"]

#: Name of the extra node that fixes the evaluation order of nodes without same-step inputs.
ORDER_NODE_NAME = "__flatten_order__"


class _Flattener:
    def __init__(self, graph: Graph) -> None:
        self.graph = graph
        self.nodes: list[Node] = []   # flat nodes in expanded (step) order
        self.next_id = graph.next_id()
        # (path, node id, port) -> (flat node id, flat port) for the sink side
        self.sink: dict[tuple, tuple[int, int]] = {}
        # (path, node id, output) -> (flat node id, flat output) for the source side
        self.source: dict[tuple, tuple[int, int]] = {}
        # edges: (flat edge, is delay, path, original index)
        self.edges: list[tuple[Edge, bool, tuple, int]] = []
        # (path, node id) -> flat node id, for copied nodes
        self.copies: dict[tuple, int] = {}
        self.dead: set[int] = set()  # flat ids of nodes that are never evaluated

    def new_id(self) -> int:
        self.next_id += 1
        return self.next_id - 1

    def add_copy(self, node: Node, path: tuple, prefix: str, keep_id: bool) -> Node:
        flat = node.copy()
        flat.subgraph = None
        flat.name = prefix + node.name
        flat.id = node.id if keep_id else self.new_id()
        self.nodes.append(flat)
        self.copies[(path, node.id)] = flat.id
        for i in range(len(node.inputs)):
            self.sink[(path, node.id, i)] = (flat.id, i)
        for j in range(len(node.outputs)):
            self.source[(path, node.id, j)] = (flat.id, j)
        return flat

    def pipe(self, name: str, port: InputPort, out_name: str, dead: bool) -> Node:
        p = InputPort(port.name, port.merge, port.bias, port.default, dict(port.extra))
        node = Node(self.new_id(), "PIPE", name, [p], [OutputPort(out_name)])
        self.nodes.append(node)
        if dead:
            self.dead.add(node.id)
        return node

    def expand(self, graph: Graph, path: tuple, prefix: str, top: bool,
               evaluated: bool = True) -> None:
        """Expand one level; ``evaluated`` is False inside a SUBGRAPH node never evaluated."""
        order = step_order(graph, warn=False)
        position = {n.id: i for i, n in enumerate(order)}
        dead_ids = {n.id for n in unevaluated_nodes(graph)} if evaluated else \
            {n.id for n in graph.nodes}
        if evaluated:
            order = order + [n for n in graph.nodes if n.id in dead_ids]
        else:
            order = graph.nodes
        for node in order:
            dead = node.id in dead_ids
            if node.type == "SUBGRAPH":
                child = node.subgraph
                sub_path, sub_prefix = (*path, node.name), f"{prefix}{node.name}/"
                for k, cin in enumerate(child.input_nodes):  # type: ignore[union-attr]
                    out_name = cin.outputs[0].name if cin.outputs else "out1"
                    pin = self.pipe(sub_prefix + cin.name, node.inputs[k], out_name, dead)
                    self.sink[(path, node.id, k)] = (pin.id, 0)
                    self.source[(sub_path, cin.id, 0)] = (pin.id, 0)
                self.expand(child, sub_path, sub_prefix, top=False,  # type: ignore[arg-type]
                            evaluated=not dead)
                for j, cout in enumerate(child.output_nodes):  # type: ignore[union-attr]
                    self.source[(path, node.id, j)] = self.source[(sub_path, cout.id, 0)]
            elif node.type == "INPUT":
                if top:
                    self.add_copy(node, path, prefix, keep_id=True)
            elif node.type == "OUTPUT" and not top:
                out_name = node.outputs[0].name if node.outputs else "out1"
                pout = self.pipe(prefix + node.name, node.inputs[0], out_name, dead)
                self.sink[(path, node.id, 0)] = (pout.id, 0)
                self.source[(path, node.id, 0)] = (pout.id, 0)
            else:
                flat = self.add_copy(node, path, prefix, keep_id=top)
                if dead:
                    self.dead.add(flat.id)
        for k, e in enumerate(graph.edges):
            # edges touching a node never evaluated are ignored in the flat graph (below)
            delay = (e.to_id in position and e.from_id in position
                     and position[e.to_id] <= position[e.from_id])
            self.edges.append((e, delay, path, k))

    def build(self) -> tuple[Graph, dict[tuple, int]]:
        self.expand(self.graph, (), "", top=True)
        names = [n.name for n in self.nodes]
        if len(set(names)) != len(names):
            dup = next(n for n in names if names.count(n) > 1)
            raise BagelError(f"cannot flatten: node name {dup!r} would occur twice (a node name "
                             "contains '/')")
        # resolve edge ends to flat nodes, group by flat sink
        by_sink: dict[int, list[tuple[Edge, tuple, int]]] = {}
        for e, delay, path, k in self.edges:
            src = self.source[(path, e.from_id, e.from_output)]
            dst = self.sink[(path, e.to_id, e.to_input)]
            self_loop = src[0] == dst[0]
            ignore = e.ignore_for_sort if self_loop else (
                delay or src[0] in self.dead or dst[0] in self.dead)
            flat = Edge(src[0], src[1], dst[0], dst[1], e.weight, ignore, dict(e.extra))
            by_sink.setdefault(dst[0], []).append((flat, path, k))
        hidden = [n for n in self.nodes if n.type not in ("INPUT", "OUTPUT")]
        outputs = [n for n in self.nodes if n.type == "OUTPUT"]
        order_nodes: list[Node] = []
        order_count: list[int] = []
        edges: list[Edge] = []
        origin: dict[tuple, int] = {}  # (path, original edge index) -> flat edge index

        introduced: set[int] = set()  # nodes already in c_bagel's relation list

        def relation(edge: Edge) -> None:
            edges.append(edge)
            if not edge.ignore_for_sort and edge.from_id != edge.to_id:
                introduced.update((edge.from_id, edge.to_id))

        def order_edge(node_id: int) -> None:
            # c_bagel keeps at most C_BAGEL_MAX_EDGES edges per port: one more order node then
            if not order_nodes or order_count[-1] == C_BAGEL_MAX_EDGES:
                name = ORDER_NODE_NAME + (f"_{len(order_nodes) + 1}" if order_nodes else "")
                while name in names:
                    name = "_" + name
                order_nodes.append(Node(self.new_id(), "PIPE", name, [InputPort("in1")],
                                        [OutputPort("out1")]))
                order_count.append(0)
            order_count[-1] += 1
            relation(Edge(node_id, 0, order_nodes[-1].id, 0, 1.0))

        def emit(node: Node) -> None:
            incoming = by_sink.get(node.id, [])
            forward = [f for f, _, _ in incoming if not f.ignore_for_sort and f.from_id != f.to_id]
            if node.type != "OUTPUT" and node.id not in self.dead:
                if not forward:
                    # nothing would put the node into the relation list at its place
                    if not node.outputs:
                        raise BagelError(f"cannot flatten: {node.describe()} has no outputs and "
                                         "no same-step inputs, so its place in the order cannot "
                                         "be kept")
                    order_edge(node.id)
                else:
                    # sources must enter the relation list before the node itself; only the
                    # first edge's source can enter just in time
                    for f in forward[1:]:
                        if f.from_id not in introduced and f.from_id != forward[0].from_id:
                            order_edge(f.from_id)
            for flat, path, k in incoming:
                origin[(path, k)] = len(edges)
                relation(flat)

        for node in hidden:
            emit(node)
        for node in outputs:
            emit(node)
        nodes = [n for n in self.nodes if n.type == "INPUT"] + hidden
        nodes += order_nodes
        nodes += outputs
        # keep the original file order of the top-level INPUT and OUTPUT nodes
        flat = Graph(nodes, edges, extra=dict(self.graph.extra), source=self.graph.source)
        return flat, origin


def flatten_with_names(graph: Graph) -> tuple[Graph, dict[str, str]]:
    """Flatten ``graph`` and map every parameter name of the original to the flat name.

    Returns
    -------
    flat : Graph
        The flat graph (see the module docstring); declared parameters are renamed.
    names : dict of str to str
        ``ParameterView(graph).names`` -> names in ``ParameterView(flat)``.
    """
    from .validate import validate

    validate(graph)
    fl = _Flattener(graph)
    flat, edge_origin = fl.build()
    flat_names = {s.key: s.name for s, _ in iter_slots(flat)}
    mapping: dict[str, str] = {}
    for slot, _ in iter_slots(graph):
        if slot.kind == "weight":
            key = ((), "weight", edge_origin[(slot.path, slot.a)], None)
        elif slot.kind == "extern":
            key = ((), "extern", fl.copies[(slot.path, slot.a)], slot.b)
        else:
            node_id, port = fl.sink[(slot.path, slot.a, slot.b)]
            key = ((), slot.kind, node_id, port)
        mapping[slot.name] = flat_names[key]
    flat.parameters = {mapping[name]: spec.copy() for name, spec in _declarations(graph).items()}
    return flat, mapping


def flatten_graph(graph: Graph) -> Graph:
    """Inline every sub-graph of ``graph``; the result computes the same outputs every step.

    Parameters
    ----------
    graph : Graph
        A valid graph (not modified).

    Returns
    -------
    flat : Graph
        A graph without SUBGRAPH nodes (see the module docstring for its construction).
    """
    return flatten_with_names(graph)[0]
