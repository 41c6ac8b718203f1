"""Fixtures of the back-end tests."""

from __future__ import annotations

import pytest


@pytest.fixture
def batch():
    """Twelve numeric candidates with their own seeds."""
    candidates = [float(c) for c in range(12)]
    seeds = [1000 + 7 * c for c in range(12)]
    return candidates, seeds
