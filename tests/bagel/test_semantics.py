"""Node types, merges and their traps, hand-computed, on every evaluator."""

from __future__ import annotations

import math

import numpy as np
import pytest
from graphgen import BAGEL_DATA

import bagel

EVALUATORS = [("interpreter", None), ("compiled", None), ("interpreter", 3), ("compiled", 3)]


def evaluate(graph: bagel.Graph, inputs: list[float], steps: int = 1) -> list[list[float]]:
    """Outputs of ``steps`` steps on every evaluator; they must agree exactly or to 1e-12."""
    results = []
    for backend, batch in EVALUATORS:
        ev = graph.compile(batch=batch, backend=backend)
        rows = []
        for _ in range(steps):
            out = ev.step(inputs)
            if batch is not None:
                assert out.shape == (batch, len(graph.output_names))
                np.testing.assert_array_equal(out, np.repeat(out[:1], batch, axis=0))
                out = out[0]
            rows.append(out.tolist())
        results.append(np.array(rows))
    for other in results[1:]:
        np.testing.assert_allclose(other, results[0], rtol=1e-12, atol=0, equal_nan=True)
    return results[0].tolist()


def function_graph(node_type: str, n_in: int) -> bagel.Graph:
    g = bagel.Graph()
    ins = [g.add_node("INPUT", f"x{i}") for i in range(n_in)]
    f = g.add_node(node_type, "f")
    for port in f.inputs:
        port.merge, port.bias = "PRODUCT", 1.0
    out = g.add_node("OUTPUT", "y")
    for i, x in enumerate(ins):
        x.inputs[0].merge, x.inputs[0].bias = "PRODUCT", 1.0  # exact pass-through, keeps -0.0
        g.add_edge(x.id, 0, f.id, i)
    out.inputs[0].merge, out.inputs[0].bias = "PRODUCT", 1.0
    g.add_edge(f.id, 0, out.id, 0)
    return g


PI = math.pi
INF = math.inf
NAN = math.nan
FUNCTION_CASES = [
    ("PIPE", [2.5], 2.5),
    ("DIVIDE", [4.0], 0.25),
    ("DIVIDE", [0.0], INF),
    ("DIVIDE", [-0.0], -INF),
    ("DIVIDE", [INF], 0.0),
    ("SIN", [PI / 2], 1.0),
    ("SIN", [INF], NAN),
    ("COS", [0.0], 1.0),
    ("TAN", [PI / 4], math.tan(PI / 4)),
    ("TAN", [-INF], NAN),
    ("ASIN", [1.0], PI / 2),
    ("ASIN", [2.0], NAN),
    ("ACOS", [1.0], 0.0),
    ("ACOS", [-1.5], NAN),
    ("TANH", [0.5], math.tanh(0.5)),
    ("TANH", [INF], 1.0),
    ("ABS", [-3.0], 3.0),
    ("SQRT", [4.0], 2.0),
    ("SQRT", [-1.0], NAN),
    ("FSIGMOID", [0.0], 0.5),
    ("FSIGMOID", [1.0], 1.0 / (1.0 + math.exp(-4.924273))),
    ("FSIGMOID", [-200.0], 0.0),  # exp overflows to inf in C
    ("FSIGMOID", [NAN], NAN),
    ("ATAN2", [1.0, -1.0], 3 * PI / 4),
    ("ATAN2", [0.0, 0.0], 0.0),
    ("POW", [2.0, 10.0], 1024.0),
    ("POW", [-8.0, 1.0 / 3.0], NAN),
    ("POW", [0.0, -1.0], INF),
    ("POW", [10.0, 400.0], INF),
    ("POW", [NAN, 0.0], 1.0),
    ("MOD", [7.0, 3.0], 1.0),
    ("MOD", [-7.0, 3.0], -1.0),  # C fmod: sign of the dividend
    ("MOD", [7.5, -2.0], 1.5),
    ("MOD", [5.0, 0.0], NAN),
    ("MOD", [INF, 1.0], NAN),
    (">0", [1.0, 10.0, 20.0], 10.0),
    (">0", [0.0, 10.0, 20.0], 20.0),
    (">0", [NAN, 10.0, 20.0], 20.0),
    ("==0", [1e-7, 10.0, 20.0], 10.0),
    ("==0", [-5e-7, 10.0, 20.0], 10.0),
    ("==0", [1e-5, 10.0, 20.0], 20.0),
    ("==0", [NAN, 10.0, 20.0], 20.0),
]


@pytest.mark.parametrize("node_type, inputs, expected", FUNCTION_CASES)
def test_function_nodes(node_type, inputs, expected):
    (out,), = evaluate(function_graph(node_type, len(inputs)), inputs)
    if math.isnan(expected):
        assert math.isnan(out)
    else:
        assert out == pytest.approx(expected, rel=1e-15, abs=0)
        assert math.copysign(1.0, out) == math.copysign(1.0, expected)


