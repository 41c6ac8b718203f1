"""Locations of the data shipped with pybolero: controller graphs and robot models.

In an installed wheel the folders live inside this package; in a source checkout
(editable install) they are the top-level ``graphs/`` and ``robots/`` folders.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["data_dir", "graphs_dir", "robots_dir", "find_graph", "shipped_graph_names"]

_HERE = Path(__file__).resolve().parent


def data_dir(name: str) -> Path:
    """Return the folder of the shipped data set ``name`` ("graphs" or "robots").

    Parameters
    ----------
    name : str
        Name of the data folder.

    Returns
    -------
    path : Path
        Existing folder.
    """
    for candidate in (_HERE / name, _HERE.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"shipped data folder {name!r} not found next to {_HERE}")


def graphs_dir() -> Path:
    """Folder of the shipped BAGEL graphs (``graphs/``)."""
    return data_dir("graphs")


def robots_dir() -> Path:
    """Folder of the shipped MJCF robot models (``robots/``)."""
    return data_dir("robots")


def find_graph(name: str | Path) -> Path | None:
    """A graph file by path, else by name relative to the shipped ``graphs/`` folder.

    Parameters
    ----------
    name : str or Path
        A path, or a name such as ``easy4_cpg.yml`` or ``lib/pulse.yml``.

    Returns
    -------
    path : Path or None
        The existing file, or None when neither exists.
    """
    path = Path(name)
    if path.is_file():
        return path
    shipped = graphs_dir() / path
    return shipped if shipped.is_file() else None


def shipped_graph_names() -> list[str]:
    """File names of the shipped top-level graphs, sorted (for "did you mean" hints)."""
    return sorted(p.name for p in graphs_dir().glob("*.yml"))
