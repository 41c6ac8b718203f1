"""A full disk (or quota, or a read-only folder) while a run writes its folder.

Every file of a results folder is written to a temporary name and renamed
(checkpoints, logs, best graphs, summary, metadata), so a failed write never
damages what is there: the last checkpoint stays intact. :func:`disk_errors`
turns the bare ``OSError`` into one :class:`DiskFullError` naming the file
that could not be written, removes the temporary files of the interrupted
writes (which also gives back their space, so that metadata.json can still
say "failed"), and says where the run can go on from.
"""

from __future__ import annotations

import errno
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from .layout import RunError

__all__ = ["DISK_ERRNOS", "DiskFullError", "disk_errors", "remove_leftovers"]

#: ``errno`` values that mean "this folder cannot take more data" rather than a bug.
DISK_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EROFS})


class DiskFullError(RunError):
    """A file of the results folder could not be written (disk full, quota, read-only)."""


def remove_leftovers(layout: Any) -> list[Path]:
    """Delete the temporary files of interrupted writes in a results folder.

    ``.NAME.*.tmp`` and ``.NAME.tmp`` (checkpoints, logs, summary, metadata) and
    ``NAME.tmp`` (``bagel.save_graph``: best graphs). Call it only when no other
    process writes into the folder.

    Parameters
    ----------
    layout : RunLayout

    Returns
    -------
    removed : list of Path
    """
    from sabre.checkpoint import remove_temporaries

    removed = remove_temporaries(layout.checkpoints, prefix="gen_")
    removed += remove_temporaries(layout.root)
    for folder in (layout.root, layout.best_dir):
        for tmp in sorted(folder.glob("*.yml.tmp")) if folder.is_dir() else []:
            tmp.unlink(missing_ok=True)
            removed.append(tmp)
    return removed


def _target(tmp: Path) -> Path:
    """The file a temporary file was to become: ``.NAME.XXXX.tmp``, ``.NAME.tmp``, ``NAME.tmp``."""
    name = tmp.name[: -len(".tmp")]
    if name.startswith("."):
        name = name[1:]
        for candidate in (name, name.rsplit(".", 1)[0]):  # mkstemp adds a random part
            if (tmp.parent / candidate).suffix in (".zip", ".json", ".csv", ".yml"):
                return tmp.parent / candidate
    return tmp.parent / name


def _describe(exc: OSError, layout: Any, removed: list[Path]) -> str:
    path = exc.filename or (_target(removed[0]) if removed else layout.root)
    reason = exc.strerror or os.strerror(exc.errno)
    checkpoints = layout.checkpoint_files()
    last = (f"the last checkpoint {checkpoints[-1].name} is intact; free some space, then "
            f"continue with: bolero evolve --resume {layout.root}") if checkpoints else (
            "no checkpoint was written")
    return f"{path}: cannot write: {reason}; {last}"


@contextmanager
def disk_errors(layout: Any, suppress: bool = False) -> Iterator[None]:
    """Within the block, a disk-full ``OSError`` becomes one :class:`DiskFullError`.

    Parameters
    ----------
    layout : RunLayout
        The results folder being written.
    suppress : bool
        Only clean up and warn, do not raise: for the writes that record the end
        of a run that fails already (its own error says more).
    """
    try:
        yield
    except OSError as exc:
        if exc.errno not in DISK_ERRNOS:
            raise
        message = _describe(exc, layout, remove_leftovers(layout))
        if not suppress:
            raise DiskFullError(message) from exc
        import warnings

        from .layout import RunWarning

        warnings.warn(f"the end of the run is not recorded: {message}", RunWarning, stacklevel=3)
