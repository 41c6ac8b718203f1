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
port ``type``          SUM
``bias``, ``default``  0
edge port index        0
edge ``weight``        1
``ignore_for_sort``    0
=====================  ==========================================================

A file may list fewer ports than the node has; the rest keep their defaults. Sub-graph files
are resolved relative to the including file's folder, then along the search path (the
``search_path`` argument, then the shipped ``graphs/`` and ``graphs/lib/`` folders). Writing
puts every key explicitly, in a stable order, with edges in id style, so c_bagel reads the
file safely and reading it back gives an equal graph. Unknown keys are kept (and warned about).
The pybolero extension ``parameters:`` (bounds of tunable parameters) is a top-level key c_bagel
ignores.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path
from typing import Any

import yaml

from .errors import BagelError, BagelWarning, did_you_mean
from .model import (
    Edge,
    Graph,
    InputPort,
    Location,
    Node,
    OutputPort,
    ParameterSpec,
    default_ports,
)
from .nodetypes import MERGE_TYPES, NODE_TYPES
from .yamltext import (
    compose,
    format_float,
    format_flow,
    format_str,
    line_of,
    read_flag,
    read_float,
    read_int,
    scalar_text,
    to_python,
)

__all__ = [
    "load_graph",
    "save_graph",
    "graph_from_yaml_string",
    "graph_to_yaml_string",
    "default_search_path",
]

_TOP_KEYS = ("nodes", "edges", "parameters")
_QUIET_TOP_KEYS = ("descriptions", "networkInputs")  # known to c_bagel, kept silently
_NODE_KEYS = ("id", "type", "name", "inputs", "outputs", "subgraph_name", "extern_name",
              "extern_parameters")
_INPUT_KEYS = ("idx", "name", "type", "bias", "default")
_OUTPUT_KEYS = ("idx", "name")
_EDGE_KEYS = ("fromNodeId", "fromNode", "fromNodeOutputIdx", "fromNodeOutput", "toNodeId",
              "toNode", "toNodeInputIdx", "toNodeInput", "weight", "ignore_for_sort")
_PARAM_KEYS = ("lower", "upper", "description")


def default_search_path() -> list[Path]:
    """Folders searched for sub-graph files after the including file's folder.

    The shipped ``graphs/`` and ``graphs/lib/`` folders (from :mod:`bolero_data`, imported
    lazily so that bagel works without it).
    """
    try:
        from bolero_data import graphs_dir

        root = graphs_dir()
    except (ImportError, FileNotFoundError):
        return []
    return [root, root / "lib"]


class _FileError(BagelError):
    """A sub-graph file is missing or includes itself (reported at the including node)."""


