"""Compiled runs, shared compilation and stacked populations: the same numbers, bit for bit."""

from __future__ import annotations

import importlib
import math
import pickle
import warnings
from pathlib import Path

import numpy as np
import pytest
from graphgen import random_graph, random_inputs
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import bagel
from bagel.compile_cache import clear_cache
from bagel.structure import parameter_table, structure_key

SEEDS = st.integers(0, 2**32 - 1)
FAST = settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
# every function node type, the ill-conditioned ones too: runs must match steps exactly
ALL_TYPES = ("PIPE", "SIN", "COS", "TAN", "ASIN", "ACOS", "TANH", "ABS", "SQRT", "DIVIDE",
             "FSIGMOID", "ATAN2", "POW", "MOD", ">0", "==0")
CPG = Path(__file__).resolve().parents[2] / "graphs" / "easy4_cpg.yml"


@pytest.fixture(autouse=True)
def _quiet():
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore", bagel.BagelWarning)
        yield


def _steps(ev: bagel.GraphEvaluator, xs: np.ndarray) -> np.ndarray:
    return np.array([ev.step(x) for x in xs])


def _same(a, b) -> None:
    np.testing.assert_array_equal(np.asarray(a), np.asarray(b))  # NaN equals NaN here


def _perturbed(graph: bagel.Graph, rng: np.random.Generator) -> bagel.Graph:
    g = graph.copy()
    view = bagel.ParameterView(g)
    values = np.round(view.get() + rng.normal(0.0, 0.3, len(view)), 3)
    view.set(np.clip(values, view.lower, view.upper))
    return g


@FAST
@given(SEEDS)
def test_run_is_bit_identical_to_steps(seed):
    rng = np.random.default_rng(seed)
    graph = random_graph(rng, types=ALL_TYPES)
    xs = random_inputs(rng, 9, (len(graph.input_names),))
    ev = graph.compile()
    ref = _steps(ev, xs)
    again = graph.compile()
    _same(again.run(xs), ref)
    # the state carries: a run in two pieces, then steps, continue exactly
    ev.reset()
    _same(np.concatenate([ev.run(xs[:4]), ev.run(xs[4:7]), _steps(ev, xs[7:])]), ref)


@FAST
@given(SEEDS)
def test_stacked_batch_run_gives_each_instance_its_own_numbers(seed):
    rng = np.random.default_rng(seed)
    graph = random_graph(rng, types=ALL_TYPES)
    graphs = [graph] + [_perturbed(graph, rng) for _ in range(3)]
    n_in = len(graph.input_names)
    xs = random_inputs(rng, 8, (len(graphs), n_in))
    batch = bagel.GraphEvaluator.stack(graphs)
    assert batch.batch == len(graphs)
    out = batch.run(xs)
    for i, g in enumerate(graphs):
        _same(out[:, i], _steps(g.compile(), xs[:, i]))
    # batch companions and batch size do not matter
    _same(bagel.GraphEvaluator.stack(graphs[2:3]).run(xs[:, 2:3])[:, 0], out[:, 2])


def test_cpg_run_matches_steps_and_populations():
    graph = bagel.load_graph(CPG)
    ev = graph.compile()
    ref = _steps(ev, np.zeros((600, 0)))
    ev.reset()
    _same(ev.run(np.zeros((600, 0))), ref)
    rng = np.random.default_rng(3)
    view = bagel.ParameterView(graph, declared_only=True)
    params = np.stack([view.get()] + [np.clip(view.get() + rng.normal(0, 0.05, len(view)),
                                              view.lower, view.upper) for _ in range(4)])
    pop = graph.compile(batch=5, parameters=view)
    pop.set_parameters(params)
    out = pop.run(np.zeros((600, 0)))
    _same(out[:, 0], ref)
    single = graph.compile(parameters=view)
    single.set_parameters(params[4])
    _same(out[:, 4], _steps(single, np.zeros((600, 0))))
    # a batched step gives the same numbers here: POW and MOD are exact in both back-ends
    pop.reset()
    _same(_steps(pop, np.zeros((50, 0))), out[:50])


def test_pow_of_a_step_that_raised_elsewhere_is_still_the_c_librarys():
    # numpy's power differs from libm's pow on some inputs; find one
    rng = np.random.default_rng(0)
    x, y = rng.uniform(0.1, 5.0, 4000), rng.uniform(-3.0, 3.0, 4000)
    differ = np.power(x, y) != np.array([math.pow(a, b) for a, b in zip(x, y, strict=True)])
    k = int(np.argmax(differ)) if differ.any() else 0
    g = bagel.Graph()
    base, div = g.add_node("INPUT", "base"), g.add_node("INPUT", "d")
    p, r = g.add_node("POW", "p"), g.add_node("DIVIDE", "r")
    p.inputs[1].bias = float(y[k])
    out_p, out_r = g.add_node("OUTPUT", "yp"), g.add_node("OUTPUT", "yr")
    g.add_edge(base.id, 0, p.id, 0)
    g.add_edge(div.id, 0, r.id, 0)
    g.add_edge(p.id, 0, out_p.id, 0)
    g.add_edge(r.id, 0, out_r.id, 0)
    ev = g.compile()
    yp, yr = ev.step([float(x[k]), 0.0])  # 1 / 0 raises in the fast code: the safe code runs
    assert yr == math.inf
    assert yp == math.pow(float(x[k]), float(y[k]))
    assert ev.run([[float(x[k]), 0.0]])[0, 0] == yp


