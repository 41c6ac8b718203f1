"""Matplotlib drawings of a graph and of its outputs over time (matplotlib imported lazily).

The layout is layered: a node's column is its longest distance from a node without
incoming edges, counted over the edges that are not delays (those form a DAG), so data
flows left to right. Delay edges (:func:`bagel.delay_edges`) are drawn dashed and curved.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

import networkx as nx
import numpy as np

from .dot import NODE_COLORS
from .errors import BagelError
from .model import Graph
from .order import delay_edges

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["graph_layout", "draw_graph", "save_drawing", "plot_outputs"]

_FUNCTION_COLOR = "#ffff99"
_DELAY_COLOR = "#c0392b"


def _flow_graph(graph: Graph) -> tuple[nx.DiGraph, set[tuple[int, int]]]:
    """Node ids as a DiGraph of the non-delay edges, and the (from, to) pairs of delays."""
    delays = set(delay_edges(graph))
    flow = nx.DiGraph()
    flow.add_nodes_from(n.id for n in graph.nodes)
    delay_pairs = set()
    for k, e in enumerate(graph.edges):
        if k in delays:
            delay_pairs.add((e.from_id, e.to_id))
        else:
            flow.add_edge(e.from_id, e.to_id)
    return flow, delay_pairs


def graph_layout(graph: Graph) -> dict[int, np.ndarray]:
    """Positions of the nodes for drawing.

    Parameters
    ----------
    graph : Graph
        A valid graph.

    Returns
    -------
    pos : dict of int to array, shape (2,)
        Node id -> (x, y): x is the layer (INPUT nodes in the first, OUTPUT nodes in the
        last), nodes of a layer spread along y in file order.
    """
    flow, _ = _flow_graph(graph)
    types = {n.id: n.type for n in graph.nodes}
    # sources that are not inputs start one column right of the inputs
    first = 1 if "INPUT" in types.values() else 0
    layer: dict[int, int] = {}
    for node_id in nx.topological_sort(flow):
        preds = list(flow.predecessors(node_id))
        if types[node_id] == "INPUT":
            layer[node_id] = 0
        else:
            layer[node_id] = 1 + max(layer[p] for p in preds) if preds else first
    last = max([layer[i] for i in layer if types[i] != "OUTPUT"], default=0) + 1
    for node_id, t in types.items():
        if t == "OUTPUT":
            layer[node_id] = last
    columns: dict[int, list[int]] = {}
    for n in graph.nodes:
        columns.setdefault(layer[n.id], []).append(n.id)
    pos = {}
    for x, ids in columns.items():
        for j, node_id in enumerate(ids):
            pos[node_id] = np.array([float(x), (len(ids) - 1) / 2.0 - j])
    return pos


def draw_graph(graph: Graph, ax: Axes | None = None, *, weights: bool = True,
               title: str | None = None) -> Axes:
    """Draw ``graph`` with networkx on a matplotlib axes.

    Parameters
    ----------
    graph : Graph
        A valid graph.
    ax : matplotlib Axes, optional
        Where to draw (default: a new figure from ``matplotlib.pyplot``).
    weights : bool
        Label the edges with their weights.
    title : str, optional
        Axes title (default: the graph's file name).

    Returns
    -------
    ax : matplotlib Axes
        The axes drawn on. Nodes are labelled ``name`` and type; delay edges are dashed.
    """
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=_figsize(graph))
    pos = graph_layout(graph)
    flow, delay_pairs = _flow_graph(graph)
    drawn = nx.DiGraph()
    drawn.add_nodes_from(pos)
    labels: dict[tuple[int, int], list[str]] = {}
    for e in graph.edges:
        drawn.add_edge(e.from_id, e.to_id)
        labels.setdefault((e.from_id, e.to_id), []).append(f"{e.weight:.3g}")
    colors = [NODE_COLORS.get(n.type, _FUNCTION_COLOR) for n in graph.nodes]
    nx.draw_networkx_nodes(drawn, pos, nodelist=[n.id for n in graph.nodes], node_color=colors,
                           node_size=1800, edgecolors="black", linewidths=0.8, ax=ax)
    nx.draw_networkx_labels(drawn, pos, labels={n.id: f"{n.name}\n{n.type}" for n in graph.nodes},
                            font_size=7, ax=ax)
    groups = {"near": [], "far": [], "delay": []}  # straight, curved, dashed and curved
    for p in drawn.edges:
        if p in delay_pairs and p not in flow.edges:
            groups["delay"].append(p)
        elif abs(pos[p[1]][0] - pos[p[0]][0]) > 1.0:  # skips a column: curve around it
            groups["far"].append(p)
        else:
            groups["near"].append(p)
    style = {
        "near": {},
        "far": {"connectionstyle": "arc3,rad=0.2"},
        "delay": {"connectionstyle": "arc3,rad=0.35", "style": "dashed",
                  "edge_color": _DELAY_COLOR},
    }
    for kind, edges in groups.items():
        nx.draw_networkx_edges(drawn, pos, edgelist=edges, arrows=True, arrowstyle="-|>",
                               node_size=1800, ax=ax, **style[kind])
        if weights:
            text = {p: ", ".join(labels[p]) for p in edges if p[0] != p[1]}
            curve = {k: v for k, v in style[kind].items() if k == "connectionstyle"}
            nx.draw_networkx_edge_labels(drawn, pos, edge_labels=text, font_size=6, ax=ax,
                                         font_color=_DELAY_COLOR if kind == "delay" else "k",
                                         **curve)
    if title is None and graph.source:
        title = Path(graph.source).name
    if title:
        ax.set_title(title)
    ax.set_axis_off()
    if pos:  # room for the node circles and the loops above them
        xy = np.array(list(pos.values()))
        ax.set_xlim(xy[:, 0].min() - 0.5, xy[:, 0].max() + 0.5)
        ax.set_ylim(xy[:, 1].min() - 0.6, xy[:, 1].max() + 0.9)
    return ax


def _figsize(graph: Graph) -> tuple[float, float]:
    pos = graph_layout(graph)
    if not pos:
        return (4.0, 3.0)
    xy = np.array(list(pos.values()))
    width = 2.0 + 1.8 * (xy[:, 0].max() - xy[:, 0].min())
    height = 2.0 + 1.2 * (xy[:, 1].max() - xy[:, 1].min())
    return (min(max(width, 4.0), 40.0), min(max(height, 3.0), 40.0))


def _new_figure(figsize: tuple[float, float]):
    """A figure on the Agg canvas, without pyplot (no GUI backend, no global state)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _save(fig, path: str | os.PathLike) -> Path:
    p = Path(path)
    try:
        fig.savefig(p, dpi=120)
    except ValueError as exc:  # e.g. an unknown file extension
        raise BagelError(f"{p}: cannot write the image: {exc}") from None
    return p


def save_drawing(graph: Graph, path: str | os.PathLike, title: str | None = None) -> Path:
    """Draw ``graph`` (see :func:`draw_graph`) into an image file (.png, .svg, .pdf, ...).

    Returns
    -------
    path : Path
        The file written.
    """
    fig = _new_figure(_figsize(graph))
    draw_graph(graph, fig.add_subplot(), title=title)
    return _save(fig, path)


def plot_outputs(names: list[str], values, path: str | os.PathLike,
                 title: str | None = None) -> Path:
    """Plot output values over the steps into an image file.

    Parameters
    ----------
    names : list of str
        Output names (one line each).
    values : array-like, shape (n_steps, n_outputs)
        Output values per step.
    path : str or path-like
        Image file to write.
    title : str, optional
        Figure title.

    Returns
    -------
    path : Path
        The file written.
    """
    v = np.asarray(values, dtype=float)
    if v.ndim != 2 or v.shape[1] != len(names):
        raise BagelError(f"expected values of shape (n_steps, {len(names)}), got {v.shape}")
    fig = _new_figure((7.0, 3.5))
    ax = fig.add_subplot()
    steps = np.arange(1, len(v) + 1)
    for j, name in enumerate(names):
        ax.plot(steps, v[:, j], label=name, marker="." if len(v) <= 50 else None)
    ax.set_xlabel("step")
    ax.set_ylabel("output value")
    if names:
        ax.legend(loc="best", fontsize="small")
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    return _save(fig, path)
