"""The checkpoint file of a SABRE run: a ZIP archive of JSON and BAGEL YAML, never a pickle.

::

    checkpoint.json     format, version and the run state (numbers, names, ids, the
                        generator's bit-generator state); graphs are referenced by number
    graphs/00000.yml    BAGEL YAML texts of the genomes' graphs, each distinct text once

Reading one executes nothing: the archive is read with :mod:`zipfile`, the state with
:mod:`json` and the graphs with bagel's safe loader, each member within a size limit.
:mod:`sabre.state` turns a run into this content and back. A write goes to a
temporary file in the same folder (``.NAME.*.tmp``), is flushed to disk and renamed
over the checkpoint, so a crash leaves the old checkpoint or the new one, never half
of one; :func:`remove_temporaries` deletes what a killed process left behind.
"""

from __future__ import annotations

import json
import os
import tempfile
import zipfile
import zlib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from .errors import CheckpointError

__all__ = ["FORMAT", "VERSION", "MAX_MEMBER_BYTES", "write_checkpoint", "read_checkpoint",
           "remove_temporaries"]

FORMAT = "sabre-checkpoint"
#: Version 1 was a pickle; version 2 is this archive.
VERSION = 2
#: Largest uncompressed member read (bytes): a bound against a crafted archive.
MAX_MEMBER_BYTES = 1 << 30
_STATE = "checkpoint.json"
_GRAPH = "graphs/{:05d}.yml"
_PICKLE_MAGIC = b"\x80"


def _graph_member(index: int) -> str:
    return _GRAPH.format(index)


def write_checkpoint(path: str | Path, state: dict[str, Any], graphs: Sequence[str]) -> Path:
    """Write a checkpoint atomically.

    Parameters
    ----------
    path : str or Path
        Checkpoint file; its folder is created if needed.
    state : dict
        JSON-serialisable run state (see :func:`sabre.state.encode_state`); ``format``
        and ``version`` are added.
    graphs : sequence of str
        BAGEL YAML texts that ``state`` refers to by position.

    Returns
    -------
    path : Path
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    document = {"format": FORMAT, "version": VERSION, **state}
    text = json.dumps(document, allow_nan=True, separators=(",", ":"))
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            # level 1: the YAML texts are repetitive, so it already compresses ~15x
            with zipfile.ZipFile(f, "w", zipfile.ZIP_DEFLATED, compresslevel=1) as archive:
                archive.writestr(_STATE, text)
                for i, graph in enumerate(graphs):
                    archive.writestr(_graph_member(i), graph)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def _read_member(archive: zipfile.ZipFile, name: str, path: Path) -> str:
    try:
        info = archive.getinfo(name)
    except KeyError:
        raise CheckpointError(f"{path}: not a SABRE checkpoint (no {name} in the archive)",
                              key=name) from None
    if info.file_size > MAX_MEMBER_BYTES:
        raise CheckpointError(f"{path}: {name} would unpack to {info.file_size} bytes, more "
                              f"than the limit of {MAX_MEMBER_BYTES}", key=name)
    with archive.open(info) as f:
        data = f.read(MAX_MEMBER_BYTES + 1)
    if len(data) > MAX_MEMBER_BYTES:
        raise CheckpointError(f"{path}: {name} unpacks to more than {MAX_MEMBER_BYTES} bytes",
                              key=name)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise CheckpointError(f"{path}: {name} is not UTF-8 text", key=name) from None


def read_checkpoint(path: str | Path) -> tuple[dict[str, Any], list[str]]:
    """Read a checkpoint written by :func:`write_checkpoint`; nothing in it is executed.

    Returns
    -------
    state : dict
        The decoded ``checkpoint.json`` (with ``format`` and ``version``).
    graphs : list of str
        The YAML texts, in the order ``state`` refers to them.

    Raises
    ------
    CheckpointError
        If the file is missing, damaged (``damaged`` is then True: truncated, not an
        archive, a bad checksum), a pickle of an older pybolero, not a SABRE checkpoint,
        or of another version.
    """
    path = Path(path)
    try:
        with path.open("rb") as f:
            head = f.read(1)
            if head == _PICKLE_MAGIC:
                raise CheckpointError(
                    f"{path}: a pickle checkpoint of an older pybolero; it is not loaded because "
                    "unpickling can run code (start the run again, or resume it with the "
                    "pybolero version that wrote it)", key="format")
            f.seek(0)
            with zipfile.ZipFile(f) as archive:
                text = _read_member(archive, _STATE, path)
                try:
                    state = json.loads(text)
                except json.JSONDecodeError as exc:
                    raise CheckpointError(f"{path}: {_STATE}: invalid JSON at line {exc.lineno} "
                                          f"({exc.msg})", key=_STATE) from None
                if not isinstance(state, dict) or state.get("format") != FORMAT:
                    raise CheckpointError(f"{path}: not a SABRE checkpoint (key 'format' is not "
                                          f"{FORMAT!r})", key="format")
                if state.get("version") != VERSION:
                    raise CheckpointError(f"{path}: key 'version': checkpoint version "
                                          f"{state.get('version')!r}, this sabre reads version "
                                          f"{VERSION}", key="version")
                n_graphs = sum(1 for name in archive.namelist() if name.startswith("graphs/"))
                graphs = [_read_member(archive, _graph_member(i), path) for i in range(n_graphs)]
    except FileNotFoundError:
        raise CheckpointError(f"{path}: no such checkpoint") from None
    except IsADirectoryError:
        raise CheckpointError(f"{path}: a folder, not a checkpoint file") from None
    except (zipfile.BadZipFile, zlib.error, EOFError) as exc:
        raise CheckpointError(f"{path}: damaged or not a SABRE checkpoint ({exc})",
                              damaged=True) from None
    return state, graphs


def remove_temporaries(folder: str | Path, prefix: str = "") -> list[Path]:
    """Delete the temporary files (``.PREFIX*.tmp``) that an interrupted write left in ``folder``.

    Call it only when no other process writes checkpoints into ``folder``.

    Returns
    -------
    removed : list of Path
    """
    folder = Path(folder)
    if not folder.is_dir():
        return []
    removed = []
    for tmp in sorted(folder.glob(f".{prefix}*.tmp")):
        if tmp.is_file():
            tmp.unlink(missing_ok=True)
            removed.append(tmp)
    return removed