def merge_graph(merge: str, bias: float, default: float, weights: list[float]) -> bagel.Graph:
    g = bagel.Graph()
    ins = [g.add_node("INPUT", f"x{i}") for i in range(len(weights))]
    p = g.add_node("PIPE", "p", inputs=[bagel.InputPort("in1", merge, bias, default)])
    out = g.add_node("OUTPUT", "y")
    for x, w in zip(ins, weights, strict=True):
        g.add_edge(x.id, 0, p.id, 0, weight=w)
    g.add_edge(p.id, 0, out.id, 0)
    return g


MERGE_CASES = [
    # merge, bias, default, weights, inputs, expected
    ("SUM", 0.5, 7.0, [0.5, 2.0], [2.0, -3.0], -4.5),
    ("SUM", 0.5, 7.0, [], [], 7.5),
    ("SUM", 0.5, 7.0, [1.0], [0.0], 0.5),  # default only for a port without edges
    ("SUM", 0.0, 0.0, [1.0, 1.0], [INF, -INF], NAN),
    ("WEIGHTED_SUM", 0.5, 7.0, [0.5, 2.0], [2.0, -3.0], -1.5),
    ("WEIGHTED_SUM", 0.5, 7.0, [], [], 7.5),
    ("WEIGHTED_SUM", 0.5, 7.0, [0.0, 1e-7], [2.0, 3.0], 0.5),  # sum |w| <= 1e-6: just bias
    ("PRODUCT", 0.5, 7.0, [0.5, 2.0], [2.0, -3.0], -3.0),
    ("PRODUCT", 0.5, 7.0, [], [], 3.5),
    ("PRODUCT", 0.0, 7.0, [1.0, 1.0], [2.0, 3.0], 0.0),  # trap: bias 0 gives 0
    ("PRODUCT", 0.0, 7.0, [1.0], [INF], NAN),
    ("MIN", 0.5, 7.0, [0.5, 2.0], [2.0, -3.0], -6.0),
    ("MIN", 0.5, 7.0, [], [], 0.5),
    ("MIN", -10.0, 7.0, [1.0, 1.0], [2.0, 3.0], -10.0),  # trap: bias is the first comparand
    ("MIN", 0.5, 7.0, [1.0, 1.0], [NAN, -3.0], -3.0),  # a NaN edge never wins
    ("MIN", NAN, 7.0, [1.0], [-3.0], NAN),  # a NaN bias stays
    ("MAX", 0.5, 7.0, [0.5, 2.0], [2.0, -3.0], 1.0),
    ("MAX", 0.5, 7.0, [], [], 7.0),
    ("MAX", 10.0, 7.0, [1.0], [2.0], 10.0),
    ("MEDIAN", 0.5, 7.0, [0.5, 2.0], [2.0, -3.0], -2.0),
    ("MEDIAN", 0.5, 7.0, [1.0, 1.0, 1.0], [1.0, -6.0, 4.0], 1.5),
    ("MEDIAN", 0.5, 7.0, [1.0, 1.0, 1.0, 1.0], [1.0, -6.0, 4.0, 3.0], 2.5),
    ("MEDIAN", 0.5, 7.0, [], [], 7.5),
    ("MEAN", 0.5, 7.0, [0.5, 2.0], [2.0, -3.0], -2.0),
    ("MEAN", 0.5, 7.0, [], [], 7.5),
    ("NORM", 0.5, 7.0, [0.5, 2.0], [2.0, -3.0], math.sqrt(37.25)),
    ("NORM", 0.5, 7.0, [], [], math.sqrt(49.25)),
    ("NORM", 0.0, 7.0, [1.0], [-INF], INF),
]


@pytest.mark.parametrize("merge, bias, default, weights, inputs, expected", MERGE_CASES)
def test_merges(merge, bias, default, weights, inputs, expected):
    (out,), = evaluate(merge_graph(merge, bias, default, weights), inputs)
    if math.isnan(expected):
        assert math.isnan(out)
    else:
        assert out == pytest.approx(expected, rel=1e-15, abs=0)


def test_input_node_merge_applies_to_the_external_value():
    g = function_graph("PIPE", 1)
    g.node_by_name("x0").inputs[0] = bagel.InputPort("in1", "SUM", 0.25, 99.0)
    assert evaluate(g, [2.0]) == [[2.25]]


