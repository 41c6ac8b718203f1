"""The Controller and ContextualController with small private test doubles."""

from __future__ import annotations

import numpy as np
import pytest

from bolero_core.behavior_search.base import BehaviorSearch, ContextualBehaviorSearch
from bolero_core.controller import ContextualController, Controller, EpisodeTask
from bolero_core.environment.base import Environment
from bolero_core.environment.contextual_objective_functions import ContextualObjectiveFunction
from bolero_core.environment.objective_functions import ObjectiveFunction
from bolero_core.errors import ConfigError
from bolero_core.evaluation import InProcessEvaluator
from bolero_core.optimizer import CMAESOptimizer, CREPSOptimizer
from bolero_core.representation.base import BehaviorTemplate, BlackBoxBehavior


class ConstantBehavior(BlackBoxBehavior):
    """Outputs its parameters at every step."""

    def init(self, n_inputs, n_outputs):
        self.params = np.zeros(n_outputs)
        self.meta = {}

    def set_meta_parameters(self, keys, meta_parameters):
        self.meta = dict(zip(keys, meta_parameters, strict=True))

    def set_inputs(self, inputs):
        self.last_inputs = np.array(inputs)

    def get_outputs(self, outputs):
        outputs[:] = self.params

    def step(self):
        pass

    def get_n_params(self):
        return len(self.params)

    def get_params(self):
        return self.params.copy()

    def set_params(self, params):
        self.params = np.array(params, dtype=float)

    def reset(self):
        pass


class OptimizerSearch(BehaviorSearch):
    """Optimizer + ConstantBehavior; the smallest black-box search."""

    def __init__(self, optimizer):
        self.optimizer = optimizer

    def init(self, n_inputs, n_outputs):
        self.behavior = ConstantBehavior()
        self.behavior.init(n_inputs, n_outputs)
        self.optimizer.init(n_outputs)
        self.params = np.zeros(n_outputs)

    def get_next_behavior(self):
        self.optimizer.get_next_parameters(self.params)
        self.behavior.set_params(self.params)
        return self.behavior

    def set_evaluation_feedback(self, feedbacks):
        self.optimizer.set_evaluation_feedback(feedbacks)

    def get_best_behavior(self):
        best = ConstantBehavior()
        best.init(0, self.optimizer.n_params_)
        best.set_params(self.optimizer.get_best_parameters())
        return best

    def is_behavior_learning_done(self):
        return self.optimizer.is_behavior_learning_done()

    def write_results(self, result_path):
        np.save(f"{result_path}/params.npy", self.optimizer.get_best_parameters())

    def get_behavior_from_results(self, result_path):
        behavior = ConstantBehavior()
        behavior.init(0, self.optimizer.n_params_)
        behavior.set_params(np.load(f"{result_path}/params.npy"))
        return behavior


class BatchSearch(OptimizerSearch):
    """Offers whole generations as batches."""

    def __init__(self, optimizer):
        super().__init__(optimizer)
        self.batches = 0

    def get_next_behavior_batch(self):
        behaviors = []
        for params in self.optimizer.get_next_parameter_batch():
            b = ConstantBehavior()
            b.init(0, len(params))
            b.set_params(params)
            behaviors.append(b)
        self.batches += 1
        return behaviors

    def set_evaluation_feedback_batch(self, feedbacks):
        self.optimizer.set_evaluation_feedback_batch(feedbacks)


class ThreeStepEnvironment(Environment):
    """Episodes of three steps; per-step reward -|action - 1|^2; observation = step index."""

    def init(self):
        self.t = 0

    def reset(self):
        self.t = 0
        self.rewards = []

    def get_num_inputs(self):
        return 2

    def get_num_outputs(self):
        return 1

    def get_outputs(self, values):
        values[:] = self.t

    def set_inputs(self, values):
        self.action = np.array(values)

    def step_action(self):
        self.rewards.append(-float(np.sum((self.action - 1.0) ** 2)))
        self.t += 1

    def is_evaluation_done(self):
        return self.t >= 3

    def get_feedback(self):
        return np.array(self.rewards)

    def is_behavior_learning_done(self):
        return False

    def get_maximum_feedback(self):
        return 0.0


