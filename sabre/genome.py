"""The SABRE genome: a BAGEL graph plus innovation ids and self-adaptive step sizes.

The genome is a thin layer over :class:`bagel.Graph`: the graph itself is a normal
graph (it saves as plain BAGEL YAML), and a side table maps each top-level gene to
its innovation id. A node gene is known by its node name and an edge gene by the
name of its weight in the parameter view (``src.port->dst.port.weight``), so
the same gene has the same name, and therefore the same innovation id, in every
genome of a run. A SUBGRAPH node (a CPG module) is one gene.

The parameters SABRE perturbs are the declared, bounded parameters of the graph
(``ParameterView(graph, declared_only=True)``) plus the weights and biases of the
edges and nodes SABRE added itself (bounded by ``structure.weight_bounds`` and
``structure.bias_bounds``).
"""

from __future__ import annotations

import copy as _copy
import dataclasses
import math
from typing import Any

import numpy as np
from deap import base

from bagel import Graph, ParameterView
from bagel.nodetypes import FUNCTION_TYPES

from .config import SabreConfig
from .innovation import InnovationRegistry

__all__ = [
    "FitnessMin",
    "Genome",
    "edge_names",
    "fixed_children",
    "genome_graph",
    "same_individual",
    "referenced_nodes",
]


class FitnessMin(base.Fitness):
    """DEAP fitness with one minimised objective (defined here, not via ``creator``)."""

    weights = (-1.0,)


def edge_names(graph: Graph) -> list[str]:
    """Names of the top-level edges, parallel to ``graph.edges``.

    The name of an edge is the parameter-view name of its weight,
    ``src.out_port->dst.in_port.weight`` (``#2``, ``#3`` for repeated ports).
    """
    nodes = graph.node_map()
    seen: dict[str, int] = {}
    out = []
    for e in graph.edges:
        src, dst = nodes[e.from_id], nodes[e.to_id]
        base_name = (f"{src.name}.{src.outputs[e.from_output].name}->"
                     f"{dst.name}.{dst.inputs[e.to_input].name}.weight")
        count = seen[base_name] = seen.get(base_name, 0) + 1
        out.append(base_name if count == 1 else f"{base_name}#{count}")
    return out


def referenced_nodes(parameter_names: list[str]) -> set[str]:
    """Top-level node names that a list of parameter-view names refers to.

    ``S/...`` refers to SUBGRAPH node ``S``; ``a.out->b.in.weight`` to ``a`` and
    ``b``; ``n.port.bias`` to ``n``.
    """
    out: set[str] = set()
    for name in parameter_names:
        arrow = name.find("->")
        slash = name.find("/")
        if slash >= 0 and (arrow < 0 or slash < arrow):
            out.add(name[:slash])
        elif arrow >= 0:
            out.add(name[:arrow].rsplit(".", 1)[0])
            out.add(name[arrow + 2:].split("#")[0].rsplit(".", 2)[0])
        else:
            out.add(name.rsplit(".", 2)[0])
    return out


def _known(table: dict[str, int], name: str, registry: InnovationRegistry, kind: str) -> int:
    found = table.get(name)
    return registry.get((kind, name)) if found is None else found


