"""Parsing graph files into :class:`bagel.Graph` objects (the reading half of :mod:`bagel.io`).

One :class:`GraphReader` reads one top-level file (or text) and, recursively, its sub-graph
files, each file once (a child used by several SUBGRAPH nodes is copied per instance). Every
problem is one :class:`bagel.BagelError` line ``file:line: node 'n' (id 3): ...``.

Besides the graph, the reader collects *notes*: one line per thing c_bagel would read
differently or not at all (an alias, an empty port list, a missing ``weight``, a port name
c_bagel cannot find, ...). :func:`bagel.portability.c_bagel_problems` reports them; the
loader warns only about those that change numbers or are undefined in c_bagel.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path
from typing import Any

import yaml

from .errors import BagelError, BagelWarning, did_you_mean
from .limits import MAX_GRAPH_NODES, MAX_NAME_LENGTH, MAX_NODE_ID, MAX_SUBGRAPH_DEPTH
from .model import Edge, Graph, InputPort, Location, Node, OutputPort, ParameterSpec, default_ports
from .nodetypes import MERGE_TYPES, NODE_TYPES
from .subgraph_files import SubgraphFiles
from .yamltext import (
    compose_document,
    line_of,
    read_flag,
    read_float,
    read_int,
    read_yaml_file,
    scalar_text,
    to_python,
)

__all__ = ["GraphReader", "shown_path"]

_TOP_KEYS = ("nodes", "edges", "parameters")
_QUIET_TOP_KEYS = ("descriptions", "networkInputs")  # known to c_bagel, kept silently
_NODE_KEYS = ("id", "type", "name", "inputs", "outputs", "subgraph_name", "extern_name",
              "extern_parameters")
_INPUT_KEYS = ("idx", "name", "type", "bias", "default")
_OUTPUT_KEYS = ("idx", "name")
_EDGE_KEYS = ("fromNodeId", "fromNode", "fromNodeOutputIdx", "fromNodeOutput", "toNodeId",
              "toNode", "toNodeInputIdx", "toNodeInput", "weight", "ignore_for_sort")
_PARAM_KEYS = ("lower", "upper", "description")


def shown_path(path: Path) -> str:
    """A path as shown in messages: relative to the working folder when inside it."""
    try:
        return str(path.relative_to(Path.cwd()))
    except ValueError:
        return str(path)


class _FileError(BagelError):
    """A sub-graph file cannot be used (reported at the including node)."""


class _Warnings:
    """Warnings of one file, one per kind: the first place, and how many more."""

    def __init__(self) -> None:
        self.kinds: dict[str, list] = {}

    def add(self, kind: str, where: str, text: str) -> None:
        entry = self.kinds.setdefault(kind, [where, text, 0])
        entry[2] += 1

    def emit(self, advice: dict[str, str]) -> None:
        for kind, (where, text, count) in self.kinds.items():
            more = f" ({count - 1} more in this file)" if count > 1 else ""
            warnings.warn(f"{where}: {text}{more}; {advice[kind]}", BagelWarning, stacklevel=5)


_ADVICE = {
    "weight": "c_bagel reads a missing weight as 0.0, and so does bagel: write the weight "
              "(weight: 1 passes the value on)",
    "port": "c_bagel reads uninitialised memory for a listed port's missing type, bias or "
            "default (bagel uses SUM, 0, 0), so the file is not portable: write all three "
            "(bagel.save_graph does)",
    "name": "c_bagel cannot find the port by that name and connects port 0 instead, so the "
            "file computes differently there: give the port by index (or the name c_bagel "
            "uses)",
}


class GraphReader:
    """Reads one top-level graph and its sub-graph files.

    Parameters
    ----------
    files : SubgraphFiles
        Where sub-graph files are looked up and which may be read.

    Attributes
    ----------
    notes : list of str
        ``file:line: what`` for everything c_bagel would read differently or not at all.
    """

    def __init__(self, files: SubgraphFiles) -> None:
        self.files = files
        self.stack: list[Path] = []  # files being read, to catch self-inclusion
        # file -> (graph, expanded node count, levels of sub-graphs)
        self.cache: dict[Path, tuple[Graph, int, int]] = {}
        self.depth = 0  # sub-graph level of the file being parsed (0: the top)
        self.notes: list[str] = []
        self.off_path: dict[Path, tuple[int, int]] = {}  # file -> (note index, uses)

    # -------------------------------------------------------------- sub-graphs
    def load_child(self, name: str, base_dir: Path | None,
                   budget: int) -> tuple[Graph, int, int]:
        """Sub-graph file ``name`` (a fresh copy), its expanded node count and its levels;
        ``budget``: how many nodes the including graph may still expand to."""
        if len(name) > MAX_NAME_LENGTH:
            raise _FileError(f"sub-graph file name is {len(name)} characters long; c_bagel "
                             f"keeps {MAX_NAME_LENGTH} (bagel.limits.MAX_NAME_LENGTH)")
        try:
            path = self.files.resolve(name, base_dir)
        except BagelError as exc:
            raise _FileError(str(exc)) from None
        if path in self.stack:
            chain = " -> ".join(p.name for p in [*self.stack[self.stack.index(path):], path])
            raise _FileError(f"sub-graph file includes itself ({chain})")
        if path not in self.cache:
            if self.depth >= MAX_SUBGRAPH_DEPTH:
                raise _FileError(self.too_deep())
            self.depth += 1
            try:
                self.load_file(path, shown_path(path))
            finally:
                self.depth -= 1
        graph, count, levels = self.cache[path]
        if self.depth + 1 + levels > MAX_SUBGRAPH_DEPTH:
            raise _FileError(self.too_deep())
        if count >= budget:  # before copying: a fan-out of files must not fill the memory
            raise _FileError(f"the graph expands to more than {MAX_GRAPH_NODES} nodes with its "
                             "sub-graph instances (bagel.limits.MAX_GRAPH_NODES)")
        if not _next_to(name, base_dir, path):
            self.note_off_path(name, path)
        return graph.copy(), count, levels

    def note_off_path(self, name: str, path: Path) -> None:
        """Note (once per file, counting the nodes) that c_bagel would not find ``path``."""
        index, uses = self.off_path.get(path, (len(self.notes), 0))
        self.off_path[path] = (index, uses + 1)
        text = (f"sub-graph file {name!r} was found at {shown_path(path)}; c_bagel looks only "
                "next to the including file (or at an absolute path without '~') and cannot "
                "load it (bolero graph export --c-bagel writes one flat file)")
        if uses == 0:
            self.notes.append(text)
        else:
            head = self.notes[index].split("sub-graph file ", 1)[0]
            self.notes[index] = f"{head}{text}; {uses + 1} nodes use it"

    @staticmethod
    def too_deep() -> str:
        return (f"sub-graphs nested more than {MAX_SUBGRAPH_DEPTH} levels deep "
                "(bagel.limits.MAX_SUBGRAPH_DEPTH)")

    def load_file(self, path: Path, shown: str) -> Graph:
        """Parse the file at ``path`` (named ``shown`` in messages); cached by real path."""
        real = path.resolve()
        text = read_yaml_file(real, shown=shown)
        self.stack.append(real)
        try:
            graph, count, levels = self.parse(text, shown, real.parent)
        finally:
            self.stack.pop()
        self.cache[real] = (graph, count, levels)
        return graph

    # ------------------------------------------------------------------ parsing
    def parse(self, text: str, source: str, base_dir: Path | None) -> tuple[Graph, int, int]:
        """Graph of ``text``, its node count with every sub-graph instance expanded, and its
        levels of sub-graphs (0 without SUBGRAPH nodes)."""
        doc = compose_document(text, source)
        self.notes += [f"{source}:{line}: YAML alias (c_bagel cannot read aliases)"
                       for line in doc.alias_lines]
        root = doc.root
        if root is None:
            raise BagelError(f"{source}:1: empty graph file (expected 'nodes:' and 'edges:')")
        if not isinstance(root, yaml.MappingNode):
            raise BagelError(f"{source}:{line_of(root)}: a graph file must be a mapping with "
                             "'nodes:' and 'edges:'")
        top = _mapping(root)
        graph = Graph(source=source)
        if "nodes" not in top:
            raise BagelError(f"{source}:{line_of(root)}: graph file has no 'nodes:' section")
        for key, (knode, vnode) in top.items():
            if key in _TOP_KEYS:
                continue
            if key not in _QUIET_TOP_KEYS:
                warnings.warn(f"{source}:{line_of(knode)}: unknown top-level key {key!r} kept"
                              f"{did_you_mean(key, _TOP_KEYS)}", BagelWarning, stacklevel=5)
            graph.extra[key] = to_python(vnode)

        file_warnings = _Warnings()
        names: dict[int, tuple[list[str], list[str]]] = {}  # SUBGRAPH id -> c_bagel port names
        next_id, count, levels = 1, 0, 0
        for item in _sequence(top["nodes"][1], source, "'nodes'"):
            node, used_counter, size, sub_levels = self.parse_node(
                item, source, base_dir, next_id, file_warnings, names, MAX_GRAPH_NODES - count)
            next_id += used_counter
            count += size
            levels = max(levels, sub_levels)
            if count > MAX_GRAPH_NODES:
                raise BagelError(f"{node.location}: {node.describe()}: the graph expands to more "
                                 f"than {MAX_GRAPH_NODES} nodes with its sub-graph instances "
                                 "(bagel.limits.MAX_GRAPH_NODES)")
            graph.nodes.append(node)
        _check_unique(graph)

        if "edges" in top:
            edges = _sequence(top["edges"][1], source, "'edges'")
            for k, item in enumerate(edges):
                graph.edges.append(self.parse_edge(item, k, graph, source, names, file_warnings))
        if "parameters" in top:
            graph.parameters = parse_parameters(top["parameters"][1], source)
        file_warnings.emit(_ADVICE)

        from .validate import validate_level

        validate_level(graph)
        return graph, count, levels

    def parse_node(self, item: yaml.Node, source: str, base_dir: Path | None, next_id: int,
                   file_warnings: _Warnings, names: dict,
                   budget: int) -> tuple[Node, int, int, int]:
        """One node: ``(node, 1 if it took an id from the counter, expanded node count,
        levels of sub-graphs)``; ``budget``: nodes the graph may still expand to."""
        loc = Location(source, line_of(item))
        if not isinstance(item, yaml.MappingNode):
            raise BagelError(f"{loc}: a node must be a mapping (id, type, name, ...)")
        keys = _mapping(item)
        label = "node"

        def err(msg: str, key: str | None = None) -> BagelError:
            where = f"{source}:{line_of(keys[key][1])}" if key in keys else str(loc)
            return BagelError(f"{where}: {label}: {msg}")

        def get(reader, key: str):
            try:
                return reader(keys[key][1], key)
            except ValueError as exc:
                raise err(str(exc), key) from None

        used_counter = 0
        if "id" in keys:
            node_id = get(read_int, "id")
        else:
            node_id, used_counter = next_id, 1
        name = get(scalar_text, "name") if "name" in keys else f"node_{node_id}"
        label = f"node {name[:60]!r}{'...' if len(name) > 60 else ''} (id {node_id})"
        if node_id == 0:
            raise err("node id 0 is not allowed: c_bagel stops evaluating a graph at the "
                      "first node with id 0 (ids start at 1)", "id")
        if node_id > MAX_NODE_ID:
            raise err(f"node id {node_id} is larger than {MAX_NODE_ID} "
                      "(bagel.limits.MAX_NODE_ID; c_bagel reads ids with atol)", "id")
        if len(name) > MAX_NAME_LENGTH:
            raise err(f"node name is {len(name)} characters long; c_bagel keeps only "
                      f"{MAX_NAME_LENGTH}, so two nodes could become one "
                      "(bagel.limits.MAX_NAME_LENGTH)", "name")
        if "type" not in keys:
            raise err("missing node type (one of " + ", ".join(NODE_TYPES) + ")")
        node_type = get(scalar_text, "type")
        if node_type not in NODE_TYPES:
            raise err(f"unknown node type {node_type!r}{did_you_mean(node_type, NODE_TYPES)}",
                      "type")
        node = Node(node_id, node_type, name, location=loc)

        for key, (knode, vnode) in keys.items():
            if key in _NODE_KEYS:
                continue
            if key != "outputCount":  # deprecated c_bagel key, ignored by c_bagel
                warnings.warn(f"{source}:{line_of(knode)}: {label}: unknown key {key!r} kept"
                              f"{did_you_mean(key, _NODE_KEYS)}", BagelWarning, stacklevel=6)
            node.extra[key] = to_python(vnode)

        size, levels = 1, 0
        if node_type == "SUBGRAPH":
            if "subgraph_name" not in keys:
                raise err("SUBGRAPH node without 'subgraph_name'")
            node.subgraph_name = get(scalar_text, "subgraph_name")
            n_notes = len(self.notes)
            try:
                node.subgraph, child_size, child_levels = self.load_child(
                    node.subgraph_name, base_dir, budget)
            except _FileError as exc:
                raise err(str(exc), "subgraph_name") from None
            if len(self.notes) > n_notes and self.notes[-1].startswith("sub-graph file"):
                where = f"{source}:{line_of(keys['subgraph_name'][1])}"
                self.notes[-1] = f"{where}: {label}: {self.notes[-1]}"
            size, levels = 1 + child_size, 1 + child_levels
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
                raise err(str(exc), "extern_name") from None
            if "extern_parameters" in keys:
                node.extern_parameters = parse_extern_parameters(
                    keys["extern_parameters"][1], cls, source, label)
        else:
            for key in ("extern_name", "extern_parameters"):
                if key in keys:
                    node.extra[key] = to_python(keys[key][1])

        inputs, outputs = default_ports(node)
        sub = node.subgraph
        c_in = [(p.inputs[0].name if p.inputs else "in1") for p in sub.input_nodes] if sub else []
        c_out = [(p.outputs[0].name if p.outputs else "out1") for p in sub.output_nodes] if sub \
            else []
        for kind, ports, cnames in (("input", inputs, c_in), ("output", outputs, c_out)):
            if f"{kind}s" not in keys:
                continue
            vnode = keys[f"{kind}s"][1]
            listed = self.parse_ports(vnode, source, label, kind, file_warnings)
            if len(listed) > len(ports):
                raise err(f"lists {len(listed)} {kind} ports, a {node_type} node has "
                          f"{len(ports)}", f"{kind}s")
            for i, (port, given) in enumerate(listed):
                if sub is not None:
                    self.check_subgraph_port(port, given, i, ports[i].name, cnames, kind,
                                             node, label)
                    # c_bagel renames its port to the listed name (in_0000i without a name);
                    # ours keeps the child's node name
                    cnames[i] = port.name
                    port.name = ports[i].name
                ports[i] = port
        if sub is not None:
            names[node_id] = (c_in, c_out)
        node.inputs, node.outputs = inputs, outputs
        for p in [*node.inputs, *node.outputs]:
            if len(p.name) > MAX_NAME_LENGTH:
                raise err(f"port name is {len(p.name)} characters long; c_bagel keeps only "
                          f"{MAX_NAME_LENGTH} (bagel.limits.MAX_NAME_LENGTH)")
        return node, used_counter, size, levels

    @staticmethod
    def check_subgraph_port(port, given: bool, i: int, ours: str, cnames: list[str], kind: str,
                            node: Node, label: str) -> None:
        """A SUBGRAPH node's listed port must name the child's port (not rename it)."""
        if not given or port.name in (ours, cnames[i]):
            return
        where = port.location
        known = [ours] if ours == cnames[i] else [ours, cnames[i]]
        raise BagelError(f"{where}: {label}: {kind} port {i} is called {port.name!r}, but "
                         f"{kind} {i} of sub-graph {node.subgraph_name!r} is "
                         + " or ".join(repr(k) for k in known)
                         + " (a SUBGRAPH node's ports are named by its sub-graph; c_bagel "
                         "would silently rename the port)")

    def parse_ports(self, vnode: yaml.Node, source: str, label: str, kind: str,
                    file_warnings: _Warnings) -> list[tuple[InputPort | OutputPort, bool]]:
        """The listed ports, each with whether the entry gives a ``name``."""
        where = f"{source}:{line_of(vnode)}"
        if isinstance(vnode, yaml.MappingNode):
            entries = [vnode]  # c_bagel accepts a single mapping instead of a list
        elif isinstance(vnode, yaml.SequenceNode):
            entries = vnode.value
            if not entries:
                self.notes.append(f"{where}: {label}: empty '{kind}s' list (c_bagel cannot "
                                  "parse '[]'; leave the key out)")
        else:
            raise BagelError(f"{where}: {label}: '{kind}s' must be a list")
        prefix = "in" if kind == "input" else "out"
        allowed = _INPUT_KEYS if kind == "input" else _OUTPUT_KEYS
        ports: list = []
        for i, entry in enumerate(entries):
            loc = Location(source, line_of(entry))
            if not isinstance(entry, yaml.MappingNode):
                raise BagelError(f"{loc}: {label}: {kind} port {i} must be a mapping")
            keys = _mapping(entry)
            if not keys:
                self.notes.append(f"{loc}: {label}: empty {kind} port entry '{{}}' (c_bagel "
                                  "cannot parse it)")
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
                                      BagelWarning, stacklevel=7)
                        extra[key] = to_python(valnode)
                except ValueError as exc:
                    raise BagelError(f"{source}:{line_of(valnode)}: {label}: {kind} port {i}: "
                                     f"{exc}") from None
            if kind == "input":
                missing = [k for k in ("type", "bias", "default")
                           if k not in keys]
                if missing:
                    text = f"{label}: input port {i} gives no {' or '.join(map(repr, missing))}"
                    file_warnings.add("port", str(loc), text)
                    self.notes.append(f"{loc}: {text} (c_bagel reads uninitialised memory)")
            given = "name" in values
            name = values.pop("name", f"{prefix}_{i:05d}")
            if kind == "input":
                ports.append((InputPort(name, extra=extra, location=loc, **values), given))
            else:
                ports.append((OutputPort(name, extra=extra, location=loc), given))
        return ports

    def parse_edge(self, item: yaml.Node, k: int, graph: Graph, source: str, cnames: dict,
                   file_warnings: _Warnings) -> Edge:
        loc = Location(source, line_of(item))
        if not isinstance(item, yaml.MappingNode):
            raise BagelError(f"{loc}: edge {k}: an edge must be a mapping")
        keys = _mapping(item)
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
                ours = [p.name for p in ports]
                theirs = cnames.get(node.id, ([], []))[kind == "output"] or ours
                line = line_of(keys[name_key][1])
                return self.port_by_name(node, pname, ours, theirs, kind, name_key, fail,
                                         f"{source}:{line}: {label}", file_warnings)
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
        if "weight" not in keys:
            edge.weight = 0.0  # c_bagel's edge records are zero-filled
            file_warnings.add("weight", str(loc), f"{label}: no 'weight'")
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

    def port_by_name(self, node: Node, pname: str, ours: list[str], theirs: list[str], kind: str,
                     key: str, fail, where: str, file_warnings: _Warnings) -> int:
        """Index of port ``pname``: by c_bagel's names ``theirs`` (the port c_bagel picks), or
        by our names ``ours`` (a SUBGRAPH node's child node names) where that is unambiguous."""
        c_hits = [i for i, n in enumerate(theirs) if n == pname]
        o_hits = [i for i, n in enumerate(ours) if n == pname]
        if len(c_hits) > 1:
            raise fail(key, f"{node.describe()}: {kind} ports {c_hits[0]} and {c_hits[1]} are "
                            f"both called {pname!r} in c_bagel (which takes port {c_hits[0]}); "
                            "give the port by index"
                            + (f" or as {ours[c_hits[0]]!r}" if ours != theirs else ""))
        if c_hits:
            if o_hits and o_hits != c_hits:
                raise fail(key, f"{node.describe()}: {kind} port name {pname!r} is ambiguous: "
                                f"c_bagel takes port {c_hits[0]} of that name, and it is also "
                                f"the name of port {o_hits[0]} ({kind} node {pname!r} of the "
                                "sub-graph); give the port by index")
            return c_hits[0]
        if o_hits:
            if o_hits[0] != 0:  # c_bagel falls back to port 0 (its edge record is zero-filled)
                text = (f"{node.describe()} has no {kind} port {pname!r} in c_bagel (its names "
                        f"there: {', '.join(map(repr, theirs))})")
                file_warnings.add("name", where, text)
                self.notes.append(f"{where}: {text}; c_bagel connects port 0, bagel port "
                                  f"{o_hits[0]}")
            return o_hits[0]
        raise fail(key, f"{node.describe()} has no {kind} port {pname!r}"
                        f"{did_you_mean(pname, list(dict.fromkeys(ours + theirs)))}")


def parse_extern_parameters(vnode: yaml.Node, cls: type, source: str,
                            label: str) -> dict[str, float]:
    if not isinstance(vnode, yaml.MappingNode):
        raise BagelError(f"{source}:{line_of(vnode)}: {label}: 'extern_parameters' must be "
                         "a mapping of parameter name to number")
    declared = dict(getattr(cls, "parameter_defaults", {}))
    out = {}
    for key, (knode, valnode) in _mapping(vnode).items():
        if key not in declared:
            raise BagelError(f"{source}:{line_of(knode)}: {label}: unknown parameter "
                             f"{key!r}{did_you_mean(key, declared)}")
        try:
            out[key] = read_float(valnode, key)
        except ValueError as exc:
            raise BagelError(f"{source}:{line_of(valnode)}: {label}: {exc}") from None
    return out


def parse_parameters(vnode: yaml.Node, source: str) -> dict[str, ParameterSpec]:
    if isinstance(vnode, yaml.ScalarNode) and vnode.value in ("", "~", "null"):
        return {}
    if not isinstance(vnode, yaml.MappingNode):
        raise BagelError(f"{source}:{line_of(vnode)}: 'parameters' must map parameter names "
                         "to {lower, upper, description}")
    out = {}
    for name, (knode, spec_node) in _mapping(vnode).items():
        loc = Location(source, line_of(knode))
        spec = ParameterSpec(location=loc)
        if isinstance(spec_node, yaml.ScalarNode) and spec_node.value in ("", "~", "null"):
            out[name] = spec
            continue
        if not isinstance(spec_node, yaml.MappingNode):
            raise BagelError(f"{loc}: parameter {name!r}: expected a mapping with lower, "
                             "upper, description")
        for key, (_k2, v2) in _mapping(spec_node).items():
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


def _sequence(node: yaml.Node, source: str, what: str) -> list[yaml.Node]:
    if isinstance(node, yaml.ScalarNode) and node.value in ("", "~", "null"):
        return []
    if not isinstance(node, yaml.SequenceNode):
        raise BagelError(f"{source}:{line_of(node)}: {what} must be a list")
    return node.value


def _mapping(node: yaml.MappingNode) -> dict[str, tuple[yaml.Node, yaml.Node]]:
    """Keys of a mapping node -> (key node, value node) (compose rejected duplicates)."""
    return {k.value: (k, v) for k, v in node.value}


def _check_unique(graph: Graph) -> None:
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


def _next_to(name: str, base_dir: Path | None, found: Path) -> bool:
    """Whether c_bagel finds sub-graph file ``name`` where bagel found it (``found``)."""
    if name.startswith("~"):
        return False
    p = Path(name)
    if p.is_absolute():
        return True
    if base_dir is None:
        return False
    try:
        return (base_dir / p).resolve() == found
    except (OSError, RuntimeError):
        return False


def reader_for(base_dir: str | os.PathLike | None, search_path, allowed_dirs) -> GraphReader:
    """A reader whose sub-graph files are confined to ``base_dir``'s tree and the options."""
    return GraphReader(SubgraphFiles(base_dir, search_path, allowed_dirs))
