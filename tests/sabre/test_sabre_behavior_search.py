"""SabreBehaviorSearch: registered names, ConfigFile, the Controller, results."""

from __future__ import annotations

import numpy as np
import pytest
from sabre_helpers import SignalEnvironment

import bagel
from bolero_core import registry
from bolero_core.config import build_controller
from bolero_core.registry import lookup
from sabre import SabreBehaviorSearch, SabreConfigError
from sabre.tasks import pattern_graph

SABRE_YML = """\
seed: 3
population_size: 8
max_evaluations: 40
initial_graph: start.yml
"""


@pytest.fixture
def run_dir(tmp_path):
    (tmp_path / "GaussConfig").mkdir()
    (tmp_path / "GaussConfig" / "Sabre.yml").write_text(SABRE_YML)
    bagel.save_graph(pattern_graph([(0.2, 0.25, 0.1, 0.1)], 0.0),
                     tmp_path / "GaussConfig" / "start.yml")
    return tmp_path


def test_both_spellings_are_registered():
    assert lookup("sabre_behavior_search") is SabreBehaviorSearch
    assert lookup("sabre_behaivor_search") is SabreBehaviorSearch


def test_controller_drives_sabre_from_a_listing_2_config(run_dir, monkeypatch):
    # the test environment is not registered: allow its module explicitly (docs/config.md)
    monkeypatch.setattr(registry, "_ALLOWED", set())
    registry.allow_package("sabre_helpers")
    (run_dir / "learn.yml").write_text(
        "BehaviorSearch:\n"
        "  type: sabre_behaivor_search\n"
        "  ConfigFile: GaussConfig/Sabre.yml\n"
        "Environment:\n"
        "  type: sabre_helpers.SignalEnvironment\n"
        "Controller:\n"
        "  MaxEvaluations: 40\n")
    controller = build_controller(run_dir / "learn.yml")
    search = controller.behavior_search
    history = controller.learn()
    sabre = search.sabre
    # whole generations are evaluated as batches, so the last one may pass 40
    assert len(history) == sabre.evaluations >= 40
    assert sabre.generation > 5  # elites are not re-evaluated
    assert search.is_behavior_learning_done()
    # feedback is a reward; SABRE's fitness is its negation
    assert sabre.best.fitness.values[0] == pytest.approx(-max(history))
    assert -max(history) < -history[0]  # it improved on the initial graph
    best = search.get_best_behavior()
    assert float(np.sum(controller.episode_with(best, record=False))) == pytest.approx(
        max(history))


def test_one_behaviour_at_a_time_and_results_round_trip(run_dir):
    search = SabreBehaviorSearch(ConfigFile="GaussConfig/Sabre.yml", config_dir=str(run_dir),
                                 population_size=4)
    env = SignalEnvironment()
    env.init()
    search.init(1, 1)
    from bolero_core.controller import run_episode

    for _ in range(4):  # the whole first generation, one behaviour at a time
        assert search.sabre.generation == 0
        behavior = search.get_next_behavior()
        search.set_evaluation_feedback(run_episode(env, behavior))
    assert search.sabre.generation == 1 and search.sabre.evaluations == 4
    for _ in range(6):
        search.set_evaluation_feedback(run_episode(env, search.get_next_behavior()))
    generation = search.sabre.generation
    assert generation > 1 and search.sabre.evaluations == 10
    search.write_results(run_dir / "results")
    assert (run_dir / "results" / "best_graph.yml").is_file()
    restored = SabreBehaviorSearch(ConfigFile="GaussConfig/Sabre.yml",
                                   config_dir=str(run_dir))
    behavior = restored.get_behavior_from_results(run_dir / "results")
    assert restored.sabre.generation == generation
    assert float(run_episode(env, behavior)[0]) == pytest.approx(
        -search.sabre.best.fitness.values[0])


def test_size_mismatch_and_bad_overrides_are_clear_errors(run_dir):
    search = SabreBehaviorSearch(ConfigFile="GaussConfig/Sabre.yml", config_dir=str(run_dir))
    with pytest.raises(bagel.BagelError, match="has 3 outputs and 2 inputs, the graph 1 inputs"):
        search.init(3, 2)
    with pytest.raises(SabreConfigError, match="did you mean 'population_size'"):
        SabreBehaviorSearch(ConfigFile="GaussConfig/Sabre.yml", config_dir=str(run_dir),
                            populaton_size=3)


def test_default_config_is_the_shipped_locomotion_one():
    search = SabreBehaviorSearch()
    assert search.config.initial_graph == "easy4_cpg.yml"
