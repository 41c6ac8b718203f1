"""Paths and helpers shared by the CPG tests (a uniquely named module, not conftest)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import bagel

ROOT = Path(__file__).resolve().parents[2]
LIB = ROOT / "graphs" / "lib"
DEFAULT_GRAPH = ROOT / "graphs" / "easy4_cpg.yml"


def run_module(name: str, inputs) -> np.ndarray:
    """Step library module ``name`` once per row of ``inputs`` (graph input order)."""
    ev = bagel.load_graph(LIB / name).compile()
    return ev.run(np.asarray(inputs, dtype=float))
