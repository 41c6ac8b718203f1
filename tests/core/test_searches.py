"""BlackBoxSearch, JustOptimizer, ContextualBlackBoxSearch, JustContextualOptimizer, MonteCarloRL."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_array_equal

from bolero_core.behavior_search import (
    BlackBoxSearch,
    ContextualBlackBoxSearch,
    JustContextualOptimizer,
    JustOptimizer,
    MonteCarloRL,
)
from bolero_core.environment import Catapult, GymnasiumEnvironment
from bolero_core.errors import BoleroError
from bolero_core.optimizer import CMAESOptimizer
from bolero_core.optimizer.base import ContextualOptimizer, Optimizer
from bolero_core.registry import make
from bolero_core.representation import DummyBehavior, LinearBehavior


def episode(env, behavior):
    env.reset()
    outputs = np.zeros(env.get_num_outputs())
    inputs = np.zeros(env.get_num_inputs())
    env.get_outputs(outputs)
    while not env.is_evaluation_done():
        behavior.set_inputs(outputs)
        if behavior.can_step():
            behavior.step()
            behavior.get_outputs(inputs)
        env.set_inputs(inputs)
        env.step_action()
        env.get_outputs(outputs)
    return env.get_feedback()


class ListOptimizer(Optimizer):
    """Test double: proposes the given candidates in turn and remembers the best."""

    def __init__(self, candidates, initial_params=None):
        self.candidates = np.asarray(candidates, dtype=float)
        self.initial_params = initial_params

    def init(self, n_params):
        self.i, self.best, self.best_reward, self.rewards = 0, None, -np.inf, []

    def get_next_parameters(self, params):
        params[:] = self.candidates[self.i % len(self.candidates)]

    def set_evaluation_feedback(self, feedbacks):
        reward = float(np.sum(feedbacks))
        self.rewards.append(reward)
        if reward > self.best_reward:
            self.best, self.best_reward = self.candidates[self.i % len(self.candidates)], reward
        self.i += 1

    def is_behavior_learning_done(self):
        return self.i >= len(self.candidates)

    def get_best_parameters(self):
        return self.best


class AffineContextualOptimizer(ContextualOptimizer):
    """Test double: proposes ``scale * context`` and keeps the scale with the best reward."""

    def __init__(self, scales):
        self.scales = list(scales)

    def init(self, n_params, n_context_dims):
        self.i, self.best_scale, self.best_reward, self.contexts = 0, None, -np.inf, []

    def get_desired_context(self):
        return None

    def set_context(self, context):
        self.context = np.asarray(context, dtype=float)
        self.contexts.append(self.context)

    def get_next_parameters(self, params, explore=True):
        params[:] = self.scales[self.i % len(self.scales)] * self.context

    def set_evaluation_feedback(self, feedbacks):
        if np.sum(feedbacks) > self.best_reward:
            self.best_scale, self.best_reward = self.scales[self.i % len(self.scales)], np.sum(feedbacks)
        self.i += 1

    def best_policy(self):
        scale = self.best_scale
        return lambda context, explore=False: scale * np.asarray(context)

    def is_behavior_learning_done(self):
        return False


class TargetEnvironment(Catapult):
    """One-step problem: reward ``-|params - target|^2``; context = target (1-D)."""

    def __init__(self, target=(0.5,)):
        super().__init__(segments=[(0, 0), (100, 0)])
        self.target = np.asarray(target, dtype=float)

    def init(self):
        super().init()
        self.context = self.target.copy()
        self.params_ = np.zeros(len(self.target))

    def get_num_inputs(self):
        return len(self.target)

    def request_context(self, context=None):
        self.context = self.target.copy() if context is None else np.asarray(context, float)
        return self.context

    def _reward(self, params, context):
        return -float(np.sum((params - context) ** 2))


def test_black_box_search_passes_parameters_and_returns_best():
    candidates = [[0.1], [0.45], [0.9]]
    env = TargetEnvironment()
    env.init()
    search = BlackBoxSearch(DummyBehavior(), ListOptimizer(candidates))
    search.init(0, 1)
    for _ in range(3):
        behavior = search.get_next_behavior()
        search.set_evaluation_feedback(episode(env, behavior))
    assert search.is_behavior_learning_done()
    assert_array_equal(search.get_best_behavior().get_params(), [0.45])


def test_components_from_mappings_start_at_behaviour_parameters():
    search = BlackBoxSearch({"type": "linear_behavior", "initial_params": [1.0, 2.0, 3.0]},
                            {"type": "cmaes_optimizer", "variance": 1e-20, "random_state": 0})
    search.init(2, 1)
    assert isinstance(search.behavior, LinearBehavior)
    assert_array_equal(search.optimizer.initial_params, [1.0, 2.0, 3.0])
    params = search.get_next_behavior().get_params()
    np.testing.assert_allclose(params, [1.0, 2.0, 3.0], atol=1e-6)
    with pytest.raises(BoleroError, match="'type' key"):
        BlackBoxSearch({"variance": 1.0}, ListOptimizer([[0.0]])).init(0, 1)
    with pytest.raises(TypeError, match="expects instance of Optimizer"):
        BlackBoxSearch(DummyBehavior(), object()).init(0, 1)


def test_results_restore_the_search_state(tmp_path):
    env = Catapult(segments=[(0, 0), (20, 0)], context_interval=(0, 20), random_state=0)
    env.init()
    env.request_context(np.array([0.5]))

    def new_search():
        return JustOptimizer(CMAESOptimizer(initial_params=[7.0, 0.5], variance=0.5,
                                            random_state=3))

    search = new_search()
    search.init(0, 2)
    for _ in range(30):
        search.set_evaluation_feedback(episode(env, search.get_next_behavior()))
    search.write_results(tmp_path)
    best = search.get_best_behavior().get_params()

    restored = new_search()
    behavior = restored.get_behavior_from_results(tmp_path)
    assert_array_equal(behavior.get_params(), best)
    # the optimizer continues exactly where the original stopped
    for _ in range(5):
        a = search.get_next_behavior().get_params()
        b = restored.get_next_behavior().get_params()
        assert_array_equal(a, b)
        feedback = episode(env, search.behavior)
        search.set_evaluation_feedback(feedback)
        restored.set_evaluation_feedback(feedback)


def test_just_optimizer_solves_catapult_target():
    env = make("catapult", segments=[(0, 0), (20, 0)], context_interval=(0, 20), random_state=0)
    env.init()
    env.request_context(np.array([0.4]))  # 8 m
    search = make("just_optimizer", optimizer=CMAESOptimizer(initial_params=[7.0, 0.5],
                                                             variance=0.5, random_state=0))
    search.init(env.get_num_outputs(), env.get_num_inputs())
    for _ in range(150):
        search.set_evaluation_feedback(episode(env, search.get_next_behavior()))
    reward = episode(env, search.get_best_behavior())[0]
    assert reward > env.get_maximum_feedback() - 0.05


def test_contextual_black_box_search_template():
    env = TargetEnvironment(target=(0.5, -1.0))
    env.init()
    search = ContextualBlackBoxSearch(DummyBehavior(), AffineContextualOptimizer([0.5, 1.0, 2.0]))
    search.init(0, 2, 2)
    assert search.get_desired_context() is None
    for _ in range(3):
        search.set_context(env.request_context(search.get_desired_context()))
        search.set_evaluation_feedback(episode(env, search.get_next_behavior()))
    template = search.get_best_behavior_template()
    assert_array_equal(template.get_behavior(np.array([2.0, 4.0])).get_params(), [2.0, 4.0])

    just = JustContextualOptimizer(AffineContextualOptimizer([1.0]))
    just.init(0, 2, 2)
    just.set_context(np.array([3.0, 1.0]))
    assert_array_equal(just.get_next_behavior().get_params(), [3.0, 1.0])
    with pytest.raises(TypeError, match="expects instance of ContextualOptimizer"):
        ContextualBlackBoxSearch(DummyBehavior(), ListOptimizer([[0.0]])).init(0, 1, 1)


def learn_frozen_lake(slippery, n_episodes, seed, stop_at_convergence=True):
    pytest.importorskip("gymnasium")
    env = GymnasiumEnvironment("FrozenLake-v1", seed=seed, env_kwargs={"is_slippery": slippery})
    env.init()
    search = MonteCarloRL(env.get_discrete_action_space(), random_state=seed)
    search.init(env.get_num_outputs(), env.get_num_inputs())
    n_done = 0
    while n_done < n_episodes:
        search.set_evaluation_feedback(episode(env, search.get_next_behavior()))
        n_done += 1
        if stop_at_convergence and search.is_behavior_learning_done():
            break
    return env, search, n_done


def test_monte_carlo_rl_on_frozen_lake(tmp_path):
    env, search, n_episodes = learn_frozen_lake(slippery=False, n_episodes=1000, seed=1)
    assert search.is_behavior_learning_done(), "the value function did not converge"
    assert n_episodes < 1000
    greedy = search.get_best_behavior()
    assert np.mean([episode(env, greedy).sum() for _ in range(20)]) == 1.0
    search.write_results(tmp_path)
    restored = MonteCarloRL(env.get_discrete_action_space())
    policy = restored.get_behavior_from_results(tmp_path)
    assert_array_equal(policy.Q[0], search.Q[0])
    assert np.mean([episode(env, policy).sum() for _ in range(5)]) == 1.0


@pytest.mark.slow
def test_monte_carlo_rl_on_slippery_frozen_lake():
    """About 10 s: 10000 episodes on the stochastic lake (seed 0 reaches 0.38)."""
    env, search, _ = learn_frozen_lake(slippery=True, n_episodes=10000, seed=0,
                                       stop_at_convergence=False)
    greedy = search.get_best_behavior()
    success = np.mean([episode(env, greedy).sum() for _ in range(500)])
    # a uniformly random policy reaches the goal in about 1.5 % of the episodes
    assert success > 0.3, f"greedy success rate {success:.2f}"


def test_monte_carlo_rl_needs_one_reward_per_step():
    search = MonteCarloRL(2)
    search.init(1, 1)
    search.get_next_behavior()
    with pytest.raises(BoleroError, match="one reward per step"):
        search.set_evaluation_feedback(np.zeros(3))
