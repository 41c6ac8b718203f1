"""Exception hierarchy of bolero_core (DESIGN.md section 11, habit 1).

Suggestions for a misspelt name come from the project's one helper,
:func:`bagel.errors.did_you_mean`.
"""

from __future__ import annotations

__all__ = ["BoleroError", "ConfigError", "RegistryError"]


class BoleroError(ValueError):
    """Root of every error that bolero_core raises on bad user input."""


class ConfigError(BoleroError):
    """A configuration file or dictionary is malformed.

    The message names the file (when there is one), the line, the section and the key.
    """


class RegistryError(BoleroError):
    """A component name is unknown or registered twice."""
