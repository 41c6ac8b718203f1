"""The parallel evaluation example runs and reports equal results on every back-end."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "parallel_evaluation.py"


@pytest.mark.slow
def test_parallel_evaluation_example(tmp_path):
    done = subprocess.run([sys.executable, str(EXAMPLE)], capture_output=True, text=True,
                          timeout=240, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "same results on every back-end: True" in done.stdout
    assert not list(tmp_path.iterdir())  # nothing written to the current folder
