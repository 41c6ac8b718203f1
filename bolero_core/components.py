"""Components of a configuration: build environments, searches and behaviours from ``type:``
mappings.

A configuration has the sections ``Environment``, ``BehaviorSearch`` and ``Controller``
(BOLeRo's loaders also know top-level ``Optimizer`` and ``Behavior``). A mapping with a
``type:`` key is a component: ``type`` is a registered name (entry-point group
``bolero.components``, e.g. ``cmaes_optimizer``) or a dotted ``package.module.Class`` of an
allowed package that implements the section's interface, checked before anything is
imported or called (:mod:`bolero_core.registry`); the other keys are constructor arguments,
passed unchanged (CamelCase keys such as ``MaxTime`` reach components that accept them).
Nested components are built first. Keys are checked against the constructor's signature
before it is called; when the constructor has a ``config_dir`` parameter that the file does
not set, it receives the folder of the configuration file (for relative paths such as
``ConfigFile:``).

Reading files is :mod:`bolero_core.config`'s job; this module only builds, so that the
:class:`~bolero_core.controller.Controller` can build a mapping it is given without
importing the file reader (which builds controllers).
"""

from __future__ import annotations

import inspect
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from bagel.errors import did_you_mean

from .behavior_search.base import BehaviorSearch, ContextualBehaviorSearch
from .controller_options import canonical_options
from .environment.base import Environment
from .errors import BoleroError, ConfigError, RegistryError
from .optimizer.base import ContextualOptimizer, Optimizer
from .registry import component_interfaces, lookup
from .representation.base import Behavior, BehaviorTemplate

__all__ = ["SECTIONS", "SECTION_INTERFACES", "LoadedConfig", "from_dict", "build_sections",
           "shown_name"]

#: Top-level sections a configuration may have.
SECTIONS = ("Environment", "BehaviorSearch", "Controller", "Optimizer", "Behavior")

#: The interfaces a component of each section implements (checked before it is built;
#: a component nested in another may implement any of ``registry.component_interfaces()``).
SECTION_INTERFACES: dict[str, tuple[type, ...]] = {
    "Environment": (Environment,),
    "BehaviorSearch": (BehaviorSearch, ContextualBehaviorSearch),
    "Optimizer": (Optimizer, ContextualOptimizer),
    "Behavior": (Behavior, BehaviorTemplate),
}


@dataclass
class LoadedConfig:
    """A configuration as read from a file.

    Attributes
    ----------
    data : dict
        The plain YAML data.
    source : Path or None
        The file it came from.
    lines : dict of tuple to int
        Line (1-based) of every key, by its path (``("Controller", "n_episodes")``).
    """

    data: dict
    source: Path | None = None
    lines: dict[tuple, int] = field(default_factory=dict)

    def location(self, path: tuple) -> str:
        """``file:line: `` of ``path`` (of its closest parent with a line), or ``''``."""
        if self.source is None:
            return ""
        shown = shown_name(self.source)
        for n in range(len(path), 0, -1):
            line = self.lines.get(tuple(path[:n]))
            if line is not None:
                return f"{shown}:{line}: "
        return f"{shown}: "

    def where(self, path: tuple) -> str:
        """``file:line: Section.sub: `` prefix of an error about the key at ``path``."""
        section = ".".join(str(p) for p in path[:-1]) if len(path) > 1 else str(path[0])
        return f"{self.location(path)}{section}: "


def shown_name(source: Path) -> str:
    """How errors name a configuration: the path as given (``<string>`` for a string)."""
    return source.name if source.name.startswith("<") else str(source)


def from_dict(config: Mapping | LoadedConfig) -> dict:
    """Build the objects of a configuration.

    Parameters
    ----------
    config : mapping or LoadedConfig
        Sections (see :data:`SECTIONS`); component sections are ``type:``
        mappings, ``Controller`` holds the controller's options.

    Returns
    -------
    objects : dict
        The same sections with every component built; ``Controller`` stays a
        mapping of (checked) options.
    """
    if not isinstance(config, LoadedConfig):
        if not isinstance(config, Mapping):
            raise ConfigError(f"a configuration must be a mapping of sections, got "
                              f"{type(config).__name__}")
        config = LoadedConfig(dict(config))
    return build_sections(config)


