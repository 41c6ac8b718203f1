"""The C back-end (bagel.codegen_c) against the compiled Python step: the same numbers bit
for bit, single instance and batched, stepped and run, on random graphs of every node type
and merge, and on the shipped CPG."""

from __future__ import annotations

import pickle
import warnings

import numpy as np
import pytest
from graphgen import ALL_TYPES, random_graph, random_inputs
from graphgen import bits as _bits
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import bagel
from bagel.codegen_c import c_compiler, generate_c_source
from bagel.plan import build_plan
from bolero_data import graphs_dir

SEEDS = st.integers(0, 2**32 - 1)
# every example compiles one shared object (a fraction of a second each)
FAST = settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@pytest.fixture(autouse=True)
def _quiet():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", bagel.BagelWarning)
        yield



def _steps(ev: bagel.GraphEvaluator, xs: np.ndarray) -> np.ndarray:
    return np.array([ev.step(x) for x in xs])


def test_a_compiler_is_there():
    # the back-end is optional for users, not for the test suite (.ci/run installs gcc)
    assert c_compiler() is not None


@FAST
@given(SEEDS)
def test_single_instance_steps_and_runs_are_the_compiled_step_bit_for_bit(seed):
    rng = np.random.default_rng(seed)
    graph = random_graph(rng, max_hidden=8, types=ALL_TYPES)
    xs = random_inputs(rng, 12, (len(graph.input_names),))
    ref = _steps(graph.compile(), xs)
    c = graph.compile(backend="c")
    np.testing.assert_array_equal(_bits(_steps(c, xs)), _bits(ref))
    c.reset()
    np.testing.assert_array_equal(_bits(c.run(xs)), _bits(ref))


@FAST
@given(SEEDS)
def test_batches_with_their_own_parameters_are_the_compiled_step_bit_for_bit(seed):
    rng = np.random.default_rng(seed)
    graph = random_graph(rng, max_hidden=8, types=ALL_TYPES)
    batch = 3
    params = graph.compile().get_parameters()
    values = params[None, :] * (1.0 + 0.1 * rng.standard_normal((batch, len(params))))
    view = bagel.ParameterView(graph)
    values = np.clip(values, view.lower, view.upper)
    xs = random_inputs(rng, 10, (batch, len(graph.input_names)))
    ref = graph.compile(batch=batch)
    ref.set_parameters(values)
    c = graph.compile(batch=batch, backend="c")
    c.set_parameters(values)
    want = _steps(ref, xs)
    np.testing.assert_array_equal(_bits(_steps(c, xs)), _bits(want))
    c.reset()
    np.testing.assert_array_equal(_bits(c.run(xs)), _bits(want))


def test_the_cpg_runs_in_c_as_in_python_and_survives_pickling():
    graph = bagel.load_graph(graphs_dir() / "easy4_cpg.yml")
    n_in = len(graph.input_names)
    xs = np.zeros((300, n_in))
    ref = graph.compile()
    c = graph.compile(backend="c")
    first = _steps(c, xs[:150])
    np.testing.assert_array_equal(_bits(first), _bits(_steps(ref, xs[:150])))
    # the phase generator's delay carries over a pickle round trip
    restored = pickle.loads(pickle.dumps(c))
    np.testing.assert_array_equal(_bits(_steps(restored, xs[150:])),
                                  _bits(_steps(ref, xs[150:])))
    batch = graph.compile(batch=4, backend="c")
    out = batch.run(xs[:50])
    ref.reset()
    single = ref.run(xs[:50])
    for i in range(4):
        np.testing.assert_array_equal(_bits(out[:, i]), _bits(single))


def test_the_source_holds_no_text_of_the_graph_file():
    graph = bagel.Graph()
    x = graph.add_node("INPUT", "x_evil\"); system(\"rm -rf /")
    y = graph.add_node("OUTPUT", "y */ int main(){}")
    graph.add_edge(x.id, 0, y.id, 0, 1.0)
    source = generate_c_source(build_plan(graph))
    assert "evil" not in source and "main" not in source
    assert graph.compile(backend="c").step([2.0])[0] == 2.0


