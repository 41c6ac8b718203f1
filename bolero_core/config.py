"""Configuration files: read YAML, build the components and the controller.

Files are read by the project's one loader (:mod:`bagel.yamltext`: safe, strict about
duplicate keys, bounded) and the line of every key is kept; the components are built by
:mod:`bolero_core.components` (registered names and interface classes only). A
configuration has the sections ``Environment``, ``BehaviorSearch`` and ``Controller``
(BOLeRo's loaders also know top-level ``Optimizer`` and ``Behavior``); see
docs/config.md.

Every error is a :class:`~bolero_core.errors.ConfigError` that names the file,
the line, the section and the key::

    learning.yml:7: Controller: unknown key 'n_episode' (did you mean 'n_episodes'?)
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from bagel.yamltext import YamlError, load_yaml, read_yaml_file

from .behavior_search.base import BehaviorSearch, ContextualBehaviorSearch
from .components import SECTION_INTERFACES, SECTIONS, LoadedConfig, build_sections, from_dict
from .components import shown_name as _shown
from .controller import ContextualController, Controller
from .controller_options import CONTEXTUAL_OPTIONS, CONTROLLER_OPTIONS, canonical_options
from .environment.base import Environment
from .errors import ConfigError

__all__ = [
    "SECTIONS",
    "SECTION_INTERFACES",
    "LoadedConfig",
    "load",
    "loads",
    "from_yaml",
    "from_yaml_string",
    "from_dict",
    "build_controller",
    "resolved_config",
]


def load(path: str | Path, conf_path: str | Path | None = None) -> LoadedConfig:
    """Read a YAML configuration (safe loader) and the line of every key.

    Parameters
    ----------
    path : str or Path
        The configuration file.
    conf_path : str or Path, optional
        Folder that ``path`` is relative to (BOLeRo's ``conf_path``); default:
        the current folder.

    Raises
    ------
    ConfigError
        If the file cannot be read, is not valid YAML, is empty or is not a mapping
        (the one loader :mod:`bagel.yamltext`: no tags, no duplicate keys, bounded size).
    """
    path = Path(path) if conf_path is None else Path(conf_path) / path
    try:
        text = read_yaml_file(path, shown=str(path))
    except YamlError as exc:
        raise ConfigError(str(exc)) from None
    return loads(text, path)


def loads(text: str, source: Path | None = None) -> LoadedConfig:
    """Read a YAML configuration from a string (safe loader) and the line of every key.

    Parameters
    ----------
    text : str
        The YAML document.
    source : Path, optional
        Where it came from: errors name its file name, and components that take a
        ``config_dir`` get its folder. Default: ``<string>`` in the current folder.

    Raises
    ------
    ConfigError
        If the text is not valid YAML, is empty or is not a mapping.
    """
    if source is None:
        source = Path("<string>")
    shown = _shown(source)
    try:
        data, lines = load_yaml(text, shown)
    except YamlError as exc:
        raise ConfigError(str(exc)) from None
    if data is None:
        raise ConfigError(f"{shown}:1: the configuration is empty; it needs sections such as "
                          "'Environment:' and 'BehaviorSearch:'")
    if not isinstance(data, Mapping):
        raise ConfigError(f"{shown}:1: a configuration must be a mapping of sections, "
                          f"got {type(data).__name__}")
    return LoadedConfig(dict(data), source, lines)


def from_yaml(path: str | Path, conf_path: str | Path | None = None) -> dict:
    """Build the objects of a configuration file (``conf_path``: its folder); see
    :func:`from_dict`."""
    return build_sections(load(path, conf_path))


def from_yaml_string(text: str, conf_path: str | Path | None = None) -> dict:
    """Build the objects of a configuration given as a YAML string; see :func:`from_dict`.

    ``conf_path`` is the folder that relative paths in it (``config_dir``) refer
    to; default: the current folder. Errors name ``<string>`` and the line.
    """
    return build_sections(loads(text, Path(conf_path or ".") / "<string>"))


def build_controller(config: str | Path | Mapping | LoadedConfig, **options: Any) -> Controller:
    """Build a :class:`Controller` (or :class:`ContextualController`) from a configuration.

    A :class:`ContextualController` is chosen when the behaviour search is a
    contextual one. ``options`` override the ``Controller`` section.
    """
    if isinstance(config, str | Path):
        config = load(config)
    loaded = config if isinstance(config, LoadedConfig) else LoadedConfig(dict(config))
    objects = from_dict(loaded)
    if "Environment" not in objects:
        raise ConfigError(f"{loaded.location(())}section 'Environment' is missing")
    search = objects.get("BehaviorSearch")
    for section, value, kinds in (("Environment", objects["Environment"], (Environment,)),
                                  ("BehaviorSearch", search,
                                   (BehaviorSearch, ContextualBehaviorSearch, type(None)))):
        if not isinstance(value, kinds):
            raise ConfigError(f"{loaded.where((section, 'type'))}got a {type(value).__name__}, "
                              f"not a {kinds[0].__name__}")
    cls = ContextualController if isinstance(search, ContextualBehaviorSearch) else Controller
    try:
        return cls(objects, **options)
    except TypeError as exc:  # e.g. a plain search with a contextual environment
        raise ConfigError(f"{loaded.location(('Controller',))}{exc}") from exc
    except ConfigError as exc:
        section = getattr(exc, "section", None)
        if section is None or loaded.source is None:
            raise
        raise ConfigError(f"{loaded.location((section, 'type'))}{exc}") from exc


def resolved_config(config: Mapping | LoadedConfig, contextual: bool = False) -> dict:
    """The configuration with the Controller's options under their canonical names and
    defaults filled in (what ``bolero run`` stores beside the results)."""
    data = config.data if isinstance(config, LoadedConfig) else dict(config)
    out = {k: v for k, v in data.items() if k != "Controller"}
    defaults = {**CONTROLLER_OPTIONS, **(CONTEXTUAL_OPTIONS if contextual else {})}
    defaults.pop("evaluator")
    options = canonical_options(data.get("Controller") or {}, contextual=True)
    out["Controller"] = {**defaults, **{k: v for k, v in options.items() if k != "evaluator"}}
    return out
