"""``bolero bench CONFIG``: run a benchmark suite resumably (docs/bench.md).

The work is done by :func:`bolero_app.bench.run_bench`; this command parses options and
shows the progress on stderr.
"""

from __future__ import annotations

from pathlib import Path

import typer

from .output import console, wrote

__all__ = ["bench_cmd"]


def bench_cmd(
    config: Path = typer.Argument(..., help="Benchmark suite (.yml): problems, methods, seeds."),
    out: Path = typer.Option(None, "--out", "-o",
                             help="Results folder (default: runs/bench-<config-stem>); "
                                  "finished cells in it are kept, the rest run."),
    workers: int = typer.Option(None, "--workers", "-j", min=1,
                                help="Local processes, one cell each (default: all cores)."),
    dask: str = typer.Option(None, "--dask", metavar="ADDR",
                             help="Run the cells on the Dask scheduler at ADDR instead."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress display."),
) -> None:
    """Run every problem x method x seed cell of CONFIG not yet finished; write the summary."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from ..bench import load_bench_config, run_bench

    suite = load_bench_config(config)
    out = out or Path("runs") / f"bench-{config.stem}"
    if quiet:
        result = run_bench(suite, out, workers=workers, dask=dask)
    else:
        with Progress(TextColumn("[bold]bench"), BarColumn(), MofNCompleteColumn(),
                      TextColumn("{task.fields[last]}"), TimeElapsedColumn(),
                      console=console) as progress:
            bar = progress.add_task("bench", total=None, last="")

            def update(done: int, total: int, label: str) -> None:
                progress.update(bar, completed=done, total=total, last=label)

            result = run_bench(suite, out, workers=workers, dask=dask, progress=update)
    console.print(f"{result['ran']} cells run, {result['skipped']} finished cells kept",
                  highlight=False)
    for path in result["files"]:
        wrote(path)
