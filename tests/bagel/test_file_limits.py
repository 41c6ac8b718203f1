"""Sub-graph files stay in their folders, resource bombs stop at the documented limits, and
values that used to be accepted silently are errors naming the file, the line and the node."""

from __future__ import annotations

import os
import time

import pytest

import bagel
from bagel.limits import MAX_GRAPH_NODES, MAX_NODE_ID, MAX_SUBGRAPH_DEPTH

LEAF = ("nodes:\n- {id: 1, type: INPUT, name: x}\n- {id: 2, type: OUTPUT, name: y}\n"
        "edges:\n- {fromNodeId: 1, toNodeId: 2, weight: 1}\n")


def parent(sub: str) -> str:
    return ("nodes:\n- {id: 1, type: INPUT, name: x}\n"
            f"- {{id: 2, type: SUBGRAPH, name: s, subgraph_name: {sub!r}}}\n"
            "- {id: 3, type: OUTPUT, name: y}\n")


@pytest.mark.parametrize("sub", ["/etc/shadow", "../../etc/passwd", "/proc/self/environ",
                                 "../../etc/no_such_file_bagel", "/no/such/dir/x.yml"])
def test_subgraph_outside_the_allowed_folders_is_refused_alike(tmp_path, sub):
    work = tmp_path / "a" / "b"
    work.mkdir(parents=True)
    (work / "g.yml").write_text(parent(sub))
    with pytest.raises(bagel.BagelError) as info:
        bagel.load_graph(work / "g.yml")
    msg = str(info.value)
    # the same words whether or not the outside file exists: nothing is revealed
    assert msg == (f"{work / 'g.yml'}:3: node 's' (id 2): sub-graph file {sub!r} is outside the "
                   "allowed folders (the graph's own folder tree and the shipped graph library; "
                   "allow others with allowed_dirs=[...] or --allow-dir)")


def test_symbolic_link_out_of_the_tree_is_refused(tmp_path):
    outside, work = tmp_path / "outside", tmp_path / "work"
    outside.mkdir()
    work.mkdir()
    (outside / "leaf.yml").write_text(LEAF)
    os.symlink(outside / "leaf.yml", work / "leaf.yml")
    (work / "g.yml").write_text(parent("leaf.yml"))
    with pytest.raises(bagel.BagelError, match="is outside the allowed folders"):
        bagel.load_graph(work / "g.yml")
    g = bagel.load_graph(work / "g.yml", allowed_dirs=[outside])  # the explicit option
    assert g.node(2).subgraph.input_names == ["x"]


def test_allowed_folders_tree_search_path_and_library(tmp_path):
    (tmp_path / "lib").mkdir()
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "leaf.yml").write_text(LEAF)
    (tmp_path / "sub" / "up.yml").write_text(parent("../leaf2.yml"))  # inside the tree
    (tmp_path / "leaf2.yml").write_text(LEAF)
    (tmp_path / "g.yml").write_text(parent("sub/up.yml"))
    assert bagel.load_graph(tmp_path / "g.yml").node(2).subgraph.node(2).subgraph is not None
    other = tmp_path.parent / f"{tmp_path.name}_other"
    other.mkdir()
    (other / "far.yml").write_text(LEAF)
    (tmp_path / "g2.yml").write_text(parent("far.yml"))
    with pytest.raises(bagel.BagelError, match=r"'far\.yml' not found \(searched "):
        bagel.load_graph(tmp_path / "g2.yml")
    assert bagel.load_graph(tmp_path / "g2.yml", search_path=[other]).node(2).subgraph
    (tmp_path / "g3.yml").write_text(parent("pulse.yml"))  # the shipped library
    assert bagel.load_graph(tmp_path / "g3.yml").node(2).subgraph.input_names[0] == "phase"


def test_subgraph_name_of_5000_characters_and_unknown_user(tmp_path):
    (tmp_path / "g.yml").write_text(parent("x" * 5000 + ".yml"))
    with pytest.raises(bagel.BagelError, match=r"g\.yml:3: node 's' \(id 2\): sub-graph file name "
                                               r"is 5004 characters long; c_bagel keeps 254"):
        bagel.load_graph(tmp_path / "g.yml")
    (tmp_path / "g.yml").write_text(parent("~nosuchuser_bagel/x.yml"))
    with pytest.raises(bagel.BagelError, match=r"g\.yml:3: node 's' \(id 2\): sub-graph file "
                                               r"'~nosuchuser_bagel/x\.yml': cannot expand"):
        bagel.load_graph(tmp_path / "g.yml")