class Genome:
    """A BAGEL graph with innovation ids and self-adaptive step sizes.

    Parameters
    ----------
    graph : bagel.Graph
        The individual's graph (owned by the genome).
    config : SabreConfig
        Bounds of SABRE's own parameters and the step-size settings.

    Attributes
    ----------
    graph : bagel.Graph
    node_innovation : dict of str to int
        Innovation id of each top-level node, by node name.
    edge_innovation : dict of str to int
        Innovation id of each top-level edge, by edge name (:func:`edge_names`).
    added_nodes, added_edges : set of str
        Names of the genes SABRE created (its structural operators may remove them).
    sigma : dict of str to float
        Step size of each parameter, as a fraction of its range (missing: the
        configured ``sigma_init``).
    fitness : FitnessMin
        Minimised; invalid until evaluated.
    metrics : dict of str to float
        What the evaluation measured.
    failed : bool
        True if the evaluation failed.
    uid : int
        Birth number within the run (elites keep theirs across generations).
    born : int
        Generation the genome was created in.
    """

    def __init__(self, graph: Graph, config: SabreConfig) -> None:
        self.graph = graph
        self.weight_bounds = tuple(config.structure.weight_bounds)
        self.bias_bounds = tuple(config.structure.bias_bounds)
        self.unbounded_range = config.perturbation.unbounded_range
        self.sigma_init = config.perturbation.sigma_init
        self.node_innovation: dict[str, int] = {}
        self.edge_innovation: dict[str, int] = {}
        self.added_nodes: set[str] = set()
        self.added_edges: set[str] = set()
        self.sigma: dict[str, float] = {}
        self.fitness = FitnessMin()
        self.metrics: dict[str, float] = {}
        self.failed = False
        self.uid = -1
        self.born = 0
        self._cache: dict[str, Any] = {}

    @classmethod
    def from_graph(cls, graph: Graph, registry: InnovationRegistry,
                   config: SabreConfig) -> Genome:
        """The genome of an initial graph (a copy); registers its genes."""
        genome = cls(graph.copy(), config)
        genome.sync(registry)
        return genome

    # --- bookkeeping -----------------------------------------------------------------------

    def __getstate__(self) -> dict[str, Any]:
        state = self.__dict__.copy()
        state["_cache"] = {}
        return state

    def __deepcopy__(self, memo: dict) -> Genome:
        # DEAP's HallOfFame deep-copies; the generic deepcopy of a graph is ~20x slower
        return self.copy()

    def sync(self, registry: InnovationRegistry) -> None:
        """Give every new gene its innovation id and forget removed ones.

        Call after any structural change of :attr:`graph`.
        """
        names = [n.name for n in self.graph.nodes]
        self.node_innovation = {name: _known(self.node_innovation, name, registry, "node")
                                for name in names}
        edges = edge_names(self.graph)
        self.edge_innovation = {name: _known(self.edge_innovation, name, registry, "edge")
                                for name in edges}
        self.added_nodes &= set(names)
        self.added_edges &= set(edges)
        self.touch(structure=True)
        params = set(self.parameter_names())
        self.sigma = {k: v for k, v in self.sigma.items() if k in params}

    def touch(self, structure: bool = False) -> None:
        """Drop cached views after the parameters (or the structure) changed."""
        if structure:
            self._cache = {}
        else:
            self._cache.pop("normalized", None)

    def copy(self) -> Genome:
        """An independent copy (graph, tables, fitness and metrics)."""
        new = Genome.__new__(Genome)
        new.__dict__.update(self.__dict__)
        new.graph = _copy_sharing_children(self.graph, self._fixed_children())
        new.node_innovation = dict(self.node_innovation)
        new.edge_innovation = dict(self.edge_innovation)
        new.added_nodes = set(self.added_nodes)
        new.added_edges = set(self.added_edges)
        new.sigma = dict(self.sigma)
        new.fitness = FitnessMin(self.fitness.values) if self.fitness.valid else FitnessMin()
        new.metrics = dict(self.metrics)
        new._cache = {}
        view = self._cache.get("view")
        if view is not None:  # same structure: the view's slots stay valid for the copy
            new_view = _copy.copy(view)
            new_view.graph = new.graph
            new._cache["view"] = new_view
        return new

    def _fixed_children(self) -> frozenset[str]:
        """SUBGRAPH nodes whose child graph SABRE never edits (no declared parameter inside).

        Operators edit only the top level, and the perturbation writes only declared
        parameters, so such child graphs can be shared between copies.
        """
        found = self._cache.get("fixed_children")
        if found is None:
            found = self._cache["fixed_children"] = fixed_children(
                self.graph, self.declared_view().names)
        return found

    @property
    def n_nodes(self) -> int:
        """Number of top-level nodes."""
        return len(self.graph.nodes)

    @property
    def n_edges(self) -> int:
        """Number of top-level edges."""
        return len(self.graph.edges)

    # --- genes -----------------------------------------------------------------------------

    def gene_ids(self) -> frozenset[int]:
        """Innovation ids of all top-level node and edge genes."""
        found = self._cache.get("genes")
        if found is None:
            found = self._cache["genes"] = frozenset(self.node_innovation.values()) | \
                frozenset(self.edge_innovation.values())
        return found

    def node_traits(self) -> dict[int, tuple]:
        """``innovation id -> (type, merge types of the input ports)`` per node."""
        found = self._cache.get("traits")
        if found is None:
            found = self._cache["traits"] = {
                self.node_innovation[n.name]: (n.type, tuple(p.merge for p in n.inputs))
                for n in self.graph.nodes}
        return found

    # --- parameters ------------------------------------------------------------------------

    def declared_view(self) -> ParameterView:
        """The declared, bounded parameters of the graph (cached until the structure changes)."""
        view = self._cache.get("view")
        if view is None:
            view = self._cache["view"] = ParameterView(self.graph, declared_only=True)
        return view

    def declared_nodes(self) -> set[str]:
        """Top-level node names that a declared parameter refers to."""
        found = self._cache.get("declared_nodes")
        if found is None:
            found = self._cache["declared_nodes"] = referenced_nodes(self.declared_view().names)
        return found

    def _own_slots(self) -> list[tuple[str, str, Any, int]]:
        """SABRE's own parameters: (name, kind, target, index) for added edges and nodes."""
        slots = []
        if self.added_edges:
            for k, name in enumerate(edge_names(self.graph)):
                if name in self.added_edges:
                    slots.append((name, "weight", self.graph.edges[k], 0))
        for node in self.graph.nodes:
            if node.name in self.added_nodes:
                for i, port in enumerate(node.inputs):
                    slots.append((f"{node.name}.{port.name}.bias", "bias", node, i))
        return slots

    def _table(self) -> tuple[list[str], np.ndarray, np.ndarray]:
        table = self._cache.get("table")
        if table is None:
            view = self.declared_view()
            own = self._own_slots()
            names = list(view.names) + [s[0] for s in own]
            lower = np.concatenate([view.lower, [self._own_bounds(s)[0] for s in own]])
            upper = np.concatenate([view.upper, [self._own_bounds(s)[1] for s in own]])
            table = self._cache["table"] = (names, lower, upper, own)
        return table[:3]

    def _own_bounds(self, slot: tuple) -> tuple[float, float]:
        return self.weight_bounds if slot[1] == "weight" else self.bias_bounds

    def parameter_names(self) -> list[str]:
        """Names of the parameters SABRE perturbs, declared ones first."""
        return self._table()[0]

    def parameter_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper bounds, each of shape (n_params,)."""
        _, lower, upper = self._table()
        return lower, upper

    def get_parameters(self) -> np.ndarray:
        """Current parameter values, shape (n_params,)."""
        self._table()
        own = self._cache["table"][3]
        values = [float(t.weight) if kind == "weight" else float(t.inputs[i].bias)
                  for _, kind, t, i in own]
        return np.concatenate([self.declared_view().get(), np.asarray(values, dtype=float)])

    def set_parameters(self, values: np.ndarray) -> None:
        """Write parameter values, shape (n_params,), within their bounds."""
        self._table()
        own = self._cache["table"][3]
        view = self.declared_view()
        values = np.asarray(values, dtype=float)
        n_decl = len(view)
        view.set(values[:n_decl])
        for (_, kind, target, i), v in zip(own, values[n_decl:].tolist(), strict=True):
            if kind == "weight":
                target.weight = v
            else:
                target.inputs[i].bias = v
        self._cache.pop("normalized", None)

    def parameter_ranges(self) -> np.ndarray:
        """``upper - lower`` per parameter; ``unbounded_range`` where a bound is infinite."""
        lower, upper = self.parameter_bounds()
        span = upper - lower
        return np.where(np.isfinite(span), span, self.unbounded_range)

    def step_sizes(self) -> np.ndarray:
        """Relative step size of each parameter, shape (n_params,)."""
        return np.array([self.sigma.get(n, self.sigma_init) for n in self.parameter_names()])

    def normalized_parameters(self) -> tuple[tuple[str, ...], np.ndarray]:
        """Parameter names and values divided by their ranges (for the distance).

        Returns
        -------
        names : tuple of str
        values : array, shape (n_params,)
        """
        found = self._cache.get("normalized")
        if found is None:
            found = self._cache["normalized"] = (
                tuple(self.parameter_names()), self.get_parameters() / self.parameter_ranges())
        return found

    # --- structure helpers used by the operators -------------------------------------------

    def is_function_node(self, name: str) -> bool:
        """True for an atomic function node (not INPUT, OUTPUT, SUBGRAPH or EXTERN)."""
        return self.graph.node_by_name(name).type in FUNCTION_TYPES

    def __repr__(self) -> str:
        fit = self.fitness.values[0] if self.fitness.valid else math.nan
        return (f"Genome(uid={self.uid}, fitness={fit:.6g}, nodes={self.n_nodes}, "
                f"edges={self.n_edges}, params={len(self.parameter_names())})")


def _copy_sharing_children(graph: Graph, shared: frozenset[str]) -> Graph:
    """Copy ``graph``, sharing the child graphs of the SUBGRAPH nodes named in ``shared``."""
    nodes = []
    for n in graph.nodes:
        if n.name in shared:
            nodes.append(dataclasses.replace(
                n, inputs=[p.copy() for p in n.inputs], outputs=[p.copy() for p in n.outputs],
                extern_parameters=dict(n.extern_parameters), extra=dict(n.extra)))
        else:
            nodes.append(n.copy())
    return Graph(nodes, [e.copy() for e in graph.edges],
                 {k: v.copy() for k, v in graph.parameters.items()},
                 _copy.deepcopy(graph.extra), graph.source)


def fixed_children(graph: Graph, declared: list[str]) -> frozenset[str]:
    """Names of the SUBGRAPH nodes with no declared parameter inside (SABRE never edits them).

    Parameters
    ----------
    graph : bagel.Graph
    declared : list of str
        The names of the graph's declared parameters (``ParameterView(graph,
        declared_only=True).names``).
    """
    inner = {name.split("/", 1)[0] for name in declared if "/" in name.split("->", 1)[0]}
    return frozenset(n.name for n in graph.nodes if n.subgraph is not None
                     and n.name not in inner)


def genome_graph(genome: Genome) -> Graph:
    """What an evaluator receives by default: the genome's plain BAGEL graph."""
    return genome.graph


def same_individual(a: Genome, b: Genome) -> bool:
    """Hall-of-fame similarity: the same individual (an elite carried over)."""
    return a.uid == b.uid
