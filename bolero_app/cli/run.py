"""``bolero run CONFIG.yml``: build a Controller from a config file and run it.

The results go to an output folder (``--out``; default
``runs/<config-stem>-<timestamp>`` under the current folder): ``feedbacks.csv``
(feedback per episode), ``best_parameters.npy`` (when the best behaviour has a
parameter vector), the search's own results (``write_results``, when the
Controller's ``log_results`` is on), ``config.yml`` (the resolved config) and
``metadata.json`` (package versions, machine, seed, start and end time, as for
``bolero evolve``). Progress is shown on stderr.
"""

from __future__ import annotations

import csv
import io
import os
import tempfile
import time
from pathlib import Path
from typing import Any

import typer

from .app import app, console

__all__ = ["run_cmd", "default_output_dir", "write_run_results"]


@app.command("run")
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
    from functools import partial

    import numpy as np

    from bolero_core.config import build_controller, load, resolved_config
    from bolero_core.controller import ContextualController
    from bolero_core.registry import allow_package

    for package in allow_import or ():
        allow_package(package)

    from ..evolution.metadata import collect_metadata

    loaded = load(config)
    options: dict[str, Any] = {}
    if workers is not None:
        from bolero_core.parallel import make_evaluator

        options["evaluator"] = partial(make_evaluator, workers=workers)
    controller = build_controller(loaded, **options)
    out_dir = out if out is not None else default_output_dir(config)
    metadata = collect_metadata(getattr(controller, "seed", 0), workers=workers)
    best = [-np.inf]

    def record_best(feedback) -> float:
        best[0] = max(best[0], float(np.sum(feedback)))
        return best[0]

    try:
        if quiet:
            feedbacks = controller.learn(callback=lambda i, f: record_best(f))
        else:
            feedbacks = _learn_with_progress(controller, record_best)
    finally:
        controller.close()
    contextual = isinstance(controller, ContextualController)
    written = write_run_results(controller, feedbacks, out_dir,
                                resolved_config(loaded, contextual=contextual), metadata)
    if not quiet:
        console.print(f"{len(feedbacks)} episodes, best feedback {best[0]:.6g}; "
                      f"results in {out_dir} ({', '.join(sorted(written))})", highlight=False)


def _learn_with_progress(controller, record_best):
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    with Progress(TextColumn("[bold]learning"), BarColumn(), MofNCompleteColumn(),
                  TextColumn("best {task.fields[best]}"), TimeElapsedColumn(),
                  console=console, transient=False) as progress:
        task = progress.add_task("learn", total=controller.n_episodes, best="-")

        def callback(i: int, feedback) -> None:
            progress.update(task, completed=i + 1, best=f"{record_best(feedback):.6g}")

        return controller.learn(callback=callback)


def default_output_dir(config: Path, root: Path | None = None) -> Path:
    """``runs/<config-stem>-<YYYYmmdd-HHMMSS>`` under ``root`` (the current folder); a
    numeric suffix keeps it unique."""
    base = (root or Path.cwd()) / "runs" / f"{Path(config).stem}-{time.strftime('%Y%m%d-%H%M%S')}"
    candidate, n = base, 1
    while candidate.exists():
        n += 1
        candidate = base.with_name(f"{base.name}-{n}")
    return candidate


def _atomic_write(path: Path, data: bytes) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-")
    with os.fdopen(fd, "wb") as f:
        f.write(data)
    os.replace(tmp, path)


def write_run_results(controller, feedbacks, out_dir: Path, resolved: dict,
                      metadata: dict | None = None) -> list[str]:
    """Store a finished run in ``out_dir`` and return the names written.

    Parameters
    ----------
    controller : Controller
        The controller after :meth:`~bolero_core.controller.Controller.learn`.
    feedbacks : array or list
        What ``learn`` returned (one entry per episode).
    out_dir : Path
        Output folder (created).
    resolved : dict
        The resolved configuration, stored as ``config.yml``.
    metadata : dict, optional
        :func:`~bolero_app.evolution.metadata.collect_metadata` of the run's start, stored
        as ``metadata.json`` with its end time and status "finished" (default: collected now).
    """
    import numpy as np
    import yaml

    from ..evolution.metadata import collect_metadata, now_iso, write_json

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []

    text = io.StringIO()
    writer = csv.writer(text)
    rows = [np.atleast_1d(np.asarray(f, dtype=float)) for f in feedbacks]
    width = max((len(r) for r in rows), default=1)
    writer.writerow(["episode"] + (["feedback"] if width == 1 else
                                   [f"feedback_{i}" for i in range(width)]))
    for i, row in enumerate(rows):
        writer.writerow([i] + [repr(float(v)) for v in row])
    _atomic_write(out_dir / "feedbacks.csv", text.getvalue().encode())
    written.append("feedbacks.csv")

    search = controller.behavior_search
    best = getattr(search, "get_best_behavior", None)
    behavior = best() if callable(best) else None
    if behavior is not None and callable(getattr(behavior, "get_params", None)):
        buffer = io.BytesIO()
        np.save(buffer, np.asarray(behavior.get_params(), dtype=float))
        _atomic_write(out_dir / "best_parameters.npy", buffer.getvalue())
        written.append("best_parameters.npy")
    if controller.log_results and search is not None:
        before = set(os.listdir(out_dir))
        search.write_results(out_dir)
        written.extend(sorted(set(os.listdir(out_dir)) - before))

    _atomic_write(out_dir / "config.yml",
                  yaml.safe_dump(_plain(resolved), sort_keys=False).encode())
    written.append("config.yml")

    if metadata is None:
        metadata = collect_metadata(getattr(controller, "seed", 0))
    write_json(out_dir / "metadata.json", {**metadata, "end_time": now_iso(), "status": "finished"})
    written.append("metadata.json")
    return written


def _plain(value):
    """Make a resolved config safe for ``yaml.safe_dump`` (arrays to lists)."""
    import numpy as np

    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value
