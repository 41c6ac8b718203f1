"""CMA-ES, its restart variants and ``fmin`` (BOLeRo's tests and thresholds)."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

from bolero_core.optimizer import (
    BIPOPCMAESOptimizer,
    CMAESOptimizer,
    IPOPCMAESOptimizer,
    RestartCMAESOptimizer,
    fmin,
)


def norm(x):
    return np.linalg.norm(x)


def test_no_initial_params():
    opt = CMAESOptimizer()
    opt.init(10)
    params = np.empty(10)
    opt.get_next_parameters(params)
    assert np.all(np.isfinite(params))


def test_dimensions_mismatch():
    opt = CMAESOptimizer(initial_params=np.zeros(5))
    with pytest.raises(ValueError, match="Number of dimensions"):
        opt.init(10)


def test_degenerate_diagonal_covariance_samples_the_mean():
    opt = CMAESOptimizer(initial_params=np.ones(10), covariance=np.zeros(10))
    opt.init(10)
    params = np.empty(10)
    opt.get_next_parameters(params)
    np.testing.assert_allclose(params, np.ones(10), atol=1e-100)


def test_full_covariance_is_used():
    opt = CMAESOptimizer(covariance=[[1.0, 0.9], [0.9, 1.0]], random_state=0)
    opt.init(2)
    X = np.array(opt.es_.ask(2000))
    assert np.corrcoef(X.T)[0, 1] == pytest.approx(0.9, abs=0.03)


def test_unknown_cma_type():
    with pytest.raises(ValueError, match="Unknown cma_type"):
        fmin(norm, cma_type="unknown", x0=np.zeros(2))


def test_stop_on_conditioning():
    opt = CMAESOptimizer(random_state=0)
    opt.init(2)
    params = np.empty(2)
    it = 0
    while not opt.is_behavior_learning_done():
        opt.get_next_parameters(params)
        opt.set_evaluation_feedback(-1e10 * params[1] ** 2)
        it += 1
    assert it < 600
    assert "max_condition" in opt.stop()


def test_stop_on_constant_fitness():
    opt = CMAESOptimizer(n_samples_per_update=5)
    opt.init(2)
    params = np.empty(2)
    it = 0
    while not opt.is_behavior_learning_done():
        opt.get_next_parameters(params)
        opt.set_evaluation_feedback([0.0])
        it += 1
    assert it == 5  # one generation
    assert "min_fitness_dist" in opt.stop()


def test_fmin_constant_objective_stops_early():
    calls = []

    def constant(x):
        calls.append(1)
        return 3.0

    _, f = fmin(constant, x0=np.zeros(3), maxfun=1000, random_state=0)
    assert f == 3.0
    assert len(calls) < 50


@pytest.mark.parametrize("cma_type", ["standard", "ipop", "bipop"])
def test_fmin_norm_2d(cma_type):
    _, f = fmin(norm, cma_type=cma_type, x0=np.zeros(2), random_state=0, maxfun=300)
    assert f < 1e-5


def test_fmin_norm_30d():
    _, f = fmin(norm, x0=np.zeros(30), random_state=0, maxfun=500)
    assert f < 1.0


def test_fmin_counts_evaluations():
    calls = []

    def f(x):
        calls.append(1)
        return norm(x) + 1.0

    fmin(f, x0=np.ones(4), maxfun=123, random_state=0, eval_initial_x=True)
    assert len(calls) == 124


def test_fmin_maximize():
    _, f = fmin(lambda x: -norm(x), x0=np.zeros(2), random_state=0, maxfun=300, maximize=True)
    assert f > -1e-5


@pytest.mark.parametrize("maximize", [False, True])
def test_fmin_eval_initial_x_best(maximize):
    sign = -1.0 if maximize else 1.0

    def x0_best(x):
        return 0.0 if np.all(x == 0.0) else sign

    _, f = fmin(x0_best, x0=np.zeros(2), random_state=0, maxfun=300,
                maximize=maximize, eval_initial_x=True)
    assert f == 0.0


def test_best_params_mean_and_best():
    opt = CMAESOptimizer()
    opt.init(10)
    params = np.empty(10)
    opt.get_next_parameters(params)
    opt.set_evaluation_feedback(np.array([0.0]))
    np.testing.assert_array_almost_equal(opt.get_best_parameters(method="mean"), np.zeros(10))
    np.testing.assert_array_equal(opt.get_best_parameters(method="best"), params)


def test_respects_bounds():
    bounds = np.array([[-5, 4], [10, 20]])
    opt = CMAESOptimizer(bounds=bounds, variance=10000.0, random_state=0)
    opt.init(2)
    params = np.empty(2)
    for _ in range(60):
        opt.get_next_parameters(params)
        assert np.all(params >= bounds[:, 0]) and np.all(params <= bounds[:, 1])
        opt.set_evaluation_feedback(-norm(params))


def test_seeded_runs_match_and_do_not_touch_global_state():
    np.random.seed(123)  # noqa: NPY002 - the global state must stay untouched
    state = np.random.get_state()[1].copy()  # noqa: NPY002

    def run(seed):
        opt = CMAESOptimizer(random_state=seed, active=True)
        opt.init(3)
        params = np.empty(3)
        out = []
        for _ in range(40):
            opt.get_next_parameters(params)
            out.append(params.copy())
            opt.set_evaluation_feedback(-norm(params - 1.0))
        return np.array(out)

    np.testing.assert_array_equal(run(7), run(7))
    assert not np.array_equal(run(7), run(8))
    np.testing.assert_array_equal(np.random.get_state()[1], state)  # noqa: NPY002


def test_pickle_resumes_identically():
    opt = CMAESOptimizer(random_state=3)
    opt.init(3)
    params = np.empty(3)
    for _ in range(10):
        opt.get_next_parameters(params)
        opt.set_evaluation_feedback(-norm(params))
    clone = pickle.loads(pickle.dumps(opt))
    a, b = np.empty(3), np.empty(3)
    for _ in range(20):
        opt.get_next_parameters(a)
        clone.get_next_parameters(b)
        np.testing.assert_array_equal(a, b)
        opt.set_evaluation_feedback(-norm(a))
        clone.set_evaluation_feedback(-norm(b))


def test_batch_interface_matches_sequential():
    def run(batch):
        opt = CMAESOptimizer(random_state=1)
        opt.init(2)
        seen = []
        for _ in range(5):
            if batch:
                X = opt.get_next_parameter_batch()
                opt.set_evaluation_feedback_batch([-norm(x) for x in X])
                seen.extend(X)
            else:
                for _ in range(opt.n_samples_per_update_):
                    x = np.empty(2)
                    opt.get_next_parameters(x)
                    opt.set_evaluation_feedback(-norm(x))
                    seen.append(x)
        return np.array(seen)

    np.testing.assert_array_equal(run(True), run(False))


def rastrigin(x):
    return 10 * len(x) + np.sum(x**2 - 10 * np.cos(2 * np.pi * x))


@pytest.mark.parametrize("cls", [RestartCMAESOptimizer, IPOPCMAESOptimizer, BIPOPCMAESOptimizer])
def test_restart_strategies_restart_and_never_stop(cls):
    opt = cls(initial_params=np.full(3, 2.0), variance=4.0, random_state=0)
    opt.init(3)
    popsize0 = opt.n_samples_per_update_
    params = np.empty(3)
    for _ in range(3000):
        opt.get_next_parameters(params)
        opt.set_evaluation_feedback(-rastrigin(params))
        assert not opt.is_behavior_learning_done()
    assert opt.n_restarts_ >= 1
    if cls is IPOPCMAESOptimizer:
        assert opt.n_samples_per_update_ == popsize0 * 2**opt.n_restarts_
    if cls is RestartCMAESOptimizer:
        assert opt.n_samples_per_update_ == popsize0


def test_ipop_finds_rastrigin_optimum():
    _, f = fmin(rastrigin, cma_type="ipop", x0=np.full(3, 2.0), variance=4.0,
                maxfun=6000, random_state=0)
    assert f < 1e-6
