"""The cells of a benchmark suite (problem x method x seed) and where each one's results go."""

from __future__ import annotations

from pathlib import Path

from .config import BenchConfig, Method, Problem

__all__ = ["Cell", "cells", "cell_folder", "DONE"]

#: Marker file of a finished cell.
DONE = "done"
Cell = tuple[Problem, Method, int]


def cells(config: BenchConfig) -> list[Cell]:
    """Every cell, interleaved by seed (seed 0 of every method first), so that a change
    of machine load affects every method alike."""
    return [(p, m, s) for s in config.seeds for p in config.problems for m in config.methods]


def cell_folder(out: Path, cell: Cell) -> Path:
    """``out/cells/<problem>/<method>-s<seed>``."""
    p, m, s = cell
    return Path(out) / "cells" / p.name / f"{m.name}-s{s}"
