"""bolero_core: BOLeRo's interfaces, optimizers, behaviours, environments and runner.

This package imports nothing from ``bagel``, ``sabre`` or ``locomotion_env`` at
module level; components are found by registered name (see :mod:`bolero_core.registry`).
"""

from .errors import BoleroError, ConfigError, RegistryError

__version__ = "0.1.0"

__all__ = ["BoleroError", "ConfigError", "RegistryError", "__version__"]
