"""``bolero graph ...`` through the CLI's ``main()`` (exit status, stdout, one-line errors)."""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import bagel

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "graphs"
ACC = str(EXAMPLES / "accumulator.yml")
SINE = str(EXAMPLES / "sine_oscillator.yml")
LEGS = str(EXAMPLES / "two_legs.yml")


def assert_one_line_error(err: str, *parts: str) -> None:
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("error: ")
    assert "Traceback" not in err
    for part in parts:
        assert part in lines[0]


@pytest.fixture
def bad_graph(tmp_path) -> Path:
    path = tmp_path / "bad.yml"
    path.write_text("nodes:\n  - {name: x, type: INPUT}\n  - {name: y, type: PIPEE}\nedges: []\n")
    return path


# ------------------------------------------------------------------------- validate
def test_validate_prints_ok_per_file(cli):
    code, out, err = cli("graph", "validate", ACC, SINE, LEGS)
    assert code == 0
    assert out.splitlines() == [f"OK {ACC}", f"OK {SINE}", f"OK {LEGS}"]


def test_validate_reports_each_bad_file_in_one_line(cli, bad_graph):
    code, out, err = cli("graph", "validate", bad_graph, ACC)
    assert code == 2
    assert out.splitlines() == [f"OK {ACC}"]
    assert_one_line_error(err, f"{bad_graph}:3", "node 'y'", "'PIPEE'", "did you mean 'PIPE'")