def test_without_a_compiler_the_error_says_what_to_do(monkeypatch, tmp_path):
    import bagel.codegen_c as codegen_c
    import bagel.compile_cache as cc

    monkeypatch.setenv("CC", "no-such-compiler-here")
    monkeypatch.setattr(codegen_c, "_BUILD_DIR", tmp_path)  # nothing built before
    cc.clear_cache()
    graph = bagel.Graph()
    x = graph.add_node("INPUT", "x")
    s = graph.add_node("SIN", "s")
    y = graph.add_node("OUTPUT", "y")
    graph.add_edge(x.id, 0, s.id, 0, 0.5)
    graph.add_edge(s.id, 0, y.id, 0, 1.0)
    with pytest.raises(bagel.BagelError, match="needs a C compiler"):
        graph.compile(backend="c")
    cc.clear_cache()


def test_c_fast_keeps_the_cpg_within_1e_12_of_the_compiled_step():
    """``c_fast`` replaces the CPG's pow calls (x^2, sigma^-2, e^y); a population of 32
    perturbed CPGs over 3000 steps (30 s) stays within 1e-12, and differs somewhere."""
    graph = bagel.load_graph(graphs_dir() / "easy4_cpg.yml")
    declared = bagel.ParameterView(graph, declared_only=True)
    rng = np.random.default_rng(5)
    lo, hi = declared.lower, declared.upper
    rows = []
    for _ in range(32):
        g = graph.copy()
        bagel.ParameterView(g, declared_only=True).set(
            np.clip(declared.get() + 0.05 * (hi - lo) * rng.standard_normal(lo.size), lo, hi))
        rows.append(bagel.parameter_table(g))
    xs = np.zeros((3000, 32, len(graph.input_names)))
    ref, fast = graph.compile(batch=32), graph.compile(batch=32, backend="c_fast")
    ref.set_parameters(np.array(rows))
    fast.set_parameters(np.array(rows))
    want, got = ref.run(xs), fast.run(xs)
    assert np.abs(got - want).max() <= 1e-12
    assert (got != want).any()  # it is not the exact back-end under another name
    single = graph.compile(backend="c_fast")
    np.testing.assert_allclose(_steps(single, xs[:100, 0]), graph.compile().run(xs[:100, 0]),
                               rtol=0, atol=1e-12)


def test_c_fast_pow_cases():
    """The replaced cases and their edges, against the C library's pow."""
    graph = bagel.Graph()
    x = graph.add_node("INPUT", "x")
    y = graph.add_node("INPUT", "y")
    p = graph.add_node("POW", "p")
    graph.add_edge(x.id, 0, p.id, 0)
    graph.add_edge(y.id, 0, p.id, 1)
    out = graph.add_node("OUTPUT", "out")
    graph.add_edge(p.id, 0, out.id, 0)
    e = float(np.e)
    cases = [(3.0, 2.0), (-1.5, 2.0), (0.1, -2.0), (-0.0, -2.0), (np.inf, 2.0), (np.nan, 2.0),
             (e, 0.5), (e, -3.2), (e, np.nan), (2.0, 0.5), (-8.0, 1.0 / 3.0), (0.0, 0.0)]
    exact, fast = graph.compile(backend="c"), graph.compile(backend="c_fast")
    for a, b in cases:
        want, got = exact.step([a, b])[0], fast.step([a, b])[0]
        same = got == want or (np.isnan(want) and np.isnan(got))
        assert same or abs(got - want) <= 1e-15 * abs(want), (a, b)
        if not (b in (2.0, -2.0) or a == e):  # the rest is pow itself
            assert _bits(np.array([got])) == _bits(np.array([want]))
