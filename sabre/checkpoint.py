"""Atomic checkpoints of a SABRE run (pickle protocol 5, write then rename)."""

from __future__ import annotations

import os
import pickle
import tempfile
from pathlib import Path
from typing import Any

from .errors import CheckpointError

__all__ = ["FORMAT", "VERSION", "write_checkpoint", "read_checkpoint"]

FORMAT = "sabre-checkpoint"
VERSION = 1


def write_checkpoint(path: str | Path, state: dict[str, Any]) -> Path:
    """Write ``state`` to ``path`` atomically.

    The state is pickled into a temporary file in the same folder, flushed to disk
    and renamed over ``path`` (``os.replace``), so a crash leaves either the old or
    the new checkpoint, never a truncated one.

    Parameters
    ----------
    path : str or Path
        Checkpoint file; its folder is created if needed.
    state : dict
        Everything the run needs to continue (see ``Sabre.state_dict``).

    Returns
    -------
    path : Path
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            pickle.dump({"format": FORMAT, "version": VERSION, "state": state}, f, protocol=5)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def read_checkpoint(path: str | Path) -> dict[str, Any]:
    """Read a checkpoint written by :func:`write_checkpoint`.

    Only load checkpoints you wrote yourself: unpickling runs code.

    Raises
    ------
    CheckpointError
        If the file is missing, not a SABRE checkpoint, or of another version.
    """
    path = Path(path)
    try:
        with path.open("rb") as f:
            data = pickle.load(f)
    except FileNotFoundError as exc:
        raise CheckpointError(f"{path}: no such checkpoint") from exc
    except (pickle.UnpicklingError, EOFError, AttributeError, ImportError) as exc:
        raise CheckpointError(f"{path}: not a readable SABRE checkpoint ({exc})") from exc
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise CheckpointError(f"{path}: not a SABRE checkpoint")
    if data.get("version") != VERSION:
        raise CheckpointError(f"{path}: checkpoint version {data.get('version')}, "
                              f"this sabre reads version {VERSION}")
    return data["state"]
