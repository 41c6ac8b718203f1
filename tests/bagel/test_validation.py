"""Every validation error: one line naming file, line and node or edge."""

from __future__ import annotations

import textwrap

import pytest
from graphgen import BAGEL_DATA

import bagel

GOOD_NODES = """\
nodes:
- {id: 1, type: INPUT, name: x}
- {id: 2, type: SIN, name: s}
- {id: 3, type: OUTPUT, name: y}
"""
GOOD_EDGES = """\
edges:
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0, weight: 1.0}
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 3, toNodeInputIdx: 0, weight: 1.0}
"""

CASES = [
    # (yaml text, expected message fragment)
    (GOOD_NODES.replace("SIN", "SINE") + GOOD_EDGES,
     r"^g\.yml:3: node 's' \(id 2\): unknown node type 'SINE' \(did you mean 'SIN'"),
    (GOOD_NODES + "- {id: 2, type: PIPE, name: t}\n" + GOOD_EDGES,
     r"^g\.yml:5: node 't' \(id 2\): duplicate node id 2"),
    (GOOD_NODES + "- {id: 4, type: PIPE, name: s}\n" + GOOD_EDGES,
     r"^g\.yml:5: node 's' \(id 4\): duplicate node name 's'"),
    (GOOD_NODES + GOOD_EDGES.replace("toNodeId: 3", "toNodeId: 9"),
     r"^g\.yml:7: edge 1: sink node id 9 does not exist"),
    (GOOD_NODES + GOOD_EDGES.replace("toNodeInputIdx: 0, weight: 1.0}\n- {fromNodeId: 2",
                                     "toNodeInputIdx: 1, weight: 1.0}\n- {fromNodeId: 2"),
     r"^g\.yml:6: edge 0 \('x' -> 's'\): input index 1 out of range: node 's' \(id 2\) has 1"),
    (GOOD_NODES + GOOD_EDGES.replace("weight: 1.0}\n- {fromNodeId: 2", "weight: abc}\n- {fromNodeId: 2"),
     r"^g\.yml:6: edge 0 \('x' -> 's'\): weight: expected a number, got 'abc'"),
    (GOOD_NODES + GOOD_EDGES.replace("weight: 1.0}\n- {fromNodeId: 2", "weight: .inf}\n- {fromNodeId: 2"),
     r"^g\.yml:6: edge 0 .*write 'inf' instead of '.inf'"),
    (GOOD_NODES.replace("name: s}", "name: s, inputs: [{type: SUM, bias: x1}]}") + GOOD_EDGES,
     r"^g\.yml:3: node 's' \(id 2\): input port 0: bias: expected a number, got 'x1'"),
    (GOOD_NODES.replace("name: s}", "name: s, inputs: [{type: SUMM}]}") + GOOD_EDGES,
     r"^g\.yml:3: node 's' \(id 2\): input port 0: unknown merge type 'SUMM' \(did you mean 'SUM'"),
    (GOOD_NODES.replace("name: s}", "name: s, inputs: [{type: SUM}, {type: SUM}]}") + GOOD_EDGES,
     r"^g\.yml:3: node 's' \(id 2\): lists 2 input ports, a SIN node has 1"),
    (GOOD_NODES + GOOD_EDGES.replace("{fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0",
                                     "{fromNode: x, fromNodeOutput: out1, toNode: s, toNodeInput: inl"),
     r"^g\.yml:6: edge 0 \('x' -> 's'\): node 's' \(id 2\) has no input port 'inl' \(did you mean 'in1'"),
    (GOOD_NODES + GOOD_EDGES.replace("{fromNodeId: 1,", "{fromNode: xx,"),
     r"^g\.yml:6: edge 0: source node 'xx' does not exist \(did you mean 'x'"),
    (GOOD_NODES + GOOD_EDGES.replace("toNodeId: 2,", "toNodeId: 1,"),
     r"^g\.yml:6: edge 0 \('x' -> 'x'\): invalid connection: an edge cannot end at INPUT node"),
    (GOOD_NODES + GOOD_EDGES.replace("ignore", "x") + "- {fromNodeId: 3, toNodeId: 2, weight: 1}\n",
     r"^g\.yml:8: edge 2 \('y' -> 's'\): invalid connection: an edge cannot start at OUTPUT"),
    (GOOD_NODES + "- {id: 4, type: EXTERN, name: e, extern_name: no_such_thing}\n" + GOOD_EDGES,
     r"^g\.yml:5: node 'e' \(id 4\): unknown extern node 'no_such_thing'"),
    (GOOD_NODES + "- {id: 4, type: SUBGRAPH, name: sub, subgraph_name: missing.yml}\n" + GOOD_EDGES,
     r"^g\.yml:5: node 'sub' \(id 4\): sub-graph file 'missing.yml' not found"),
    (GOOD_NODES + "- {id: 4, name: notype}\n" + GOOD_EDGES,
     r"^g\.yml:5: node 'notype' \(id 4\): missing node type"),
    (GOOD_NODES + GOOD_EDGES.replace("weight: 1.0}\n- {fromNodeId: 2",
                                     "weight: 1.0, ignore_for_sort: true}\n- {fromNodeId: 2"),
     r"^g\.yml:6: edge 0 .*ignore_for_sort: write 1 or 0 instead of 'true'"),
    (GOOD_NODES.replace("name: s}", "name: s, inputs: [{idx: 1, type: SUM}]}") + GOOD_EDGES,
     r"^g\.yml:3: node 's' \(id 2\): input port 0: idx is 1 but the entry is number 0"),
    (GOOD_NODES + GOOD_EDGES + "parameters:\n  s.in1.bais: {lower: 0, upper: 1}\n",
     r"^g\.yml:9: declared parameter 's\.in1\.bais' does not exist \(did you mean 's\.in1\.bias'"),
    (GOOD_NODES + GOOD_EDGES + "parameters:\n  s.in1.bias: {lower: 2, upper: 1}\n",
     r"^g\.yml:9: parameter 's\.in1\.bias': lower bound 2\.0 is above upper bound 1\.0"),
    ("nodes:\n- {id: 1, type: INPUT, name: x\n", r"^g\.yml:3: YAML syntax error"),
    ("nodes:\n  - id: 1\n   type: PIPE\n", r"^g\.yml:3: YAML syntax error"),
    ("- 1\n- 2\n", r"^g\.yml:1: a graph file must be a mapping"),
    ("edges: []\n", r"^g\.yml:1: graph file has no 'nodes:' section"),
    ("nodes:\n- {id: 1, id: 2, type: PIPE}\n", r"^g\.yml:2: duplicate key 'id' \(first at line 2\)"),
    ("nodes:\n- {id: -1, type: PIPE}\n", r"^g\.yml:2: node: id: expected a non-negative integer"),
    (GOOD_NODES + GOOD_EDGES.replace("{fromNodeId: 1,", "{fromNodeId: 1, fromNode: x,"),
     r"^g\.yml:6: edge 0: cannot have both 'fromNodeId' and 'fromNode'"),
]