def build_sections(loaded: LoadedConfig) -> dict:
    out: dict[str, Any] = {}
    for section, value in loaded.data.items():
        if section not in SECTIONS:
            raise ConfigError(f"{loaded.location((section,))}unknown section "
                              f"{section!r}{did_you_mean(str(section), SECTIONS)}")
        if section == "Controller":
            out[section] = _check_controller_section(value, loaded)
        else:
            out[section] = _build(value, (section,), loaded)
    return out


def _check_controller_section(value: Any, loaded: LoadedConfig) -> dict:
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise ConfigError(f"{loaded.where(('Controller', ''))}expected a mapping of options, got "
                          f"{type(value).__name__}")
    try:  # names and values, checked where the controller's options are defined
        canonical_options(value, contextual=True)
    except ConfigError as exc:
        raise ConfigError(f"{loaded.location(('Controller', exc.key))}{exc}") from None
    return dict(value)


def _build(spec: Any, path: tuple, loaded: LoadedConfig) -> Any:
    if isinstance(spec, Mapping):
        if "type" not in spec:
            return {k: _build(v, path + (k,), loaded) for k, v in spec.items()}
        return _build_component(spec, path, loaded)
    if isinstance(spec, list):
        return [_build(v, path + (i,), loaded) for i, v in enumerate(spec)]
    return spec


def _build_component(spec: Mapping, path: tuple, loaded: LoadedConfig) -> Any:
    type_name = spec["type"]
    if not isinstance(type_name, str) or not type_name:
        raise ConfigError(f"{loaded.where(path + ('type',))}'type' must be a component name, "
                          f"got {type_name!r}")
    interfaces = SECTION_INTERFACES.get(path[0]) if len(path) == 1 else component_interfaces()
    try:
        factory = lookup(type_name, interfaces)
    except RegistryError as exc:
        raise ConfigError(f"{loaded.where(path + ('type',))}{exc}") from exc
    kwargs = {k: _build(v, path + (k,), loaded) for k, v in spec.items() if k != "type"}
    _check_arguments(factory, type_name, kwargs, path, loaded)
    try:
        return factory(**kwargs)
    except (BoleroError, ValueError, TypeError) as exc:
        raise _constructor_error(exc, type_name, path, loaded) from exc


def _constructor_error(exc: Exception, type_name: str, path: tuple,
                       loaded: LoadedConfig) -> ConfigError:
    """The error of a component's constructor, at the file and line it concerns.

    An error that names a file of its own (a component's ``ConfigFile``) keeps it; one that
    names a ``key`` of the component's arguments (``exc.key``, dotted for nested keys) is
    placed at that key's line of this configuration.
    """
    if getattr(exc, "file", None) is not None:
        return ConfigError(str(exc))
    key = getattr(exc, "key", None)
    if isinstance(key, str) and key:
        section = ".".join(str(p) for p in path)
        return ConfigError(f"{loaded.location(path + tuple(key.split('.')))}{section}: {exc}")
    return ConfigError(f"{loaded.where(path + ('type',))}cannot build {type_name!r}: {exc}")


def _check_arguments(factory, type_name: str, kwargs: dict, path: tuple,
                     loaded: LoadedConfig) -> None:
    try:
        params = inspect.signature(factory).parameters
    except (TypeError, ValueError):  # builtins without a signature: let the call decide
        return
    named = {n: p for n, p in params.items()
             if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)}
    takes_any = any(p.kind is p.VAR_KEYWORD for p in params.values())
    if "config_dir" in named and "config_dir" not in kwargs and loaded.source is not None:
        kwargs["config_dir"] = str(loaded.source.parent)
    if not takes_any:
        for key in kwargs:
            if key not in named:
                raise ConfigError(f"{loaded.where(path + (key,))}unknown key {key!r} for "
                                  f"{type_name!r}{did_you_mean(str(key), named)}")
    missing = [n for n, p in named.items() if p.default is p.empty and n not in kwargs]
    if missing:
        raise ConfigError(f"{loaded.where(path + ('type',))}{type_name!r} needs "
                          + ", ".join(repr(m) for m in missing))