def test_nan_propagates_through_a_chain_and_out():
    g = bagel.Graph.from_yaml_string("""\
nodes:
- {id: 1, type: INPUT, name: x}
- {id: 2, type: SQRT, name: root}
- {id: 3, type: SIN, name: s}
- {id: 4, type: OUTPUT, name: y}
- {id: 5, type: OUTPUT, name: z}
edges:
- {fromNodeId: 1, toNodeId: 2, weight: 1.0}
- {fromNodeId: 2, toNodeId: 3, weight: 1.0}
- {fromNodeId: 3, toNodeId: 4, weight: 1.0}
- {fromNodeId: 1, toNodeId: 5, weight: 2.0}
""")
    (y, z), = evaluate(g, [-4.0])
    assert math.isnan(y) and z == -8.0
    (y, z), = evaluate(g, [4.0])
    assert y == pytest.approx(math.sin(2.0)) and z == 8.0


def two_node_loop(order: list[int]) -> bagel.Graph:
    edges = [(1, 2), (2, 3), (3, 2), (3, 4)]  # x -> A, A -> B, B -> A, B -> y
    text = ["nodes:", "- {id: 1, type: INPUT, name: x}", "- {id: 2, type: PIPE, name: A}",
            "- {id: 3, type: PIPE, name: B}", "- {id: 4, type: OUTPUT, name: y}", "edges:"]
    for k in order:
        a, b = edges[k]
        text.append(f"- {{fromNodeId: {a}, toNodeId: {b}, weight: 1.0}}")
    return bagel.Graph.from_yaml_string("\n".join(text) + "\n")


def test_two_node_loop_delay_moves_with_edge_order():
    g1 = two_node_loop([0, 1, 2, 3])
    assert bagel.delay_edges(g1) == [2]  # B -> A is the delay
    assert [n.name for n in bagel.evaluation_order(g1)] == ["A", "B"]
    assert evaluate(g1, [1.0], steps=3) == [[1.0], [2.0], [3.0]]
    g2 = two_node_loop([2, 1, 0, 3])  # B -> A, A -> B, x -> A, B -> y
    assert bagel.delay_edges(g2) == [1]  # now A -> B is the delay
    assert [n.name for n in bagel.evaluation_order(g2)] == ["B", "A"]
    assert evaluate(g2, [1.0], steps=3) == [[0.0], [1.0], [2.0]]


def test_dfs_visits_successors_in_reverse_edge_order():
    # c_bagel prepends successors, so A's later edge (A -> C) is followed first and the
    # cycle B <-> C is cut at B -> C (edge 3), not at C -> B (edge 4)
    g = bagel.Graph.from_yaml_string("""\
nodes:
- {id: 1, type: INPUT, name: x}
- {id: 2, type: PIPE, name: A}
- {id: 3, type: PIPE, name: B}
- {id: 4, type: PIPE, name: C}
- {id: 5, type: OUTPUT, name: y}
edges:
- {fromNodeId: 1, toNodeId: 2, weight: 1}
- {fromNodeId: 2, toNodeId: 3, weight: 1}
- {fromNodeId: 2, toNodeId: 4, weight: 1}
- {fromNodeId: 3, toNodeId: 4, weight: 1}
- {fromNodeId: 4, toNodeId: 3, weight: 1}
- {fromNodeId: 3, toNodeId: 5, weight: 1}
""")
    assert bagel.delay_edges(g) == [3]
    assert [n.name for n in bagel.evaluation_order(g)] == ["A", "C", "B"]
    # B = A + C, C = A + B(previous): with x = 1: C=1, B=2; C=3, B=4; C=5, B=6
    assert evaluate(g, [1.0], steps=3) == [[2.0], [4.0], [6.0]]


def test_self_loops_and_ignored_edges_are_delays():
    g = bagel.Graph.from_yaml_string("""\
nodes:
- {id: 1, type: INPUT, name: x}
- {id: 2, type: PIPE, name: acc}
- {id: 3, type: PIPE, name: late}
- {id: 4, type: OUTPUT, name: y}
edges:
- {fromNodeId: 1, toNodeId: 2, weight: 1}
- {fromNodeId: 2, toNodeId: 2, weight: 1}
- {fromNodeId: 3, toNodeId: 2, ignore_for_sort: 1, weight: 1}
- {fromNodeId: 2, toNodeId: 3, weight: 1}
- {fromNodeId: 3, toNodeId: 4, weight: 1}
""")
    assert bagel.delay_edges(g) == [1, 2]
    # acc = x + acc' + late'; late = acc
    assert evaluate(g, [1.0], steps=3) == [[1.0], [3.0], [7.0]]


def test_subgraph_path_runs_within_the_parent_step():
    # b_echo = 2x + 0.5 the same step: a path from child input to child output has no delay
    g = bagel.load_graph(BAGEL_DATA / "two_counters.yml")
    assert evaluate(g, [1.0], steps=2) == [[1.0, 2.5, 2.5], [2.0, 5.0, 2.5]]
    assert evaluate(g, [3.0])[0][2] == 6.5
