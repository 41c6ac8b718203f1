"""Shared helpers of the movement-primitive behaviours (not public API)."""

from __future__ import annotations

import importlib
from pathlib import Path
from types import ModuleType

import numpy as np
import yaml

from ..errors import BoleroError

__all__ = [
    "import_movement_primitives",
    "n_steps_for",
    "demonstrations",
    "write_yaml",
    "read_yaml",
]


def import_movement_primitives(module: str = "dmp") -> ModuleType:
    """Import ``movement_primitives.<module>`` or say how to install it (habit 2)."""
    try:
        return importlib.import_module(f"movement_primitives.{module}")
    except ImportError as exc:
        raise ImportError(
            f"movement-primitive behaviours need movement_primitives and pytransform3d "
            f"({exc}); install them with: python -m pip install movement_primitives pytransform3d"
        ) from exc


def n_steps_for(execution_time: float, dt: float) -> int:
    """Number of steps at ``0, dt, ..., execution_time`` (both ends included)."""
    if execution_time <= 0 or dt <= 0:
        raise BoleroError(
            f"execution_time and dt must be positive, got {execution_time!r} and {dt!r}"
        )
    return int(np.floor(execution_time / dt + 1e-6)) + 1


def demonstrations(X, n_task_dims: int) -> np.ndarray:
    """Demonstrations as an array of shape (n_demos, n_steps, n_task_dims).

    ``X`` is either BOLeRo's layout, shape (n_task_dims, n_steps, n_demos), or a
    single demonstration of shape (n_steps, n_task_dims).
    """
    X = np.asarray(X, dtype=float)
    if X.ndim == 2:
        if X.shape[1] != n_task_dims:
            raise BoleroError(
                f"expected a demonstration of shape (n_steps, {n_task_dims}), got {X.shape}"
            )
        return X[np.newaxis].copy()
    if X.ndim == 3:
        if X.shape[0] != n_task_dims:
            raise BoleroError(
                f"expected demonstrations of shape ({n_task_dims}, n_steps, n_demos), got {X.shape}"
            )
        return np.ascontiguousarray(X.transpose(2, 1, 0))
    raise BoleroError(f"expected a 2-D or 3-D array of demonstrations, got shape {X.shape}")


def _plain(value):
    """Numpy values to YAML-safe Python values."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


def write_yaml(filename: str | Path, content: dict) -> None:
    """Write ``content`` as one YAML document."""
    with open(filename, "w") as f:
        yaml.safe_dump(_plain(content), f, explicit_start=True, sort_keys=False)


def read_yaml(filename: str | Path, required: tuple[str, ...]) -> dict:
    """Read a YAML mapping and check that it has the ``required`` keys."""
    with open(filename) as f:
        content = yaml.safe_load(f)
    if not isinstance(content, dict):
        raise BoleroError(f"{filename}: expected a YAML mapping, got {type(content).__name__}")
    missing = [key for key in required if key not in content]
    if missing:
        raise BoleroError(f"{filename}: missing keys {missing}")
    return content
