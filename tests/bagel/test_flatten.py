"""Flattening keeps every delay: loops through sub-graphs, unordered nodes, input order."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from graphgen import BAGEL_DATA

import bagel
from bagel.flattening import ORDER_NODE_NAME

PARENT = """\
nodes:
- {id: 1, type: INPUT, name: x}
- {id: 2, type: INPUT, name: z}
- {id: 3, type: SUBGRAPH, name: S, subgraph_name: loop_child.yml,
   inputs: [{name: u, type: SUM, bias: 0.1, default: 0}]}
- {id: 4, type: SIN, name: f}
- {id: 5, type: PIPE, name: counter, inputs: [{name: in1, type: SUM, bias: 1.0, default: 0}]}
- {id: 6, type: OUTPUT, name: y}
- {id: 7, type: OUTPUT, name: c}
edges:
- {fromNodeId: 1, toNodeId: 3, weight: 1.0}
- {fromNodeId: 3, toNodeId: 3, weight: -0.5}
- {fromNodeId: 3, toNodeId: 4, weight: 1.0}
- {fromNodeId: 2, toNodeId: 4, weight: 0.3}
- {fromNodeId: 4, toNodeId: 6, weight: 1.0}
- {fromNodeId: 5, toNodeId: 5, weight: 1.0}
- {fromNodeId: 5, toNodeId: 7, weight: 1.0}
"""


def run_all(graph: bagel.Graph, xs: np.ndarray) -> np.ndarray:
    return graph.compile(backend="interpreter").run(xs)


def test_flat_graph_computes_the_same():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", bagel.BagelWarning)  # 'counter' has only a self-loop
        g = bagel.Graph.from_yaml_string(PARENT, base_dir=BAGEL_DATA)
        flat = bagel.flatten(g)
        xs = np.column_stack([np.linspace(-1, 1, 9), np.cos(np.arange(9))])
        ref = run_all(g, xs)
        np.testing.assert_array_equal(run_all(flat, xs), ref)
        np.testing.assert_allclose(flat.compile().run(xs), ref, rtol=1e-12, atol=1e-15)
        reloaded = bagel.Graph.from_yaml_string(flat.to_yaml_string())
        np.testing.assert_array_equal(run_all(reloaded, xs), ref)
    assert ref[:4, 1].tolist() == [1.0, 2.0, 3.0, 4.0]
    names = [n.name for n in flat.nodes]
    assert {"S/u", "S/A", "S/B", "S/out"} <= set(names)
    # 'counter' has no same-step input: an order node pins its place
    assert ORDER_NODE_NAME in names
    # the loop S.out -> S.u became a delay edge from S/out to S/u
    edges = {(flat.node(e.from_id).name, flat.node(e.to_id).name): k
             for k, e in enumerate(flat.edges)}
    assert edges[("S/out", "S/u")] in bagel.delay_edges(flat)
    assert edges[("S/B", "S/A")] in bagel.delay_edges(flat)
    assert edges[("S/u", "S/A")] not in bagel.delay_edges(flat)


def test_input_entering_late_keeps_the_order():
    # f reads S (expanded first) and then the INPUT z: z must enter c_bagel's relation list
    # before f, or the sweep sort would run f after nodes that follow it
    g = bagel.Graph.from_yaml_string(PARENT.replace("- {id: 5, type: PIPE", "- {id: 8, type: COS, "
                                                    "name: g}\n- {id: 5, type: PIPE")
                                     + "- {fromNodeId: 8, toNodeId: 4, weight: 0.7, "
                                       "ignore_for_sort: 1}\n- {fromNodeId: 4, toNodeId: 8, weight: 1}\n",
                                     base_dir=BAGEL_DATA)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", bagel.BagelWarning)
        flat = bagel.flatten(g)
        xs = np.column_stack([np.linspace(-2, 2, 7), np.linspace(1, -1, 7)])
        np.testing.assert_array_equal(run_all(flat, xs), run_all(g, xs))


def test_flatten_without_subgraphs_keeps_the_numbers():
    g = bagel.Graph.from_yaml_string("""\
nodes:
- {id: 1, type: INPUT, name: x}
- {id: 2, type: PIPE, name: A}
- {id: 3, type: PIPE, name: B}
- {id: 4, type: OUTPUT, name: y}
edges:
- {fromNodeId: 3, toNodeId: 2, weight: 1}
- {fromNodeId: 2, toNodeId: 3, weight: 1}
- {fromNodeId: 1, toNodeId: 2, weight: 1}
- {fromNodeId: 3, toNodeId: 4, weight: 1}
""")
    flat = bagel.flatten(g)
    xs = np.ones((4, 1))
    np.testing.assert_array_equal(run_all(flat, xs), run_all(g, xs))
    assert run_all(flat, xs)[:, 0].tolist() == [0.0, 1.0, 2.0, 3.0]


def test_flatten_rejects_ambiguous_names():
    g = bagel.load_graph(BAGEL_DATA / "two_counters.yml")
    g.parameters.clear()
    for _, node in g.iter_subgraphs():
        node.subgraph.parameters.clear()
    g.add_node("PIPE", "a/acc")
    with pytest.raises(bagel.BagelError, match="node name 'a/acc' would occur twice"):
        bagel.flatten(g)
