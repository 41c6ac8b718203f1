"""The one line-tracking YAML loader of the project, and c_bagel-safe writing of YAML text.

Graph files, and the configurations of sabre, locomotion_env and bolero_core, are read here,
so every file a user gives gets the same protection and the same one-line errors
(``file:line: problem``, raised as :class:`YamlError`):

- **Safe.** The text is parsed into events by PyYAML's safe parser (libyaml when present)
  and composed here; nothing is ever constructed from a tag. Any explicit tag (``!!python/
  object:os.system``, ``!foo``, even ``!!str``) is an error naming its line.
- **Bounded.** A file is at most :data:`bagel.limits.MAX_FILE_BYTES` long and expands to at
  most :data:`bagel.limits.MAX_YAML_VALUES` values, each alias counted with everything it
  repeats (so an alias bomb fails after a few bytes of work), nested at most
  :data:`bagel.limits.MAX_YAML_DEPTH` deep. Merge keys (``<<``) are not supported.
- **Strict.** A key given twice in one mapping is an error (``file:line: duplicate key
  'MaxTime'``); keys must be scalars; a file holds one document.
- **Line-tracking.** Every value keeps its start line (:func:`line_of`), and
  :func:`key_lines` maps every key and list item path to its line.

Public functions (their names and signatures stay stable):

==========================  ====================================================================
:func:`read_yaml_file`      the text of a file, with clean errors for a missing or over-long
                            name, ``~nosuchuser``, a folder, a binary file or one over the limit
:func:`load_yaml_file`      ``(data, lines)`` of a file: plain Python data (dict, list, str, int,
                            float, bool, None, dates) and :func:`key_lines` of its tree
:func:`load_yaml`           the same for text already read
:func:`compose`             the node tree of a text (``yaml.Node`` objects, aliases shared)
:func:`compose_document`    the tree and the lines where aliases were used
:func:`to_python`           plain Python data of a (sub)tree
:func:`key_lines`           ``{("Environment", "MaxTime"): 12, ("nodes", 0): 2, ...}``
:func:`line_of`             1-based start line of a node
==========================  ====================================================================

Scalars of graph files are read from their *text*, the way c_bagel reads them (``atof`` /
``atol`` on the scalar text, whatever the quoting), but strictly (:func:`read_float`,
:func:`read_int`, :func:`read_flag`): text that ``atof`` would silently turn into something
else (``.inf``, ``1_000``, ``abc``, ``1e400``) is an error instead. :func:`format_float`,
:func:`format_str` and :func:`format_flow` write text that c_bagel reads back exactly.
"""

from __future__ import annotations

import errno
import json
import math
import os
import re
import stat
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from .errors import BagelError
from .limits import MAX_FILE_BYTES, MAX_YAML_DEPTH, MAX_YAML_VALUES

__all__ = [
    "YamlError",
    "Document",
    "read_yaml_file",
    "load_yaml_file",
    "load_yaml",
    "compose",
    "compose_document",
    "to_python",
    "key_lines",
    "line_of",
    "scalar_text",
    "read_float",
    "read_int",
    "read_flag",
    "format_float",
    "format_str",
    "format_flow",
]

_FLOAT_RE = re.compile(
    r"[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|inf|infinity|nan)", re.IGNORECASE
)
_INT_RE = re.compile(r"\+?\d+")
_PLAIN_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_./-]*")
_YAML_WORDS = {"y", "n", "yes", "no", "true", "false", "on", "off", "null", "nan", "inf"}
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_RESOLVER = yaml.resolver.Resolver()
_MAP_TAG = "tag:yaml.org,2002:map"
_SEQ_TAG = "tag:yaml.org,2002:seq"


