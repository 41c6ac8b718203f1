"""Figures without pyplot: a matplotlib ``Figure`` saved by the file name's suffix.

Plots are made on :class:`matplotlib.figure.Figure` objects directly (no pyplot, no
global figure state, no GUI backend), so they work in worker threads and headless
sessions; PNG is rendered with Agg, SVG and PDF with matplotlib's vector backends.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from bolero_core.errors import BoleroError

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["FIGURE_FORMATS", "PlotError", "new_figure", "save_figure", "check_figure_path"]

#: Image formats that the plot commands write, by file suffix.
FIGURE_FORMATS = (".png", ".svg", ".pdf")


class PlotError(BoleroError):
    """A plot cannot be made from the given input (bad file name, empty data)."""


def check_figure_path(path: str | Path) -> Path:
    """Return ``path`` as a Path after checking its suffix.

    Raises
    ------
    PlotError
        If the suffix is not one of :data:`FIGURE_FORMATS`.
    """
    path = Path(path)
    if path.suffix.lower() not in FIGURE_FORMATS:
        raise PlotError(f"{path}: unknown image format {path.suffix or '(no suffix)'!r}; "
                        f"use one of {', '.join(FIGURE_FORMATS)}")
    return path


def new_figure(width: float = 8.0, height: float = 5.0) -> Figure:
    """A new figure (inches) with constrained layout, not registered with pyplot."""
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), layout="constrained")


def save_figure(fig: Figure, path: str | Path, dpi: int = 110) -> Path:
    """Write ``fig`` to ``path`` (format from the suffix) and return the path.

    The folder is created if needed.
    """
    path = check_figure_path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi, format=path.suffix[1:].lower())
    return path
