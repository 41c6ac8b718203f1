"""Fixtures of the bagel tests."""

from __future__ import annotations

from pathlib import Path

import pytest

BAGEL_DATA = Path(__file__).resolve().parent.parent / "data" / "bagel"


@pytest.fixture
def bagel_data() -> Path:
    """Folder of the bagel test graphs."""
    return BAGEL_DATA
