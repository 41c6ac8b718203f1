"""Property tests on random valid graphs: back-ends agree, round trip, flattening."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from graphgen import assert_close, random_graph, random_inputs, write_tree
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import bagel

SEEDS = st.integers(0, 2**32 - 1)
FAST = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _graph(seed: int) -> tuple[bagel.Graph, np.random.Generator]:
    rng = np.random.default_rng(seed)
    return random_graph(rng), rng


@pytest.fixture(autouse=True)
def _quiet():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", bagel.BagelWarning)
        yield


@FAST
@given(SEEDS)
def test_backends_agree(seed):
    graph, rng = _graph(seed)
    n_in = len(graph.input_names)
    xs = random_inputs(rng, 6, (n_in,))
    ref = graph.compile(backend="interpreter").run(xs)
    assert_close(graph.compile(backend="compiled").run(xs), ref)
    batch = 3
    xb = random_inputs(rng, 6, (batch, n_in))
    xb[:, 0] = xs  # instance 0 sees the same inputs as the single instance
    ref_b = graph.compile(batch=batch, backend="interpreter").run(xb)
    out_b = graph.compile(batch=batch, backend="compiled").run(xb)
    assert_close(out_b, ref_b)
    assert_close(out_b[:, 0], ref)


@FAST
@given(SEEDS)
def test_per_instance_parameters_match_separate_graphs(seed):
    graph, rng = _graph(seed)
    view = bagel.ParameterView(graph)
    base = view.get()
    params = np.stack([base, np.round(base + rng.normal(0, 0.3, base.shape), 3)])
    xs = random_inputs(rng, 5, (len(graph.input_names),))
    for backend in ("interpreter", "compiled"):
        ev = graph.compile(batch=2, backend=backend)
        ev.set_parameters(params)
        out = ev.run(np.repeat(xs[:, None], 2, axis=1))
        for i in range(2):
            g = graph.copy()
            bagel.ParameterView(g).set(params[i])
            assert_close(out[:, i], g.compile(backend="interpreter").run(xs))


@FAST
@given(SEEDS)
def test_save_load_round_trip(tmp_path_factory, seed):
    graph, _ = _graph(seed)
    folder = tmp_path_factory.mktemp("rt")
    write_tree(graph, folder)
    text = graph.to_yaml_string()
    loaded = bagel.Graph.from_yaml_string(text, base_dir=folder)
    assert loaded == graph
    assert loaded.to_yaml_string() == text
    path = folder / "top.yml"
    bagel.save_graph(loaded, path)
    again = bagel.load_graph(path)
    assert again == graph


@FAST
@given(SEEDS)
def test_flatten_keeps_outputs(seed):
    graph, rng = _graph(seed)
    flat = bagel.flatten(graph)
    assert not any(n.type == "SUBGRAPH" for n in flat.nodes)
    assert flat.input_names == graph.input_names
    assert flat.output_names == graph.output_names
    xs = random_inputs(rng, 7, (len(graph.input_names),))
    ref = graph.compile(backend="interpreter").run(xs)
    np.testing.assert_array_equal(flat.compile(backend="interpreter").run(xs), ref)
    # the flat graph must also survive a file round trip (c_bagel reads the same thing)
    again = bagel.Graph.from_yaml_string(flat.to_yaml_string())
    np.testing.assert_array_equal(again.compile(backend="compiled").run(xs),
                                  flat.compile(backend="compiled").run(xs))


@pytest.mark.slow
@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(SEEDS)
def test_backends_and_flatten_agree_on_bigger_graphs(seed):
    rng = np.random.default_rng(seed)
    graph = random_graph(rng, max_hidden=12)
    xs = random_inputs(rng, 10, (len(graph.input_names),))
    ref = graph.compile(backend="interpreter").run(xs)
    assert_close(graph.compile().run(xs), ref)
    flat = bagel.flatten(graph)
    np.testing.assert_array_equal(flat.compile(backend="interpreter").run(xs), ref)
    assert_close(flat.compile(batch=2).run(np.repeat(xs[:, None], 2, axis=1))[:, 1], ref)
