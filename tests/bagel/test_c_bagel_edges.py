"""c_bagel at the edges: what the real c_bagel does with each corner case, pinned.

Every expected number here was measured with DFKI's c_bagel (github.com/dfki-ric/c_bagel,
commit 58febdb, built with gcc and libyaml 0.2.5), feeding each INPUT node through one
external edge of weight 1, as bagel does. Where c_bagel crashes or reads something else
than the file says, bagel rejects the file or flags it; the comment says what c_bagel did.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import bagel
from bagel.portability import c_bagel_problems

EVALUATORS = [("interpreter", None), ("compiled", None), ("interpreter", 3), ("compiled", 3)]


def outputs(graph: bagel.Graph, xs) -> list[np.ndarray]:
    """Outputs of every evaluator (step by step) and of compiled runs, shape (steps, n_out)."""
    xs = np.asarray(xs, dtype=float)
    results = []
    for backend, batch in EVALUATORS:
        ev = graph.compile(batch=batch, backend=backend)
        rows = [ev.step(x if batch is None else np.repeat(x[None], batch, 0)) for x in xs]
        results.append(np.array([r if batch is None else r[1] for r in rows]))
    results.append(graph.compile().run(xs))
    results.append(graph.compile(batch=2).run(xs)[:, 1])
    return results


def assert_bits(results: list[np.ndarray], expected: list[list[float]]) -> None:
    """Every result equals ``expected`` bit for bit (NaN matches NaN, -0.0 only -0.0)."""
    want = np.array(expected, dtype=float)
    for got in results:
        assert got.shape == want.shape
        for a, b in zip(got.ravel().tolist(), want.ravel().tolist(), strict=True):
            assert (math.isnan(a) and math.isnan(b)) or a.hex() == b.hex(), (got, want)


def load(text: str, tmp_path=None, name: str = "g.yml") -> bagel.Graph:
    if tmp_path is None:
        return bagel.Graph.from_yaml_string(text)
    (tmp_path / name).write_text(text)
    return bagel.load_graph(tmp_path / name)


LOOP_NO_WEIGHTS = """\
nodes:
- {name: x, type: INPUT}
- {name: a, type: PIPE}
- {name: b, type: PIPE}
- {name: y, type: OUTPUT}
edges:
- {fromNode: x, toNode: a}
- {fromNode: a, toNode: b}
- {fromNode: b, toNode: a}
- {fromNode: b, toNode: y}
"""


def test_missing_weight_is_zero_as_in_c_bagel_and_warned():
    # c_bagel zero-fills its edge records: this loop outputs 0, 0, 0 for the input 1, 1, 1
    with pytest.warns(bagel.BagelWarning, match=r"^<string>:7: edge 0 \('x' -> 'a'\): no "
                                                r"'weight' \(3 more in this file\); c_bagel "
                                                r"reads a missing weight as 0\.0"):
        g = load(LOOP_NO_WEIGHTS)
    assert [e.weight for e in g.edges] == [0.0] * 4
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", bagel.BagelWarning)
        assert_bits(outputs(g, [[1.0]] * 3), [[0.0], [0.0], [0.0]])


def test_listed_port_without_bias_default_or_type_is_not_portable():
    # c_bagel leaves these fields of its stack record uninitialised: the numbers are garbage
    text = ("nodes:\n- {id: 1, name: x, type: INPUT}\n"
            "- {id: 2, name: p, type: PIPE, inputs: [{name: in1, type: SUM}]}\n"
            "- {id: 3, name: y, type: OUTPUT}\n"
            "edges:\n- {fromNodeId: 1, toNodeId: 2, weight: 1}\n"
            "- {fromNodeId: 2, toNodeId: 3, weight: 1}\n")
    with pytest.warns(bagel.BagelWarning, match=r"^<string>:3: node 'p' \(id 2\): input port 0 "
                                                r"gives no 'bias' or 'default'.*not portable"):
        load(text)


def test_node_reached_only_through_ignored_edges_is_never_evaluated():
    # c_bagel evaluates only the nodes of its sorted relation list; 'lonely' (bias 2, a
    # self-loop) is in none, so its output stays 0: y = 1, 1, 1 for x = 1, 1, 1
    text = """\
