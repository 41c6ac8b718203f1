"""The Listing 2 example and its CMA-ES twin run through ``bolero run`` (tiny budgets)."""

from __future__ import annotations

import csv
import re
import shutil

import pytest
from evolve_helpers import EXAMPLES

from bolero_app.evolution import load_evolve_config


def _shrink(folder, name: str, evaluations: int) -> None:
    """Cut the copied example down to a tiny budget, keeping its structure."""
    path = folder / name
    text = path.read_text()
    text = re.sub(r"MaxTime: \d+", "MaxTime: 1000", text)
    text = re.sub(r"EvaluationCountdown: \d+", "EvaluationCountdown: 500", text)
    text = re.sub(r"MaxEvaluations: \d+", f"MaxEvaluations: {evaluations}", text)
    path.write_text(text)


@pytest.fixture
def examples(tmp_path):
    for name in ("learning_config.yml", "learning_config_cmaes.yml", "sabre.yml"):
        shutil.copy(EXAMPLES / name, tmp_path / name)
    sabre = tmp_path / "sabre.yml"
    sabre.write_text(re.sub(r"population_size: \d+", "population_size: 4", sabre.read_text()))
    return tmp_path


@pytest.mark.parametrize("name", ["learning_config.yml", "learning_config_cmaes.yml"])
def test_bolero_run_on_the_example(cli, examples, name):
    _shrink(examples, name, 8)
    out = examples / "out"
    code, _, err = cli("run", examples / name, "--out", out, "--quiet")
    assert code == 0, err
    with (out / "feedbacks.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 8
    assert all(float(r["feedback"]) < 0 for r in rows)  # minus the paper's fitness
    if "cmaes" not in name:
        assert (out / "best_graph.yml").is_file()


def test_the_shipped_examples_are_evolve_configurations():
    cfg = load_evolve_config(EXAMPLES / "learning_config.yml")
    assert cfg.sabre.max_evaluations == 6000 and cfg.env.max_time_ms == 30000
    assert cfg.env.evaluation_body == "root" and cfg.env.feet[0] == "fl_foot"