def test_fan_out_of_25_files_stops_at_the_node_limit(tmp_path):
    # file k holds two instances of file k+1: 2**25 nodes in all, 8 KB of files
    for k in range(25):
        text = LEAF if k == 24 else (
            "nodes:\n" + "".join(f"- {{id: {i}, type: SUBGRAPH, name: s{i}, subgraph_name: "
                                 f"f{k + 1}.yml}}\n" for i in (1, 2)))
        (tmp_path / f"f{k}.yml").write_text(text)
    start = time.perf_counter()
    with pytest.raises(bagel.BagelError, match=rf"f\d+\.yml:3: node 's2' \(id 2\): the graph "
                                               rf"expands to more than {MAX_GRAPH_NODES} nodes"):
        bagel.load_graph(tmp_path / "f0.yml")
    assert time.perf_counter() - start < 30.0


def test_deep_nesting_stops_at_the_depth_limit(tmp_path):
    for k in range(400):
        text = (f"nodes:\n- {{id: 1, type: SUBGRAPH, name: s, subgraph_name: n{k + 1}.yml}}\n"
                if k < 399 else LEAF)
        (tmp_path / f"n{k}.yml").write_text(text)
    with pytest.raises(bagel.BagelError, match=rf"n{MAX_SUBGRAPH_DEPTH}\.yml:2: node 's' \(id 1\): "
                                               rf"sub-graphs nested more than "
                                               rf"{MAX_SUBGRAPH_DEPTH} levels deep"):
        bagel.load_graph(tmp_path / "n0.yml")
    g = bagel.load_graph(tmp_path / f"n{400 - MAX_SUBGRAPH_DEPTH - 1}.yml")  # 32 levels: fine
    bagel.validate(g)
    deeper = bagel.Graph()  # a 33rd level, built in memory
    deeper.add_node("SUBGRAPH", "s", subgraph=g, subgraph_name="n0.yml")
    with pytest.raises(bagel.BagelError, match="nested more than 32 levels deep"):
        bagel.validate(deeper)


SILENT = [
    ("weight: 1}", "weight: 1e400}",
     r"g\.yml:5: edge 0 \('x' -> 'y'\): weight: 1e400 is too large for a float64 \(it would be "
     r"read as inf; write inf if you mean it\)"),
    ("weight: 1}", "weight: -1e-400}",
     r"g\.yml:5: edge 0 \('x' -> 'y'\): weight: -1e-400 is too small for a float64"),
    ("{id: 2,", "{id: 12345678901234567890123456789,",
     r"g\.yml:3: node 'y' \(id 12345678901234567890123456789\): node id "
     rf"12345678901234567890123456789 is larger than {MAX_NODE_ID}"),
]


@pytest.mark.parametrize("old, new, pattern", SILENT)
def test_values_once_accepted_silently_are_errors(tmp_path, old, new, pattern):
    text = LEAF.replace(old, new)
    if "12345" in new:
        text = text.replace("toNodeId: 2", "toNodeId: 12345678901234567890123456789")
    (tmp_path / "g.yml").write_text(text)
    with pytest.raises(bagel.BagelError, match=pattern):
        bagel.load_graph(tmp_path / "g.yml")


@pytest.mark.parametrize("value", ["nan", "inf"])
def test_literal_nan_or_inf_in_a_declared_parameter_names_file_line_and_node(tmp_path, value):
    text = ("nodes:\n- {id: 1, type: INPUT, name: x}\n"
            f"- id: 2\n  type: PIPE\n  name: fl_knee\n  inputs:\n"
            f"  - {{name: in1, type: SUM, bias: {value}, default: 0}}\n"
            "- {id: 3, type: OUTPUT, name: y}\n"
            "parameters:\n  fl_knee.in1.bias: {lower: -1, upper: 1}\n")
    (tmp_path / "g.yml").write_text(text)
    with pytest.raises(bagel.BagelError, match=rf"g\.yml:7: node 'fl_knee' \(id 2\): parameter "
                                               rf"'fl_knee\.in1\.bias': value {value} is outside "
                                               r"its declared bounds \[-1\.0, 1\.0\]"):
        bagel.load_graph(tmp_path / "g.yml")
    (tmp_path / "g.yml").write_text(text.replace("parameters:\n  fl_knee.in1.bias: "
                                                 "{lower: -1, upper: 1}\n", ""))
    assert bagel.load_graph(tmp_path / "g.yml")  # an undeclared literal is IEEE, allowed
