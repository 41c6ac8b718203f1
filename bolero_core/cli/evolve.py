"""``bolero evolve`` and ``bolero report``: locomotion evolution and its results."""

from __future__ import annotations

from .app import app  # noqa: F401
