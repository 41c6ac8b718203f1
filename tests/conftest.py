"""Shared fixtures and test settings."""

from __future__ import annotations

import os

# One BLAS thread: small linear algebra in many tests is far slower with thread
# contention on a 2-core machine. Set before numpy is first imported.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MUJOCO_GL", "egl")

from pathlib import Path  # noqa: E402

import pytest  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
DATA = Path(__file__).resolve().parent / "data"


@pytest.fixture
def root() -> Path:
    """The repository's root folder."""
    return ROOT


@pytest.fixture
def data_dir() -> Path:
    """Folder of the test data files."""
    return DATA
