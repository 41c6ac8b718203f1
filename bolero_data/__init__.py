"""Locations of the data shipped with pybolero: controller graphs and robot models.

In an installed wheel the folders live inside this package; in a source checkout
(editable install) they are the top-level ``graphs/`` and ``robots/`` folders.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["data_dir", "graphs_dir", "robots_dir"]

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
