"""DOT export and matplotlib drawing of graphs."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import bagel
from bagel.dot import to_dot
from bagel.draw import draw_graph, graph_layout, plot_outputs, save_drawing

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "graphs"

ODD_NAMES = """
nodes:
  - {id: 1, name: "a b|{x}<y>", type: INPUT}
  - {id: 2, name: 'q"uote\\\\', type: ">0", inputs: [{type: PRODUCT, bias: 2}]}
  - {id: 3, name: out, type: OUTPUT}
edges:
  - {fromNodeId: 1, toNodeId: 2, weight: 0.25}
  - {fromNodeId: 2, toNodeId: 2, toNodeInputIdx: 1, weight: -1}
  - {fromNodeId: 2, toNodeId: 3}
"""


def _edge_lines(text: str) -> dict[int, str]:
    return {int(m.group(1)): line for line in text.splitlines()
            if (m := re.search(r"// edge (\d+)$", line))}


@pytest.mark.parametrize("name", ["loop_order_a.yml", "loop_order_b.yml", "sine_oscillator.yml",
                                  "two_legs.yml"])
def test_dot_has_every_node_and_edge_and_dashes_exactly_the_delays(name):
    graph = bagel.load_graph(EXAMPLES / name)
    text = to_dot(graph)
    assert text.startswith(f'digraph "{name}" {{') and text.rstrip().endswith("}")
    for node in graph.nodes:
        assert re.search(rf"^  n{node.id} \[label=", text, re.MULTILINE)
    lines = _edge_lines(text)
    assert sorted(lines) == list(range(len(graph.edges)))
    delays = set(bagel.delay_edges(graph))
    for k, line in lines.items():
        e = graph.edges[k]
        assert line.lstrip().startswith(f"n{e.from_id}")
        assert f"-> n{e.to_id}" in line
        assert ("style=dashed" in line) == (k in delays)
        assert ("constraint=false" in line) == (k in delays)


def test_dot_escapes_record_labels():
    graph = bagel.Graph.from_yaml_string(ODD_NAMES)
    text = to_dot(graph)
    assert r"a\ b\|\{x\}\<y\>" in text
    assert r"\>0" in text
    assert "q'uote/" in text  # quotes and backslashes are replaced, never half-escaped
    assert r"in_00000\ (PRODUCT,\ b=2)" in text  # listed port without a name
    assert 'label="-1", style=dashed' in _edge_lines(text)[1]  # self-loop


@pytest.mark.parametrize("source", ["odd", "two_legs.yml", "sine_oscillator.yml"])
def test_graphviz_renders_the_dot_text(source, system_tool):
    dot = system_tool("dot")  # Debian package graphviz
    graph = (bagel.Graph.from_yaml_string(ODD_NAMES) if source == "odd"
             else bagel.load_graph(EXAMPLES / source))
    proc = subprocess.run([dot, "-Tsvg"], input=to_dot(graph), capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "Warning" not in proc.stderr and "Error" not in proc.stderr
    assert "<svg" in proc.stdout


def test_layout_runs_left_to_right_along_the_non_delay_edges():
    graph = bagel.load_graph(EXAMPLES / "loop_order_b.yml")
    pos = graph_layout(graph)
    assert set(pos) == {n.id for n in graph.nodes}
    x = {nid: p[0] for nid, p in pos.items()}
    delays = set(bagel.delay_edges(graph))
    for k, e in enumerate(graph.edges):
        if k not in delays:
            assert x[e.from_id] < x[e.to_id]
    inputs = [x[n.id] for n in graph.input_nodes]
    outputs = [x[n.id] for n in graph.output_nodes]
    assert max(inputs) == 0.0 and min(outputs) == max(x.values())
    assert len({tuple(p) for p in pos.values()}) == len(pos)  # no two nodes on one spot


def _figure():
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure()
    FigureCanvasAgg(fig)
    return fig


@pytest.mark.parametrize("name", ["loop_order_a.yml", "sine_oscillator.yml", "two_legs.yml"])
def test_draw_graph_dashes_the_delays(name):
    graph = bagel.load_graph(EXAMPLES / name)
    ax = _figure().add_subplot()
    assert draw_graph(graph, ax=ax) is ax
    styles = [p.get_linestyle() for p in ax.patches]
    pairs = {(e.from_id, e.to_id) for e in graph.edges}
    assert len(styles) == len(pairs)  # one arrow per connected pair of nodes
    assert styles.count("dashed") == len({(graph.edges[k].from_id, graph.edges[k].to_id)
                                      for k in bagel.delay_edges(graph)})
    texts = [t.get_text() for t in ax.texts]
    for node in graph.nodes:
        assert f"{node.name}\n{node.type}" in texts
    assert ax.get_title() == name


def test_draw_graph_without_axes_uses_pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ax = draw_graph(bagel.load_graph(EXAMPLES / "accumulator.yml"), weights=False, title="acc")
    try:
        assert ax.get_title() == "acc"
        assert not any(t.get_text() == "1" for t in ax.texts)  # no weight labels
    finally:
        plt.close(ax.figure)


def test_save_drawing_and_plot_outputs_write_images(tmp_path):
    graph = bagel.load_graph(EXAMPLES / "two_legs.yml")
    png = save_drawing(graph, tmp_path / "g.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = save_drawing(graph, tmp_path / "g.svg")
    assert "<svg" in svg.read_text()
    values = graph.compile().run(np.ones((30, 1)))
    out = plot_outputs(graph.output_names, values, tmp_path / "y.png", title="legs")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_plot_outputs_checks_the_shape(tmp_path):
    with pytest.raises(bagel.BagelError, match=r"shape \(n_steps, 2\)"):
        plot_outputs(["a", "b"], np.zeros((5, 3)), tmp_path / "y.png")
