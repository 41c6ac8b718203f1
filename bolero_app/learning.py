"""``bolero run CONFIG.yml``: build a Controller from a config file, learn, store the results.

The results folder (default ``runs/<config-stem>-<timestamp>`` under the current folder):
``feedbacks.csv`` (feedback per episode), ``best_parameters.npy`` (when the best behaviour has
a parameter vector), the search's own results (``write_results``, when the Controller's
``log_results`` is on), ``config.yml`` (the resolved config) and ``metadata.json``.
"""

from __future__ import annotations

import csv
import io
import os
import tempfile
from collections.abc import Callable, Iterable
from contextlib import AbstractContextManager
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from bolero_core.config import build_controller, load, resolved_config
from bolero_core.controller import ContextualController
from bolero_core.errors import ConfigError
from bolero_core.registry import allow_package

from .evolution.layout import unique_run_folder
from .evolution.metadata import collect_metadata, now_iso, write_json

__all__ = ["LearningResult", "learn_from_config", "default_output_dir", "write_run_results"]

#: ``progress(n_episodes)`` -> a context manager giving ``update(episode_index, best)``.
Progress = Callable[[int], AbstractContextManager[Callable[[int, float], None]]]


@dataclass
class LearningResult:
    """What :func:`learn_from_config` did.

    Attributes
    ----------
    feedbacks : array or list
        What ``Controller.learn`` returned, one entry per episode.
    best : float
        The best summed feedback of an episode.
    out_dir : Path
        The results folder.
    written : list of str
        The names written into it.
    """

    feedbacks: Any
    best: float
    out_dir: Path
    written: list[str]


def learn_from_config(config: str | Path, out_dir: str | Path | None = None, *,
                      workers: int | None = None, allow_import: Iterable[str] = (),
                      progress: Progress | None = None) -> LearningResult:
    """Build the Controller that ``config`` describes, learn and store the results.

    Parameters
    ----------
    config : str or Path
        The learning configuration (YAML, ``docs/config.md``).
    out_dir : str or Path, optional
        Results folder [default: :func:`default_output_dir` of ``config``].
    workers : int, optional
        Worker processes for batch evaluation [default: in process].
    allow_import : iterable of str
        Packages whose classes ``type:`` paths may import (trusted code only).
    progress : callable, optional
        Shows the progress (see :data:`Progress`); None shows nothing.
    """
    for package in allow_import:
        allow_package(package)
    loaded = load(config)
    options: dict[str, Any] = {}
    if workers is not None:
        from bolero_core.parallel import make_evaluator

        options["evaluator"] = partial(make_evaluator, workers=workers)
    controller = build_controller(loaded, **options)
    if controller.behavior_search is None:  # an episode needs none, learning does
        raise ConfigError(f"{loaded.location(())}section 'BehaviorSearch' is missing "
                          "(bolero run learns with it)")
    out_dir = Path(out_dir) if out_dir is not None else default_output_dir(config)
    metadata = collect_metadata(getattr(controller, "seed", 0), workers=workers)
    best = [-np.inf]

    def record_best(feedback) -> float:
        best[0] = max(best[0], float(np.sum(feedback)))
        return best[0]

    try:
        if progress is None:
            feedbacks = controller.learn(callback=lambda i, f: record_best(f))
        else:
            with progress(controller.n_episodes) as update:
                feedbacks = controller.learn(callback=lambda i, f: update(i, record_best(f)))
    finally:
        controller.close()
    contextual = isinstance(controller, ContextualController)
    written = write_run_results(controller, feedbacks, out_dir,
                                resolved_config(loaded, contextual=contextual), metadata)
    return LearningResult(feedbacks, best[0], out_dir, written)


def default_output_dir(config: Path, root: Path | None = None) -> Path:
    """``runs/<config-stem>-<YYYYmmdd-HHMMSS>`` under ``root`` (the current folder); a
    numeric suffix keeps it unique."""
    return unique_run_folder(Path(config).stem, root)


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
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value
