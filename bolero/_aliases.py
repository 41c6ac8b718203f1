"""Make BOLeRo's module paths aliases of the :mod:`bolero_core` modules that hold the code."""

from __future__ import annotations

import importlib
import sys
from collections.abc import Mapping

__all__ = ["alias_modules"]


def alias_modules(package: str, modules: Mapping[str, str]) -> None:
    """Register ``package.name`` as another name of each module in ``modules``.

    Parameters
    ----------
    package : str
        The compatibility package, e.g. ``"bolero.optimizer"``.
    modules : mapping of str to str
        BOLeRo's submodule name -> the dotted name of our module.

    After this, ``import package.name`` and ``from package.name import X`` give the
    very module object of ours (one module, two names), and it is an attribute
    of the package as an imported submodule would be.
    """
    parent = sys.modules[package]
    for name, target in modules.items():
        module = importlib.import_module(target)
        sys.modules[f"{package}.{name}"] = module
        setattr(parent, name, module)
