"""Graphviz DOT text of a graph (no Graphviz needed to write it; ``dot -Tsvg`` renders it).

Each node is a record: its input ports on top, name and type in the middle, its output
ports below; edges run from output port to input port and are labelled with their weight.
Delay edges (:func:`bagel.delay_edges`) are dashed and red and do not constrain the layout,
so the drawing flows from the inputs to the outputs. SUBGRAPH nodes are drawn as one node
(flatten the graph first to see inside).
"""

from __future__ import annotations

from .model import Graph, InputPort, Node
from .order import delay_edges

__all__ = ["to_dot", "NODE_COLORS"]

#: Fill colour of a node by type (other types: function nodes).
NODE_COLORS = {
    "INPUT": "#bbeebb",
    "OUTPUT": "#bbccff",
    "SUBGRAPH": "#ffd59a",
    "EXTERN": "#f4b6d2",
}
_FUNCTION_COLOR = "#ffff99"
_DELAY_COLOR = "#c0392b"
_RECORD_SPECIAL = set("{}|<> ")


def _clean(text: str) -> str:
    """Text without backslashes and double quotes, which DOT's two escape layers make fragile."""
    return str(text).replace("\\", "/").replace('"', "'")


def _record_text(text: str) -> str:
    """Escape text for one field of a record label (special characters get a backslash)."""
    out = []
    for ch in _clean(text):
        if ch in _RECORD_SPECIAL:
            out.append("\\" + ch)
        elif ch == "\n":
            out.append("\\n")
        else:
            out.append(ch)
    return "".join(out)


def _quoted(text: str) -> str:
    """A DOT double-quoted string (label text: newlines become ``\\n``)."""
    return '"' + _clean(text).replace("\n", "\\n") + '"'


def _port_text(port: InputPort) -> str:
    """Port name, plus merge and bias/default where they differ from SUM/0/0."""
    notes = []
    if port.merge != "SUM":
        notes.append(port.merge)
    if port.bias != 0.0:
        notes.append(f"b={port.bias:g}")
    if port.default != 0.0:
        notes.append(f"d={port.default:g}")
    return port.name + (f" ({', '.join(notes)})" if notes else "")


def _node_label(node: Node) -> str:
    title = f"{node.name}\n{node.type}"
    if node.type == "SUBGRAPH":
        title += f" {node.subgraph_name}"
    elif node.type == "EXTERN":
        title += f" {node.extern_name}"
    fields = []
    # an INPUT node's port receives the external value, not edges: show it in the title
    if node.type == "INPUT":
        port = node.inputs[0] if node.inputs else None
        if port is not None and _port_text(port) != port.name:
            title += "\n" + _port_text(port).removeprefix(port.name).strip()
    elif node.inputs:
        fields.append("{" + "|".join(f"<i{i}> {_record_text(_port_text(p))}"
                                     for i, p in enumerate(node.inputs)) + "}")
    fields.append(_record_text(title))
    if node.outputs and node.type != "OUTPUT":
        fields.append("{" + "|".join(f"<o{j}> {_record_text(p.name)}"
                                     for j, p in enumerate(node.outputs)) + "}")
    return "{" + "|".join(fields) + "}"


def to_dot(graph: Graph, name: str | None = None) -> str:
    """Write ``graph`` as Graphviz DOT text.

    Parameters
    ----------
    graph : Graph
        A valid graph.
    name : str, optional
        Graph name and label (default: the file name of ``graph.source``).

    Returns
    -------
    text : str
        A ``digraph`` with one record node per node (``n<id>``) and one edge per edge, in
        file order; delay edges are dashed.
    """
    if name is None:
        name = graph.source.replace("\\", "/").rsplit("/", 1)[-1] if graph.source else "bagel"
    delays = set(delay_edges(graph))
    lines = [
        f"digraph {_quoted(name)} {{",
        f"  label={_quoted(name)};",
        "  labelloc=t;",
        "  node [shape=Mrecord, style=filled, fontname=Helvetica, fontsize=10];",
        "  edge [fontname=Helvetica, fontsize=9];",
    ]
    for node in graph.nodes:
        color = NODE_COLORS.get(node.type, _FUNCTION_COLOR)
        lines.append(f'  n{node.id} [label="{_node_label(node)}", fillcolor={_quoted(color)}];')
    nodes = graph.node_map()
    for k, e in enumerate(graph.edges):
        attrs = [f"label={_quoted(f'{e.weight:.6g}')}"]
        if k in delays:
            attrs += ["style=dashed", f"color={_quoted(_DELAY_COLOR)}",
                      f"fontcolor={_quoted(_DELAY_COLOR)}", "constraint=false"]
        if e.ignore_for_sort:
            attrs.append("arrowhead=onormal")
        tail = f"n{e.from_id}" + ("" if nodes[e.from_id].type == "OUTPUT" else f":o{e.from_output}:s")
        head = f"n{e.to_id}" + ("" if nodes[e.to_id].type == "INPUT" else f":i{e.to_input}:n")
        lines.append(f"  {tail} -> {head} [{', '.join(attrs)}];  // edge {k}")
    lines.append("}")
    return "\n".join(lines) + "\n"
