"""Exception hierarchy of bolero_core (DESIGN.md section 11, habit 1).

Suggestions for a misspelt name come from the project's one helper,
:func:`bagel.errors.did_you_mean`.
"""

from __future__ import annotations

import reprlib
from typing import Any

__all__ = ["BoleroError", "KeyedError", "ConfigError", "RegistryError", "brief"]


class BoleroError(ValueError):
    """Root of every error that bolero_core raises on bad user input."""


class KeyedError:
    """Mixin of an error about one key, whose message may not carry the file and line yet.

    Parameters
    ----------
    message : str
        What is wrong.
    key : str, optional
        The offending key (dotted for a nested one); the caller that knows where the key
        was written adds the file and line.

    Attributes
    ----------
    key : str or None
        As given.
    """

    def __init__(self, message: str, key: str | None = None) -> None:
        super().__init__(message)
        self.key = key


class ConfigError(KeyedError, BoleroError):
    """A configuration file or dictionary is malformed.

    The message names the file (when there is one), the line, the section and the key
    (``key``: see :class:`KeyedError`).
    """


class RegistryError(BoleroError):
    """A component name is unknown or registered twice."""


_REPR = reprlib.Repr()
_REPR.maxstring = _REPR.maxother = 60
_REPR.maxlist = _REPR.maxtuple = _REPR.maxdict = _REPR.maxset = 4
_REPR.maxlevel = 2
_MAX_BRIEF = 80


def brief(value: Any) -> str:
    """``repr(value)``, at most about 80 characters: an error message stays one short line,
    whatever a file holds."""
    text = _REPR.repr(value)
    return text if len(text) <= _MAX_BRIEF else text[:_MAX_BRIEF - 3] + "..."
