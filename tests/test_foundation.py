"""The package skeleton: registry, interfaces, data folders and the CLI entry point."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from bolero_core import registry
from bolero_core.behavior_search import BehaviorSearch
from bolero_core.environment import Environment
from bolero_core.errors import RegistryError
from bolero_core.evaluation import EvaluationResult, InProcessEvaluator
from bolero_core.optimizer import Optimizer
from bolero_core.representation import BlackBoxBehavior


@pytest.mark.parametrize("cls", [Environment, BlackBoxBehavior, BehaviorSearch, Optimizer])
def test_abstract_interfaces_cannot_be_instantiated(cls):
    with pytest.raises(TypeError):
        cls()


def test_registry_rejects_double_registration_and_suggests_names():
    registry.register("test_thing_xyz", dict)
    try:
        with pytest.raises(RegistryError, match="registered already"):
            registry.register("test_thing_xyz", dict)
        with pytest.raises(RegistryError, match="did you mean 'test_thing_xyz'"):
            registry.lookup("test_thing_xzy")
        assert registry.make("test_thing_xyz", a=1) == {"a": 1}
    finally:
        registry.unregister("test_thing_xyz")


def test_registry_dotted_path():
    from bolero_core.optimizer.cmaes import CMAESOptimizer

    assert registry.lookup("bolero_core.optimizer.cmaes.CMAESOptimizer") is CMAESOptimizer
    # only interface classes of allowed packages (docs/config.md, "What a config can import")
    with pytest.raises(RegistryError, match="may import only from the packages"):
        registry.lookup("numpy.linalg.norm")
    with pytest.raises(RegistryError, match="cannot import"):
        registry.lookup("bolero_core.no_such_module_abc.Thing")


def test_in_process_evaluator_keeps_order():
    def task(x, seed):
        return EvaluationResult(fitness=x * 10 + seed)

    with InProcessEvaluator(task) as ev:
        out = ev.map([1, 2, 3], [0, 1, 2])
    assert [r.fitness for r in out] == [10, 21, 32]
    assert out[0].reward == -10


def test_evaluation_result_rejects_nan():
    with pytest.raises(ValueError, match="NaN"):
        EvaluationResult(fitness=float("nan"))


def test_shipped_data_folders_exist():
    from bolero_data import graphs_dir, robots_dir

    assert graphs_dir().is_dir()
    assert robots_dir().is_dir()


def test_find_graph_prefers_a_file_then_the_shipped_one(tmp_path, monkeypatch):
    from bolero_data import find_graph, graphs_dir, shipped_graph_names

    monkeypatch.chdir(tmp_path)
    assert find_graph("easy4_cpg.yml") == graphs_dir() / "easy4_cpg.yml"
    assert find_graph("lib/pulse.yml") == graphs_dir() / "lib" / "pulse.yml"
    (tmp_path / "easy4_cpg.yml").write_text("nodes: []\n")
    assert find_graph("easy4_cpg.yml") == Path("easy4_cpg.yml")  # the local file wins
    assert find_graph("nothing.yml") is None
    assert {"easy4_cpg.yml", "easy4_evolved.yml", "easy4_fast.yml"} <= set(shipped_graph_names())


def test_cli_help_runs():
    out = subprocess.run([sys.executable, "-m", "bolero_app.cli", "--help"],
                         capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr
    assert "graph" in out.stdout
