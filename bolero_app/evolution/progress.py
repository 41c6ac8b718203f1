"""Showing an evolution's progress on the terminal (rich), or as one line per generation.

Both displays take SABRE's :class:`sabre.GenerationReport` after every generation (the
speed and collision of the best individual are its ``mean_speed`` and ``collided``
metrics).
"""

from __future__ import annotations

import math
import time
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from sabre import GenerationReport

__all__ = ["LiveProgress", "LineProgress", "format_duration", "progress_table"]


def format_duration(seconds: float | None) -> str:
    """``1:05:03``, ``4:12`` or ``-`` for None/NaN."""
    if seconds is None or not math.isfinite(seconds):
        return "-"
    seconds = int(round(seconds))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


def _budget(info: GenerationReport) -> str:
    text = f"{info.evaluations}"
    if info.max_evaluations is not None:
        text += f" / {info.max_evaluations}"
    return text


def _speed(info: GenerationReport) -> str:
    speed = float(info.best_metrics.get("mean_speed", math.nan))
    if not math.isfinite(speed):
        return "-"
    return f"{speed:.3f} m/s" + (" (collided)" if info.best_metrics.get("collided") else "")


def progress_table(info: GenerationReport | None, title: str, started: float,
                   note: str = "") -> Any:
    """A rich table of the latest progress (``info`` None before the first generation)."""
    from rich.table import Table

    table = Table(title=title, show_header=False, box=None, pad_edge=False)
    table.add_column(style="bold")
    table.add_column()
    elapsed = time.monotonic() - started
    if info is None:
        table.add_row("generation", "0 (evaluating the initial population)")
        table.add_row("elapsed", format_duration(elapsed))
    else:
        gens = f"{info.generation + 1}"
        if info.max_generations is not None:
            gens += f" / {info.max_generations}"
        table.add_row("generations", gens)
        table.add_row("evaluations", _budget(info))
        table.add_row("best fitness", f"{info.best_fitness:.6g}")
        table.add_row("median fitness", f"{info.median_fitness:.6g}")
        table.add_row("best forward speed", _speed(info))
        table.add_row("species", str(info.n_species))
        table.add_row("evaluations/s", f"{info.evaluations_per_second:.2f}")
        table.add_row("elapsed", format_duration(elapsed))
        left = None if info.time_left is None else max(0.0, info.time_left - (elapsed - info.elapsed))
        table.add_row("time left (est.)", format_duration(left))
    if note:
        table.add_row("", note)
    return table


class LiveProgress:
    """A live rich table on the stderr console, refreshed while a generation is evaluated.

    Use as a context manager; call the object with each :class:`GenerationReport`.
    """

    def __init__(self, console: Any, title: str) -> None:
        from rich.live import Live

        self.console = console
        self.title = title
        self.started = time.monotonic()
        self.info: GenerationReport | None = None
        self.note = ""
        self._live = Live(console=console, refresh_per_second=2, transient=False,
                          get_renderable=self._render)

    def _render(self) -> Any:
        return progress_table(self.info, self.title, self.started, self.note)

    def __enter__(self) -> LiveProgress:
        self._live.__enter__()
        return self

    def __exit__(self, *exc: Any) -> None:
        self._live.__exit__(*exc)

    def __call__(self, info: GenerationReport) -> None:
        self.info = info

    def set_note(self, note: str) -> None:
        """A line shown under the table (e.g. "stopping after this generation")."""
        self.note = note


class LineProgress:
    """One plain line per generation on the console (for logs and non-terminals)."""

    def __init__(self, console: Any) -> None:
        self.console = console

    def __enter__(self) -> LineProgress:
        return self

    def __exit__(self, *exc: Any) -> None:
        return None

    def __call__(self, info: GenerationReport) -> None:
        self.console.print(
            f"gen {info.generation}: evals {_budget(info)}, best {info.best_fitness:.6g}, "
            f"median {info.median_fitness:.6g}, speed {_speed(info)}, species {info.n_species}, "
            f"{info.evaluations_per_second:.2f} evals/s, elapsed {format_duration(info.elapsed)}, "
            f"left {format_duration(info.time_left)}", highlight=False, soft_wrap=True)

    def set_note(self, note: str) -> None:
        """Print the note once."""
        self.console.print(note, highlight=False, soft_wrap=True)
