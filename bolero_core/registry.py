"""Registry of named components (`type:` strings of a config).

Components are found by registered name through the entry-point group
``bolero.components`` (DESIGN.md section 2), or by a dotted path
``package.module.Class`` as in BOLeRo's Python configs. Registering a name twice
is an error.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from importlib.metadata import entry_points
from typing import Any

from .errors import RegistryError, close_matches

__all__ = ["register", "unregister", "lookup", "make", "registered_names", "ENTRY_POINT_GROUP"]

ENTRY_POINT_GROUP = "bolero.components"

# name -> object, or name -> "module:attr" string not yet imported
_REGISTRY: dict[str, Any] = {}
_ENTRY_POINTS_LOADED = False


def _load_entry_points() -> None:
    global _ENTRY_POINTS_LOADED
    if _ENTRY_POINTS_LOADED:
        return
    _ENTRY_POINTS_LOADED = True
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        _REGISTRY.setdefault(ep.name, ep.value)


def register(name: str, obj: Any) -> None:
    """Register ``obj`` (a class or factory) under ``name``.

    Raises
    ------
    RegistryError
        If ``name`` is registered already.
    """
    _load_entry_points()
    if name in _REGISTRY:
        raise RegistryError(f"component name {name!r} is registered already")
    _REGISTRY[name] = obj


def unregister(name: str) -> None:
    """Remove ``name`` from the registry (used by tests to isolate it)."""
    _REGISTRY.pop(name, None)


def registered_names() -> list[str]:
    """All registered component names, sorted."""
    _load_entry_points()
    return sorted(_REGISTRY)


def _import_dotted(path: str) -> Any:
    if ":" in path:
        module_name, attr = path.split(":", 1)
    else:
        module_name, _, attr = path.rpartition(".")
    if not module_name:
        raise RegistryError(f"{path!r} is neither a registered name nor a dotted path")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise RegistryError(f"cannot import module {module_name!r} for {path!r}: {exc}") from exc
    try:
        obj = module
        for part in attr.split("."):
            obj = getattr(obj, part)
    except AttributeError as exc:
        raise RegistryError(f"module {module_name!r} has no attribute {attr!r}") from exc
    return obj


def lookup(name: str) -> Callable[..., Any]:
    """Return the class or factory registered as ``name`` (or at dotted path ``name``)."""
    _load_entry_points()
    if name in _REGISTRY:
        obj = _REGISTRY[name]
        if isinstance(obj, str):
            obj = _import_dotted(obj)
            _REGISTRY[name] = obj
        return obj
    if "." in name or ":" in name:
        return _import_dotted(name)
    raise RegistryError(f"unknown component type {name!r}{close_matches(name, _REGISTRY)}")


def make(name: str, **kwargs: Any) -> Any:
    """Build the component ``name`` with constructor arguments ``kwargs``."""
    return lookup(name)(**kwargs)
