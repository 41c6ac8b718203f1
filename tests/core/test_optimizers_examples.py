"""The optimizer examples run and show what their docstrings claim."""

from __future__ import annotations

import importlib.util
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def load(name: str):
    spec = importlib.util.spec_from_file_location(f"example_{name}", EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_rosenbrock_example():
    # ACM-ES is left out here: tests/core/test_optimizers_rosenbrock.py runs it
    results = load("optimizers_rosenbrock").main(["CMA-ES", "xNES", "Random"])
    assert results["CMA-ES"] > -1e-5 and results["xNES"] > -1e-5
    assert results["Random"] > -0.1


def test_contextual_example():
    results = load("optimizers_contextual").main()
    assert results["C-REPS"] > -1e-6 and results["C-CMA-ES"] > -1e-4


def test_config_example_runs(tmp_path, cli):
    result = cli("run", EXAMPLES / "optimizers_learning.yml", "--out", tmp_path, "--quiet")
    assert result.code == 0, result.err
    assert (tmp_path / "feedbacks.csv").read_text().count("\n") == 501
