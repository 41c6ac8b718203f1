"""Run metadata: package versions, machine, seed, start and end time (``metadata.json``)."""

from __future__ import annotations

import json
import os
import platform
import re
import socket
import subprocess
import sys
from datetime import UTC, datetime
from importlib import metadata as importlib_metadata
from pathlib import Path
from typing import Any

__all__ = ["PACKAGES", "package_versions", "collect_metadata", "now_iso", "write_json"]

#: Where the recorded versions start when pybolero itself is not installed (a bare source
#: tree); an installed pybolero starts from its own requirements instead.
PACKAGES = ("pybolero", "mujoco", "numpy", "scipy", "deap", "cma", "networkx", "pyyaml",
            "matplotlib", "movement-primitives", "pytransform3d", "gymnasium", "dask",
            "distributed", "typer", "rich", "imageio", "imageio-ffmpeg")
_REQUIREMENT = re.compile(r"\s*([A-Za-z0-9][A-Za-z0-9._-]*)\s*(?:\[([^\]]*)\])?")
_EXTRA = re.compile(r"""extra\s*==\s*['"]([^'"]+)['"]""")


def now_iso() -> str:
    """The current time in UTC, ISO 8601 with seconds (``2026-01-31T12:00:00+00:00``)."""
    return datetime.now(UTC).isoformat(timespec="seconds")


def _normalise(name: str) -> str:
    """A distribution name in PEP 503 form (``PyYAML`` -> ``pyyaml``, ``a_b`` -> ``a-b``)."""
    return re.sub(r"[-_.]+", "-", name).lower()


def _installed() -> dict[str, importlib_metadata.Distribution]:
    """Installed distributions by normalised name (the first on ``sys.path`` wins, as for
    imports)."""
    found: dict[str, importlib_metadata.Distribution] = {}
    for dist in importlib_metadata.distributions():
        name = dist.metadata["Name"]
        if name:
            found.setdefault(_normalise(name), dist)
    return found


def _requirements(dist: importlib_metadata.Distribution,
                  extras: frozenset[str] | None) -> list[tuple[str, frozenset[str]]]:
    """What ``dist`` requires: (normalised name, extras asked of it) pairs.

    ``extras`` names the extras of ``dist`` whose requirements count too (None: all).
    Other environment markers are not evaluated: the caller keeps only what is installed.
    """
    out = []
    for req in dist.requires or []:
        spec, _, marker = req.partition(";")
        extra = _EXTRA.search(marker)
        if extra and extras is not None and _normalise(extra.group(1)) not in extras:
            continue
        match = _REQUIREMENT.match(spec)
        if match:
            asked = frozenset(_normalise(e) for e in (match.group(2) or "").split(",") if e.strip())
            out.append((_normalise(match.group(1)), asked))
    return out


def package_versions(names: tuple[str, ...] | None = None) -> dict[str, str | None]:
    """Version of every distribution a run can use, by normalised name, sorted.

    Parameters
    ----------
    names : tuple of str, optional
        The distributions to start from. Default: pybolero and everything it requires,
        its extras too (e.g. scikit-optimize for ``skopt_optimizer``), or :data:`PACKAGES`
        when pybolero is not installed.

    Returns
    -------
    versions : dict
        Every start distribution (None when it is not installed) and every installed
        distribution they require, transitively, with the extras they ask for
        (``dask[distributed]`` brings ``distributed``).
    """
    installed = _installed()
    if names is None:
        own = installed.get("pybolero")
        todo = ([("pybolero", frozenset())] + _requirements(own, extras=None) if own is not None
                else [(_normalise(n), frozenset()) for n in PACKAGES])
    else:
        todo = [(_normalise(n), frozenset()) for n in names]
    out: dict[str, str | None] = {name: None for name, _ in todo}
    seen: set[tuple[str, frozenset[str]]] = set()
    while todo:
        name, extras = todo.pop()
        dist = installed.get(name)
        if dist is None or (name, extras) in seen:
            continue
        seen.add((name, extras))
        out[name] = dist.version
        todo.extend(dep for dep in _requirements(dist, extras) if dep[0] in installed)
    return dict(sorted(out.items()))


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
        ``packages`` (:func:`package_versions`: pybolero and every distribution it uses),
        ``git_commit``, plus ``extra``.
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
