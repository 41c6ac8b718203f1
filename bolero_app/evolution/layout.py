"""The results folder of ``bolero evolve``: file names, and finding things in it.

::

    RUN/
      config.yml            resolved configuration (Listing 2 shape, SABRE keys inline)
      metadata.json         package versions, seed, machine, start and end time, status
      checkpoints/          gen_NNNN.zip (JSON and BAGEL YAML, no pickle), atomic, the last few kept
      logbook.csv           one row per generation (DEAP logbook + wall time)
      fitness_log.csv       one row per evaluation: generation, id, fitness, every metric
      species.csv           one row per species and generation: size, best fitness
      best/gen_NNNN.yml     best graph of each generation, and gen_NNNN_flat.yml (c_bagel)
      best.yml              best graph overall, and best_flat.yml (c_bagel)
      summary.json          best fitness, its metrics, evaluations, wall time
      report/               written by ``bolero report RUN``
"""

from __future__ import annotations

import csv
import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from bolero_core.errors import BoleroError

__all__ = ["RunLayout", "RunError", "unique_run_folder", "RunWarning", "is_run_folder", "resolve_graph", "read_csv",
           "read_json"]


class RunError(BoleroError):
    """A results folder is missing, incomplete or unreadable."""


class RunWarning(UserWarning):
    """Something about a results folder that the run worked around (a damaged checkpoint)."""


@dataclass(frozen=True)
class RunLayout:
    """Paths of one results folder.

    Parameters
    ----------
    root : Path
        The folder.
    """

    root: Path

    def __post_init__(self) -> None:
        object.__setattr__(self, "root", Path(self.root))

    @property
    def config(self) -> Path:
        return self.root / "config.yml"

    @property
    def metadata(self) -> Path:
        return self.root / "metadata.json"

    @property
    def checkpoints(self) -> Path:
        return self.root / "checkpoints"

    @property
    def logbook(self) -> Path:
        return self.root / "logbook.csv"

    @property
    def fitness_log(self) -> Path:
        return self.root / "fitness_log.csv"

    @property
    def species(self) -> Path:
        return self.root / "species.csv"

    @property
    def best_dir(self) -> Path:
        return self.root / "best"

    @property
    def best(self) -> Path:
        return self.root / "best.yml"

    @property
    def best_flat(self) -> Path:
        return self.root / "best_flat.yml"

    @property
    def summary(self) -> Path:
        return self.root / "summary.json"

    @property
    def report_dir(self) -> Path:
        return self.root / "report"

    def checkpoint(self, generation: int) -> Path:
        """Checkpoint written after ``generation`` completed generations (0: before the first)."""
        return self.checkpoints / f"gen_{generation:04d}.zip"

    def checkpoint_files(self) -> list[Path]:
        """The checkpoints in the folder, oldest first."""
        return sorted(self.checkpoints.glob("gen_*.zip"))

    def generation_best(self, generation: int, flat: bool = False) -> Path:
        """Best graph of a generation (0-based), or its c_bagel version."""
        return self.best_dir / f"gen_{generation:04d}{'_flat' if flat else ''}.yml"


def unique_run_folder(stem: str, root: Path | None = None) -> Path:
    """``runs/<stem>-<YYYYmmdd-HHMMSS>`` under ``root`` (the current folder); a numeric suffix
    (``-2``, ``-3``, ...) keeps it new. Nothing is created."""
    base = (root or Path.cwd()) / "runs" / f"{stem}-{time.strftime('%Y%m%d-%H%M%S')}"
    candidate, n = base, 1
    while candidate.exists():
        n += 1
        candidate = base.with_name(f"{base.name}-{n}")
    return candidate


def is_run_folder(path: str | Path) -> bool:
    """True for a folder that holds a ``config.yml`` and a ``metadata.json`` of a run."""
    p = Path(path)
    return p.is_dir() and (p / "config.yml").is_file() and (p / "metadata.json").is_file()


def resolve_graph(source: str | Path) -> Path:
    """A graph file: ``source`` itself, a run folder's ``best.yml``, or a shipped graph.

    Raises
    ------
    RunError
        For a run folder without a best graph yet, or a name that is nothing of these.
    """
    path = Path(source)
    if path.is_dir():
        layout = RunLayout(path)
        if layout.best.is_file():
            return layout.best
        if is_run_folder(path):
            raise RunError(f"{path}: the run has no best graph yet (best.yml is written after "
                           "the first generation)")
        raise RunError(f"{path}: a folder, but not a results folder of bolero evolve "
                       "(no config.yml and metadata.json)")
    from bolero_data import find_graph, shipped_graph_names

    found = find_graph(path)
    if found is not None:
        return found
    from bagel.errors import did_you_mean

    raise RunError(f"{source}: no such graph file or results folder"
                   f"{did_you_mean(path.name, shipped_graph_names())}")


def read_csv(path: Path) -> list[dict[str, str]]:
    """Rows of a CSV file as dicts (strings).

    Raises
    ------
    RunError
        If the file does not exist.
    """
    if not path.is_file():
        raise RunError(f"{path}: no such file (is the run folder complete?)")
    with path.open(newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def read_json(path: Path) -> Any:
    """A JSON file's content.

    Raises
    ------
    RunError
        If it does not exist or is not valid JSON.
    """
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise RunError(f"{path}: no such file (is the run folder complete?)") from None
    except json.JSONDecodeError as exc:
        raise RunError(f"{path}: invalid JSON ({exc})") from None
