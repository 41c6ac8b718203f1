"""Strict reading of YAML scalars and c_bagel-safe writing of YAML text.

Graph files are composed (not constructed) with PyYAML's safe loader, so every value keeps its
line mark and no tag can create objects. Scalars are then read from their *text*, the way
c_bagel reads them (``atof``/``atol`` on the scalar text, whatever the quoting), but strictly:
text that ``atof`` would silently turn into something else (``.inf``, ``1_000``, ``abc``) is
an error instead.
"""

from __future__ import annotations

import json
import math
import re
from typing import Any

import yaml

from .errors import BagelError

__all__ = [
    "compose",
    "line_of",
    "scalar_text",
    "read_float",
    "read_int",
    "read_flag",
    "to_python",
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


def compose(text: str, source: str) -> yaml.Node | None:
    """Compose YAML ``text`` into a node tree (safe: no object construction).

    Raises
    ------
    BagelError
        ``source:line: YAML syntax error: ...`` for malformed text.
    """
    try:
        return yaml.compose(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else 1
        problem = exc.problem or exc.context or "malformed YAML"
        raise BagelError(f"{source}:{line}: YAML syntax error: {problem}") from None
    except yaml.YAMLError as exc:
        msg = " ".join(str(exc).split())
        raise BagelError(f"{source}:1: YAML syntax error: {msg}") from None


def line_of(node: yaml.Node) -> int:
    """1-based line where ``node`` starts."""
    return node.start_mark.line + 1


def scalar_text(node: yaml.Node, what: str) -> str:
    """The text of a scalar node; BagelError (``what``: expected a scalar) otherwise."""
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

    Raises
    ------
    ValueError
        With a message naming ``what`` (the caller adds file, line and node).
    """
    text = scalar_text(node, what).strip()
    if _FLOAT_RE.fullmatch(text):
        return float(text)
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


def to_python(node: yaml.Node) -> Any:
    """Construct plain Python data from a composed node (safe constructor)."""
    return yaml.safe_load(yaml.serialize(node))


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


def reraise(exc: ValueError, prefix: str) -> BagelError:
    """Turn a ValueError from the readers into a BagelError with ``prefix: message``."""
    return BagelError(f"{prefix}: {exc}")
