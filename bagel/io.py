"""Reading and writing BAGEL graph files (YAML, c_bagel compatible).

Reading accepts both edge styles: ids (``fromNodeId``, ``fromNodeOutputIdx``, ``toNodeId``,
``toNodeInputIdx``) and names (``fromNode``, ``fromNodeOutput``, ``toNode``, ``toNodeInput``,
as the Bagel GUI saves), also mixed per edge end. Missing keys get these defaults:

=====================  ==========================================================
key                    default
=====================  ==========================================================
node ``id``            c_bagel's counter: 1, 2, ... over the nodes without an id
node ``name``          ``node_<id>``
``inputs``/``outputs`` ``in1, in2, ...`` / ``out1, ...`` with SUM, bias 0, default 0
                       (SUBGRAPH: the child's INPUT/OUTPUT node names and the child
                       INPUT ports' settings; EXTERN: the declared names)
port ``name``          ``in_00000``, ``in_00001``, ... / ``out_00000``, ... (by position)
port ``type``          SUM (warned: c_bagel reads uninitialised memory)
``bias``, ``default``  0 (warned: c_bagel reads uninitialised memory)
edge port index        0
edge ``weight``        0.0, as c_bagel reads it (warned with the file and line)
``ignore_for_sort``    0
=====================  ==========================================================

A file may list fewer ports than the node has; the rest keep their defaults. A SUBGRAPH
node's ports are known by the child's INPUT/OUTPUT node names and, as in c_bagel, by the
port names of those nodes (``in1`` / ``out1`` unless the child names them); a name-style
edge may use either where it picks one port, the port c_bagel picks. Sub-graph files are
looked up and confined as :mod:`bagel.subgraph_files` describes. Files are read through
:mod:`bagel.yamltext` (no tags, no duplicate keys, bounded aliases) within the limits of
:mod:`bagel.limits`. Writing puts every key explicitly, in a stable order, with edges in
id style, so c_bagel reads the file safely and reading it back gives an equal graph.
Unknown keys are kept (and warned about). The pybolero extension ``parameters:`` (bounds of
tunable parameters) is a top-level key c_bagel ignores.

While reading, the loader notes what c_bagel would read differently or not at all (see
:func:`bagel.portability.c_bagel_problems`).
"""

from __future__ import annotations

import os
from pathlib import Path

import yaml

from .model import Graph
from .reader import reader_for
from .subgraph_files import shipped_graph_folders
from .yamltext import YamlError, format_float, format_flow, format_str, read_yaml_file

__all__ = [
    "load_graph",
    "save_graph",
    "graph_from_yaml_string",
    "graph_to_yaml_string",
    "default_search_path",
]


def default_search_path() -> list[Path]:
    """Folders searched for sub-graph files after the including file's folder.

    The shipped ``graphs/`` and ``graphs/lib/`` folders (from :mod:`bolero_data`, imported
    lazily so that bagel works without it).
    """
    return shipped_graph_folders()


def load_graph(path: str | os.PathLike, search_path: list[str | os.PathLike] | None = None,
               allowed_dirs: list[str | os.PathLike] | None = None) -> Graph:
    """Load a graph file and its sub-graph files.

    Parameters
    ----------
    path : str or path-like
        The YAML file.
    search_path : list of str or path-like, optional
        Extra folders searched for sub-graph files (after the including file's folder, before
        the shipped ``graphs/`` and ``graphs/lib/``); sub-graph files may be read there.
    allowed_dirs : list of str or path-like, optional
        Extra folders (with everything below them) from which sub-graph files may be read,
        for absolute names or names with ``..``. By default only the folder tree of ``path``,
        the ``search_path`` folders and the shipped library are allowed
        (:mod:`bagel.subgraph_files`).

    Returns
    -------
    graph : Graph
        The validated graph; ``graph.source`` is ``path``.

    Raises
    ------
    BagelError
        One line naming the file, the line and the node or edge; the limits of
        :mod:`bagel.limits` apply.
    """
    return load_with_notes(path, search_path, allowed_dirs)[0]


def load_with_notes(path: str | os.PathLike, search_path=None,
                    allowed_dirs=None) -> tuple[Graph, list[str]]:
    """:func:`load_graph`, also returning the reader's notes on what c_bagel would read
    differently or not at all (one ``file:line: ...`` line each)."""
    shown = str(path)
    p = Path(path)
    text = read_yaml_file(p, shown=shown)  # clean errors for a missing or odd file
    try:
        real = p.expanduser().resolve()
    except (OSError, RuntimeError) as exc:
        raise YamlError(shown, None, f"cannot resolve the path: {exc}") from None
    reader = reader_for(real.parent, search_path, allowed_dirs)
    reader.stack.append(real)
    graph, _, _ = reader.parse(text, shown, real.parent)
    _check_whole(graph)
    graph.source = shown
    return graph, reader.notes


def _check_whole(graph: Graph) -> None:
    """What only the whole graph shows: the declared parameters (bounds, current values)."""
    from .validate import check_declarations

    check_declarations(graph)


