"""bolero graph validate --c-bagel, --allow-dir, and export --c-bagel at the c_bagel edges."""

from __future__ import annotations

from pathlib import Path

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "graphs"

LEAF = ("nodes:\n- {id: 1, type: INPUT, name: x}\n- {id: 2, type: OUTPUT, name: y, inputs: "
        "[{name: in1, type: MEDIAN, bias: 0, default: 0}]}\n"
        "edges:\n- {fromNodeId: 1, toNodeId: 2, weight: 1}\n")
PARENT = ("nodes:\n- {id: 1, type: INPUT, name: x}\n"
          "- {id: 2, type: SUBGRAPH, name: s, subgraph_name: '@SUB@'}\n"
          "- {id: 3, type: OUTPUT, name: y}\nedges:\n- {fromNodeId: 1, toNodeId: 2, weight: 1}\n"
          "- {fromNodeId: 2, toNodeId: 3, weight: 1}\n")


def test_validate_c_bagel_lists_problems_and_notes(cli, tmp_path):
    (tmp_path / "g.yml").write_text(LEAF.replace("weight: 1}", "weight: &w 1}") +
                                    "- {fromNodeId: 1, toNodeId: 2, weight: *w}\n")
    code, out, err = cli("graph", "validate", tmp_path / "g.yml")
    assert code == 0 and out == f"OK {tmp_path / 'g.yml'}\n"  # bagel itself loads it
    code, out, err = cli("graph", "validate", "--c-bagel", tmp_path / "g.yml")
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert lines[0] == f"c_bagel: {tmp_path / 'g.yml'}:6: YAML alias (c_bagel cannot read aliases)"
    assert lines[1].startswith(f"note: {tmp_path / 'g.yml'}:3: node 'y' (id 2): input port "
                               "'in1' is a MEDIAN merge")
    code, out, err = cli("graph", "validate", "--c-bagel", *sorted(EXAMPLES.glob("*.yml")))
    assert code == 0 and err == "" and out.count("OK ") == 6


def test_allow_dir_lets_a_graph_read_a_folder_outside_its_tree(cli, tmp_path):
    lib, work = tmp_path / "lib", tmp_path / "work"
    lib.mkdir()
    work.mkdir()
    (lib / "leaf.yml").write_text(LEAF)
    (work / "g.yml").write_text(PARENT.replace("@SUB@", str(lib / "leaf.yml")))
    code, _, err = cli("graph", "info", work / "g.yml")
    assert code == 2 and "is outside the allowed folders" in err and "\n" not in err.strip()
    code, out, _ = cli("graph", "info", "--allow-dir", lib, work / "g.yml")
    assert code == 0 and "inputs" in out and "x" in out
    code, _, err = cli("graph", "export", "--c-bagel", work / "g.yml", "-o", tmp_path / "f.yml",
                       "--allow-dir", lib)
    assert code == 0 and (tmp_path / "f.yml").is_file()
