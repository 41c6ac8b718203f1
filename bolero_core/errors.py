"""Exception hierarchy of bolero_core (DESIGN.md section 11, habit 1)."""

from __future__ import annotations

import difflib
from collections.abc import Iterable

__all__ = ["BoleroError", "ConfigError", "RegistryError", "close_matches"]


class BoleroError(ValueError):
    """Root of every error that bolero_core raises on bad user input."""


class ConfigError(BoleroError):
    """A configuration file or dictionary is malformed.

    The message names the file (when there is one), the line, the section and the key.
    """


class RegistryError(BoleroError):
    """A component name is unknown or registered twice."""


def close_matches(word: str, candidates: Iterable[str]) -> str:
    """Return a " (did you mean ...?)" hint for a misspelt name, or an empty string."""
    matches = difflib.get_close_matches(word, list(candidates), n=3, cutoff=0.6)
    if not matches:
        return ""
    return " (did you mean " + ", ".join(repr(m) for m in matches) + "?)"