def graph_from_yaml_string(text: str, base_dir: str | os.PathLike | None = None,
                           source: str = "<string>",
                           search_path: list[str | os.PathLike] | None = None,
                           allowed_dirs: list[str | os.PathLike] | None = None) -> Graph:
    """Parse a graph from YAML text (see :func:`load_graph`).

    Parameters
    ----------
    text : str
        YAML text.
    base_dir : str or path-like, optional
        Folder sub-graph file names are relative to (default: only the search path); its
        tree is allowed.
    source : str
        Name used for this text in error messages.
    search_path, allowed_dirs : list, optional
        As for :func:`load_graph`.
    """
    reader = reader_for(base_dir, search_path, allowed_dirs)
    base = None if base_dir is None else Path(base_dir)
    graph, _, _ = reader.parse(text, source, base)
    _check_whole(graph)
    return graph


def _port_entries(ports: list, kind: str) -> list[str]:
    out = []
    for i, p in enumerate(ports):
        parts = [f"idx: {i}", f"name: {format_str(p.name)}"]
        if kind == "input":
            parts += [f"type: {p.merge}", f"bias: {format_float(p.bias)}",
                      f"default: {format_float(p.default)}"]
        parts += [f"{format_str(k)}: {format_flow(v)}" for k, v in p.extra.items()]
        out.append("  - {" + ", ".join(parts) + "}")
    return out


def graph_to_yaml_string(graph: Graph) -> str:
    """Write ``graph`` as YAML text: every key explicit, stable order, c_bagel-safe.

    Nodes keep their order; each node gives ``id, type, name`` (then ``subgraph_name`` or
    ``extern_name`` and ``extern_parameters``), ``inputs`` and ``outputs`` with ``idx``; edges are
    written in id style with ``weight`` and ``ignore_for_sort``; then ``parameters`` and the
    kept unknown top-level keys. Empty port lists are left out (c_bagel cannot read ``[]``).
    Numbers are written so that c_bagel's ``atof`` reads them back exactly (``inf``, ``nan``,
    shortest round-trip decimals).
    """
    lines = ["nodes:"] if graph.nodes else ["nodes: []"]
    for n in graph.nodes:
        lines.append(f"- id: {int(n.id)}")
        lines.append(f"  type: {format_str(n.type)}")
        lines.append(f"  name: {format_str(n.name)}")
        if n.type == "SUBGRAPH":
            lines.append(f"  subgraph_name: {format_str(n.subgraph_name or '')}")
        if n.type == "EXTERN":
            lines.append(f"  extern_name: {format_str(n.extern_name or '')}")
            if n.extern_parameters:
                params = ", ".join(f"{format_str(k)}: {format_float(v)}"
                                   for k, v in n.extern_parameters.items())
                lines.append(f"  extern_parameters: {{{params}}}")
        if n.inputs:
            lines.append("  inputs:")
            lines.extend(_port_entries(n.inputs, "input"))
        if n.outputs:
            lines.append("  outputs:")
            lines.extend(_port_entries(n.outputs, "output"))
        for k, v in n.extra.items():
            lines.append(f"  {format_str(k)}: {format_flow(v)}")
    if graph.edges:
        lines.append("edges:")
        for e in graph.edges:
            parts = [f"fromNodeId: {int(e.from_id)}", f"fromNodeOutputIdx: {int(e.from_output)}",
                     f"toNodeId: {int(e.to_id)}", f"toNodeInputIdx: {int(e.to_input)}",
                     f"weight: {format_float(e.weight)}",
                     f"ignore_for_sort: {1 if e.ignore_for_sort else 0}"]
            parts += [f"{format_str(k)}: {format_flow(v)}" for k, v in e.extra.items()]
            lines.append("- {" + ", ".join(parts) + "}")
    if graph.parameters:
        lines.append("parameters:")
        for name, spec in graph.parameters.items():
            parts = [f"lower: {format_float(spec.lower)}", f"upper: {format_float(spec.upper)}",
                     f"description: {format_str(spec.description)}"]
            lines.append(f"  {format_str(name)}: {{{', '.join(parts)}}}")
    text = "\n".join(lines) + "\n"
    if graph.extra:
        text += yaml.safe_dump(graph.extra, sort_keys=False, default_flow_style=False,
                               allow_unicode=True)
    return text


def save_graph(graph: Graph, path: str | os.PathLike) -> None:
    """Write ``graph`` to ``path`` (see :func:`graph_to_yaml_string`).

    Only this file is written; SUBGRAPH nodes refer to their child files by
    ``subgraph_name`` as loaded. The file is written to a temporary name and renamed, so an
    existing file is never left half-written.
    """
    from .validate import validate

    validate(graph)
    p = Path(path)
    tmp = p.with_name(p.name + ".tmp")
    tmp.write_text(graph_to_yaml_string(graph), encoding="utf-8")
    os.replace(tmp, p)
