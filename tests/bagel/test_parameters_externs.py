"""Parameter view (names, bounds, declared set), per-instance parameters, extern nodes."""

from __future__ import annotations

import numpy as np
import pytest
from graphgen import BAGEL_DATA

import bagel


def test_parameter_names_follow_the_documented_scheme():
    g = bagel.load_graph(BAGEL_DATA / "two_counters.yml")
    names = bagel.ParameterView(g).names
    assert names[:2] == ["x.in1.bias", "x.in1.default"]
    assert "a.u.bias" in names and "b.u.bias" in names  # the SUBGRAPH node's own ports
    assert "x.out1->b.u.weight" in names
    assert "b.total->b_total.in1.weight" in names
    assert "a/acc.in1.bias" in names and "b/acc.out1->acc.in1.weight" in names
    assert "a/total.in1.bias" in names  # child OUTPUT ports are real
    assert "a/u.in1.bias" not in names  # child INPUT ports are replaced by a.u
    assert "a/u.out1->acc.in1.weight" in names
    assert len(set(names)) == len(names)


def test_duplicate_edges_get_numbered_names():
    g = bagel.load_graph(BAGEL_DATA / "square_sum_names.yml")
    names = bagel.ParameterView(g).names
    assert "x.out1->x_squared.in1.weight" in names
    assert "x.out1->x_squared.in1.weight#2" in names


def test_declared_parameters_and_bounds():
    g = bagel.load_graph(BAGEL_DATA / "two_counters.yml")
    view = bagel.ParameterView(g, declared_only=True)
    assert view.names == ["a/acc.in1.bias", "b/acc.in1.bias"]
    np.testing.assert_array_equal(view.lower, [-10.0, -1.0])  # the parent's section wins for b
    np.testing.assert_array_equal(view.upper, [10.0, 1.0])
    assert view.descriptions == ["constant added every step", "drift of counter b"]
    full = bagel.ParameterView(g)
    i = full.index("x.in1.bias")
    assert full.lower[i] == -np.inf and full.upper[i] == np.inf
    view.set([0.5, -0.25])
    np.testing.assert_array_equal(view.get(), [0.5, -0.25])
    assert g.node_by_name("b").subgraph.node_by_name("acc").inputs[0].bias == -0.25
    with pytest.raises(bagel.BagelError, match=r"parameter 'b/acc\.in1\.bias': value 2\.0 is "
                                               r"outside its bounds \[-1\.0, 1\.0\]"):
        view.set([0.0, 2.0])
    with pytest.raises(bagel.BagelError, match=r"expected parameter values of shape \(2,\)"):
        view.set([0.0])
    with pytest.raises(bagel.BagelError, match="outside its bounds"):
        view.set([np.nan, 0.0])
    with pytest.raises(bagel.BagelError, match=r"unknown parameter 'x\.in1\.bais'"):
        full.index("x.in1.bais")


def test_declared_parameters_survive_the_round_trip():
    g = bagel.load_graph(BAGEL_DATA / "two_counters.yml")
    text = g.to_yaml_string()
    assert "b/acc.in1.bias" in text
    again = bagel.Graph.from_yaml_string(text, base_dir=BAGEL_DATA)
    assert again.parameters == g.parameters


@pytest.mark.parametrize("backend", ["interpreter", "compiled"])
def test_population_in_one_batch(backend):
    g = bagel.load_graph(BAGEL_DATA / "two_counters.yml")
    view = bagel.ParameterView(g, declared_only=True)
    ev = g.compile(batch=3, backend=backend, parameters=view)
    assert ev.parameter_names == view.names
    ev.set_parameters([[0.0, 0.0], [1.0, -1.0], [2.0, 0.5]])
    out = ev.run(np.ones((2, 3, 1)))
    # a_total accumulates x + bias_a, b_total accumulates 2x + 0.5 + bias_b
    np.testing.assert_allclose(out[:, :, 0], [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0]])
    np.testing.assert_allclose(out[:, :, 1], [[2.5, 1.5, 3.0], [5.0, 3.0, 6.0]])
    np.testing.assert_allclose(ev.get_parameters(), [[0.0, 0.0], [1.0, -1.0], [2.0, 0.5]])
    with pytest.raises(bagel.BagelError, match=r"parameter 'b/acc\.in1\.bias'.*outside"):
        ev.set_parameters([[0.0, 0.0], [0.0, 5.0], [0.0, 0.0]])
    ev.set_parameters([0.0, 0.0])  # one vector for all instances; the state is kept
    np.testing.assert_allclose(ev.step([1.0])[:, 0], [3.0, 5.0, 7.0])