nodes:
- {id: 1, type: INPUT, name: x}
- {id: 2, type: PIPE, name: lonely, inputs: [{name: in1, type: SUM, bias: 2.0, default: 0}]}
- {id: 3, type: OUTPUT, name: y}
edges:
- {fromNodeId: 1, toNodeId: 3, weight: 1}
- {fromNodeId: 2, toNodeId: 3, weight: 1, ignore_for_sort: 1}
- {fromNodeId: 2, toNodeId: 2, weight: 1}
"""
    g = load(text)
    with pytest.warns(bagel.BagelWarning, match=r"node 'lonely' .*never evaluated"):
        assert bagel.evaluation_order(g) == []
    assert [n.name for n in bagel.unevaluated_nodes(g)] == ["lonely"]
    assert bagel.delay_edges(g) == []  # its edges carry nothing
    with pytest.warns(bagel.BagelWarning, match="never evaluated"):
        results = outputs(g, [[1.0]] * 3)
    assert_bits(results, [[1.0], [1.0], [1.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", bagel.BagelWarning)
        flat = bagel.flatten(g)
        assert_bits(outputs(flat, [[1.0]] * 3), [[1.0], [1.0], [1.0]])


def _median_graph(w_a: float, w_b: float) -> str:
    return f"""\
nodes:
- {{id: 1, type: INPUT, name: a}}
- {{id: 2, type: INPUT, name: b}}
- {{id: 3, type: PIPE, name: m, inputs: [{{name: in1, type: MEDIAN, bias: -0.0, default: 0}}]}}
- {{id: 4, type: DIVIDE, name: r, inputs: [{{name: in1, type: SUM, bias: -0.0, default: 0}}]}}
- {{id: 5, type: OUTPUT, name: med, inputs: [{{name: in1, type: SUM, bias: -0.0, default: 0}}]}}
- {{id: 6, type: OUTPUT, name: inv}}
edges:
- {{fromNode: a, toNode: m, weight: {w_a}}}
- {{fromNode: b, toNode: m, weight: {w_b}}}
- {{fromNode: m, toNode: r, weight: 1}}
- {{fromNode: m, toNode: med, weight: 1}}
- {{fromNode: r, toNode: inv, weight: 1}}
"""


@pytest.mark.parametrize("w_a, w_b, inv", [
    (1, 1, math.inf),      # median(+0, +0) = +0
    (1, -1, math.inf),     # median(+0, -0) = +0 in c_bagel
    (-1, 1, -math.inf),    # median(-0, +0) = -0 in c_bagel (the mean of the sorted pair is +0)
    (-1, -1, -math.inf),   # median(-0, -0) = -0
])
def test_median_of_signed_zeros_has_c_bagels_sign(w_a, w_b, inv):
    g = load(_median_graph(w_a, w_b))
    med = math.copysign(0.0, inv)
    assert_bits(outputs(g, [[0.0, 0.0]]), [[med, inv]])


def test_median_with_a_nan_is_nan_a_documented_difference():
    # c_bagel's quickselect: median(0, nan) = 0 with the edges in this order (and nan with
    # them swapped); bagel's median of values with a NaN is NaN, whatever the order
    g = load(_median_graph(1, 1))
    assert_bits(outputs(g, [[0.0, math.nan], [math.nan, 0.0], [1.0, math.nan]]),
                [[math.nan, math.nan]] * 3)
    (problem,) = c_bagel_problems(g)
    assert not problem.fatal and "MEDIAN" in problem.text and problem.text.startswith("<string>:")


def test_node_id_zero_is_rejected(tmp_path):
    # c_bagel stops evaluating at the first id 0 of its sorted list, silently: with
    # x -> first -> zero (id 0) -> after -> y it outputs 0 for x = 1 (first ran, nothing after)
    text = ("nodes:\n- {id: 1, type: INPUT, name: x}\n- {id: 5, type: PIPE, name: first}\n"
            "- {id: 0, type: PIPE, name: zero}\n- {id: 3, type: OUTPUT, name: y}\n"
            "edges:\n- {fromNodeId: 1, toNodeId: 5, weight: 1}\n"
            "- {fromNodeId: 5, toNodeId: 0, weight: 1}\n- {fromNodeId: 0, toNodeId: 3, weight: 1}\n")
    with pytest.raises(bagel.BagelError, match=r"g\.yml:4: node 'zero' \(id 0\): node id 0 is not "
                                               r"allowed: c_bagel stops evaluating"):
        load(text, tmp_path)
    g = bagel.Graph()
    with pytest.raises(bagel.BagelError, match="node id must be an integer from 1"):
        g.add_node("PIPE", "p", id=0)
        bagel.validate(g)


def test_names_longer_than_254_characters_are_rejected(tmp_path):
    # c_bagel keeps 254 characters: two nodes whose names agree that far become one name, the
    # edges to the second reach the first, and for x = 1 it outputs 3 where the file means 11
    n = "n" * 254
    text = (f"nodes:\n- {{id: 1, type: INPUT, name: x}}\n"
            f"- {{id: 2, type: PIPE, name: {n}a, inputs: [{{type: SUM, bias: 1, default: 0}}]}}\n"
            f"- {{id: 3, type: PIPE, name: {n}b, inputs: [{{type: SUM, bias: 10, default: 0}}]}}\n"
            f"- {{id: 4, type: OUTPUT, name: y}}\n")
    with pytest.raises(bagel.BagelError, match=r"g\.yml:3: node 'n{20,}'\.\.\. \(id 2\): node name "
                                               r"is 255 characters long; c_bagel keeps only 254"):
        load(text, tmp_path)
    g = bagel.Graph()
    g.add_node("PIPE", "p" * 255)
    with pytest.raises(bagel.BagelError, match="255 characters long"):
        bagel.validate(g)


CHILD = """\
nodes:
- {id: 1, type: INPUT, name: a}
- {id: 2, type: INPUT, name: b, inputs: [{name: second, type: SUM, bias: 0, default: 0}]}
- {id: 3, type: PIPE, name: s, inputs: [{name: in1, type: SUM, bias: 0, default: 0}]}
- {id: 4, type: OUTPUT, name: o}
edges:
- {fromNodeId: 1, toNodeId: 3, weight: 1}
- {fromNodeId: 2, toNodeId: 3, weight: 10}
- {fromNodeId: 3, toNodeId: 4, weight: 1}
"""


def _parent(port_a: str, port_b: str, out: str = "out1") -> str:
    return f"""\
