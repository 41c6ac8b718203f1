"""What a command's graph argument names, and loading it.

A graph argument is a graph file, the name of a shipped graph (``easy4_cpg.yml``) or, for
the commands that simulate, a results folder of ``bolero evolve`` (its best graph, in the
run's own environment unless ``--config`` is given).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from pathlib import Path

import bagel
from bolero_data import find_graph

from .evolution.layout import RunLayout, is_run_folder, resolve_graph

__all__ = ["load_graph_file", "check_graph_files", "c_bagel_report", "load_controller",
           "environment_of"]


def load_graph_file(path: str | Path, search_path: Iterable[str | Path] | None = None,
                    allowed_dirs: Iterable[str | Path] | None = None) -> bagel.Graph:
    """Load a graph file with optional extra sub-graph folders (the ``bolero graph`` commands).

    A name that is not a file here is looked up among the shipped graphs, so
    ``bolero graph info easy4_cpg.yml`` works on any install; a missing file keeps its own
    name, so the error names what the user typed. ``allowed_dirs`` are extra folders
    sub-graph files may be read from (``--allow-dir``, :mod:`bagel.subgraph_files`).
    """
    path = find_graph(path) or path
    return bagel.load_graph(path, search_path=list(search_path or []) or None,
                            allowed_dirs=list(allowed_dirs or []) or None)


def c_bagel_report(path: str | Path, search_path: Iterable[str | Path] | None = None,
                   allowed_dirs: Iterable[str | Path] | None = None) -> list:
    """What c_bagel would not load or would compute differently in a graph file
    (:func:`bagel.portability.c_bagel_problems`; ``bolero graph validate --c-bagel``)."""
    from bagel.portability import c_bagel_problems

    path = find_graph(path) or path
    return c_bagel_problems(path, list(search_path or []) or None,
                            list(allowed_dirs or []) or None)


def check_graph_files(paths: Iterable[str | Path],
                      search_path: Iterable[str | Path] | None = None,
                      allowed_dirs: Iterable[str | Path] | None = None
                      ) -> Iterator[tuple[Path, bagel.BagelError | None]]:
    """Load and validate each file; yield ``(path, None)`` or ``(path, the error)``."""
    folders = list(search_path or [])
    for path in paths:
        try:
            bagel.validate(load_graph_file(path, folders, allowed_dirs))
        except bagel.BagelError as exc:
            yield Path(path), exc
        else:
            yield Path(path), None


def load_controller(source: str | Path) -> bagel.Graph:
    """The controller graph of ``source``: a results folder's best, a file or a shipped name.

    Raises
    ------
    ControllerError
        For a name that is neither a file nor a shipped graph (with close matches).
    RunError
        For a results folder without a best graph yet.
    """
    from locomotion_env.report import find_graph_file

    if is_run_folder(source):
        return bagel.load_graph(str(resolve_graph(source)))
    return bagel.load_graph(str(find_graph_file(source)))


def environment_of(source: str | Path, config: str | Path | None) -> Path | None:
    """The environment to simulate ``source`` in: ``config``, else a results folder's own
    ``config.yml``, else None (the default environment)."""
    if config is None and is_run_folder(source):
        return RunLayout(Path(source)).config
    return None if config is None else Path(config)