def test_a_bare_name_finds_a_shipped_graph(cli, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # not in the checkout: only the shipped copy exists
    code, out, _ = cli("graph", "validate", "easy4_evolved.yml")
    assert code == 0 and out.strip() == "OK easy4_evolved.yml"


def test_missing_file_is_a_one_line_error(cli, tmp_path):
    code, _, err = cli("graph", "info", tmp_path / "nope.yml")
    assert code == 2
    assert_one_line_error(err, "nope.yml", "not found")


def test_console_script_gives_exit_2_without_traceback(bad_graph):
    exe = shutil.which("bolero")
    cmd = [exe] if exe else [sys.executable, "-m", "bolero_app.cli"]
    proc = subprocess.run([*cmd, "graph", "info", str(bad_graph)], capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 2
    assert_one_line_error(proc.stderr, f"{bad_graph}:3", "PIPEE")


# ----------------------------------------------------------------------------- info
def test_info_lists_ports_counts_delays_and_parameters(cli):
    code, out, _ = cli("graph", "info", SINE)
    assert code == 0
    assert "amplitude" in out and "│ y " in out
    assert "│ PIPE" in out and "│ SIN" in out
    assert "4 (1 delay)" in out
    assert "clock.out1 │ clock.in1" in out and "self-loop" in out
    assert "12 (2 declared)" in out
    assert "clock.out1->phase.in1.weight" in out and "62.83185307179586" in out
    assert "time step (s)" in out


def test_info_shows_sub_graph_instances(cli):
    code, out, _ = cli("graph", "info", LEGS)
    assert code == 0
    assert "left_osc" in out and "sine_oscillator.yml" in out
    assert "right_osc/clock.in1.bias" in out


@pytest.mark.parametrize(("name", "delay"), [("loop_order_a.yml", "b.out1 │ a.in1"),
                                             ("loop_order_b.yml", "a.out1 │ b.in1")])
def test_info_shows_that_edge_order_moves_the_delay(cli, name, delay):
    path = EXAMPLES / name
    code, out, _ = cli("graph", "info", path)
    assert code == 0
    assert delay in out and "back edge" in out
    graph = bagel.load_graph(path)
    (k,) = bagel.delay_edges(graph)
    assert f"│ {k}    │ {delay}" in out


def test_loop_order_examples_compute_what_their_comments_say():
    ones = np.ones((4, 1))
    a = bagel.load_graph(EXAMPLES / "loop_order_a.yml").compile().run(ones)
    b = bagel.load_graph(EXAMPLES / "loop_order_b.yml").compile().run(ones)
    np.testing.assert_array_equal(a.ravel(), [1, 2, 3, 4])
    np.testing.assert_array_equal(b.ravel(), [0, 1, 2, 3])


# ------------------------------------------------------------------------------ run
def test_run_json_is_exact(cli):
    code, out, err = cli("graph", "run", ACC, "--steps", "4", "--input", "x=1",
                         "--json")
    assert code == 0
    assert out == '{"outputs": ["sum"], "values": [[1.0], [2.0], [3.0], [4.0]]}\n'
    assert err == ""


def test_run_json_keeps_full_precision(cli):
    code, out, _ = cli("graph", "run", SINE, "-n", "50", "-i", "amplitude=0.7",
                       "--json")
    assert code == 0
    expected = bagel.load_graph(SINE).compile().run(np.full((50, 1), 0.7))
    data = json.loads(out)
    assert data["outputs"] == ["y"]
    assert np.array(data["values"]).tolist() == expected.tolist()  # bit for bit


def test_run_json_writes_nan_and_infinity(cli):
    _, out, _ = cli("graph", "run", ACC, "-n", "2", "-i", "x=nan", "--json")
    assert out == '{"outputs": ["sum"], "values": [[NaN], [NaN]]}\n'
    assert math.isnan(json.loads(out)["values"][0][0])
    _, out, _ = cli("graph", "run", ACC, "-n", "1", "-i", "x=-inf", "--json")
    assert json.loads(out)["values"] == [[-math.inf]]


def test_run_default_table_and_note_about_missing_inputs(cli):
    code, out, err = cli("graph", "run", ACC, "--steps", "3")
    assert code == 0
    assert "sum" in out and "0.0" in out
    assert "inputs not given are 0: x" in err


def test_run_interpreter_backend_agrees(cli):
    _, fast, _ = cli("graph", "run", LEGS, "-n", "30", "-i", "amplitude=2", "--json")
    _, slow, _ = cli("graph", "run", LEGS, "-n", "30", "-i", "amplitude=2", "--json",
                     "--backend", "interpreter")
    np.testing.assert_allclose(json.loads(fast)["values"], json.loads(slow)["values"], atol=1e-12)


def test_run_unknown_input_suggests_close_matches(cli):
    code, _, err = cli("graph", "run", SINE, "-i", "amplitud=1")
    assert code == 2
    assert_one_line_error(err, "'amplitud'", "did you mean 'amplitude'")


@pytest.mark.parametrize("item", ["x", "x=", "=1", "x=abc"])
def test_run_bad_input_assignment(cli, item):
    code, _, err = cli("graph", "run", ACC, "-i", item)
    assert code == 2
    assert_one_line_error(err, "--input")


def test_run_input_csv(cli, tmp_path):
    csv_in = tmp_path / "in.csv"
    csv_in.write_text("x\n1\n2\n\n3.5\n")
    code, out, _ = cli("graph", "run", ACC, "--input-csv", csv_in, "--json")
    assert code == 0
    assert json.loads(out)["values"] == [[1.0], [3.0], [6.5]]
    _, out, _ = cli("graph", "run", ACC, "--input-csv", csv_in, "-n", "2", "--json")
    assert json.loads(out)["values"] == [[1.0], [3.0]]
    code, _, err = cli("graph", "run", ACC, "--input-csv", csv_in, "-n", "5")
    assert code == 2
    assert_one_line_error(err, "3 rows", "5")


def test_run_csv_with_constant_inputs(cli, tmp_path):
    csv_in = tmp_path / "in.csv"
    csv_in.write_text(" amplitude \n1\n")
    code, _, err = cli("graph", "run", SINE, "--input-csv", csv_in,
                       "-i", "amplitude=2")
    assert code == 2
    assert_one_line_error(err, "'amplitude'", "both")


def test_run_csv_bad_header_names_the_column(cli, tmp_path):
    csv_in = tmp_path / "in.csv"
    csv_in.write_text("amplitude,amplitdue\n1,2\n")
    code, _, err = cli("graph", "run", SINE, "--input-csv", csv_in)
    assert code == 2
    assert_one_line_error(err, f"{csv_in}:1", "column 2", "'amplitdue'",
                          "did you mean 'amplitude'")


def test_run_csv_bad_value_names_line_and_column(cli, tmp_path):
    csv_in = tmp_path / "in.csv"
    csv_in.write_text("x\n1\nfoo\n")
    code, _, err = cli("graph", "run", ACC, "--input-csv", csv_in)
    assert code == 2
    assert_one_line_error(err, f"{csv_in}:3", "column 'x'", "'foo'")


def test_run_writes_csv_and_plot(cli, tmp_path):
    csv_out, png = tmp_path / "out.csv", tmp_path / "out.png"
    code, out, err = cli("graph", "run", LEGS, "-n", "20", "-i", "amplitude=1",
                         "--csv", csv_out, "--plot", png)
    assert code == 0
    assert out == ""
    rows = csv_out.read_text().splitlines()
    assert rows[0] == "left,right"
    assert len(rows) == 21
    expected = bagel.load_graph(LEGS).compile().run(np.ones((20, 1)))
    values = np.array([[float(v) for v in r.split(",")] for r in rows[1:]])
    assert values.tolist() == expected.tolist()
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_run_json_and_csv_exclude_each_other(cli, tmp_path):
    code, _, err = cli("graph", "run", ACC, "--json", "--csv", tmp_path / "o.csv")
    assert code == 2
    assert "either --json or --csv" in err


# ------------------------------------------------------------- dot, draw, flatten, schema
def test_dot_to_stdout_and_file(cli, tmp_path):
    code, out, _ = cli("graph", "dot", SINE)
    assert code == 0
    assert out.startswith('digraph "sine_oscillator.yml" {')
    assert "style=dashed" in out
    target = tmp_path / "g.dot"
    code, out, err = cli("graph", "dot", SINE, "-o", target)
    assert code == 0 and out == "" and "wrote" in err
    assert target.read_text().startswith("digraph")


def test_draw_writes_png(cli, tmp_path):
    target = tmp_path / "g.png"
    code, _, _ = cli("graph", "draw", LEGS, "-o", target)
    assert code == 0
    assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_draw_unknown_image_format_is_an_error(cli, tmp_path):
    code, _, err = cli("graph", "draw", ACC, "-o", tmp_path / "g.xyz")
    assert code == 2
    assert_one_line_error(err, "g.xyz")


def test_flatten_keeps_the_numbers(cli, tmp_path):
    target = tmp_path / "flat.yml"
    code, _, _ = cli("graph", "flatten", LEGS, "-o", target)
    assert code == 0
    flat = bagel.load_graph(target)
    assert not [n for n in flat.nodes if n.type == "SUBGRAPH"]
    inputs = np.linspace(-1.0, 1.0, 25)[:, None]
    expected = bagel.load_graph(LEGS).compile().run(inputs)
    np.testing.assert_allclose(flat.compile().run(inputs), expected, rtol=0, atol=1e-12)
    declared = bagel.ParameterView(bagel.load_graph(LEGS), declared_only=True)
    flat_declared = bagel.ParameterView(flat, declared_only=True)
    assert sorted(flat_declared.upper.tolist()) == sorted(declared.upper.tolist())
    assert sorted(flat_declared.lower.tolist()) == sorted(declared.lower.tolist())
    code, out, _ = cli("graph", "flatten", LEGS)
    assert code == 0 and out == target.read_text()


def test_schema_command_prints_the_path_and_modeline(cli):
    code, out, _ = cli("graph", "schema")
    assert code == 0
    path, line = out.splitlines()
    assert Path(path).is_file()
    assert line.startswith("# yaml-language-server: $schema=file://")


def test_help_lists_the_commands(cli):
    code, out, _ = cli("graph", "--help")
    assert code == 0
    for command in ("validate", "info", "run", "dot", "draw", "flatten", "schema"):
        assert command in out


def test_graph_basics_example_runs(capsys):
    import runpy

    runpy.run_path(str(EXAMPLES.parent / "graph_basics.py"), run_name="__main__")
    out = capsys.readouterr().out
    assert "running sum of 1, 2, 3, 4: [1.0, 3.0, 6.0, 10.0]" in out
    assert "batched first step, shape (8, 2)" in out
