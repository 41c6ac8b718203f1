"""bagel: a BAGEL-compatible hierarchical dataflow graph engine."""

from .errors import BagelError

__all__ = ["BagelError"]
