"""Errors of the parallel evaluation back-ends."""

from __future__ import annotations

from ..errors import BoleroError

__all__ = ["ParallelError"]


class ParallelError(BoleroError):
    """A back-end cannot be built or cannot run the task (bad address, unpicklable task, ...)."""
