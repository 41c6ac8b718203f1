"""``bolero graph export --c-bagel``: only c_bagel's node types and keys, every key, same numbers."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from evolve_helpers import tiny_run

import bagel
from bolero_app.evolution.export import C_BAGEL_NODE_TYPES, ExportError, to_c_bagel

NODE_KEYS = {"id", "type", "name", "inputs", "outputs"}
INPUT_KEYS = {"idx", "name", "type", "bias", "default"}
OUTPUT_KEYS = {"idx", "name"}
EDGE_KEYS = {"fromNodeId", "fromNodeOutputIdx", "toNodeId", "toNodeInputIdx", "weight",
             "ignore_for_sort"}


def _graph_path():
    from bolero_data import graphs_dir

    return graphs_dir() / "easy4_cpg.yml"


def test_export_writes_c_bagel_keys_only(cli, tmp_path):
    out = tmp_path / "flat.yml"
    code, _, err = cli("graph", "export", "--c-bagel", _graph_path(), "-o", out)
    assert code == 0, err
    data = yaml.safe_load(out.read_text())
    assert set(data) == {"nodes", "edges"}  # no parameters:, no descriptions
    for node in data["nodes"]:
        assert node["type"] in C_BAGEL_NODE_TYPES
        assert set(node) <= NODE_KEYS and {"id", "type", "name"} <= set(node)
        for port in node.get("inputs", []):
            assert set(port) == INPUT_KEYS
        for port in node.get("outputs", []):
            assert set(port) == OUTPUT_KEYS
    for edge in data["edges"]:
        assert set(edge) == EDGE_KEYS
    original = bagel.load_graph(_graph_path()).compile()
    flat = bagel.load_graph(out).compile()
    x = np.zeros((300, 0))
    np.testing.assert_array_equal(original.run(x), flat.run(x))


def test_export_of_a_run_folder_takes_its_best(cli, tmp_path):
    run = tiny_run()
    out = tmp_path / "best.yml"
    code, _, err = cli("graph", "export", "--c-bagel", run, "-o", out)
    assert code == 0, err
    assert out.read_text() == (run / "best_flat.yml").read_text()


def test_extern_nodes_and_bad_arguments_are_refused(cli, tmp_path):
    graph = bagel.Graph()
    graph.add_node("INPUT", "x")
    node = graph.add_node("PIPE", "y")
    node.type = "EXTERN"
    node.extern_name = "python_thing"
    with pytest.raises(ExportError, match="python_thing"):
        to_c_bagel(graph)
    code, _, err = cli("graph", "export", _graph_path(), "-o", tmp_path / "a.yml")
    assert code == 2 and "--c-bagel" in err
    code, _, err = cli("graph", "export", "--c-bagel", _graph_path(), "-o",
                       tmp_path / "a.json")
    assert code == 2 and ".yml" in err