class _Reader:
    """Reads one top-level file and, recursively, its sub-graph files."""

    def __init__(self, search_path: list[str | os.PathLike] | None) -> None:
        self.search_path = [Path(p) for p in (search_path or [])] + default_search_path()
        self.stack: list[Path] = []  # files being read, to catch self-inclusion
        self.cache: dict[Path, Graph] = {}

    # -------------------------------------------------------------- sub-graphs
    def resolve(self, name: str, base_dir: Path | None, where: str) -> Path:
        candidates = []
        path = Path(name).expanduser()
        if path.is_absolute():
            candidates.append(path)
        else:
            if base_dir is not None:
                candidates.append(base_dir / path)
            candidates.extend(d / path for d in self.search_path)
        for c in candidates:
            if c.is_file():
                return c.resolve()
        searched = ", ".join(str(c.parent) for c in candidates) or "nowhere (no base folder)"
        raise _FileError(f"sub-graph file {name!r} not found (searched {searched})")

    def load_file(self, path: Path, shown: str) -> Graph:
        real = path.resolve()
        if real in self.stack:
            chain = " -> ".join(p.name for p in [*self.stack[self.stack.index(real):], real])
            raise _FileError(f"sub-graph file includes itself ({chain})")
        if real in self.cache:
            return self.cache[real].copy()
        try:
            text = real.read_text(encoding="utf-8")
        except OSError as exc:
            raise BagelError(f"{shown}: cannot read graph file: {exc.strerror or exc}") from None
        except UnicodeDecodeError as exc:
            raise BagelError(f"{shown}: not a UTF-8 text file ({exc.reason})") from None
        self.stack.append(real)
        try:
            graph = self.parse(text, shown, real.parent)
        finally:
            self.stack.pop()
        self.cache[real] = graph
        return graph.copy()

    # ------------------------------------------------------------------ parsing
    def parse(self, text: str, source: str, base_dir: Path | None) -> Graph:
        root = compose(text, source)
        if root is None:
            raise BagelError(f"{source}:1: empty graph file (expected 'nodes:' and 'edges:')")
        if not isinstance(root, yaml.MappingNode):
            raise BagelError(f"{source}:{line_of(root)}: a graph file must be a mapping with "
                             "'nodes:' and 'edges:'")
        top = _mapping(root, source, "graph file")
        graph = Graph(source=source)
        if "nodes" not in top:
            raise BagelError(f"{source}:{line_of(root)}: graph file has no 'nodes:' section")
        for key, (knode, vnode) in top.items():
            if key in _TOP_KEYS:
                continue
            if key not in _QUIET_TOP_KEYS:
                warnings.warn(f"{source}:{line_of(knode)}: unknown top-level key {key!r} kept"
                              f"{did_you_mean(key, _TOP_KEYS)}", BagelWarning, stacklevel=4)
            graph.extra[key] = to_python(vnode)

        nodes_node = top["nodes"][1]
        node_items = self._sequence(nodes_node, source, "'nodes'")
        next_id = 1
        for item in node_items:
            node, used_counter = self.parse_node(item, source, base_dir, next_id)
            next_id += used_counter
            graph.nodes.append(node)
        _check_unique(graph, source)

        if "edges" in top:
            edges_node = top["edges"][1]
            for k, item in enumerate(self._sequence(edges_node, source, "'edges'")):
                graph.edges.append(self.parse_edge(item, k, graph, source))
        if "parameters" in top:
            graph.parameters = self.parse_parameters(top["parameters"][1], source)

        from .validate import validate

        validate(graph)
        return graph

    @staticmethod
    def _sequence(node: yaml.Node, source: str, what: str) -> list[yaml.Node]:
        if isinstance(node, yaml.ScalarNode) and node.value in ("", "~", "null"):
            return []
        if not isinstance(node, yaml.SequenceNode):
            raise BagelError(f"{source}:{line_of(node)}: {what} must be a list")
        return node.value

    def parse_node(self, item: yaml.Node, source: str, base_dir: Path | None,
                   next_id: int) -> tuple[Node, int]:
        loc = Location(source, line_of(item))
        if not isinstance(item, yaml.MappingNode):
            raise BagelError(f"{loc}: a node must be a mapping (id, type, name, ...)")
        keys = _mapping(item, source, "node")
        label = "node"

        def err(msg: str) -> BagelError:
            return BagelError(f"{loc}: {label}: {msg}")

        def get(reader, key: str):
            try:
                return reader(keys[key][1], key)
            except ValueError as exc:
                raise BagelError(f"{source}:{line_of(keys[key][1])}: {label}: {exc}") from None

        used_counter = 0
        if "id" in keys:
            node_id = get(read_int, "id")
        else:
            node_id, used_counter = next_id, 1
        name = get(scalar_text, "name") if "name" in keys else f"node_{node_id}"
        label = f"node {name!r} (id {node_id})"
        if "type" not in keys:
            raise err("missing node type (one of " + ", ".join(NODE_TYPES) + ")")
        node_type = get(scalar_text, "type")
        if node_type not in NODE_TYPES:
            raise err(f"unknown node type {node_type!r}{did_you_mean(node_type, NODE_TYPES)}")
        node = Node(node_id, node_type, name, location=loc)

        for key, (knode, vnode) in keys.items():
            if key in _NODE_KEYS:
                continue
            if key != "outputCount":  # deprecated c_bagel key, ignored by c_bagel
                warnings.warn(f"{source}:{line_of(knode)}: {label}: unknown key {key!r} kept"
                              f"{did_you_mean(key, _NODE_KEYS)}", BagelWarning, stacklevel=5)
            node.extra[key] = to_python(vnode)

        if node_type == "SUBGRAPH":
            if "subgraph_name" not in keys:
                raise err("SUBGRAPH node without 'subgraph_name'")
            node.subgraph_name = get(scalar_text, "subgraph_name")
            where = f"{source}:{line_of(keys['subgraph_name'][1])}: {label}"
            try:
                path = self.resolve(node.subgraph_name, base_dir, where)
                node.subgraph = self.load_file(path, _shown(path))
            except _FileError as exc:
                raise BagelError(f"{where}: {exc}") from None
        elif "subgraph_name" in keys:
            node.extra["subgraph_name"] = to_python(keys["subgraph_name"][1])
        if node_type == "EXTERN":
            if "extern_name" not in keys:
                raise err("EXTERN node without 'extern_name'")
            node.extern_name = get(scalar_text, "extern_name")
            from .externs import lookup_extern

            try:
                cls = lookup_extern(node.extern_name)
            except BagelError as exc:
                raise err(str(exc)) from None
            if "extern_parameters" in keys:
                node.extern_parameters = self.parse_extern_parameters(
                    keys["extern_parameters"][1], cls, source, label)
        else:
            for key in ("extern_name", "extern_parameters"):
                if key in keys:
                    node.extra[key] = to_python(keys[key][1])

        inputs, outputs = default_ports(node)
        if "inputs" in keys:
            listed = self.parse_ports(keys["inputs"][1], source, label, "input")
            if len(listed) > len(inputs):
                raise BagelError(f"{source}:{line_of(keys['inputs'][1])}: {label}: lists "
                                 f"{len(listed)} input ports, a {node_type} node has "
                                 f"{len(inputs)}")
            inputs[: len(listed)] = listed
        if "outputs" in keys:
            listed = self.parse_ports(keys["outputs"][1], source, label, "output")
            if len(listed) > len(outputs):
                raise BagelError(f"{source}:{line_of(keys['outputs'][1])}: {label}: lists "
                                 f"{len(listed)} output ports, a {node_type} node has "
                                 f"{len(outputs)}")
            outputs[: len(listed)] = listed
        node.inputs, node.outputs = inputs, outputs
        return node, used_counter

    @staticmethod
    def parse_extern_parameters(vnode: yaml.Node, cls: type, source: str,
                                label: str) -> dict[str, float]:
        if not isinstance(vnode, yaml.MappingNode):
            raise BagelError(f"{source}:{line_of(vnode)}: {label}: 'extern_parameters' must be "
                             "a mapping of parameter name to number")
        declared = dict(getattr(cls, "parameter_defaults", {}))
        out = {}
        for key, (knode, valnode) in _mapping(vnode, source, "extern_parameters").items():
            if key not in declared:
                raise BagelError(f"{source}:{line_of(knode)}: {label}: unknown parameter "
                                 f"{key!r}{did_you_mean(key, declared)}")
            try:
                out[key] = read_float(valnode, key)
            except ValueError as exc:
                raise BagelError(f"{source}:{line_of(valnode)}: {label}: {exc}") from None
        return out

    @staticmethod
    def parse_ports(vnode: yaml.Node, source: str, label: str, kind: str) -> list:
        if isinstance(vnode, yaml.MappingNode):
            entries = [vnode]  # c_bagel accepts a single mapping instead of a list
        elif isinstance(vnode, yaml.SequenceNode):
            entries = vnode.value
        else:
            raise BagelError(f"{source}:{line_of(vnode)}: {label}: '{kind}s' must be a list")
        prefix = "in" if kind == "input" else "out"
        allowed = _INPUT_KEYS if kind == "input" else _OUTPUT_KEYS
        ports: list = []
        for i, entry in enumerate(entries):
            loc = Location(source, line_of(entry))
            if not isinstance(entry, yaml.MappingNode):
                raise BagelError(f"{loc}: {label}: {kind} port {i} must be a mapping")
            keys = _mapping(entry, source, f"{kind} port")
            values: dict[str, Any] = {}
            extra: dict[str, Any] = {}
            for key, (knode, valnode) in keys.items():
                try:
                    if key == "idx":
                        idx = read_int(valnode, "idx")
                        if idx != i:
                            raise ValueError(f"idx is {idx} but the entry is number {i} of the "
                                             "list (c_bagel ignores idx and uses the position)")
                    elif key == "name":
                        values["name"] = scalar_text(valnode, "name")
                    elif key == "type" and kind == "input":
                        merge = scalar_text(valnode, "type")
                        if merge not in MERGE_TYPES:
                            raise ValueError(f"unknown merge type {merge!r}"
                                             f"{did_you_mean(merge, MERGE_TYPES)}")
                        values["merge"] = merge
                    elif key in ("bias", "default") and kind == "input":
                        values[key] = read_float(valnode, key)
                    else:
                        warnings.warn(f"{source}:{line_of(knode)}: {label}: {kind} port {i}: "
                                      f"unknown key {key!r} kept{did_you_mean(key, allowed)}",
                                      BagelWarning, stacklevel=6)
                        extra[key] = to_python(valnode)
                except ValueError as exc:
                    raise BagelError(f"{source}:{line_of(valnode)}: {label}: {kind} port {i}: "
                                     f"{exc}") from None
            name = values.pop("name", f"{prefix}_{i:05d}")
            if kind == "input":
                ports.append(InputPort(name, extra=extra, location=loc, **values))
            else:
                ports.append(OutputPort(name, extra=extra, location=loc))
        return ports

    @staticmethod
    def parse_edge(item: yaml.Node, k: int, graph: Graph, source: str) -> Edge:
        loc = Location(source, line_of(item))
        if not isinstance(item, yaml.MappingNode):
            raise BagelError(f"{loc}: edge {k}: an edge must be a mapping")
        keys = _mapping(item, source, "edge")
        nodes_by_name = {}
        for n in graph.nodes:
            nodes_by_name.setdefault(n.name, n)
        nodes_by_id = graph.node_map()
        label = f"edge {k}"

        def fail(key: str | None, msg: str) -> BagelError:
            line = line_of(keys[key][1]) if key in keys else loc.line
            return BagelError(f"{source}:{line}: {label}: {msg}")

        def end(id_key: str, name_key: str, what: str) -> Node:
            if id_key in keys and name_key in keys:
                raise fail(name_key, f"cannot have both {id_key!r} and {name_key!r}")
            if id_key in keys:
                try:
                    node_id = read_int(keys[id_key][1], id_key)
                except ValueError as exc:
                    raise fail(id_key, str(exc)) from None
                if node_id not in nodes_by_id:
                    raise fail(id_key, f"{what} node id {node_id} does not exist"
                               f"{did_you_mean(str(node_id), [str(i) for i in nodes_by_id])}")
                return nodes_by_id[node_id]
            if name_key in keys:
                try:
                    name = scalar_text(keys[name_key][1], name_key)
                except ValueError as exc:
                    raise fail(name_key, str(exc)) from None
                if name not in nodes_by_name:
                    raise fail(name_key, f"{what} node {name!r} does not exist"
                               f"{did_you_mean(name, nodes_by_name)}")
                return nodes_by_name[name]
            raise fail(None, f"missing {id_key!r} or {name_key!r}")

        def port(node: Node, idx_key: str, name_key: str, kind: str) -> int:
            ports = node.outputs if kind == "output" else node.inputs
            if idx_key in keys and name_key in keys:
                raise fail(name_key, f"cannot have both {idx_key!r} and {name_key!r}")
            if name_key in keys:
                try:
                    pname = scalar_text(keys[name_key][1], name_key)
                except ValueError as exc:
                    raise fail(name_key, str(exc)) from None
                for i, p in enumerate(ports):
                    if p.name == pname:
                        return i
                raise fail(name_key, f"{node.describe()} has no {kind} port {pname!r}"
                           f"{did_you_mean(pname, [p.name for p in ports])}")
            if idx_key in keys:
                try:
                    return read_int(keys[idx_key][1], idx_key)
                except ValueError as exc:
                    raise fail(idx_key, str(exc)) from None
            return 0

        src = end("fromNodeId", "fromNode", "source")
        dst = end("toNodeId", "toNode", "sink")
        label = f"edge {k} ({src.name!r} -> {dst.name!r})"
        edge = Edge(src.id, port(src, "fromNodeOutputIdx", "fromNodeOutput", "output"),
                    dst.id, port(dst, "toNodeInputIdx", "toNodeInput", "input"), location=loc)
        for key, (knode, vnode) in keys.items():
            try:
                if key == "weight":
                    edge.weight = read_float(vnode, "weight")
                elif key == "ignore_for_sort":
                    edge.ignore_for_sort = read_flag(vnode, "ignore_for_sort")
                elif key not in _EDGE_KEYS:
                    warnings.warn(f"{source}:{line_of(knode)}: {label}: unknown key {key!r} kept"
                                  f"{did_you_mean(key, _EDGE_KEYS)}", BagelWarning, stacklevel=5)
                    edge.extra[key] = to_python(vnode)
            except ValueError as exc:
                raise fail(key, str(exc)) from None
        return edge

    @staticmethod
    def parse_parameters(vnode: yaml.Node, source: str) -> dict[str, ParameterSpec]:
        if isinstance(vnode, yaml.ScalarNode) and vnode.value in ("", "~", "null"):
            return {}
        if not isinstance(vnode, yaml.MappingNode):
            raise BagelError(f"{source}:{line_of(vnode)}: 'parameters' must map parameter names "
                             "to {lower, upper, description}")
        out = {}
        for name, (knode, spec_node) in _mapping(vnode, source, "parameters").items():
            loc = Location(source, line_of(knode))
            spec = ParameterSpec(location=loc)
            if isinstance(spec_node, yaml.ScalarNode) and spec_node.value in ("", "~", "null"):
                out[name] = spec
                continue
            if not isinstance(spec_node, yaml.MappingNode):
                raise BagelError(f"{loc}: parameter {name!r}: expected a mapping with lower, "
                                 "upper, description")
            for key, (_k2, v2) in _mapping(spec_node, source, "parameter").items():
                try:
                    if key in ("lower", "upper"):
                        setattr(spec, key, read_float(v2, key))
                    elif key == "description":
                        spec.description = scalar_text(v2, key)
                    else:
                        raise ValueError(f"unknown key {key!r}{did_you_mean(key, _PARAM_KEYS)}")
                except ValueError as exc:
                    raise BagelError(f"{source}:{line_of(v2)}: parameter {name!r}: {exc}") from None
            out[name] = spec
        return out


