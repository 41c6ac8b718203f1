"""``bolero run CONFIG.yml``: build a Controller from a config file and run it."""

from __future__ import annotations

from .app import app  # noqa: F401
