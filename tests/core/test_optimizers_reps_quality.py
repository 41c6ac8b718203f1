"""REPS and C-REPS against premature convergence (issue 18): BOLeRo's thresholds, reliably."""

from __future__ import annotations

import numpy as np
import pytest

from bolero_core.behavior_search import JustContextualOptimizer
from bolero_core.controller import ContextualController
from bolero_core.environment import ContextualObjectiveFunction
from bolero_core.environment.bbob import Rosenbrock
from bolero_core.optimizer import CREPSOptimizer, REPSOptimizer
from bolero_core.optimizer._weighted import gaussian_kl, weighted_mean_and_covariance


def rosenbrock_regret(seed: int, n_evals: int = 1000, **kwargs) -> float:
    """Best regret of REPS on the 2-D Rosenbrock instance 0, started at 0 (BOLeRo's setup)."""
    objective = Rosenbrock(0, 2)
    opt = REPSOptimizer(np.zeros(2), random_state=seed, **kwargs)
    opt.init(2)
    x, best = np.empty(2), -np.inf
    for _ in range(n_evals):
        opt.get_next_parameters(x)
        reward = objective.feedback(x)
        opt.set_evaluation_feedback(reward)
        best = max(best, reward)
    return best - objective.f_opt


def test_reps_solves_rosenbrock_on_the_first_seed_and_most_others():
    regrets = np.array([rosenbrock_regret(seed) for seed in range(10)])
    assert regrets[0] > -1e-10  # BOLeRo's threshold on its own first seed
    assert np.sum(regrets > -1e-6) >= 8, regrets


def test_the_kl_bound_of_an_update_holds_on_the_fitted_gaussians():
    opt = REPSOptimizer(np.zeros(3), random_state=1, train_freq=10, n_samples_per_update=10)
    opt.init(3)
    x = np.empty(3)
    for _ in range(5):
        old = opt.mean_.copy(), opt.cov_.copy()
        for _ in range(10):
            opt.get_next_parameters(x)
            opt.set_evaluation_feedback([-np.sum((x - 5.0) ** 2)])
        assert gaussian_kl(opt.mean_, opt.cov_, *old) <= opt.kl_bound_ * (1 + 1e-9)
    assert opt.kl_bound_ == 1.0  # epsilon / 2 by default
    with pytest.raises(ValueError, match="kl_bound"):
        REPSOptimizer(kl_bound=0.0).init(2)


def test_covariance_about_the_old_mean_holds_the_step():
    samples = np.array([[1.0, 0.0], [3.0, 0.0]])
    weights = np.array([1.0, 1.0])
    mean, cov_new = weighted_mean_and_covariance(samples, weights)
    _, cov_old = weighted_mean_and_covariance(samples, weights, center=np.zeros(2))
    np.testing.assert_allclose(mean, [2.0, 0.0])
    # about the new mean: the spread of the samples only; about 0: the step of 2 as well
    np.testing.assert_allclose(cov_new, [[2.0, 0.0], [0.0, 0.0]])
    np.testing.assert_allclose(cov_old, [[10.0, 0.0], [0.0, 0.0]])


@pytest.mark.parametrize("seed", [0, 4, 5])
def test_creps_learns_the_contextual_sphere_in_every_test_context(seed):
    # fitted about the new mean, the covariance shrank to ~1e-5 far from the optimum: seeds
    # 4 and 5 of 0-9 missed (regret -0.03, -0.3); about the mean that drew the samples
    # (BOLeRo's order) none of the ten does
    opt = CREPSOptimizer(initial_params=np.zeros(1), random_state=seed)
    controller = ContextualController(
        environment=ContextualObjectiveFunction(random_state=seed),
        behavior_search=JustContextualOptimizer(opt), n_episodes=200,
        n_episodes_before_test=200, test_contexts=np.linspace(-5, 5, 11)[:, np.newaxis])
    controller.learn()
    assert np.min(controller.test_results_[-1]) > -1e-5
