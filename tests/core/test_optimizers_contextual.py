"""Contextual optimizers: C-REPS and C-CMA-ES (BOLeRo's tests and thresholds)."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

from bolero_core.environment.contextual_objective_functions import LinearContextualSphere
from bolero_core.optimizer import CCMAESOptimizer, CREPSOptimizer
from bolero_core.optimizer.creps import solve_dual_contextual_reps
from bolero_core.representation.context_transformations import quadratic


def target_function(x, c):
    return -(x[0] - c[0]) ** 2


def eval_loop(opt, n_evals=300):
    contexts = np.linspace(-1.0, 1.0, 10)[:, np.newaxis]
    x = np.zeros(1)
    results = np.empty(n_evals)
    for i in range(n_evals):
        c = opt.get_desired_context()
        if c is None:
            c = contexts[i % len(contexts)]
        opt.set_context(c)
        opt.get_next_parameters(x)
        results[i] = target_function(x, c)
        opt.set_evaluation_feedback(results[i])
    return results


def test_creps():
    opt = CREPSOptimizer(np.zeros(1), random_state=0)
    opt.init(1, 1)
    assert eval_loop(opt).max() > -1e-8


def test_ccmaes():
    opt = CCMAESOptimizer(np.zeros(1), random_state=0)
    opt.init(1, 1)
    assert eval_loop(opt, n_evals=1000).max() > -1e-7


def linear_contextual_sphere_regret(n_evals, seed=0):
    """Mean regret of C-CMA-ES's mean policy over an 11 x 11 context grid."""
    rng = np.random.default_rng(seed)
    obj = LinearContextualSphere(rng, 3, 2)
    opt = CCMAESOptimizer(context_features="affine", random_state=rng)
    opt.init(3, 2)
    params = np.empty(3)
    for _ in range(n_evals):
        context = rng.uniform(-1.0, 1.0, 2)
        opt.set_context(context)
        opt.get_next_parameters(params)
        opt.set_evaluation_feedback([obj.feedback(params, context)])
    policy = opt.best_policy()
    grid = np.linspace(-1, 1, 11)
    contexts = np.array([(a, b) for a in grid for b in grid])
    return np.mean([obj.feedback(policy(s, explore=False), s) - obj.f_opt(s) for s in contexts])


def test_linear_contextual_sphere():
    """BOLeRo asks for > -1e-4 after 1000 evaluations.

    Measured after 1000 evaluations (seeds 0-3): -5.7e-4, -6.6e-4, -8.1e-4, -2.6e-3.
    The same algorithm on BOLeRo's RandomState stream reaches -9e-5 for seed 0 only
    (seeds 1-7: -1.1e-3 ... -4.0e-3), so -1e-4 at 1000 is a lucky seed; we check a
    relaxed bound at 1000 and BOLeRo's bound at 2000 evaluations (-1.0e-5 measured).
    """
    assert linear_contextual_sphere_regret(1000) > -5e-3
    assert linear_contextual_sphere_regret(2000) > -1e-4


def test_creps_dual_shapes_mismatch():
    with pytest.raises(ValueError, match="Number of contexts .* number of returns"):
        solve_dual_contextual_reps(np.linspace(0, 1, 11)[:, None], np.zeros(10), 1.0, 0.0)


def test_creps_dual_baseline_overestimates():
    x = np.linspace(0, 1, 11)
    S = np.array([quadratic(s) for s in x[:, None]])
    R = 10 * (x - 0.3) ** 2
    min_eta = 1e-6
    d, eta, nu = solve_dual_contextual_reps(S, R, 1.0, min_eta)
    assert eta == pytest.approx(min_eta)
    assert np.all(S @ nu >= R - 1e-6)
    assert np.all(d >= 0)
    assert np.sum(d) == pytest.approx(1.0)


@pytest.mark.parametrize("cls", [CREPSOptimizer, CCMAESOptimizer])
def test_dimensions_mismatch(cls):
    with pytest.raises(ValueError, match="Number of dimensions"):
        cls(initial_params=np.zeros(5)).init(10, 2)


@pytest.mark.parametrize("cls", [CREPSOptimizer, CCMAESOptimizer])
def test_seeded_and_picklable(cls):
    def run(opt, n):
        return eval_loop(opt, n)

    a = cls(np.zeros(1), random_state=5)
    a.init(1, 1)
    first = run(a, 60)
    clone = pickle.loads(pickle.dumps(a))
    np.testing.assert_array_equal(run(a, 60), run(clone, 60))
    b = cls(np.zeros(1), random_state=5)
    b.init(1, 1)
    np.testing.assert_array_equal(run(b, 60), first)
    policy = a.best_policy()
    assert policy(np.array([0.5])).shape == (1,)


def test_ccmaes_diagonal_covariance_and_no_initial_params():
    opt = CCMAESOptimizer(covariance=np.ones(10))
    opt.init(10, 5)
    params = np.empty(10)
    opt.set_context(np.zeros(5))
    opt.get_next_parameters(params)
    assert np.all(np.isfinite(params))


def test_creps_bounds_are_respected():
    opt = CREPSOptimizer(np.zeros(2), variance=100.0, bounds=[[-1, 1], [0, 2]], random_state=0)
    opt.init(2, 1)
    params = np.empty(2)
    for _ in range(50):
        opt.set_context([0.3])
        opt.get_next_parameters(params)
        assert -1 <= params[0] <= 1 and 0 <= params[1] <= 2
        opt.set_evaluation_feedback(-np.sum(params**2))
