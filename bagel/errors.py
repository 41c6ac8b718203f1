"""Exceptions of the bagel package."""

from __future__ import annotations

__all__ = ["BagelError"]


class BagelError(ValueError):
    """A graph file or graph is invalid; the message names file, line and node or edge."""
