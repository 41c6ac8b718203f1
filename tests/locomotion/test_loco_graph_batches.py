"""Open-loop graphs evaluated together: a controller's numbers never depend on its companions."""

from __future__ import annotations

import numpy as np
import pytest
from loco_helpers import GRAPHS

import bagel
import locomotion_env as le
from locomotion_env.batching import control_sources

TWO_S = {"MaxTime": 2000}


@pytest.fixture(scope="module")
def cpg():
    return bagel.load_graph(str(GRAPHS / "easy4_cpg.yml"))


def _variants(graph, n: int, seed: int = 0, scale: float = 0.05) -> list:
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        g = graph.copy()
        view = bagel.ParameterView(g, declared_only=True)
        view.set(np.clip(view.get() + rng.normal(0.0, scale, len(view)), view.lower, view.upper))
        out.append(g)
    return out


def _same_results(a, b) -> None:
    assert [r.fitness for r in a] == [r.fitness for r in b]
    np.testing.assert_equal([r.metrics for r in a], [r.metrics for r in b])  # NaN == NaN
    assert [r.error for r in a] == [r.error for r in b]


def test_controls_of_a_group_equal_stepping_each_graph(cpg):
    robot = le.load_robot(le.EnvConfig.from_mapping(TWO_S))
    graphs = [cpg, *_variants(cpg, 2)]
    bound = [le.bind_controller(g, robot) for g in graphs]
    sources = control_sources(bound, 0.01, horizon=200)
    for g, b, src in zip(graphs, bound, sources, strict=True):
        first, valid, _ = src.take(100)
        rest, valid2, _ = src.take(100)
        assert valid == valid2 == 100
        ev = g.compile()
        ref = np.zeros((200, robot.n_act))
        ref[:, b.out_idx] = [ev.step(()) for _ in range(200)]
        np.testing.assert_array_equal(np.concatenate([first, rest]), ref)


def test_fitness_does_not_depend_on_batch_companions(cpg):
    graphs = [*_variants(cpg, 3, seed=1), cpg]
    task = le.LocomotionTask(TWO_S, nthread=2)
    try:
        together = task.evaluate_batch(graphs, [0, 1, 2, 3])
        pairs = task.evaluate_batch(graphs[2:], [2, 3])
    finally:
        task.close()
    alone = [le.LocomotionTask(TWO_S, nthread=0)(g, k) for k, g in enumerate(graphs)]
    _same_results(together, alone)
    _same_results(pairs, alone[2:])
    assert le.evaluate(cpg, TWO_S, path="step")[0] == alone[3].fitness


def test_a_faulty_graph_does_not_fail_its_companions(cpg):
    nan_graph = cpg.copy()
    nan_graph.node_by_name("phase").inputs[0].bias = float("nan")  # NaN targets at once
    broken = cpg.copy()
    broken.edges[0].weight = "heavy"
    good = _variants(cpg, 1, seed=2)[0]
    task = le.LocomotionTask(TWO_S, nthread=0)
    results = task.evaluate_batch([good, nan_graph, broken], [0, 0, 0])
    assert results[1].failed and "invalid action" in results[1].error
    assert results[2].failed and "weight must be a number" in results[2].error
    _same_results(results[:1], task.evaluate_batch([good], [0]))


class _Wrapped:
    """A graph's names and an already compiled, tuned evaluator (as bolero evolve passes them)."""

    def __init__(self, graph, evaluator):
        self.input_names = list(graph.input_names)
        self.output_names = list(graph.output_names)
        self._ev = evaluator

    def compile(self, *args, **kwargs):
        return self._ev


def test_wrapped_evaluators_are_grouped_with_graphs(cpg):
    tuned = _variants(cpg, 1, seed=3)[0]
    ev = cpg.compile()
    ev.set_parameters(bagel.ParameterView(tuned).get())
    task = le.LocomotionTask(TWO_S, nthread=0)
    results = task.evaluate_batch([_Wrapped(cpg, ev), cpg], [0, 0])
    _same_results(results, task.evaluate_batch([tuned, cpg], [0, 0]))


def _reflex_graph():
    """Closed loop: every knee = 0.3 + sin(pitch) (an input the CPG does not have)."""
    g = bagel.Graph()
    pitch = g.add_node("INPUT", "pitch")
    s = g.add_node("SIN", "s")
    s.inputs[0].bias = 0.3
    g.add_edge(pitch.id, 0, s.id, 0, 2.0)
    for leg in ("fl", "fr", "rl", "rr"):
        out = g.add_node("OUTPUT", f"{leg}_knee")
        out.inputs[0].bias = 0.3
        g.add_edge(s.id, 0, out.id, 0, 0.5)
    return g


def test_parameter_populations_equal_individual_graphs(cpg):
    task = le.LocomotionTask({"MaxTime": 1500}, nthread=0)
    reflex = _reflex_graph()
    reflexes = []
    for k in (1.05, 0.95):
        g = reflex.copy()
        view = bagel.ParameterView(g)
        view.set(view.get() * k)
        reflexes.append(g)
    for graph, variants in ((cpg, _variants(cpg, 2, seed=4)), (reflex, reflexes)):
        graphs = [graph, *variants]
        rows = np.stack([bagel.parameter_table(g) for g in graphs])
        together = task.evaluate_parameters(graph, rows, [0, 1, 2])
        _same_results(together, [task(g, k) for k, g in enumerate(graphs)])
