"""bolero_core GraphBehavior: a BAGEL graph as a bolero_core BlackBoxBehavior (and its
``ignore_inputs`` alias OpenLoopGraphBehavior)."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest

import bagel
from bolero_core.registry import make
from bolero_core.representation import BlackBoxBehavior, GraphBehavior, OpenLoopGraphBehavior

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = ROOT / "graphs" / "easy4_cpg.yml"

# y = w * x + b with a self-loop accumulator z += x: state, an input and declared parameters
SMALL = """
nodes:
- {id: 1, type: INPUT, name: x}
- {id: 2, type: PIPE, name: gain, inputs: [{name: in1, type: SUM, bias: 0.5, default: 0.0}]}
- {id: 3, type: PIPE, name: acc}
- {id: 4, type: OUTPUT, name: y}
- {id: 5, type: OUTPUT, name: z}
edges:
- {fromNodeId: 1, toNodeId: 2, weight: 2.0}
- {fromNodeId: 1, toNodeId: 3, weight: 1.0}
- {fromNodeId: 3, toNodeId: 3, weight: 1.0}
- {fromNodeId: 2, toNodeId: 4, weight: 1.0}
- {fromNodeId: 3, toNodeId: 5, weight: 1.0}
parameters:
  gain.in1.bias: {lower: -1.0, upper: 1.0, description: offset}
  "x.out1->gain.in1.weight": {lower: 0.0, upper: 5.0, description: gain}