def _mapping(node: yaml.MappingNode, source: str, what: str) -> dict[str, tuple[yaml.Node, yaml.Node]]:
    """Keys of a mapping node -> (key node, value node); duplicate keys are an error."""
    out: dict[str, tuple[yaml.Node, yaml.Node]] = {}
    for knode, vnode in node.value:
        if not isinstance(knode, yaml.ScalarNode):
            raise BagelError(f"{source}:{line_of(knode)}: {what}: keys must be plain names")
        key = knode.value
        if key in out:
            raise BagelError(f"{source}:{line_of(knode)}: {what}: duplicate key {key!r}")
        out[key] = (knode, vnode)
    return out


def _check_unique(graph: Graph, source: str) -> None:
    ids: dict[int, Node] = {}
    names: dict[str, Node] = {}
    for n in graph.nodes:
        if n.id in ids:
            raise BagelError(f"{n.location}: {n.describe()}: duplicate node id {n.id} (first used "
                             f"by {ids[n.id].describe()} at line {ids[n.id].location.line})")
        if n.name in names:
            raise BagelError(f"{n.location}: {n.describe()}: duplicate node name {n.name!r} "
                             f"(first used at line {names[n.name].location.line})")
        ids[n.id] = n
        names[n.name] = n


def _shown(path: Path) -> str:
    """A path as shown in messages: relative to the working folder when inside it."""
    try:
        return str(path.relative_to(Path.cwd()))
    except ValueError:
        return str(path)