def test_learn_returns_feedback_per_episode_and_records():
    ctrl = Controller(environment=ThreeStepEnvironment(),
                      behavior_search=OptimizerSearch(CMAESOptimizer(random_state=0)),
                      n_episodes=12, record_inputs=True, record_outputs=True,
                      record_feedbacks=True)
    history = ctrl.learn()
    assert history.shape == (12,)
    assert ctrl.episode_cnt == 12
    assert len(ctrl.inputs_) == 12 and len(ctrl.inputs_[0]) == 3
    assert ctrl.inputs is ctrl.inputs_  # the paper's Listing 1 name
    np.testing.assert_array_equal(ctrl.outputs_[0][-1], [3.0])
    np.testing.assert_allclose([np.sum(f) for f in ctrl.feedbacks_], history)


def test_feedbacks_not_accumulated():
    ctrl = Controller(environment=ThreeStepEnvironment(),
                      behavior_search=OptimizerSearch(CMAESOptimizer(random_state=0)),
                      n_episodes=4, accumulate_feedbacks=False)
    assert ctrl.learn().shape == (4, 3)


def test_learning_improves_and_tests_report_regret():
    ctrl = Controller(environment=ObjectiveFunction("Sphere", 2, random_state=0),
                      behavior_search=OptimizerSearch(CMAESOptimizer(random_state=0)),
                      n_episodes=300, n_episodes_before_test=100)
    history = ctrl.learn()
    assert history[-30:].max() > history[:10].max()
    assert len(ctrl.test_results_) == 3
    assert all(r <= 0 for r in ctrl.test_results_)
    assert ctrl.test_results_[-1] > -1e-6


def test_finish_after_convergence():
    class Done(ObjectiveFunction):
        def is_behavior_learning_done(self):
            return True

    ctrl = Controller(environment=Done("Sphere", 2, random_state=0),
                      behavior_search=OptimizerSearch(CMAESOptimizer(random_state=0)),
                      n_episodes=50, finish_after_convergence=True)
    assert len(ctrl.learn()) == 1


def test_meta_parameters_reach_the_behavior():
    search = OptimizerSearch(CMAESOptimizer(random_state=0))
    ctrl = Controller(environment=ThreeStepEnvironment(), behavior_search=search, n_episodes=1)
    ctrl.learn(["g"], [5.0])
    assert search.behavior.meta == {"g": 5.0}


def test_episode_with_a_fixed_behavior_needs_no_search():
    ctrl = Controller(environment=ThreeStepEnvironment())
    behavior = ConstantBehavior()
    behavior.init(1, 2)
    behavior.set_params([1.0, 1.0])
    np.testing.assert_array_equal(ctrl.episode_with(behavior), [0.0, 0.0, 0.0])
    with pytest.raises(ConfigError, match="BehaviorSearch is required"):
        ctrl.learn()


def test_camel_case_aliases_and_unknown_options():
    ctrl = Controller(environment=ThreeStepEnvironment(),
                      behavior_search=OptimizerSearch(CMAESOptimizer(random_state=0)),
                      MaxEvaluations=7, GenerateFitnessLog=True)
    assert ctrl.n_episodes == 7 and ctrl.record_feedbacks
    with pytest.raises(ConfigError, match="unknown key 'n_episode' .*'n_episodes'"):
        Controller(environment=ThreeStepEnvironment(), n_episode=3)
    with pytest.raises(ConfigError, match="second time"):
        Controller(environment=ThreeStepEnvironment(), n_episodes=3, MaxEvaluations=4)


def test_keyword_overrides_config_with_a_warning():
    config = {"Environment": ThreeStepEnvironment(), "Controller": {"n_episodes": 3}}
    with pytest.warns(UserWarning, match="overrides"):
        ctrl = Controller(config, n_episodes=5)
    assert ctrl.n_episodes == 5


