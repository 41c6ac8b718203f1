"""``bolero eval`` and ``bolero replay``: score and show a controller on the robot."""

from __future__ import annotations

from .app import app  # noqa: F401
