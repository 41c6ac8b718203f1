"""Fixtures of the CPG tests."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import bagel

ROOT = Path(__file__).resolve().parents[2]
LIB = ROOT / "graphs" / "lib"
DEFAULT_GRAPH = ROOT / "graphs" / "easy4_cpg.yml"


@pytest.fixture(scope="module")
def lib_dir() -> Path:
    """The shipped module folder ``graphs/lib``."""
    return LIB


@pytest.fixture(scope="session")
def default_graph() -> bagel.Graph:
    """The shipped default controller (loaded once; copy before editing)."""
    return bagel.load_graph(DEFAULT_GRAPH)


def run_module(name: str, inputs) -> np.ndarray:
    """Step library module ``name`` once per row of ``inputs`` (graph input order)."""
    ev = bagel.load_graph(LIB / name).compile()
    return ev.run(np.asarray(inputs, dtype=float))
