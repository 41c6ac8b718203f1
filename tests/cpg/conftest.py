"""Fixtures of the CPG tests (shared paths and helpers live in cpg_helpers.py)."""

from __future__ import annotations

from pathlib import Path

import pytest
from cpg_helpers import DEFAULT_GRAPH, LIB

import bagel


@pytest.fixture(scope="module")
def lib_dir() -> Path:
    """The shipped module folder ``graphs/lib``."""
    return LIB


@pytest.fixture(scope="session")
def default_graph() -> bagel.Graph:
    """The shipped default controller (loaded once; copy before editing)."""
    return bagel.load_graph(DEFAULT_GRAPH)
