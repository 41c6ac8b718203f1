"""Cheap tasks for testing and benchmarking SABRE without physics.

:func:`pattern_graph` builds a one-joint Gaussian pattern, ``phase -> kernels ->
q``, from the shipped ``gaussian_kernel.yml`` module, with the kernel and offset
parameters declared (so it is a kernel site for the add/remove-kernel operators).
:class:`SignalFitTask` scores a graph by how well its output follows a target
periodic signal over a phase sweep (a joint trajectory).
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import yaml

from bolero_core.evaluation import EvaluationResult

__all__ = ["pattern_graph", "target_pattern", "SignalFitTask", "is_stateless", "structure_key"]

_KERNEL_PORTS = ("amplitude", "center", "width_left", "width_right")


def pattern_graph(kernels: Sequence[Sequence[float]], offset: float = 0.0,
                  output: str = "q"):
    """A Gaussian joint pattern ``q = offset + sum_k a_k G(wrap(phase - mu_k))``.

    Parameters
    ----------
    kernels : sequence of (amplitude, center, width_left, width_right)
        One entry per kernel (rad, cycles, cycles, cycles), within the bounds of
        :data:`bagel.cpg.BOUNDS`.
    offset : float
        Constant term (rad).
    output : str
        Name of the OUTPUT node (the joint).

    Returns
    -------
    graph : bagel.Graph
        Input ``phase`` (cycles), output ``output``; every kernel port bias and
        the offset are declared parameters.
    """
    from bagel import Graph
    from bagel.cpg import BOUNDS, kernel_node
    from bagel.cpg.modules import KERNEL_FILE

    def port(name: str, bias: float = 0.0, merge: str = "SUM") -> dict:
        return {"name": name, "type": merge, "bias": float(bias), "default": 0.0}

    def declare(name: str, kind: str) -> dict:
        b = BOUNDS[kind]
        return {"lower": b.lower, "upper": b.upper, "description": b.description}

    nodes = [{"id": 1, "type": "INPUT", "name": "phase", "inputs": [port("in1")],
              "outputs": [{"name": "out1"}]}]
    edges, params = [], {}
    for k, values in enumerate(kernels, start=1):
        name = kernel_node(output, k)
        nodes.append({"id": k + 1, "type": "SUBGRAPH", "name": name,
                      "subgraph_name": KERNEL_FILE,
                      "inputs": [port("phase")] + [port(p, v) for p, v in
                                                   zip(_KERNEL_PORTS, values, strict=True)],
                      "outputs": [{"name": "value"}]})
        edges.append({"fromNodeId": 1, "fromNodeOutputIdx": 0, "toNodeId": k + 1,
                      "toNodeInputIdx": 0, "weight": 1.0, "ignore_for_sort": 0})
        for p in _KERNEL_PORTS:
            params[f"{name}.{p}.bias"] = declare(f"{name}.{p}.bias", p)
    out_id = len(kernels) + 2
    nodes.append({"id": out_id, "type": "OUTPUT", "name": output,
                  "inputs": [port("in1", offset)], "outputs": [{"name": "out1"}]})
    params[f"{output}.in1.bias"] = declare(output, "joint_offset")
    for k in range(1, len(kernels) + 1):
        edges.append({"fromNodeId": k + 1, "fromNodeOutputIdx": 0, "toNodeId": out_id,
                      "toNodeInputIdx": 0, "weight": 1.0, "ignore_for_sort": 0})
    text = yaml.safe_dump({"nodes": nodes, "edges": edges, "parameters": params},
                          sort_keys=False)
    return Graph.from_yaml_string(text, source="<pattern graph>")


def target_pattern(phase: np.ndarray, kernels: Sequence[Sequence[float]],
                   offset: float = 0.0) -> np.ndarray:
    """The exact pattern of :func:`pattern_graph` (via :func:`bagel.cpg.reference.pattern`).

    Parameters
    ----------
    phase : array, shape (n,)
        Local phase (cycles).
    kernels, offset
        As for :func:`pattern_graph`.

    Returns
    -------
    q : array, shape (n,)
    """
    from bagel.cpg import reference

    q = np.full(np.shape(phase), float(offset))
    for a, c, wl, wr in kernels:
        q = q + reference.kernel(phase, a, c, wl, wr)
    return q


def is_stateless(graph) -> bool:
    """True if the graph's outputs depend on the current inputs only.

    That holds when no level has a delay edge (self-loop, back edge or ignored
    edge acting as delay) and there is no EXTERN node, whose state is its own.
    """
    from bagel import delay_edges

    levels = [graph] + [node.subgraph for _, node in graph.iter_subgraphs()]
    return all(not delay_edges(g) and not any(n.type == "EXTERN" for n in g.nodes)
               for g in levels)


def structure_key(graph) -> tuple:
    """A hashable summary of a graph's structure, without its parameter values.

    Two graphs with equal keys differ at most in weights, biases and defaults, so
    one compiled evaluator serves both through ``set_parameters``.
    """
    nodes = tuple((n.id, n.type, n.name, tuple((p.name, p.merge) for p in n.inputs),
                   tuple(p.name for p in n.outputs), n.extern_name,
                   None if n.subgraph is None else structure_key(n.subgraph))
                  for n in graph.nodes)
    edges = tuple((e.from_id, e.from_output, e.to_id, e.to_input, e.ignore_for_sort)
                  for e in graph.edges)
    return nodes, edges


@dataclass
class SignalFitTask:
    """Root-mean-square error of a graph's output against a periodic target.

    The graph gets the phase sweep ``phase[t]`` as its first input (other inputs
    0) for ``n_periods`` cycles after a reset; the error is measured on the last
    cycle, so a recurrent graph is judged after a transient. A graph without
    state (:func:`is_stateless`) is computed as one batch of all samples, which
    gives the same numbers much faster. The task is picklable and ignores the
    seed (it is deterministic).

    Parameters
    ----------
    target : array, shape (n_samples,)
        Target values (rad) at ``phase``.
    phase : array, shape (n_samples,)
        One cycle of phase samples (cycles, in [0, 1)).
    n_periods : int
        Cycles stepped for a stateful graph.
    failure_fitness : float
        Fitness of a graph whose output is not finite.
    cache_size : int
        Compiled evaluators kept per process, by :func:`structure_key` (a
        population shares few structures; compiling dominates the cost otherwise).
    """

    target: np.ndarray
    phase: np.ndarray
    n_periods: int = 2
    failure_fitness: float = 1e3
    cache_size: int = 64

    def __post_init__(self) -> None:
        self._cache: OrderedDict = OrderedDict()
        self.target = np.asarray(self.target, dtype=float)
        self.phase = np.asarray(self.phase, dtype=float)
        if self.target.shape != self.phase.shape or self.target.ndim != 1:
            raise ValueError(f"target and phase must have the same shape (n,), got "
                             f"{self.target.shape} and {self.phase.shape}")

    def __getstate__(self) -> dict:
        state = self.__dict__.copy()
        state["_cache"] = OrderedDict()
        return state

    def _evaluator(self, graph, batch: int | None):
        from bagel import ParameterView

        key = (structure_key(graph), batch)
        ev = self._cache.get(key)
        if ev is None:
            ev = graph.compile(batch=batch)
            self._cache[key] = ev
            if len(self._cache) > self.cache_size:
                self._cache.popitem(last=False)
        else:
            self._cache.move_to_end(key)
            ev.set_parameters(ParameterView(graph).get())
        ev.reset()
        return ev

    def outputs(self, graph) -> np.ndarray:
        """First output of ``graph`` over one cycle of the sweep, shape (n_samples,)."""
        n = len(self.phase)
        n_in = len(graph.input_names)
        if is_stateless(graph):
            ev = self._evaluator(graph, n)
            inputs = np.zeros((n, n_in))
            if n_in:
                inputs[:, 0] = self.phase
            return ev.step(inputs)[:, 0]
        ev = self._evaluator(graph, None)
        inputs = np.zeros((n * self.n_periods, n_in))
        if n_in:
            inputs[:, 0] = np.tile(self.phase, self.n_periods)
        return ev.run(inputs)[-n:, 0]

    def __call__(self, graph, seed: int = 0) -> EvaluationResult:
        with np.errstate(all="ignore"):
            y = self.outputs(graph)
            err = y - self.target
            rmse = float(np.sqrt(np.mean(err * err)))
        if not np.isfinite(rmse):
            return EvaluationResult(self.failure_fitness, {}, failed=True,
                                    error="output is not finite")
        return EvaluationResult(rmse, {"rmse": rmse, "max_error": float(np.max(np.abs(err)))})