"""


@pytest.fixture
def small() -> bagel.Graph:
    return bagel.Graph.from_yaml_string(SMALL)


def _episode(beh, xs):
    beh.reset()
    out = np.empty((len(xs), len(beh.output_names)))
    for t, x in enumerate(xs):
        beh.set_inputs(np.atleast_1d(x))
        beh.step()
        beh.get_outputs(out[t])
    return out


def test_is_a_black_box_behavior_with_the_declared_parameters(small):
    beh = GraphBehavior(small)
    assert isinstance(beh, BlackBoxBehavior)
    beh.init(1, 2)
    assert beh.parameter_names == ["gain.in1.bias", "x.out1->gain.in1.weight"]
    assert beh.get_n_params() == 2
    np.testing.assert_array_equal(beh.get_params(), [0.5, 2.0])
    np.testing.assert_array_equal(beh.lower, [-1.0, 0.0])
    with pytest.raises(bagel.BagelError, match="1 inputs"):
        beh.init(3, 2)


def test_get_set_params_round_trip_and_bounds(small):
    beh = GraphBehavior(small)
    beh.set_params(np.array([-0.25, 4.0]))
    np.testing.assert_array_equal(beh.get_params(), [-0.25, 4.0])
    with pytest.raises(bagel.BagelError, match="outside its bounds"):
        beh.set_params(np.array([0.0, 9.0]))
    with pytest.raises(bagel.BagelError, match="shape"):
        beh.set_params(np.zeros(3))
    clipped = GraphBehavior(small, clip=True)
    clipped.set_params(np.array([3.0, -1.0]))
    np.testing.assert_array_equal(clipped.get_params(), [1.0, 0.0])


def test_stepping_equals_the_graphs_own_evaluation(small):
    beh = GraphBehavior(small)
    beh.set_params(np.array([0.1, 3.0]))
    xs = np.linspace(-1, 1, 9)
    ref = beh.graph.compile()
    expected = ref.run(xs[:, None])
    np.testing.assert_array_equal(_episode(beh, xs), expected)
    np.testing.assert_allclose(expected[:, 0], 3.0 * xs + 0.1)
    np.testing.assert_allclose(expected[:, 1], np.cumsum(xs))
    # reset clears the accumulator
    np.testing.assert_array_equal(_episode(beh, xs), expected)


def test_all_parameters_option(small):
    beh = GraphBehavior(small, parameters="all")
    assert beh.get_n_params() == len(bagel.ParameterView(small))
    assert np.isinf(beh.upper).any()
    with pytest.raises(bagel.BagelError, match="parameters must be one of"):
        GraphBehavior(small, parameters="some")


def test_graph_without_declarations_needs_all():
    g = bagel.Graph.from_yaml_string(SMALL.split("parameters:")[0])
    with pytest.raises(bagel.BagelError, match="parameters='all'"):
        GraphBehavior(g)


def test_meta_parameters_set_named_graph_parameters(small):
    beh = GraphBehavior(small)
    beh.set_meta_parameters(["gain.in1.bias"], [-0.5])
    np.testing.assert_array_equal(beh.get_params(), [-0.5, 2.0])
    beh.reset()
    beh.set_inputs(np.array([1.0]))
    beh.step()
    out = np.zeros(2)
    beh.get_outputs(out)
    assert out[0] == 1.5
    # a parameter outside the vector (the accumulator's bias) reaches the evaluator too
    beh.set_meta_parameters(["acc.in1.bias"], [10.0])
    assert beh.get_n_params() == 2
    beh.set_inputs(np.array([1.0]))
    beh.step()
    beh.get_outputs(out)
    assert out[1] == 11.0


def test_default_cpg_as_behavior_and_pickle():
    beh = GraphBehavior(DEFAULT)
    beh.init(0, 16)
    p = beh.get_params()
    p[0] = 1.0  # frequency
    beh.set_params(p)
    first = _episode(beh, np.zeros((50, 0)))
    clone = pickle.loads(pickle.dumps(beh))
    np.testing.assert_array_equal(clone.get_params(), p)
    np.testing.assert_array_equal(_episode(clone, np.zeros((50, 0))), first)
    ref = bagel.load_graph(DEFAULT)
    view = bagel.ParameterView(ref, declared_only=True)
    view.set(p)
    np.testing.assert_array_equal(first, ref.compile().run(np.zeros((50, 0))))


def test_default_construction_is_an_empty_graph_that_follows_the_protocol():
    # BOLeRo's conformance checks build every behaviour without arguments and step it
    # with no inputs and no outputs
    for cls in (GraphBehavior, OpenLoopGraphBehavior):
        beh = cls()
        beh.init(0, 0)
        beh.set_meta_parameters([], [])
        assert beh.can_step()
        beh.set_inputs(np.array([]))
        beh.step()
        beh.get_outputs(np.array([]))
        assert beh.get_n_params() == 0
        assert beh.get_params().shape == (0,)
        clone = pickle.loads(pickle.dumps(beh))
        assert clone.output_names == [] and clone.input_names == []
    with pytest.raises(bagel.BagelError, match="16 actions, the graph has 0 outputs"):
        OpenLoopGraphBehavior().init(3, 16)


def test_ignore_inputs_accepts_any_observation_and_ignores_it():
    beh = GraphBehavior(DEFAULT, ignore_inputs=True)
    beh.init(53, 16)  # the locomotion environment's observations
    with pytest.raises(bagel.BagelError, match="takes 15 actions, the graph has 16 outputs"):
        beh.init(53, 15)
    rng = np.random.default_rng(0)
    beh.reset()
    out = np.empty((40, 16))
    for t in range(40):
        beh.set_inputs(rng.standard_normal(53))
        beh.step()
        beh.get_outputs(out[t])
    np.testing.assert_array_equal(out, bagel.load_graph(DEFAULT).compile().run(np.zeros((40, 0))))
    strict = GraphBehavior(DEFAULT)
    with pytest.raises(bagel.BagelError, match="53 outputs and 16 inputs"):
        strict.init(53, 16)


def test_ignore_inputs_refuses_a_graph_that_reads_inputs(small):
    with pytest.raises(bagel.BagelError, match="ignore_inputs=True needs a graph without "
                                               "inputs, but this one reads x"):
        GraphBehavior(small, ignore_inputs=True)
    with pytest.raises(bagel.BagelError, match="reads x"):
        OpenLoopGraphBehavior(small)


def test_open_loop_graph_behavior_is_graph_behavior_with_ignore_inputs_and_clip():
    alias = OpenLoopGraphBehavior(DEFAULT)
    assert isinstance(alias, GraphBehavior)
    assert alias.ignore_inputs and alias.clip and alias.parameters == "declared"
    plain = GraphBehavior(DEFAULT, ignore_inputs=True, clip=True)
    p = plain.get_params() + 10.0  # far outside the bounds: both clip
    alias.set_params(p)
    plain.set_params(p)
    np.testing.assert_array_equal(alias.get_params(), plain.get_params())
    np.testing.assert_array_equal(_episode(alias, np.zeros((30, 5))),
                                  _episode(plain, np.zeros((30, 5))))
    built = make("open_loop_graph_behavior", graph="easy4_cpg.yml")
    assert type(built) is OpenLoopGraphBehavior
    assert type(make("graph_behavior", graph="easy4_cpg.yml", ignore_inputs=True)) is GraphBehavior


def test_graph_files_are_found_next_to_the_config_then_as_given_then_shipped(tmp_path, small):
    (tmp_path / "mine.yml").write_text(SMALL)
    beh = GraphBehavior("mine.yml", config_dir=str(tmp_path))
    assert beh.parameter_names == GraphBehavior(small).parameter_names
    shipped = GraphBehavior("easy4_cpg.yml", config_dir=str(tmp_path))
    assert shipped.get_n_params() == GraphBehavior(DEFAULT).get_n_params()
    with pytest.raises(bagel.BagelError, match="nope.yml: no such graph file or shipped graph"):
        GraphBehavior("nope.yml", config_dir=str(tmp_path))


def test_inputs_by_name_from_a_named_observation_vector(small):
    b = GraphBehavior(small)
    b.set_input_names(["time", "x", "roll"])
    b.init(3, 2)
    with pytest.raises(bagel.BagelError, match="names 3 outputs"):
        b.init(1, 2)
    b.set_inputs(np.array([7.0, 1.5, -3.0]))  # x is the middle entry
    b.step()
    out = np.zeros(2)
    b.get_outputs(out)
    assert out[0] == pytest.approx(2.0 * 1.5 + 0.5)
    with pytest.raises(bagel.BagelError, match=r"shape \(3,\)"):
        b.set_inputs(np.zeros(1))
    restored = pickle.loads(pickle.dumps(b))  # the mapping survives a pickle
    restored.set_inputs(np.array([0.0, 1.0, 0.0]))
    with pytest.raises(bagel.BagelError, match="graph input 'x' is not among"):
        GraphBehavior(small).set_input_names(["time", "xx"])
