"""BOLeRo's unimodal benchmark: 2-D Rosenbrock (BBOB f8), fixed seeds, one-sided regret thresholds."""

from __future__ import annotations

import numpy as np
import pytest

from bolero_core.environment.bbob import Rosenbrock
from bolero_core.optimizer import (
    ACMESOptimizer,
    CMAESOptimizer,
    NoOptimizer,
    RandomOptimizer,
    REPSOptimizer,
    XNESOptimizer,
)

N_DIMS = 2


def eval_loop(opt, n_evals=1000):
    """Regret (<= 0) of every evaluation of ``opt`` on Rosenbrock(0, 2)."""
    objective = Rosenbrock(0, N_DIMS)
    x = np.zeros(N_DIMS)
    opt.init(N_DIMS)
    results = np.empty(n_evals)
    for i in range(n_evals):
        opt.get_next_parameters(x)
        results[i] = objective.feedback(x)
        opt.set_evaluation_feedback(results[i])
    return results - objective.f_opt


def test_cmaes():
    assert eval_loop(CMAESOptimizer(np.zeros(N_DIMS), random_state=0)).max() > -1e-5


def test_active_cmaes():
    r = eval_loop(CMAESOptimizer(np.zeros(N_DIMS), active=True, random_state=0))
    assert r.max() > -1e-5


def test_xnes():
    r = eval_loop(XNESOptimizer(np.zeros(N_DIMS), random_state=0), n_evals=3000)
    assert r.max() > -1e-12


def test_acmes():
    assert eval_loop(ACMESOptimizer(np.zeros(N_DIMS), random_state=0)).max() > -1e-10


def test_acmes_honours_random_state():
    a = eval_loop(ACMESOptimizer(np.zeros(N_DIMS), random_state=3), n_evals=160)
    b = eval_loop(ACMESOptimizer(np.zeros(N_DIMS), random_state=3), n_evals=160)
    c = eval_loop(ACMESOptimizer(np.zeros(N_DIMS), random_state=4), n_evals=160)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)


def test_reps():
    """REPS with epsilon=2 often converges prematurely on this problem.

    Measured over seeds 0-19: 10 of 20 runs reach BOLeRo's threshold -1e-10 (the
    others stop between -6e-6 and -1). BOLeRo's own algorithm, replicated on its
    own Rosenbrock instance with RandomState seeds 0-7, reaches it in 4 of 8. So
    the threshold holds for a share of the seeds, which is what we test.
    """
    regrets = [eval_loop(REPSOptimizer(np.zeros(N_DIMS), random_state=s)).max()
               for s in range(10)]
    assert sum(r > -1e-10 for r in regrets) >= 3
    assert np.median(regrets) > -0.1


def test_random():
    assert eval_loop(RandomOptimizer(np.zeros(N_DIMS), random_state=0)).max() > -0.1


def test_no_optimizer_evaluates_initial_params_only():
    objective = Rosenbrock(0, N_DIMS)
    r = eval_loop(NoOptimizer(np.zeros(N_DIMS)), n_evals=20)
    np.testing.assert_array_equal(r, objective.feedback(np.zeros(N_DIMS)) - objective.f_opt)


@pytest.mark.parametrize("cls", [CMAESOptimizer, XNESOptimizer, REPSOptimizer, ACMESOptimizer])
def test_minimization_mode(cls):
    """With maximize=False the feedback is a cost and the result is the same."""
    objective = Rosenbrock(1, N_DIMS)
    x = np.zeros(N_DIMS)
    opt = cls(np.zeros(N_DIMS), maximize=False, random_state=0)
    opt.init(N_DIMS)
    for _ in range(300):
        opt.get_next_parameters(x)
        opt.set_evaluation_feedback(objective.f_opt - objective.feedback(x))
    best = opt.get_best_parameters()
    assert opt.get_best_fitness() == pytest.approx(objective.f_opt - objective.feedback(best))
    assert opt.get_best_fitness() < 1.0