class YamlError(BagelError):
    """A YAML file cannot be read; ``str()`` is one line ``source:line: problem``.

    Attributes
    ----------
    source : str
        The file as named to the loader.
    line : int or None
        1-based line, or None when the problem is the file itself.
    problem : str
        What is wrong.
    """

    def __init__(self, source: str, line: int | None, problem: str) -> None:
        self.source, self.line, self.problem = str(source), line, problem
        where = self.source if line is None else f"{self.source}:{line}"
        super().__init__(f"{where}: {problem}")


# ------------------------------------------------------------------------- files
def read_yaml_file(path: str | os.PathLike, max_bytes: int = MAX_FILE_BYTES,
                   shown: str | None = None) -> str:
    """The text of a YAML file, read safely.

    Parameters
    ----------
    path : str or path-like
        The file (``~`` is expanded; ``~nosuchuser`` is an error).
    max_bytes : int
        Largest size accepted (default :data:`bagel.limits.MAX_FILE_BYTES`).
    shown : str, optional
        How the file is named in messages (default: ``path`` as given).

    Raises
    ------
    YamlError
        One line naming the file: not found, a folder, not a regular file, a name too long,
        no permission, larger than ``max_bytes``, not UTF-8 text.
    """
    shown = str(path) if shown is None else shown
    p = expand_user(path, shown)
    try:
        st = os.stat(p)
    except OSError as exc:
        raise YamlError(shown, None, _os_problem(exc, p)) from None
    if stat.S_ISDIR(st.st_mode):
        raise YamlError(shown, None, "is a folder, not a file")
    if not stat.S_ISREG(st.st_mode):
        raise YamlError(shown, None, "is not a regular file")
    if st.st_size > max_bytes:
        raise YamlError(shown, None, f"file is {st.st_size} bytes, more than the limit of "
                                     f"{max_bytes} (bagel.limits.MAX_FILE_BYTES)")
    try:
        with open(p, "rb") as fh:
            data = fh.read(max_bytes + 1)
    except OSError as exc:
        raise YamlError(shown, None, _os_problem(exc, p)) from None
    if len(data) > max_bytes:
        raise YamlError(shown, None, f"file is more than the limit of {max_bytes} bytes "
                                     "(bagel.limits.MAX_FILE_BYTES)")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise YamlError(shown, line, f"not a UTF-8 text file (byte 0x{data[exc.start]:02x})") \
            from None


def expand_user(path: str | os.PathLike, shown: str) -> Path:
    """``Path(path).expanduser()``, with a clean error for an unknown ``~user``."""
    p = Path(path)
    if not str(p).startswith("~"):
        return p
    try:
        return p.expanduser()
    except RuntimeError:
        user = str(p).split(os.sep, 1)[0][1:] or "$HOME"
        raise YamlError(shown, None, f"cannot expand '~{user if user != '$HOME' else ''}': "
                                     f"no home folder for user {user!r}") from None


def _os_problem(exc: OSError, p: Path) -> str:
    if exc.errno == errno.ENAMETOOLONG:
        return f"file name too long ({len(str(p))} characters)"
    if exc.errno in (errno.ENOENT, errno.ENOTDIR):
        return "file not found"
    if exc.errno in (errno.EACCES, errno.EPERM):
        return "permission denied"
    return f"cannot read the file: {exc.strerror or exc}"


def load_yaml_file(path: str | os.PathLike, max_bytes: int = MAX_FILE_BYTES,
                   shown: str | None = None) -> tuple[Any, dict[tuple, int]]:
    """Plain data and key lines of a YAML file (:func:`read_yaml_file`, :func:`load_yaml`).

    Returns
    -------
    data : object
        None for an empty file, else dict, list or scalar.
    lines : dict of tuple to int
        See :func:`key_lines`.
    """
    shown = str(path) if shown is None else shown
    return load_yaml(read_yaml_file(path, max_bytes, shown), shown)


def load_yaml(text: str, source: str) -> tuple[Any, dict[tuple, int]]:
    """Plain data and key lines of YAML ``text`` (``source`` names it in errors)."""
    root = compose(text, source)
    if root is None:
        return None, {}
    return to_python(root), key_lines(root)


