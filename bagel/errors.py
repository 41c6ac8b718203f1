"""Exceptions and warnings of the bagel package."""

from __future__ import annotations

import difflib
from collections.abc import Iterable

__all__ = ["BagelError", "BagelWarning", "close_matches", "did_you_mean"]


class BagelError(ValueError):
    """A graph file or graph is invalid; the message names file, line and node or edge."""


class BagelWarning(UserWarning):
    """Something in a graph is suspicious but well defined (an unknown key, an unordered node)."""


def close_matches(word: str, candidates: Iterable[str], n: int = 3) -> list[str]:
    """Return up to ``n`` candidates close to ``word`` (difflib, cutoff 0.6)."""
    return difflib.get_close_matches(str(word), [str(c) for c in candidates], n=n, cutoff=0.6)


def did_you_mean(word: str, candidates: Iterable[str]) -> str:
    """Return ``" (did you mean 'a'?)"`` or ``" (did you mean 'a' or 'b'?)"``, or ``""``."""
    matches = close_matches(word, candidates)
    if not matches:
        return ""
    return " (did you mean " + " or ".join(repr(m) for m in matches) + "?)"
