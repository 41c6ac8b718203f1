"""Extern nodes: node types implemented in Python and registered by name.

A graph file names an implementation with ``type: EXTERN`` and ``extern_name: NAME``; the
name is looked up in this registry, which is filled from the entry-point group
``bagel.nodes`` and by :func:`register_extern`. A graph file can never name arbitrary code:
an unknown extern name is an error.

An implementation is a class (subclass :class:`ExternNode` for the defaults) with

* ``input_names`` / ``output_names``: tuples of port names (fixing the port counts),
* ``parameter_defaults``: dict of parameter name to float (the tunable numbers),
* ``__init__(self, parameters, batch)``: ``parameters`` maps every parameter name to a
  float (or, in a batch with per-instance parameters, an array of shape (batch,));
  ``batch`` is None for a single instance or the number of instances,
* ``reset(self)``: clear the internal state,
* ``step(self, inputs)``: ``inputs`` is a list with one value per input port (floats, or
  arrays of shape (batch,)); return a sequence with one value per output port,
* ``set_parameters(self, parameters)``: take new parameter values (same form as in
  ``__init__``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from importlib.metadata import entry_points
from typing import Any, ClassVar

from .errors import BagelError, did_you_mean

__all__ = [
    "ExternNode",
    "register_extern",
    "unregister_extern",
    "lookup_extern",
    "registered_externs",
    "ENTRY_POINT_GROUP",
]

ENTRY_POINT_GROUP = "bagel.nodes"

# name -> class, or name -> entry point not yet loaded
_REGISTRY: dict[str, Any] = {}
_ENTRY_POINTS_LOADED = False


class ExternNode:
    """Base class of extern node implementations (see the module docstring).

    Parameters
    ----------
    parameters : mapping of str to float or array
        Value of every declared parameter.
    batch : int or None
        Number of instances evaluated at once (values are then arrays of shape (batch,)).

    Attributes
    ----------
    parameters : dict
        Current parameter values.
    batch : int or None
        As given.
    """

    input_names: ClassVar[tuple[str, ...]] = ()
    output_names: ClassVar[tuple[str, ...]] = ()
    parameter_defaults: ClassVar[dict[str, float]] = {}

    def __init__(self, parameters: Mapping[str, Any], batch: int | None = None) -> None:
        self.parameters = dict(parameters)
        self.batch = batch

    def set_parameters(self, parameters: Mapping[str, Any]) -> None:
        """Take new parameter values."""
        self.parameters.update(parameters)

    def reset(self) -> None:
        """Clear the internal state (nothing by default)."""

    def step(self, inputs: Sequence[Any]) -> Sequence[Any]:
        """Compute the outputs from the merged input values."""
        raise NotImplementedError


def _check_class(name: str, cls: Any) -> None:
    for attr in ("input_names", "output_names"):
        names = getattr(cls, attr, None)
        if not isinstance(names, tuple | list) or not all(isinstance(n, str) for n in names):
            raise BagelError(f"extern node {name!r}: {attr} must be a tuple of str")
        if len(set(names)) != len(names):
            raise BagelError(f"extern node {name!r}: duplicate names in {attr}")
    defaults = getattr(cls, "parameter_defaults", {})
    if not isinstance(defaults, Mapping):
        raise BagelError(f"extern node {name!r}: parameter_defaults must be a dict")
    for attr in ("step", "reset"):
        if not callable(getattr(cls, attr, None)):
            raise BagelError(f"extern node {name!r}: missing method {attr}()")


def _load_entry_points() -> None:
    global _ENTRY_POINTS_LOADED
    if _ENTRY_POINTS_LOADED:
        return
    _ENTRY_POINTS_LOADED = True
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        _REGISTRY.setdefault(ep.name, ep)


def register_extern(name: str, cls: type) -> None:
    """Register extern node class ``cls`` under ``name``.

    Raises
    ------
    BagelError
        If ``name`` is registered already or ``cls`` lacks the required attributes.
    """
    _load_entry_points()
    if name in _REGISTRY:
        raise BagelError(f"extern node name {name!r} is registered already")
    _check_class(name, cls)
    _REGISTRY[name] = cls


def unregister_extern(name: str) -> None:
    """Remove ``name`` from the registry (tests use it to isolate the registry)."""
    _REGISTRY.pop(name, None)


def registered_externs() -> list[str]:
    """All registered extern names, sorted."""
    _load_entry_points()
    return sorted(_REGISTRY)


def lookup_extern(name: str) -> type:
    """The class registered as ``name``.

    Raises
    ------
    BagelError
        If no class is registered under ``name`` (with the close matches).
    """
    _load_entry_points()
    if name not in _REGISTRY:
        raise BagelError(f"unknown extern node {name!r}{did_you_mean(name, _REGISTRY)}")
    obj = _REGISTRY[name]
    if not isinstance(obj, type):
        try:
            obj = obj.load()
        except Exception as exc:  # a broken plug-in must not crash graph loading
            raise BagelError(f"extern node {name!r}: cannot load entry point: {exc}") from exc
        _check_class(name, obj)
        _REGISTRY[name] = obj
    return obj
