"""A graph with sensor inputs in BOLeRo's Controller loop (``bolero run``): the locomotion
environment names its observations, so each individual reads its own by name."""

from __future__ import annotations

import pytest

import bagel
import locomotion_env as le
from bolero_core.controller import Controller
from bolero_data import graphs_dir
from sabre import SabreBehaviorSearch

ENV = {"MaxTime": 600, "EvaluationCountdown": 100}


def test_a_reactive_graph_learns_in_the_controller_loop_with_the_tasks_numbers():
    reactive = bagel.load_graph(str(graphs_dir() / "easy4_reactive.yml"))
    assert {"yaw", "roll"} <= set(reactive.input_names)  # not the observation vector's order
    search = SabreBehaviorSearch(initial_graph=reactive, population_size=4, max_evaluations=8,
                                 seed=1)
    environment = le.LocomotionEnvironment(ENV)
    controller = Controller(environment=environment, behavior_search=search,
                            n_episodes=8)
    history = controller.learn()
    assert len(history) >= 8
    best = search.sabre.best
    # the Controller loop, fed by name, gives the fitness that the task's binding gives
    fitness, _ = le.evaluate(best.graph, ENV, path="step")
    assert best.fitness.values[0] == pytest.approx(fitness, rel=1e-12)
    assert -max(history) == pytest.approx(fitness, rel=1e-12)