def test_constant_nodes_leave_the_step():
    g = bagel.Graph()
    a, b = g.add_node("SIN", "a"), g.add_node("DIVIDE", "b")
    a.inputs[0].bias = 0.5
    x, out = g.add_node("INPUT", "x"), g.add_node("OUTPUT", "y")
    add = g.add_node("PIPE", "add")
    g.add_edge(a.id, 0, b.id, 0)
    g.add_edge(b.id, 0, add.id, 0)
    g.add_edge(x.id, 0, add.id, 0)
    g.add_edge(add.id, 0, out.id, 0)
    ev = g.compile()
    body = ev._engine.source.split("def _safe")[1]
    assert "_sin" not in body and "_recip" not in body  # computed once, in the factory
    assert ev.step([2.0])[0] == 1.0 / math.sin(0.5) + 2.0
    ev.set_parameters(np.where(np.array(ev.parameter_names) == "a.in1.bias", 1.0,
                               ev.get_parameters()))
    assert ev.step([2.0])[0] == 1.0 / math.sin(1.0) + 2.0


def test_structure_key_and_parameter_table():
    graph = bagel.load_graph(CPG)
    view = bagel.ParameterView(graph)
    _same(parameter_table(graph), view.get())
    other = _perturbed(graph, np.random.default_rng(1))
    assert structure_key(other) == structure_key(graph)
    _same(parameter_table(other), bagel.ParameterView(other).get())
    changed = graph.copy()
    changed.nodes[0].inputs[0].merge = "PRODUCT"
    assert structure_key(changed) != structure_key(graph)
    renamed = graph.copy()
    renamed.nodes[1].name = "renamed"
    assert structure_key(renamed) != structure_key(graph)
    bad = graph.copy()
    bad.edges[0].weight = "heavy"
    with pytest.raises(bagel.BagelError, match="weight must be a number"):
        parameter_table(bad)


def test_a_shared_structure_is_checked_once_but_numbers_always(monkeypatch):
    clear_cache()
    graph = bagel.load_graph(CPG)
    graph.compile()
    calls = []
    validate_module = importlib.import_module("bagel.validate")  # not the function bagel.validate
    real = validate_module.validate
    monkeypatch.setattr(validate_module, "validate", lambda g: (calls.append(g), real(g)))
    _perturbed(graph, np.random.default_rng(2)).compile(batch=3)
    assert calls == []
    bad = graph.copy()
    bad.nodes[0].inputs[0].bias = True
    with pytest.raises(bagel.BagelError, match="bias must be a number"):
        bad.compile()
    broken = graph.copy()
    broken.edges[0].to_input = 7
    with pytest.raises(bagel.BagelError, match="out of range"):
        broken.compile()


def test_the_shared_table_is_bounded():
    import bagel.compile_cache as cache

    clear_cache()
    for k in range(cache.CACHE_SIZE + 3):
        g = bagel.Graph()
        x = g.add_node("INPUT", f"x{k}")  # another name: another structure
        g.add_edge(x.id, 0, g.add_node("OUTPUT", "y").id, 0)
        assert g.compile().step([2.0])[0] == 2.0
    assert len(cache._CACHE) == cache.CACHE_SIZE


def test_stack_errors_and_evaluator_items():
    graph = bagel.load_graph(CPG)
    with pytest.raises(bagel.BagelError, match="at least one"):
        bagel.GraphEvaluator.stack([])
    other = graph.copy()
    other.nodes[0].inputs[0].merge = "MAX"
    with pytest.raises(bagel.BagelError, match="structure of graph 0"):
        bagel.GraphEvaluator.stack([graph, other])
    tuned = graph.compile()
    values = tuned.all_parameters()
    values[tuned.parameter_names.index("phase.frequency.bias")] = 0.7
    tuned.set_parameters(values)
    pop = bagel.GraphEvaluator.stack([graph, tuned])
    _same(pop.all_parameters()[1], values)
    tuned.reset()
    _same(pop.run(np.zeros((40, 0)))[:, 1], tuned.run(np.zeros((40, 0))))


def test_run_state_survives_pickling():
    graph = bagel.load_graph(CPG)
    ev = graph.compile(batch=2)
    ev.run(np.zeros((30, 0)))
    clone = pickle.loads(pickle.dumps(ev))
    _same(clone.run(np.zeros((5, 0))), ev.run(np.zeros((5, 0))))


def test_run_checks_shapes():
    g = bagel.Graph()
    x, y = g.add_node("INPUT", "x"), g.add_node("OUTPUT", "y")
    g.add_edge(x.id, 0, y.id, 0)
    with pytest.raises(bagel.BagelError, match="expected inputs of shape"):
        g.compile().run(np.zeros((3, 2)))
    with pytest.raises(bagel.BagelError, match="expected inputs of shape"):
        g.compile(batch=2).run(np.zeros((3, 3, 1)))
    _same(g.compile(batch=2).run(np.ones((3, 1)))[:, 1], g.compile().run(np.ones((3, 1))))


def test_evaluator_is_the_former_name_of_graph_evaluator():
    assert bagel.Evaluator is bagel.GraphEvaluator
    assert isinstance(bagel.Graph().compile(), bagel.GraphEvaluator)
