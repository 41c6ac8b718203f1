"""``bolero run CONFIG.yml``: build a Controller from a config file and run it.

The work is done by :func:`bolero_app.learning.learn_from_config`, which also describes
the results folder; this command parses options and shows the progress on stderr.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

import typer

from .output import console

__all__ = ["run_cmd"]


def run_cmd(
    config: Path = typer.Argument(..., help="Learning configuration (.yml)."),
    out: Path = typer.Option(None, "--out", "-o",
                             help="Output folder (default: runs/<config-stem>-<timestamp>)."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress display."),
    workers: int = typer.Option(None, "--workers", "-j",
                                help="Worker processes for batch evaluation (default: in process)."),
    allow_import: list[str] = typer.Option(
        None, "--allow-import", metavar="PACKAGE",
        help="Let type: paths import classes of this package (repeatable; trusted code only)."),
) -> None:
    """Run the learning configured in CONFIG and store its results."""
    from ..learning import learn_from_config

    result = learn_from_config(config, out, workers=workers, allow_import=allow_import or (),
                               progress=None if quiet else _progress_bar)
    if not quiet:
        console.print(f"{len(result.feedbacks)} episodes, best feedback {result.best:.6g}; "
                      f"results in {result.out_dir} ({', '.join(sorted(result.written))})",
                      highlight=False, soft_wrap=True)


@contextmanager
def _progress_bar(total: int) -> Iterator[Callable[[int, float], None]]:
    """A rich progress bar of ``total`` episodes with the best feedback so far."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    with Progress(TextColumn("[bold]learning"), BarColumn(), MofNCompleteColumn(),
                  TextColumn("best {task.fields[best]}"), TimeElapsedColumn(),
                  console=console, transient=False) as progress:
        task = progress.add_task("learn", total=total, best="-")

        def update(i: int, best: float) -> None:
            progress.update(task, completed=i + 1, best=f"{best:.6g}")

        yield update