def test_single_instance_set_parameters_keeps_state():
    g = bagel.load_graph(BAGEL_DATA / "accumulator.yml")
    for backend in ("interpreter", "compiled"):
        ev = g.compile(backend=backend)
        assert ev.step([1.0])[0] == 1.0
        values = bagel.ParameterView(g).get()
        values[bagel.ParameterView(g).index("acc.in1.bias")] = 10.0
        ev.set_parameters(values)
        assert ev.step([1.0])[0] == 12.0
        assert g.node_by_name("acc").inputs[0].bias == 0.0  # the evaluator has its own copy


class Accumulate(bagel.ExternNode):
    """Running sum of gain * x, and the step count."""

    input_names = ("x",)
    output_names = ("sum", "count")
    parameter_defaults = {"gain": 1.0}

    def __init__(self, parameters, batch=None):
        super().__init__(parameters, batch)
        self.reset()

    def reset(self):
        self.total = 0.0 if self.batch is None else np.zeros(self.batch)
        self.count = 0.0

    def step(self, inputs):
        self.total = self.total + self.parameters["gain"] * inputs[0]
        self.count += 1.0
        return [self.total, self.count]


@pytest.fixture
def accumulate():
    bagel.register_extern("test_accumulate", Accumulate)
    yield "test_accumulate"
    bagel.unregister_extern("test_accumulate")


EXTERN_GRAPH = """\
nodes:
- {id: 1, type: INPUT, name: x}
- {id: 2, type: EXTERN, name: acc, extern_name: test_accumulate,
   extern_parameters: {gain: 2.0}}
- {id: 3, type: OUTPUT, name: total}
- {id: 4, type: OUTPUT, name: n}
edges:
- {fromNode: x, toNode: acc, toNodeInput: x, weight: 1}
- {fromNode: acc, fromNodeOutput: sum, toNode: total, weight: 1}
- {fromNode: acc, fromNodeOutput: count, toNode: n, weight: 1}
"""


@pytest.mark.parametrize("backend, batch", [("interpreter", None), ("compiled", None),
                                            ("interpreter", 2), ("compiled", 2)])
def test_extern_node_state_and_parameters(accumulate, backend, batch):
    g = bagel.Graph.from_yaml_string(EXTERN_GRAPH)
    node = g.node_by_name("acc")
    assert [p.name for p in node.inputs] == ["x"]
    assert [p.name for p in node.outputs] == ["sum", "count"]
    assert "acc.gain" in bagel.ParameterView(g).names
    ev = g.compile(batch=batch, backend=backend)
    outs = [np.asarray(ev.step([1.5])).reshape(-1, 2)[0].tolist() for _ in range(3)]
    assert outs == [[3.0, 1.0], [6.0, 2.0], [9.0, 3.0]]
    ev.reset()
    assert np.asarray(ev.step([1.0])).reshape(-1, 2)[0].tolist() == [2.0, 1.0]
    values = bagel.ParameterView(g).get()
    values[bagel.ParameterView(g).index("acc.gain")] = -1.0
    ev.set_parameters(values)
    assert np.asarray(ev.step([1.0])).reshape(-1, 2)[0].tolist() == [1.0, 2.0]
    assert bagel.Graph.from_yaml_string(g.to_yaml_string()) == g


def test_extern_registry_rules(accumulate):
    with pytest.raises(bagel.BagelError, match="registered already"):
        bagel.register_extern("test_accumulate", Accumulate)
    with pytest.raises(bagel.BagelError, match=r"unknown extern node 'test_acumulate' \(did you "
                                               r"mean 'test_accumulate'"):
        bagel.Graph.from_yaml_string(EXTERN_GRAPH.replace("test_accumulate", "test_acumulate"))
    with pytest.raises(bagel.BagelError, match=r"<string>:4: node 'acc' \(id 2\): unknown "
                                               r"parameter 'gian' \(did you mean 'gain'"):
        bagel.Graph.from_yaml_string(EXTERN_GRAPH.replace("gain:", "gian:"))

    class NoNames:
        step = reset = staticmethod(lambda *a: None)

    with pytest.raises(bagel.BagelError, match="input_names must be a tuple"):
        bagel.register_extern("test_broken", NoNames)
    assert "test_broken" not in bagel.registered_externs()