@pytest.mark.parametrize("text, pattern", CASES)
def test_error_names_file_line_and_item(text, pattern, tmp_path):
    path = tmp_path / "g.yml"
    path.write_text(text)
    with pytest.raises(bagel.BagelError, match=pattern) as info:
        bagel.load_graph("g.yml")
    msg = str(info.value)
    assert "\n" not in msg


@pytest.fixture(autouse=True)
def _short_paths(tmp_path, monkeypatch):
    # messages show the path as given; run from the folder so that it is just "g.yml"
    monkeypatch.chdir(tmp_path)


@pytest.mark.parametrize("name, pattern", [
    ("self_include.yml", r"self_include\.yml:2: node 'me' \(id 1\): sub-graph file includes "
                         r"itself \(self_include\.yml -> self_include\.yml\)"),
    ("include_a.yml", r"include_\w\.yml:2: node '\w' \(id 1\): sub-graph file includes itself "
                      r"\(include_a\.yml -> include_b\.yml -> include_a\.yml\)"),
])
def test_recursive_subgraph_file_is_an_error(name, pattern):
    with pytest.raises(bagel.BagelError, match=pattern):
        bagel.load_graph(BAGEL_DATA / name)


def test_string_source_name_in_message():
    text = textwrap.dedent("""\
        nodes:
        - {id: 1, type: COSS, name: c}
        """)
    with pytest.raises(bagel.BagelError, match=r"^<string>:2: node 'c' \(id 1\): unknown node "
                                               r"type 'COSS' \(did you mean 'COS'"):
        bagel.Graph.from_yaml_string(text)


def test_validate_in_memory_edits():
    graph = bagel.Graph.from_yaml_string(GOOD_NODES + GOOD_EDGES, source="mem.yml")
    graph.validate()
    graph.edges[0].to_input = 3
    with pytest.raises(bagel.BagelError, match=r"^mem\.yml:6: edge 0 \('x' -> 's'\): input index 3"):
        bagel.validate(graph)
    graph.edges[0].to_input = 0
    node = graph.add_node("PIPE", "p")
    node.inputs[0].bias = "0.5"
    with pytest.raises(bagel.BagelError, match=r"^mem\.yml: node 'p' \(id 4\): input port 'in1': "
                                               r"bias must be a number"):
        bagel.validate(graph)
    node.inputs[0].bias = 0.5
    graph.add_edge(4, 0, 2, "in1")
    bagel.validate(graph)
    graph.nodes.append(bagel.Node(7, "TAN", "p"))
    with pytest.raises(bagel.BagelError, match="a TAN node has 1 input port"):
        bagel.validate(graph)


def test_unknown_keys_are_kept_and_warned():
    text = GOOD_NODES.replace("name: s}", "name: s, colour: red}") + GOOD_EDGES + "layout: {a: 1}\n"
    with pytest.warns(bagel.BagelWarning) as record:
        graph = bagel.Graph.from_yaml_string(text)
    messages = [str(w.message) for w in record]
    assert any("<string>:3: node 's' (id 2): unknown key 'colour' kept" in m for m in messages)
    assert any("unknown top-level key 'layout' kept" in m for m in messages)
    assert graph.extra == {"layout": {"a": 1}}
    assert graph.node(2).extra == {"colour": "red"}
    with pytest.warns(bagel.BagelWarning, match="unknown (top-level )?key"):
        again = bagel.Graph.from_yaml_string(graph.to_yaml_string())
    assert again == graph
