"""YAML details: defaults, styles, number formats, search path, round trips, flatten names."""

from __future__ import annotations

import math

import numpy as np
import pytest
from graphgen import BAGEL_DATA

import bagel
from bagel.flattening import ORDER_NODE_NAME, flatten_with_names


def test_defaults_for_missing_keys():
    with pytest.warns(bagel.BagelWarning) as record:
        g = bagel.Graph.from_yaml_string("""\
nodes:
- {type: INPUT}
- {type: ATAN2, inputs: [{bias: 0.5}]}
- {id: 7, type: OUTPUT, outputCount: 1}
edges:
- {fromNodeId: 1, toNodeId: 2, toNodeInputIdx: 1}
- {fromNodeId: 2, toNodeId: 7}
""")
    messages = [str(w.message) for w in record]
    # a listed port's missing type and default: c_bagel reads uninitialised memory
    assert any(m.startswith("<string>:3: node 'node_2' (id 2): input port 0 gives no 'type' or "
                            "'default'") and "not portable" in m for m in messages)
    # a missing weight is c_bagel's 0.0, warned once per file with the first place
    assert any(m.startswith("<string>:6: edge 0 ('node_1' -> 'node_2'): no 'weight' (1 more in "
                            "this file)") for m in messages)
    x, f, y = g.nodes
    assert (x.id, x.name, f.id, f.name, y.name) == (1, "node_1", 2, "node_2", "node_7")
    assert [p.name for p in f.inputs] == ["in_00000", "in2"]  # listed, then c_bagel default
    assert (f.inputs[0].merge, f.inputs[0].bias, f.inputs[0].default) == ("SUM", 0.5, 0.0)
    assert g.edges[0].weight == 0.0 and g.edges[0].from_output == 0
    assert g.edges[0].ignore_for_sort is False
    assert y.extra == {"outputCount": 1}


def test_single_mapping_instead_of_list_and_mixed_edge_styles():
    g = bagel.Graph.from_yaml_string("""\
nodes:
- {id: 4, type: INPUT, name: a}
- {id: 5, type: PIPE, name: p, inputs: {name: value, type: MAX, bias: -1, default: 0}}
- {id: 6, type: OUTPUT, name: y}
edges:
- {fromNodeId: 4, fromNodeOutput: out1, toNode: p, toNodeInputIdx: 0, weight: 2}
- {fromNode: p, fromNodeOutputIdx: 0, toNodeId: 6, toNodeInput: in1, weight: 1}
""")
    assert g.node(5).inputs[0].name == "value"
    assert g.compile().step([3.0]).tolist() == [6.0]
    assert g.compile().step([-3.0]).tolist() == [-1.0]


def test_numbers_round_trip_exactly():
    g = bagel.Graph.from_yaml_string("""\
nodes:
- {id: 1, type: INPUT, name: x, inputs: [{type: SUM, bias: inf, default: -inf}]}
- {id: 2, type: OUTPUT, name: y, inputs: [{type: SUM, bias: nan, default: 1e-300}]}
edges:
- {fromNodeId: 1, toNodeId: 2, weight: 0.1}
""")
    text = g.to_yaml_string()
    assert "bias: inf" in text and "default: -inf" in text and "bias: nan" in text
    again = bagel.Graph.from_yaml_string(text)
    assert math.isinf(again.node(1).inputs[0].bias) and math.isnan(again.node(2).inputs[0].bias)
    assert again.node(2).inputs[0].default == 1e-300 and again.edges[0].weight == 0.1
    assert again.to_yaml_string() == text


def test_saved_file_is_explicit_and_quotes_special_names(tmp_path):
    g = bagel.Graph()
    x = g.add_node("INPUT", "x: 1")
    t = g.add_node(">0", "branch")
    g.add_edge(x.id, 0, t.id, 0, 0.5)
    path = tmp_path / "g.yml"
    bagel.save_graph(g, path)
    text = path.read_text()
    assert "type: \">0\"" in text and "name: \"x: 1\"" in text
    for key in ("idx:", "bias:", "default:", "weight:", "ignore_for_sort:"):
        assert key in text
    assert bagel.load_graph(path) == g
    assert not list(tmp_path.glob("*.tmp"))


def test_search_path_for_subgraph_files(tmp_path):
    (tmp_path / "top.yml").write_text((BAGEL_DATA / "two_counters.yml").read_text())
    with pytest.raises(bagel.BagelError, match="sub-graph file 'counter_child.yml' not found"):
        bagel.load_graph(tmp_path / "top.yml")
    g = bagel.load_graph(tmp_path / "top.yml", search_path=[BAGEL_DATA])
    assert g.node_by_name("a").subgraph.output_names == ["total", "echo"]
    # each SUBGRAPH node owns its own copy of the child
    assert g.node_by_name("a").subgraph is not g.node_by_name("b").subgraph


def test_copy_is_deep():
    g = bagel.load_graph(BAGEL_DATA / "two_counters.yml")
    c = g.copy()
    assert c == g
    c.node_by_name("a").subgraph.node_by_name("acc").inputs[0].bias = 3.0
    c.edges[0].weight = -1.0
    assert g.node_by_name("a").subgraph.node_by_name("acc").inputs[0].bias == 0.0
    assert g.edges[0].weight == 1.0 and c != g


def test_editing_helpers():
    g = bagel.Graph()
    x = g.add_node("INPUT", "x")
    s = g.add_node("SIN")
    y = g.add_node("OUTPUT", "y")
    assert s.name == "node_2" and [p.name for p in s.inputs] == ["in1"]
    e1 = g.add_edge(x.id, "out1", s.id, "in1", 2.0)
    g.add_edge(s.id, 0, y.id, 0)
    with pytest.raises(bagel.BagelError, match="no input port 'in9'"):
        g.add_edge(x.id, 0, s.id, "in9")
    with pytest.raises(bagel.BagelError, match="duplicate node name 'x'"):
        g.add_node("PIPE", "x")
    assert g.edges_into(s.id) == [e1] and g.edges_from(x.id) == [e1]
    assert g.compile().step([0.25]).tolist() == [math.sin(0.5)]
    removed = g.remove_node(s.id)
    assert len(removed) == 2 and g.edges == []
    bagel.validate(g)


def test_flatten_renames_parameters_and_keeps_declarations():
    g = bagel.load_graph(BAGEL_DATA / "two_counters.yml")
    flat, names = flatten_with_names(g)
    assert names["a/acc.in1.bias"] == "a/acc.in1.bias"
    assert names["b.u.bias"] == "b/u.u.bias"
    assert names["x.out1->b.u.weight"] == "x.out1->b/u.u.weight"
    assert set(flat.parameters) == {"a/acc.in1.bias", "b/acc.in1.bias"}
    assert flat.parameters["b/acc.in1.bias"].upper == 1.0
    view, flat_view = bagel.ParameterView(g), bagel.ParameterView(flat)
    values = dict(zip(view.names, view.get(), strict=True))
    flat_values = dict(zip(flat_view.names, flat_view.get(), strict=True))
    assert all(flat_values[names[k]] == v for k, v in values.items())
    assert ORDER_NODE_NAME not in [n.name for n in flat.nodes]  # every node has a same-step input
    xs = np.linspace(-1, 1, 6)[:, None]
    np.testing.assert_array_equal(flat.compile().run(xs), g.compile().run(xs))