nodes:
- {{id: 1, type: INPUT, name: x}}
- {{id: 2, type: SUBGRAPH, name: S, subgraph_name: child.yml}}
- {{id: 3, type: OUTPUT, name: y}}
edges:
- {{fromNode: x, toNode: S, toNodeInput: {port_a}, weight: 2}}
- {{fromNode: x, toNode: S, toNodeInput: {port_b}, weight: 1}}
- {{fromNode: S, fromNodeOutput: {out}, toNode: y, weight: 1}}
"""


@pytest.mark.parametrize("port_a, port_b", [("in1", "second"), ("a", "second"), ("in1", "b")])
def test_subgraph_ports_by_c_bagels_names_and_by_node_names(tmp_path, port_a, port_b):
    # c_bagel names a SUBGRAPH node's ports by the port names of the child's INPUT and OUTPUT
    # nodes ('in1', 'second', 'out1'): for x = 1 it outputs 2 * 1 + 10 * 1 = 12 with the
    # names ('in1', 'second'); bagel accepts the node names ('a', 'b', 'o') too
    (tmp_path / "child.yml").write_text(CHILD)
    if port_b == "b":
        # c_bagel cannot find 'b' and connects port 0 instead: it outputs 3, bagel 12
        with pytest.warns(bagel.BagelWarning, match=r"g\.yml:7: edge 1 \('x' -> 'S'\): node 'S' "
                                                    r"\(id 2\) has no input port 'b' in c_bagel"):
            g = load(_parent(port_a, port_b), tmp_path)
            problems = c_bagel_problems(tmp_path / "g.yml")
        assert [p.fatal for p in problems] == [True] and "connects port 0" in problems[0].text
    else:
        g = load(_parent(port_a, port_b, out="o" if port_a == "a" else "out1"), tmp_path)
        assert c_bagel_problems(tmp_path / "g.yml") == []
    assert_bits(outputs(g, [[1.0]]), [[12.0]])
    assert [p.name for p in g.node(2).inputs] == ["a", "b"]  # parameter names stay the same


def test_ambiguous_subgraph_port_name_is_an_error(tmp_path):
    # both INPUT nodes of this child have c_bagel's default port name 'in1': c_bagel takes
    # the first; bagel asks for the index or the node name
    (tmp_path / "child.yml").write_text(CHILD.replace(
        "inputs: [{name: second, type: SUM, bias: 0, default: 0}]", "inputs: []"))
    with pytest.raises(bagel.BagelError, match=r"g\.yml:6: edge 0 \('x' -> 'S'\): node 'S' \(id 2\): "
                                               r"input ports 0 and 1 are both called 'in1' in "
                                               r"c_bagel"):
        load(_parent("in1", "b"), tmp_path)


def test_misspelt_subgraph_port_in_the_inputs_list_is_an_error(tmp_path):
    # c_bagel renames the child's port to 'nope' (and then finds it: 2 for x = 1)
    (tmp_path / "child.yml").write_text(CHILD)
    text = _parent("in1", "second").replace(
        "subgraph_name: child.yml}", "subgraph_name: child.yml, "
        "inputs: [{name: nope, type: SUM, bias: 0, default: 0}]}")
    with pytest.raises(bagel.BagelError, match=r"g\.yml:3: node 'S' \(id 2\): input port 0 is "
                                               r"called 'nope', but input 0 of sub-graph "
                                               r"'child.yml' is 'a' or 'in1'"):
        load(text, tmp_path)
    ok = text.replace("name: nope", "name: in1")
    assert_bits(outputs(load(ok, tmp_path), [[1.0]]), [[12.0]])


@pytest.mark.parametrize("edge, message", [
    ("{fromNodeId: 2, toNodeId: 1, weight: 1}", "cannot end at INPUT node"),
    ("{fromNodeId: 3, toNodeId: 2, weight: 1}", "cannot start at OUTPUT node"),
    ("{fromNodeId: 1, toNodeId: 2, toNodeInputIdx: 5, weight: 1}", "input index 5 out of range"),
    ("{fromNodeId: 1, fromNodeOutputIdx: 3, toNodeId: 2, weight: 1}",
     "output index 3 out of range"),
    ("{fromNodeId: 9, toNodeId: 2, weight: 1}", "source node id 9 does not exist"),
    ("{fromNodeId: 1, toNodeId: 9, weight: 1}", "sink node id 9 does not exist"),
])
def test_edges_c_bagel_cannot_create_are_rejected(tmp_path, edge, message):
    # c_bagel fails to create each of these edges and then crashes (segmentation fault,
    # exit status 139) writing the edge's ignore_for_sort flag through a null pointer
    text = ("nodes:\n- {id: 1, type: INPUT, name: x}\n- {id: 2, type: PIPE, name: p}\n"
            "- {id: 3, type: OUTPUT, name: y}\nedges:\n- {fromNodeId: 1, toNodeId: 2, weight: 1}\n"
            f"- {{fromNodeId: 2, toNodeId: 3, weight: 1}}\n- {edge}\n")
    with pytest.raises(bagel.BagelError, match=rf"g\.yml:8: edge 2\b.*{message}"):
        load(text, tmp_path)


def test_more_than_256_edges_at_a_port_is_flagged():
    # c_bagel keeps 256 edges per port (its output for x = 1 is then 256); the 257th edge
    # fails to be created and c_bagel crashes as above
    lines = ["nodes:", "- {id: 1, type: INPUT, name: x}", "- {id: 2, type: PIPE, name: p}",
             "- {id: 3, type: OUTPUT, name: y}", "edges:"]
    g = load("\n".join(lines + ["- {fromNodeId: 1, toNodeId: 2, weight: 1}"] * 257
                       + ["- {fromNodeId: 2, toNodeId: 3, weight: 1}"]) + "\n")
    assert_bits(outputs(g, [[1.0]])[:2], [[257.0]])
    texts = [p.text for p in c_bagel_problems(g) if p.fatal]
    assert len(texts) == 2 and all("c_bagel keeps at most 256" in t for t in texts)
    g.edges.pop(0)
    assert c_bagel_problems(g) == []


def test_level_whose_only_sorted_edges_are_self_loops_is_flagged(tmp_path):
    # c_bagel's sort leaves a stale node count behind; a level whose relations are all
    # self-loops then walks a freed list: the parent below crashes c_bagel (status 139),
    # though the same child alone (the first level sorted) runs and outputs 0, 0
    (tmp_path / "child.yml").write_text(
        "nodes:\n- {id: 1, type: INPUT, name: u}\n"
        "- {id: 2, type: PIPE, name: acc, inputs: [{name: in1, type: SUM, bias: 1, default: 0}]}\n"
        "- {id: 3, type: OUTPUT, name: v}\nedges:\n- {fromNodeId: 2, toNodeId: 2, weight: 1}\n"
        "- {fromNodeId: 2, toNodeId: 3, weight: 1, ignore_for_sort: 1}\n")
    (tmp_path / "g.yml").write_text(
        "nodes:\n- {id: 1, type: INPUT, name: x}\n"
        "- {id: 2, type: SUBGRAPH, name: s, subgraph_name: child.yml}\n"
        "- {id: 3, type: OUTPUT, name: y}\nedges:\n- {fromNodeId: 1, toNodeId: 2, weight: 1}\n"
        "- {fromNodeId: 2, toNodeId: 3, weight: 1}\n")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", bagel.BagelWarning)
        g = bagel.load_graph(tmp_path / "g.yml")
        assert_bits(outputs(g, [[1.0], [1.0]]), [[0.0], [0.0]])
        (problem,) = c_bagel_problems(g)
    assert problem.fatal and "in sub-graph s: node 'acc' (id 2)" in problem.text
    assert "self-loops" in problem.text and "crashes" in problem.text
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", bagel.BagelWarning)
        (alone,) = c_bagel_problems(tmp_path / "child.yml")  # the first level c_bagel sorts
    assert not alone.fatal and "if it has sorted another graph before" in alone.text


def test_aliases_and_empty_port_mappings_are_flagged(tmp_path):
    # c_bagel's parser expects a scalar where the alias is, and a key in '{}': it stops
    # reading the file there (measured: the graph then outputs 0, or has no outputs)
    text = """\
