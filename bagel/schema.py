"""The JSON Schema (draft 2020-12) of the BAGEL graph file, shipped as ``graph.schema.json``.

The schema checks the *shape* of a file (keys, value types, node and merge type
names) so that an editor can flag mistakes while a graph is edited by hand. It
cannot check what needs the whole graph (ids that exist, port names, arity of
atomic nodes, sub-graph files); :func:`bagel.validate` does that.
"""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path
from typing import Any

from .errors import BagelError

__all__ = ["schema_path", "load_schema", "schema_modeline", "check_against_schema"]

_SCHEMA_FILE = "graph.schema.json"


def schema_path() -> Path:
    """Location of the installed ``graph.schema.json``.

    Returns
    -------
    path : Path
        Absolute path of the schema file inside the ``bagel`` package.
    """
    return Path(__file__).resolve().parent / _SCHEMA_FILE


@cache
def _schema_text() -> str:
    return schema_path().read_text(encoding="utf-8")


def load_schema() -> dict[str, Any]:
    """The schema as a dictionary (a fresh copy on each call).

    Returns
    -------
    schema : dict
        Parsed JSON Schema document.
    """
    return json.loads(_schema_text())


def schema_modeline() -> str:
    """The first line that makes VS Code's YAML extension check a graph file.

    Returns
    -------
    line : str
        ``# yaml-language-server: $schema=<file URI of the schema>``.
    """
    return f"# yaml-language-server: $schema={schema_path().as_uri()}"


def check_against_schema(data: Any, source: str = "<graph>") -> None:
    """Check parsed YAML data against the schema (needs the optional ``jsonschema``).

    Parameters
    ----------
    data : Any
        The document as ``yaml.safe_load`` returns it.
    source : str
        Name of the file, used in the error message.

    Raises
    ------
    BagelError
        If ``data`` does not match the schema (the first error, with its path in the
        document), or if ``jsonschema`` is not installed.
    """
    try:
        import jsonschema
    except ImportError as exc:
        raise BagelError("checking against the JSON Schema needs jsonschema: "
                         "pip install jsonschema") from exc
    validator = jsonschema.Draft202012Validator(load_schema())
    errors = sorted(validator.iter_errors(data), key=lambda e: list(e.absolute_path))
    if errors:
        first = errors[0]
        where = "/".join(str(p) for p in first.absolute_path) or "<document>"
        raise BagelError(f"{source}: {where}: {first.message}")