# ----------------------------------------------------------------------- composing
@dataclass
class Document:
    """A composed YAML document.

    Attributes
    ----------
    root : yaml.Node or None
        The tree (None for an empty document). An alias is the very node it refers to.
    alias_lines : list of int
        Lines where an alias (``*name``) is used (c_bagel cannot read aliases).
    n_values : int
        Values the document expands to (aliases counted with what they repeat).
    """

    root: yaml.Node | None
    alias_lines: list[int] = field(default_factory=list)
    n_values: int = 0


class _Composer:
    def __init__(self, source: str, max_values: int, max_depth: int) -> None:
        self.source, self.max_values, self.max_depth = source, max_values, max_depth
        self.anchors: dict[str, tuple[yaml.Node, int]] = {}
        self.open_anchors: set[str] = set()
        # per open collection: [node, size so far, anchor, pending key node (mappings)]
        self.stack: list[list] = []
        self.doc = Document(None)
        self.documents = 0

    def fail(self, mark, problem: str) -> YamlError:
        return YamlError(self.source, None if mark is None else mark.line + 1, problem)

    def count(self, n: int, mark) -> None:
        self.doc.n_values += n
        if self.doc.n_values > self.max_values:
            raise self.fail(mark, f"the document expands to more than {self.max_values} YAML "
                                  "values (aliases counted with what they repeat; "
                                  "bagel.limits.MAX_YAML_VALUES)")

    def check_tag(self, event) -> None:
        if event.tag not in (None, "!"):
            raise self.fail(event.start_mark, f"YAML tag {event.tag!r} is not allowed (tags "
                                              "are never turned into objects)")

    def add(self, node: yaml.Node, size: int, mark) -> None:
        """Attach a finished ``node`` to the open collection (or make it the root)."""
        if not self.stack:
            self.doc.root = node
            return
        top = self.stack[-1]
        top[1] += size
        parent = top[0]
        if isinstance(parent, yaml.SequenceNode):
            parent.value.append(node)
            return
        if top[3] is None:  # a key
            if not isinstance(node, yaml.ScalarNode):
                raise self.fail(mark, "mapping keys must be plain values, not lists or mappings")
            if node.tag == "tag:yaml.org,2002:merge":
                raise self.fail(mark, "YAML merge keys ('<<') are not supported")
            if node.value in top[4]:
                raise self.fail(mark, f"duplicate key {node.value!r} (first at line "
                                      f"{top[4][node.value]})")
            top[4][node.value] = line_of(node)
            top[3] = node
        else:
            parent.value.append((top[3], node))
            top[3] = None

    def event(self, ev) -> None:
        if isinstance(ev, yaml.ScalarEvent):
            self.check_tag(ev)
            self.count(1, ev.start_mark)
            tag = _RESOLVER.resolve(yaml.ScalarNode, ev.value, ev.implicit)
            node = yaml.ScalarNode(tag, ev.value, ev.start_mark, ev.end_mark, ev.style)
            self.remember(ev.anchor, node, 1)
            self.add(node, 1, ev.start_mark)
        elif isinstance(ev, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            self.check_tag(ev)
            self.count(1, ev.start_mark)
            if len(self.stack) >= self.max_depth:
                raise self.fail(ev.start_mark, f"lists and mappings nested more than "
                                               f"{self.max_depth} deep "
                                               "(bagel.limits.MAX_YAML_DEPTH)")
            if isinstance(ev, yaml.SequenceStartEvent):
                node = yaml.SequenceNode(_SEQ_TAG, [], ev.start_mark, ev.end_mark, ev.flow_style)
            else:
                node = yaml.MappingNode(_MAP_TAG, [], ev.start_mark, ev.end_mark, ev.flow_style)
            if ev.anchor is not None:
                self.open_anchors.add(ev.anchor)
            self.stack.append([node, 1, ev.anchor, None, {}])
        elif isinstance(ev, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            node, size, anchor, _key, _keys = self.stack.pop()
            node.end_mark = ev.end_mark
            if anchor is not None:
                self.open_anchors.discard(anchor)
            self.remember(anchor, node, size)
            self.add(node, size, node.start_mark)
        elif isinstance(ev, yaml.AliasEvent):
            if ev.anchor in self.open_anchors:
                raise self.fail(ev.start_mark, f"alias *{ev.anchor} refers to a list or mapping "
                                               "that contains it")
            if ev.anchor not in self.anchors:
                raise self.fail(ev.start_mark, f"alias *{ev.anchor} has no anchor &{ev.anchor} "
                                               "before it")
            node, size = self.anchors[ev.anchor]
            self.count(size, ev.start_mark)
            self.doc.alias_lines.append(ev.start_mark.line + 1)
            self.add(node, size, ev.start_mark)
        elif isinstance(ev, yaml.DocumentStartEvent):
            self.documents += 1
            if self.documents > 1:
                raise self.fail(ev.start_mark, "more than one YAML document in the file "
                                               "(a '---' line starts a second one)")

    def remember(self, anchor: str | None, node: yaml.Node, size: int) -> None:
        if anchor is not None:
            self.anchors[anchor] = (node, size)


def compose_document(text: str, source: str, max_values: int = MAX_YAML_VALUES,
                     max_depth: int = MAX_YAML_DEPTH) -> Document:
    """Compose YAML ``text`` into a :class:`Document` (safe, bounded, strict: see the module
    docstring).

    Raises
    ------
    YamlError
        ``source:line: problem`` for malformed text, a tag, a duplicate key, an alias bomb,
        nesting too deep or a second document.
    """
    composer = _Composer(source, max_values, max_depth)
    try:
        for ev in yaml.parse(text, Loader=_LOADER):
            composer.event(ev)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else 1
        problem = exc.problem or exc.context or "malformed YAML"
        raise YamlError(source, line, f"YAML syntax error: {problem}") from None
    except yaml.YAMLError as exc:
        msg = " ".join(str(exc).split())
        raise YamlError(source, 1, f"YAML syntax error: {msg}") from None
    return composer.doc


def compose(text: str, source: str) -> yaml.Node | None:
    """The node tree of YAML ``text`` (see :func:`compose_document`); None if empty."""
    return compose_document(text, source).root


def line_of(node: yaml.Node) -> int:
    """1-based line where ``node`` starts."""
    return node.start_mark.line + 1


def key_lines(node: yaml.Node, path: tuple = ()) -> dict[tuple, int]:
    """Map the path of every mapping key and list item under ``node`` to its 1-based line.

    Paths are tuples of keys (the key's text) and list positions, e.g. ``("Environment",
    "MaxTime")`` or ``("nodes", 3, "inputs", 0)``.
    """
    lines: dict[tuple, int] = {}
    work = [(node, path)]
    while work:
        n, p = work.pop()
        if isinstance(n, yaml.MappingNode):
            for k, v in n.value:
                lines[(*p, k.value)] = line_of(k)
                work.append((v, (*p, k.value)))
        elif isinstance(n, yaml.SequenceNode):
            for i, item in enumerate(n.value):
                lines[(*p, i)] = line_of(item)
                work.append((item, (*p, i)))
    return lines


_SAFE = yaml.constructor.SafeConstructor()


def to_python(node: yaml.Node) -> Any:
    """Plain Python data of a composed (sub)tree, as ``yaml.safe_load`` would give it.

    Scalars are built by PyYAML's safe constructor from their resolved standard tags (str,
    int, float, bool, null, timestamp); each alias gives an independent copy.
    """
    if isinstance(node, yaml.ScalarNode):
        build = _SAFE.yaml_constructors.get(node.tag)
        if build is None:
            return node.value
        return build(_SAFE, node)
    if isinstance(node, yaml.SequenceNode):
        return [to_python(item) for item in node.value]
    return {to_python(k): to_python(v) for k, v in node.value}


# ------------------------------------------------------------------- reading scalars
def scalar_text(node: yaml.Node, what: str) -> str:
    """The text of a scalar node; ValueError (``what``: expected a single value) otherwise."""
    if not isinstance(node, yaml.ScalarNode):
        raise ValueError(f"{what}: expected a single value, got a {_kind(node)}")
    return node.value


def _kind(node: yaml.Node) -> str:
    if isinstance(node, yaml.MappingNode):
        return "mapping"
    if isinstance(node, yaml.SequenceNode):
        return "list"
    return "value"


def read_float(node: yaml.Node, what: str) -> float:
    """Read a number the way c_bagel's ``atof`` would, rejecting what it would misread.

    A number too large for a float64 (``1e400``, which ``atof`` reads as inf) and a non-zero
    number too small for one (``1e-400``, read as 0) are errors; write ``inf`` or ``0``.

    Raises
    ------
    ValueError
        With a message naming ``what`` (the caller adds file, line and node).
    """
    text = scalar_text(node, what).strip()
    if _FLOAT_RE.fullmatch(text):
        x = float(text)
        if math.isinf(x) and "inf" not in text.lower():
            raise ValueError(f"{what}: {text} is too large for a float64 (it would be read as "
                             f"{'-' if x < 0 else ''}inf; write {'-' if x < 0 else ''}inf if "
                             "you mean it)")
        if x == 0.0 and re.search(r"[1-9]", text.lower().split("e")[0]):
            raise ValueError(f"{what}: {text} is too small for a float64 (it would be read as "
                             "0; write 0 if you mean it)")
        return x
    if text.lower() in (".inf", "+.inf", "-.inf", ".nan"):
        hint = text.replace(".", "")
        raise ValueError(f"{what}: write {hint!r} instead of {text!r} (c_bagel reads {text!r} as 0)")
    if text in ("", "~", "null", "Null", "NULL"):
        raise ValueError(f"{what}: missing number")
    raise ValueError(f"{what}: expected a number, got {text!r}")


def read_int(node: yaml.Node, what: str) -> int:
    """Read a non-negative integer (ids, port indices)."""
    text = scalar_text(node, what).strip()
    if _INT_RE.fullmatch(text):
        return int(text)
    raise ValueError(f"{what}: expected a non-negative integer, got {text!r}")


def read_flag(node: yaml.Node, what: str) -> bool:
    """Read ``ignore_for_sort``: an integer, non-zero meaning true (c_bagel uses ``atol``)."""
    text = scalar_text(node, what).strip()
    if _INT_RE.fullmatch(text):
        return int(text) != 0
    if text.lower() in ("true", "false", "yes", "no", "on", "off"):
        raise ValueError(f"{what}: write 1 or 0 instead of {text!r} (c_bagel reads {text!r} as 0)")
    raise ValueError(f"{what}: expected 0 or 1, got {text!r}")


# --------------------------------------------------------------------------- writing
def format_float(x: float) -> str:
    """Shortest round-trip text of ``x`` that c_bagel's ``atof`` reads back exactly."""
    x = float(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return repr(x)


def format_str(s: str) -> str:
    """``s`` as a YAML scalar: plain when unambiguous, else double-quoted (JSON escapes)."""
    if _PLAIN_RE.fullmatch(s) and s.lower() not in _YAML_WORDS:
        return s
    return json.dumps(s, ensure_ascii=False)


def format_flow(value: Any) -> str:
    """Any plain Python data as one line of flow-style YAML."""
    if isinstance(value, str):
        return format_str(value)
    if isinstance(value, bool) or value is None:
        return {True: "true", False: "false", None: "null"}[value]
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return format_float(value)
    text = yaml.safe_dump(value, default_flow_style=True, width=10**9, sort_keys=False,
                          allow_unicode=True)
    return text.strip()