nodes:
- {id: 1, type: INPUT, name: x}
- {id: 2, type: PIPE, name: p, inputs: [{}]}
- {id: 3, type: PIPE, name: q, inputs: []}
- {id: 4, type: OUTPUT, name: y}
edges:
- {fromNodeId: 1, toNodeId: 2, weight: &w 2}
- {fromNodeId: 2, toNodeId: 4, weight: *w}
"""
    (tmp_path / "g.yml").write_text(text)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", bagel.BagelWarning)
        texts = [p.text for p in c_bagel_problems(tmp_path / "g.yml")]
    assert any(t.startswith(f"{tmp_path / 'g.yml'}:8: YAML alias") for t in texts)
    assert any(":3: node 'p' (id 2): empty input port entry '{}'" in t for t in texts)
    assert any(":4: node 'q' (id 3): empty 'inputs' list" in t for t in texts)


def test_tanh_is_the_c_librarys_on_every_evaluator():
    # numpy's tanh differs from the C library's in the last bit for about a quarter of the
    # inputs; c_bagel's tanh(-1.996) is -0x1.ed6fd6a1cfd81p-1 (numpy: ...82p-1)
    text = ("nodes:\n- {id: 1, type: INPUT, name: x}\n"
            "- {id: 2, type: TANH, name: t, inputs: [{name: in1, type: SUM, bias: 0, default: 0}]}\n"
            "- {id: 3, type: OUTPUT, name: y}\nedges:\n- {fromNodeId: 1, toNodeId: 2, weight: 1}\n"
            "- {fromNodeId: 2, toNodeId: 3, weight: 1}\n")
    assert_bits(outputs(load(text), [[-1.996]]), [[float.fromhex("-0x1.ed6fd6a1cfd81p-1")]])


def test_subgraph_found_on_the_search_path_is_flagged(tmp_path):
    # c_bagel looks for a sub-graph file only next to the including file
    lib = tmp_path / "lib"
    lib.mkdir()
    (lib / "child.yml").write_text(CHILD)
    (tmp_path / "g.yml").write_text(_parent("in1", "second"))
    texts = [p.text for p in c_bagel_problems(tmp_path / "g.yml", search_path=[lib])]
    assert len(texts) == 1 and "c_bagel looks only next to the including file" in texts[0]
    assert texts[0].startswith(f"{tmp_path / 'g.yml'}:3: node 'S' (id 2): sub-graph file")


def test_shipped_graphs_export_cleanly():
    # the shipped CPG uses sub-graphs from the library (which c_bagel cannot find from the
    # file alone) but no MEDIAN, extern or other difference; its flat form has none at all
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", bagel.BagelWarning)
        path = bagel.io.default_search_path()[0] / "easy4_cpg.yml"
        problems = c_bagel_problems(path)
        assert problems and all("c_bagel looks only next to" in p.text for p in problems)
        assert c_bagel_problems(bagel.flatten(bagel.load_graph(path))) == []
