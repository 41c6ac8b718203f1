"""Registry of named components (the ``type:`` strings of a config).

A config never calls an arbitrary callable (DESIGN.md sections 2 and 10). A ``type:``
names one of:

1. a **registered name**: an entry point of the group ``bolero.components`` of an
   installed package, or a name given to :func:`register` at run time;
2. a **dotted path** ``package.module.Class`` (or ``package.module:Class``), as in
   BOLeRo's configs, only when

   - ``package`` is an allowed package (:func:`allowed_packages`): ``bolero`` and
     ``bolero_core``, a package that registers components through the entry-point group,
     or one that the user allowed explicitly with :func:`allow_package`
     (``bolero run --allow-import PACKAGE``); this is checked *before* anything is
     imported, because importing a module runs its top-level code;
   - every part is a public Python identifier (no ``_`` prefix, so no ``__main__``);
   - it names a class, reached from its module without passing through another module,
     that implements the section's interface (a subclass of ``Environment``,
     ``BehaviorSearch``, ...): checked before the class is called.

Registering a name twice is an error; tests isolate the registry with
:func:`unregister`.
"""

from __future__ import annotations

import importlib
import inspect
import keyword
import types
from collections.abc import Callable
from importlib.metadata import entry_points
from typing import Any

from bagel.errors import did_you_mean

from .errors import RegistryError

__all__ = [
    "register",
    "unregister",
    "lookup",
    "make",
    "registered_names",
    "allowed_packages",
    "allow_package",
    "ENTRY_POINT_GROUP",
    "FIRST_PARTY_PACKAGES",
    "component_interfaces",
]

ENTRY_POINT_GROUP = "bolero.components"

#: Packages whose modules a dotted ``type:`` path may always import.
FIRST_PARTY_PACKAGES = ("bolero", "bolero_core")


def component_interfaces() -> tuple[type, ...]:
    """The interfaces a component implements; a dotted path must name a subclass of one."""
    # imported here, not at the top: the registry itself needs only the entry points, and
    # the interfaces' packages load every optimizer and environment
    from .behavior_search.base import BehaviorSearch, ContextualBehaviorSearch
    from .environment.base import Environment
    from .optimizer.base import ContextualOptimizer, Optimizer
    from .representation.base import Behavior, BehaviorTemplate

    return (Environment, BehaviorSearch, ContextualBehaviorSearch, Optimizer,
            ContextualOptimizer, Behavior, BehaviorTemplate)

# name -> object, or name -> "module:attr" string not yet imported
_REGISTRY: dict[str, Any] = {}
_ENTRY_POINTS_LOADED = False
# top-level packages of the entry points, and those allowed with allow_package()
_ENTRY_POINT_PACKAGES: set[str] = set()
_ALLOWED: set[str] = set()


def _load_entry_points() -> None:
    global _ENTRY_POINTS_LOADED
    if _ENTRY_POINTS_LOADED:
        return
    _ENTRY_POINTS_LOADED = True
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        _REGISTRY.setdefault(ep.name, ep.value)
        _ENTRY_POINT_PACKAGES.add(ep.value.split(":", 1)[0].split(".", 1)[0].strip())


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


def allowed_packages() -> list[str]:
    """Top-level packages that a dotted ``type:`` path may import, sorted."""
    _load_entry_points()
    return sorted(set(FIRST_PARTY_PACKAGES) | _ENTRY_POINT_PACKAGES | _ALLOWED)


def allow_package(name: str) -> None:
    """Let dotted ``type:`` paths import modules of the top-level package ``name``.

    The explicit opt-in for components that are not registered: only the package's
    classes that implement a section's interface can be constructed, but importing
    one of its modules runs that module's code, so allow only packages you trust.

    Raises
    ------
    RegistryError
        If ``name`` is not a top-level package name (``my_package``, not ``a.b``).
    """
    if not _is_public_identifier(name):
        raise RegistryError(f"allowed packages are top-level package names, got {name!r}")
    _ALLOWED.add(name)


def _is_public_identifier(part: str) -> bool:
    return part.isidentifier() and not keyword.iskeyword(part) and not part.startswith("_")


def _a(name: str) -> str:
    return f"an {name}" if name[:1] in "AEIOU" else f"a {name}"


