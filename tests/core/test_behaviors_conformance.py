"""Conformance of the registered behaviours and environments of issue 7 (DESIGN.md habit 7).

Each is built by its registered name, runs an episode twice with the same seed
to the same result, and survives pickling mid-way.
"""

from __future__ import annotations

import pickle

import numpy as np
import pytest

from bolero_core.registry import make
from bolero_core.representation import RandomBehavior
from bolero_core.representation.base import BlackBoxBehavior

# name -> (constructor arguments, n_inputs, n_outputs)
BEHAVIORS = {
    "dmp_behavior": ({"n_features": 5}, 6, 6),
    "cartesian_dmp_behavior": ({"n_features": 5}, 7, 7),
    "dmp_sequence": ({"n_dmps": 2, "execution_times": [0.2, 0.3], "n_features": 5}, 6, 6),
    "promp_behavior": ({"n_features": 5}, 4, 4),
    "linear_behavior": ({}, 3, 2),
    "constant_behavior": ({}, 3, 2),
    "dummy_behavior": ({}, 0, 2),
    "random_behavior": ({"random_state": 0}, 3, 2),
}
ENVIRONMENTS = {
    "optimum_trajectory": {"obstacles": [[0.5, 0.5]], "penalty_obstacle": 10.0,
                           "penalty_acc": 1.0},
    "optimum_trajectory_curbing_obstacles": {"penalty_goal_dist": 1.0},
    "catapult": {"random_state": 0},
    "gymnasium_environment": {"env_name": "CartPole-v1", "seed": 0},
}


def run_behavior(behavior, n_inputs, n_outputs, n_steps=30):
    rng = np.random.default_rng(0)
    outputs = np.zeros(n_outputs)
    rows = []
    for _ in range(n_steps):
        inputs = rng.standard_normal(n_inputs)
        if n_inputs == 7:
            inputs[3:] /= np.linalg.norm(inputs[3:])
        behavior.set_inputs(inputs)
        if behavior.can_step():
            behavior.step()
        behavior.get_outputs(outputs)
        rows.append(outputs.copy())
    return np.asarray(rows)


@pytest.mark.parametrize("name", sorted(BEHAVIORS))
def test_behavior_conformance(name):
    kwargs, n_inputs, n_outputs = BEHAVIORS[name]
    results = []
    for _ in range(2):
        behavior = make(name, **kwargs)
        behavior.init(n_inputs, n_outputs)
        if isinstance(behavior, BlackBoxBehavior) and behavior.get_n_params() > 0:
            params = np.random.default_rng(1).standard_normal(behavior.get_n_params())
            behavior.set_params(params)
            np.testing.assert_array_equal(behavior.get_params(), params)
        behavior.reset()
        first = run_behavior(behavior, n_inputs, n_outputs, 10)
        copy = pickle.loads(pickle.dumps(behavior))
        rest = run_behavior(behavior, n_inputs, n_outputs)
        np.testing.assert_array_equal(run_behavior(copy, n_inputs, n_outputs), rest)
        results.append(np.vstack((first, rest)))
        assert np.all(np.isfinite(results[-1]))
    np.testing.assert_array_equal(results[0], results[1])


@pytest.mark.parametrize("name", sorted(ENVIRONMENTS))
def test_environment_conformance(name):
    if name == "gymnasium_environment":
        pytest.importorskip("gymnasium")
    feedbacks = []
    for _ in range(2):
        env = make(name, **ENVIRONMENTS[name])
        env.init()
        if hasattr(env, "request_context"):
            env.request_context(None)
        behavior = RandomBehavior(random_state=0)
        behavior.init(env.get_num_outputs(), env.get_num_inputs())
        episode_feedbacks = []
        for _episode in range(2):
            env.reset()
            outputs = np.zeros(env.get_num_outputs())
            inputs = np.zeros(env.get_num_inputs())
            while not env.is_evaluation_done():
                env.get_outputs(outputs)
                behavior.set_inputs(outputs)
                behavior.step()
                behavior.get_outputs(inputs)
                if name == "catapult":
                    inputs[:] = [7.0 + inputs[0], 0.8 + 0.1 * inputs[1]]
                env.set_inputs(inputs)
                env.step_action()
            episode_feedbacks.append(env.get_feedback())
            assert np.all(np.isfinite(episode_feedbacks[-1]))
        pickle.loads(pickle.dumps(env))
        feedbacks.append(np.concatenate(episode_feedbacks))
    np.testing.assert_array_equal(feedbacks[0], feedbacks[1])