def test_wrong_component_kinds():
    with pytest.raises(TypeError, match="Environment"):
        Controller(environment=object())
    with pytest.raises(ConfigError, match="Environment specification is missing"):
        Controller()


def test_batches_go_through_the_evaluator_and_match_sequential_runs():
    made = []

    def factory(task):
        assert isinstance(task, EpisodeTask)
        made.append(InProcessEvaluator(task))
        return made[-1]

    def run(search, **options):
        ctrl = Controller(environment=ObjectiveFunction("Rosenbrock", 2, random_state=1),
                          behavior_search=search, n_episodes=60, **options)
        return ctrl.learn()

    batch_search = BatchSearch(CMAESOptimizer(random_state=2))
    batched = run(batch_search, evaluator=factory, record_feedbacks=True)
    sequential = run(OptimizerSearch(CMAESOptimizer(random_state=2)))
    assert len(made) == 1 and batch_search.batches == 10
    np.testing.assert_allclose(batched, sequential)


class ContextualOptimizerSearch(ContextualBehaviorSearch):
    """Contextual optimizer + ConstantBehavior."""

    def __init__(self, optimizer):
        self.optimizer = optimizer

    def init(self, n_inputs, n_outputs, n_context_dims):
        self.optimizer.init(n_outputs, n_context_dims)
        self.behavior = ConstantBehavior()
        self.behavior.init(n_inputs, n_outputs)
        self.params = np.zeros(n_outputs)

    def get_desired_context(self):
        return self.optimizer.get_desired_context()

    def set_context(self, context):
        self.optimizer.set_context(context)

    def get_next_behavior(self):
        self.optimizer.get_next_parameters(self.params)
        self.behavior.set_params(self.params)
        return self.behavior

    def set_evaluation_feedback(self, feedbacks):
        self.optimizer.set_evaluation_feedback(feedbacks)

    def get_best_behavior_template(self):
        policy = self.optimizer.best_policy()

        class Template(BehaviorTemplate):
            def get_behavior(self, context):
                b = ConstantBehavior()
                b.init(0, 1)
                b.set_params(policy(context))
                return b

        return Template()

    def is_behavior_learning_done(self):
        return False

    def write_results(self, result_path):
        pass

    def get_behavior_from_results(self, result_path):
        return self.get_best_behavior_template()


def test_contextual_controller_negotiates_contexts_and_tests():
    env = ContextualObjectiveFunction("LinearContextualSphere", 1, 1, random_state=0)
    ctrl = ContextualController(
        environment=env, behavior_search=ContextualOptimizerSearch(CREPSOptimizer(random_state=0)),
        n_episodes=200, record_contexts=True, n_episodes_before_test=100,
        test_contexts=[[-1.0], [0.0], [1.0]])
    history = ctrl.learn()
    assert history.shape == (200,)
    contexts = np.array(ctrl.contexts_)
    assert contexts.shape == (200, 1) and np.ptp(contexts) > 5.0  # drawn from [-5, 5]
    assert len(ctrl.test_results_) == 2
    assert ctrl.test_results_[-1].shape == (3,)
    assert np.all(ctrl.test_results_[-1] <= 1e-12)
    assert ctrl.test_results_[-1].mean() > ctrl.test_results_[0].mean() - 1e-9


def test_contextual_controller_checks_its_components():
    with pytest.raises(TypeError, match="ContextualEnvironment"):
        ContextualController(environment=ThreeStepEnvironment())
    env = ContextualObjectiveFunction(random_state=0)
    with pytest.raises(TypeError, match="ContextualBehaviorSearch"):
        ContextualController(environment=env,
                             behavior_search=OptimizerSearch(CMAESOptimizer()))
    with pytest.raises(ConfigError, match="test_contexts"):
        ContextualController(environment=env, n_episodes_before_test=5)
