"""Run metadata: package versions, machine, seed, start and end time (``metadata.json``)."""

from __future__ import annotations

import json
import os
import platform
import socket
import subprocess
import sys
from datetime import UTC, datetime
from importlib import metadata as importlib_metadata
from pathlib import Path
from typing import Any

__all__ = ["PACKAGES", "package_versions", "collect_metadata", "now_iso", "write_json"]

#: Distributions whose versions a run records.
PACKAGES = ("pybolero", "mujoco", "numpy", "scipy", "deap", "cma", "networkx", "pyyaml",
            "matplotlib", "dask", "distributed", "typer", "rich", "imageio", "imageio-ffmpeg")


def now_iso() -> str:
    """The current time in UTC, ISO 8601 with seconds (``2026-01-31T12:00:00+00:00``)."""
    return datetime.now(UTC).isoformat(timespec="seconds")


def package_versions(names: tuple[str, ...] = PACKAGES) -> dict[str, str | None]:
    """Installed version of each distribution (None when it is not installed)."""
    out: dict[str, str | None] = {}
    for name in names:
        try:
            out[name] = importlib_metadata.version(name)
        except importlib_metadata.PackageNotFoundError:
            out[name] = None
    return out


def _git_commit() -> str | None:
    """The commit of the source checkout pybolero runs from, if it is a git checkout."""
    root = Path(__file__).resolve().parents[2]
    if not (root / ".git").exists():
        return None
    try:
        done = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True,
                              text=True, timeout=5, check=False)
    except (OSError, subprocess.SubprocessError):
        return None
    if done.returncode != 0:
        return None
    return done.stdout.strip() or None


def collect_metadata(seed: int, command: list[str] | None = None, **extra: Any) -> dict[str, Any]:
    """What a results folder records about how and where the run was made.

    Parameters
    ----------
    seed : int
        The run seed.
    command : list of str, optional
        The command line (default ``sys.argv``).
    **extra
        Further entries (workers, back-end, ...).

    Returns
    -------
    metadata : dict
        ``seed``, ``command``, ``start_time`` (UTC), ``end_time`` (None until the end),
        ``status``, ``python``, ``platform``, ``hostname``, ``cpu_count``,
        ``available_cores``, ``load_average`` (1, 5, 15 min at the start),
        ``packages`` (versions), ``git_commit``, plus ``extra``.
    """
    from bolero_core.parallel import available_cores

    try:
        load = list(os.getloadavg())
    except (AttributeError, OSError):
        load = None
    return {
        "seed": int(seed),
        "command": list(sys.argv if command is None else command),
        "start_time": now_iso(),
        "end_time": None,
        "status": "running",
        "python": sys.version.split()[0],
        "platform": platform.platform(),
        "hostname": socket.gethostname(),
        "cpu_count": os.cpu_count(),
        "available_cores": available_cores(),
        "load_average": load,
        "packages": package_versions(),
        "git_commit": _git_commit(),
        **extra,
    }


def write_json(path: Path, data: Any) -> None:
    """Write JSON atomically (temporary file, then rename); NaN and inf become null."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(_clean(data), indent=2) + "\n", encoding="utf-8")
    os.replace(tmp, path)


def _clean(value: Any) -> Any:
    import math

    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_clean(v) for v in value]
    if hasattr(value, "item") and callable(value.item):  # numpy scalars
        return _clean(value.item())
    return value