# ---------------------------------------------------------------------- public API
def load_graph(path: str | os.PathLike, search_path: list[str | os.PathLike] | None = None) -> Graph:
    """Load a graph file and its sub-graph files.

    Parameters
    ----------
    path : str or path-like
        The YAML file.
    search_path : list of str or path-like, optional
        Extra folders searched for sub-graph files (after the including file's folder, before
        the shipped ``graphs/`` and ``graphs/lib/``).

    Returns
    -------
    graph : Graph
        The validated graph; ``graph.source`` is ``path``.

    Raises
    ------
    BagelError
        One line naming the file, the line and the node or edge.
    """
    p = Path(path)
    if not p.is_file():
        raise BagelError(f"{path}: graph file not found")
    reader = _Reader(search_path)
    graph = reader.load_file(p, str(path))
    graph.source = str(path)
    return graph


def graph_from_yaml_string(text: str, base_dir: str | os.PathLike | None = None,
                           source: str = "<string>",
                           search_path: list[str | os.PathLike] | None = None) -> Graph:
    """Parse a graph from YAML text (see :func:`load_graph`).

    Parameters
    ----------
    text : str
        YAML text.
    base_dir : str or path-like, optional
        Folder sub-graph file names are relative to (default: only the search path).
    source : str
        Name used for this text in error messages.
    search_path : list, optional
        Extra folders searched for sub-graph files.
    """
    reader = _Reader(search_path)
    return reader.parse(text, source, None if base_dir is None else Path(base_dir))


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
