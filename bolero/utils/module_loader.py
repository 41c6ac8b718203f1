"""BOLeRo's ``bolero.utils.module_loader``: objects from nested ``type:`` mappings.

BOLeRo's loader builds *any* nested structure: a mapping with a ``type`` key is
a component (``type`` a registered name or a dotted path, optionally split
into ``package`` + ``type``), every other mapping, list or tuple is walked and
rebuilt, everything else is kept. :func:`bolero_core.config.from_dict` reads
configuration files with fixed sections instead (and errors that name file,
line and key); both find classes through :func:`bolero_core.registry.lookup`,
so a dotted path is held to the same rules (allowed packages, interface
classes only).
"""

from __future__ import annotations

import os
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from bolero_core.config import load, loads
from bolero_core.errors import ConfigError, RegistryError
from bolero_core.registry import lookup, registered_names

__all__ = ["from_dict", "from_yaml", "from_yaml_string"]


def from_dict(config: Any) -> Any:
    """Build every component of ``config``, leaves first.

    Parameters
    ----------
    config : mapping, list, tuple or any value
        A mapping with ``type`` (and optionally ``package``) is built with its
        other items as constructor arguments, after they were built themselves.

    Returns
    -------
    object
        The built structure: components in place of their mappings.

    Raises
    ------
    RegistryError
        If a ``type`` is unknown or may not be constructed (a ValueError).
    TypeError
        If a constructor does not take the given arguments.
    """
    if isinstance(config, Mapping):
        built = {key: from_dict(value) for key, value in config.items()}
        if "type" not in built:
            return built
        type_name = str(built.pop("type"))
        package = built.pop("package", None)
        if package:
            type_name = f"{package}.{type_name}"
        return _lookup(type_name)(**built)
    if isinstance(config, list | tuple):
        return [from_dict(value) for value in config]
    return config


def _lookup(type_name: str):
    """:func:`bolero_core.registry.lookup`, with BOLeRo's wording for its two common mistakes."""
    module_name, _, class_name = type_name.rpartition(".")
    if not module_name and type_name not in registered_names():
        raise RegistryError(f"{type_name!r} is not a registered name, and as a dotted path it "
                            "has an Empty module name: write package.module.Class")
    try:
        return lookup(type_name)
    except RegistryError as exc:
        module = sys.modules.get(module_name)  # imported by lookup if it was allowed
        if module is not None and not hasattr(module, class_name):
            raise RegistryError(f"class {class_name!r} does not exist in module "
                                f"{module_name!r}") from exc
        raise


def from_yaml(filename: str | os.PathLike, conf_path: str | os.PathLike | None = None) -> Any:
    """Build the objects of a YAML file (safe loader); see :func:`from_dict`.

    Parameters
    ----------
    filename : str or path
        The file, relative to ``conf_path``.
    conf_path : str or path, optional
        Folder of the file; default: the environment variable ``BL_CONF_PATH``
        (as in BOLeRo), else the current folder.

    Raises
    ------
    ConfigError
        If the file does not exist or is not a valid YAML mapping.
    """
    if conf_path is None:
        conf_path = os.environ.get("BL_CONF_PATH")
    path = Path(filename) if conf_path is None else Path(conf_path) / filename
    if not path.is_file():
        raise ConfigError(f"{path}: configuration file does not exist")
    return from_dict(load(path).data)


def from_yaml_string(text: str) -> Any:
    """Build the objects of a YAML mapping given as a string; see :func:`from_dict`."""
    return from_dict(loads(text).data)
