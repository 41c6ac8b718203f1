"""Command-line module `plot_cpg` (filled in by its feature)."""

from __future__ import annotations