def _interface_names(interfaces: tuple[type, ...]) -> str:
    return _a(" or ".join(cls.__name__ for cls in interfaces))


def _check_class(obj: Any, name: str, interfaces: tuple[type, ...]) -> None:
    if not isinstance(obj, type):
        raise RegistryError(f"{name!r} is {_a(type(obj).__name__)}, not a component class")
    if not issubclass(obj, interfaces):
        kind = next((c.__name__ for c in component_interfaces() if issubclass(obj, c)), None)
        if kind is None:
            raise RegistryError(f"{name!r} ({obj.__name__}) is not a component class: not a "
                                f"subclass of {', '.join(c.__name__ for c in interfaces)}")
        raise RegistryError(f"{name!r} ({obj.__name__}) is {_a(kind)}, not "
                            f"{_interface_names(interfaces)}")


def _split_dotted(path: str) -> tuple[str, list[str]]:
    if ":" in path:
        module_name, attr = path.split(":", 1)
        attrs = attr.split(".")
    else:
        module_name, _, attr = path.rpartition(".")
        attrs = [attr]
    parts = module_name.split(".") + attrs
    if not module_name or not all(_is_public_identifier(p) for p in parts):
        raise RegistryError(f"{path!r} is neither a registered name nor a dotted path "
                            "package.module.Class of public names")
    return module_name, attrs


def _import_dotted(path: str, interfaces: tuple[type, ...]) -> type:
    module_name, attrs = _split_dotted(path)
    package = module_name.split(".", 1)[0]
    allowed = allowed_packages()
    if package not in allowed:
        raise RegistryError(f"{path!r} is not a registered component type, and a config may "
                            f"import only from the packages {', '.join(allowed)} "
                            "(register the class, or allow its package explicitly: "
                            "docs/config.md)")
    try:
        module = importlib.import_module(module_name)
    except Exception as exc:  # the module's own code failed: still the config's problem
        raise RegistryError(f"cannot import module {module_name!r} for {path!r}: {exc}") from None
    obj: Any = module
    for part in attrs:
        try:
            obj = getattr(obj, part)
        except AttributeError:
            raise RegistryError(f"module {module_name!r} has no attribute "
                                f"{'.'.join(attrs)!r}") from None
        if isinstance(obj, types.ModuleType):
            raise RegistryError(f"{path!r} names a module, not a component class")
    _check_class(obj, path, interfaces)
    return obj


def lookup(name: str, interfaces: type | tuple[type, ...] | None = None) -> Callable[..., Any]:
    """Return the class or factory registered as ``name``, or the class at dotted path ``name``.

    Parameters
    ----------
    name : str
        A registered name or a dotted path (see the module docstring).
    interfaces : type or tuple of type, optional
        What the component must implement (a config section's interface). A registered
        class is checked against it; a registered factory function is trusted and its
        result is checked by the caller. A dotted path must name a subclass of it
        (default: of any of :func:`component_interfaces`).

    Raises
    ------
    RegistryError
        For an unknown name, a package that may not be imported, or anything but a class
        that implements ``interfaces``.
    """
    _load_entry_points()
    if isinstance(interfaces, type):
        interfaces = (interfaces,)
    if name in _REGISTRY:
        obj = _REGISTRY[name]
        if isinstance(obj, str):
            obj = _load_registered(name, obj)
        if interfaces and inspect.isclass(obj):
            _check_class(obj, name, interfaces)
        return obj
    if "." in name or ":" in name:
        return _import_dotted(name, interfaces or component_interfaces())
    raise RegistryError(f"unknown component type {name!r}{did_you_mean(name, _REGISTRY)}")


def _load_registered(name: str, target: str) -> Any:
    """Import the object of entry point ``target`` (installed code: trusted as it is)."""
    module_name, _, attr = target.partition(":")
    try:
        obj: Any = importlib.import_module(module_name.strip())
        for part in attr.strip().split(".") if attr else ():
            obj = getattr(obj, part)
    except Exception as exc:
        raise RegistryError(f"cannot load the registered component {name!r} ({target}): "
                            f"{exc}") from None
    _REGISTRY[name] = obj
    return obj


def make(name: str, **kwargs: Any) -> Any:
    """Build the component ``name`` with constructor arguments ``kwargs``."""
    return lookup(name)(**kwargs)
