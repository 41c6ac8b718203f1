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

__all__ = ["FIGURE_FORMATS", "PlotError", "new_figure", "save_figure", "check_figure_path",
           "fit_text", "set_title"]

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


def fit_text(fig: Figure, text: str, size: float | str | None = None, share: float = 0.94) -> str:
    """``text`` with line breaks between words so that every line fits the figure's width.

    A title wider than its figure is cut at the edges (constrained layout moves it, but
    does not shrink or wrap it), so long run and graph names are wrapped instead.

    Parameters
    ----------
    fig : Figure
    text : str
        The text; its own line breaks are kept.
    size : float or str, optional
        Font size (points or a name such as ``"large"``); default the axes title size.
    share : float
        Fraction of the figure's width a line may take.
    """
    import matplotlib as mpl
    from matplotlib.font_manager import FontProperties
    from matplotlib.textpath import text_to_path

    prop = FontProperties(size=mpl.rcParams["axes.titlesize"] if size is None else size)
    room = fig.get_figwidth() * 72.0 * share  # points

    def width(line: str) -> float:
        return text_to_path.get_text_width_height_descent(line, prop, ismath=False)[0]

    def pieces(word: str) -> list[str]:
        # a word wider than a line (a long path or run name) is broken where it must be
        out = [""]
        for char in word:
            if out[-1] and width(out[-1] + char) > room:
                out.append("")
            out[-1] += char
        return out

    lines = []
    for paragraph in text.split("\n"):
        line = ""
        for word in paragraph.split(" "):
            for piece in pieces(word) if width(word) > room else [word]:
                candidate = f"{line} {piece}" if line else piece
                if line and width(candidate) > room:
                    lines.append(line)
                    line = piece
                else:
                    line = candidate
        lines.append(line)
    return "\n".join(lines)


def set_title(ax, title: str, detail: str = "") -> None:
    """Give ``ax`` a title that fits its figure: ``title``, then ``detail`` on its own line."""
    fig = ax.get_figure()
    ax.set_title(fit_text(fig, title if not detail else f"{title}\n{detail}"))


def save_figure(fig: Figure, path: str | Path, dpi: int = 110) -> Path:
    """Write ``fig`` to ``path`` (format from the suffix) and return the path.

    The folder is created if needed.
    """
    path = check_figure_path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi, format=path.suffix[1:].lower())
    return path
