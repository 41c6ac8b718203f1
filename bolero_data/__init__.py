"""Locations of the data shipped with pybolero: controller graphs and robot models.

In an installed wheel the folders live inside this package; in a source checkout
(editable install) they are the top-level ``graphs/`` and ``robots/`` folders. Robot
models sit one folder per robot, as MuJoCo Menagerie keeps them (``robots/easy4/easy4.xml``,
``scene.xml``, ``ground.xml``, README, CHANGELOG); a robot file is named relative to
``robots/``, and the flat names of version 0.1 (``easy4.xml``, ...) still resolve
(:data:`LEGACY_ROBOT_FILES`).
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["data_dir", "graphs_dir", "robots_dir", "find_graph", "shipped_graph_names",
           "shipped_robot_file", "shipped_robot_files", "shipped_robot_name", "LEGACY_ROBOT_FILES"]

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
    """Folder of the shipped MJCF robot models (``robots/``, one sub-folder per robot)."""
    return data_dir("robots")


#: Former names of the shipped robot files (before each robot got its own folder) and the
#: files they name now, relative to ``robots/``: configs that use them keep working.
LEGACY_ROBOT_FILES = {
    "easy4.xml": "easy4/easy4.xml",
    "ground.xml": "easy4/ground.xml",
    "scene.xml": "easy4/scene.xml",
}


def shipped_robot_file(name: str | Path) -> Path | None:
    """A shipped MJCF file by its name relative to ``robots/``, or by a former name.

    Only files inside ``robots/`` are found.

    Parameters
    ----------
    name : str or Path
        For example ``easy4/easy4.xml``, or ``easy4.xml`` (see :data:`LEGACY_ROBOT_FILES`).

    Returns
    -------
    path : Path or None
        The existing file, or None when no shipped file has that name.
    """
    path = Path(name)
    if path.is_absolute():
        return None
    for candidate in (path, LEGACY_ROBOT_FILES.get(path.as_posix())):
        if candidate is None:
            continue
        found = robots_dir() / candidate
        # only files inside robots/ ("../x.xml" is no shipped robot)
        if found.is_file() and shipped_robot_name(found) is not None:
            return found
    return None


def shipped_robot_files() -> list[str]:
    """Names (relative to ``robots/``) of every shipped MJCF file, sorted (for hints)."""
    root = robots_dir()
    return sorted(p.relative_to(root).as_posix() for p in root.rglob("*.xml"))


def shipped_robot_name(path: str | Path) -> str | None:
    """The name relative to ``robots/`` of a shipped MJCF file, or None for any other file."""
    try:
        return Path(path).resolve().relative_to(robots_dir().resolve()).as_posix()
    except ValueError:
        return None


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
