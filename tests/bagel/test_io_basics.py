"""Loading c_bagel's own behaviours: both edge styles, delays, sub-graph instances."""

from __future__ import annotations

import numpy as np
import pytest
from graphgen import BAGEL_DATA

import bagel

BACKENDS = ["interpreter", "compiled"]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("name", ["square_sum_ids.yml", "square_sum_names.yml"])
def test_square_sum_in_both_edge_styles(name, backend):
    graph = bagel.load_graph(BAGEL_DATA / name)
    ev = graph.compile(backend=backend)
    np.testing.assert_allclose(ev.step([3.0, 5.0]), [34.0])
    np.testing.assert_allclose(ev.step([-1.0, 2.0]), [5.0])


def test_id_style_default_names():
    graph = bagel.load_graph(BAGEL_DATA / "square_sum_ids.yml")
    assert graph.input_names == ["node_2", "node_4"]
    assert graph.output_names == ["node_14"]
    # a listed port without a name gets c_bagel's numbered name
    assert graph.node(8).inputs[0].name == "in_00000"
    assert graph.node(8).outputs[0].name == "out1"


def test_name_style_ids_count_from_one():
    graph = bagel.load_graph(BAGEL_DATA / "square_sum_names.yml")
    assert [n.id for n in graph.nodes] == [1, 2, 3, 4, 5]


@pytest.mark.parametrize("backend", BACKENDS)
def test_self_loop_pipe_accumulates(backend):
    ev = bagel.load_graph(BAGEL_DATA / "accumulator.yml").compile(backend=backend)
    assert [ev.step([1.0])[0] for _ in range(4)] == [1.0, 2.0, 3.0, 4.0]
    ev.reset()
    assert ev.step([1.0])[0] == 1.0


@pytest.mark.parametrize("backend", BACKENDS)
def test_subgraph_instances_have_own_state(backend):
    graph = bagel.load_graph(BAGEL_DATA / "two_counters.yml")
    assert graph.node_by_name("a").inputs[0].name == "u"
    assert [p.name for p in graph.node_by_name("b").outputs] == ["total", "echo"]
    ev = graph.compile(backend=backend)
    out = [ev.step([1.0]).tolist() for _ in range(3)]
    # a: plain accumulator of x; b: accumulates 2x + 0.5; b_echo passes 2x + 0.5 at once
    assert out == [[1.0, 2.5, 2.5], [2.0, 5.0, 2.5], [3.0, 7.5, 2.5]]


@pytest.mark.parametrize("backend, batch", [("interpreter", None), ("compiled", None),
                                            ("compiled", 2)])
def test_evaluators_pickle_with_their_state(backend, batch):
    import pickle

    graph = bagel.load_graph(BAGEL_DATA / "two_counters.yml")
    ev = graph.compile(batch=batch, backend=backend)
    ev.step([1.0])
    ev.step([1.0])
    clone = pickle.loads(pickle.dumps(ev))
    np.testing.assert_array_equal(clone.step([1.0]), ev.step([1.0]))
    assert clone.output_names == ev.output_names
