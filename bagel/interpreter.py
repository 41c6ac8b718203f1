"""The reference interpreter: walks the graph structure every step.

It is the plain reading of DESIGN.md section 3 (and of c_bagel): per graph level, INPUT nodes,
hidden nodes in :func:`bagel.order.evaluation_order`, OUTPUT nodes; each node merges the
values its input edges hold and writes its outputs; a SUBGRAPH node runs its own instance of
the child graph completely. It is slow and simple on purpose; the compiled back-ends are
tested against it. Values are arrays of shape (n,) (n = 1 for a single instance).
"""

from __future__ import annotations

import numpy as np

from .externs import lookup_extern
from .model import Graph
from .ops import apply_function, merge
from .order import step_order
from .parameters import iter_slots

__all__ = ["Interpreter"]


class _Instance:
    """State of one graph level: last output values, child instances, extern objects."""

    def __init__(self, graph: Graph, path: tuple[str, ...], owner: Interpreter) -> None:
        self.graph = graph
        self.path = path
        self.owner = owner
        self.order = step_order(graph)
        self.incoming: dict[tuple[int, int], list[int]] = {}
        for k, e in enumerate(graph.edges):
            self.incoming.setdefault((e.to_id, e.to_input), []).append(k)
        self.children = {n.id: _Instance(n.subgraph, (*path, n.name), owner)
                         for n in graph.nodes if n.type == "SUBGRAPH"}
        self.externs = {}
        for n in graph.nodes:
            if n.type == "EXTERN":
                cls = lookup_extern(n.extern_name or "")
                self.externs[n.id] = cls(self._extern_params(n.id), owner.batch)
        self.values: dict[tuple[int, int], np.ndarray] = {}
        self.reset()

    def _p(self, kind: str, a: int, b) -> float | np.ndarray:
        return self.owner.table[self.owner.index[(self.path, kind, a, b)]]

    def _extern_params(self, node_id: int) -> dict:
        return {key: self._p("extern", nid, key)
                for (path, kind, nid, key) in self.owner.index
                if path == self.path and kind == "extern" and nid == node_id}

    def reset(self) -> None:
        zeros = np.zeros(self.owner.n)
        self.values = {(n.id, j): zeros for n in self.graph.nodes for j in range(len(n.outputs))}
        for child in self.children.values():
            child.reset()
        for ext in self.externs.values():
            ext.reset()

    def refresh_parameters(self) -> None:
        for node_id, ext in self.externs.items():
            ext.set_parameters(self._extern_params(node_id))
        for child in self.children.values():
            child.refresh_parameters()

    def merged(self, node, port: int) -> np.ndarray:
        p = node.inputs[port]
        ks = self.incoming.get((node.id, port), [])
        values = [self.values[(self.graph.edges[k].from_id, self.graph.edges[k].from_output)]
                  for k in ks]
        weights = [self._p("weight", k, None) for k in ks]
        out = merge(p.merge, self._p("bias", node.id, port), self._p("default", node.id, port),
                    values, weights)
        return self.owner.as_values(out)

    def step(self, inputs: list[np.ndarray], top: bool) -> list[np.ndarray]:
        """Run one step; ``inputs`` are raw external values (top) or merged port values."""
        k_in = 0
        for node in self.order:
            if node.type == "INPUT":
                if top:
                    p = node.inputs[0]
                    # the external value arrives on one edge of weight 1
                    out = merge(p.merge, self._p("bias", node.id, 0),
                                self._p("default", node.id, 0), [inputs[k_in]], [1.0])
                else:
                    out = inputs[k_in]  # the parent merged it with the SUBGRAPH port's settings
                k_in += 1
                outs = [out]
            else:
                args = [self.merged(node, i) for i in range(len(node.inputs))]
                if node.type == "SUBGRAPH":
                    outs = self.children[node.id].step(args, top=False)
                elif node.type == "EXTERN":
                    outs = self.owner.call_extern(self.externs[node.id], args)
                else:
                    outs = [apply_function(node.type, args)]
            for j, v in enumerate(outs):
                self.values[(node.id, j)] = self.owner.as_values(v, copy=True)
        return [self.values[(n.id, 0)] for n in self.graph.output_nodes]


class Interpreter:
    """Reference back-end (see the module docstring).

    Parameters
    ----------
    graph : Graph
        A valid graph (not copied; do not edit it while using the interpreter).
    batch : int or None
        Number of instances, or None for one.
    table : list of float or array
        Value of every parameter in full :class:`bagel.ParameterView` order.
    """

    def __init__(self, graph: Graph, batch: int | None, table: list) -> None:
        self.batch = batch
        self.n = 1 if batch is None else batch
        self.index = {slot.key: i for i, (slot, _) in enumerate(iter_slots(graph))}
        self.table = list(table)
        self.graph = graph
        with np.errstate(all="ignore"):
            self.root = _Instance(graph, (), self)

    def as_values(self, v, copy: bool = False) -> np.ndarray:
        """``v`` (a number or an array) as a fresh float array of shape (n,)."""
        if isinstance(v, np.ndarray) and v.shape == (self.n,) and v.dtype == float:
            return v.copy() if copy else v
        return np.full(self.n, v, dtype=float)

    def call_extern(self, ext, args: list[np.ndarray]) -> list:
        if self.batch is None:
            outs = ext.step([float(a[0]) for a in args])
        else:
            outs = ext.step([a.copy() for a in args])
        return list(outs)

    def set_table(self, table: list) -> None:
        self.table = list(table)
        self.root.refresh_parameters()

    def reset(self) -> None:
        self.root.reset()

    def step(self, inputs: np.ndarray) -> np.ndarray:
        """One step.

        Parameters
        ----------
        inputs : array, shape (n_inputs, n)
            External input values.

        Returns
        -------
        outputs : array, shape (n_outputs, n)
        """
        with np.errstate(all="ignore"):
            outs = self.root.step([inputs[i] for i in range(inputs.shape[0])], top=True)
        if not outs:
            return np.zeros((0, self.n))
        return np.stack(outs)
