"""Helpers for conformance tests of every component: ``all_subclasses`` and ``assert_pickle``."""

from __future__ import annotations

import importlib
import inspect
import pickle
import pkgutil
from types import ModuleType

__all__ = ["all_subclasses", "assert_pickle"]


def assert_pickle(name: str, obj) -> None:
    """Raise AssertionError unless ``obj`` survives a pickle round trip (in memory).

    Parameters
    ----------
    name : str
        Name of the object, used in the message.
    obj : object
        The object to pickle.
    """
    try:
        pickle.loads(pickle.dumps(obj))
    except Exception as exc:  # any failure of the round trip is the finding
        raise AssertionError(f"{name} cannot be pickled: {type(exc).__name__}: {exc}") from exc


def all_subclasses(base_class: type, exclude_classes=(), root: ModuleType | str = "bolero_core",
                   verbose: int = 0) -> list[tuple[str, type]]:
    """Every concrete subclass of ``base_class`` defined anywhere in package ``root``.

    Parameters
    ----------
    base_class : type
        The interface, e.g. :class:`bolero_core.optimizer.Optimizer`.
    exclude_classes : str or iterable of str, optional
        Class names to leave out.
    root : module or str, optional (default: 'bolero_core')
        Package whose modules are imported and searched.
    verbose : int, optional (default: 0)
        Print the modules that cannot be imported.

    Returns
    -------
    subclasses : list of (str, type)
        ``(class name, class)``, sorted by name; abstract classes and the base
        class itself are left out.
    """
    if isinstance(root, str):
        root = importlib.import_module(root)
    if isinstance(exclude_classes, str):
        exclude_classes = (exclude_classes,)
    found: dict[str, type] = {}
    modules = [root] + [info.name for info in pkgutil.walk_packages(
        root.__path__, prefix=root.__name__ + ".", onerror=lambda name: None)]
    for module in modules:
        if isinstance(module, str):
            if ".test" in module:
                continue
            try:
                module = importlib.import_module(module)
            except ImportError as exc:  # an optional dependency is missing
                if verbose:
                    print(f"skipped {module}: {exc}")
                continue
        for _, cls in inspect.getmembers(module, inspect.isclass):
            if (issubclass(cls, base_class) and cls is not base_class
                    and not inspect.isabstract(cls) and cls.__name__ not in exclude_classes):
                found[f"{cls.__module__}.{cls.__qualname__}"] = cls
    return sorted(((cls.__name__, cls) for cls in found.values()), key=lambda item: item[0])
