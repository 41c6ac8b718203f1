"""Every optimizer has a pycma-style ``stop()``; ``is_behavior_learning_done()`` agrees with it."""

from __future__ import annotations

import numpy as np
import pytest

import bolero_core.optimizer as optimizers
from bolero_core.optimizer import (
    CEMOptimizer,
    CMAESOptimizer,
    ContextualOptimizer,
    Optimizer,
    XNESOptimizer,
)

PLAIN = [getattr(optimizers, name) for name in optimizers.__all__
         if isinstance(getattr(optimizers, name), type)
         and issubclass(getattr(optimizers, name), Optimizer | ContextualOptimizer)
         and getattr(optimizers, name) not in (Optimizer, ContextualOptimizer)]


def _sphere_steps(opt, n_params: int, n_evals: int) -> None:
    params = np.empty(n_params)
    for _ in range(n_evals):
        if opt.is_behavior_learning_done():
            return
        if isinstance(opt, ContextualOptimizer):
            opt.set_context(np.zeros(1))
        opt.get_next_parameters(params)
        opt.set_evaluation_feedback(np.array([-float(params @ params)]))


@pytest.mark.parametrize("cls", PLAIN, ids=lambda c: c.__name__)
def test_stop_is_a_dict_that_agrees_with_is_behavior_learning_done(cls):
    kwargs = {"random_state": 0} if "random_state" in cls.__init__.__code__.co_varnames else {}
    opt = cls(**kwargs)
    if isinstance(opt, ContextualOptimizer):
        opt.init(2, 1)
    else:
        opt.init(2)
    _sphere_steps(opt, 2, 60)
    reasons = opt.stop()
    assert isinstance(reasons, dict)
    assert bool(reasons) == opt.is_behavior_learning_done()


def test_the_interface_default_has_no_criteria():
    class Fixed(Optimizer):
        def init(self, n_params):
            self.n = n_params

        def get_next_parameters(self, params):
            params[:] = 0.0

        def set_evaluation_feedback(self, feedbacks):
            pass

        def is_behavior_learning_done(self):
            return False

        def get_best_parameters(self):
            return np.zeros(self.n)

    assert Fixed().stop() == {}


@pytest.mark.parametrize("cls", [CMAESOptimizer, XNESOptimizer, CEMOptimizer],
                         ids=lambda c: c.__name__)
def test_optimizers_with_criteria_say_which_ones_hold(cls):
    opt = cls(initial_params=np.ones(2), variance=1e-33, random_state=1)  # below min_variance
    opt.init(2)
    _sphere_steps(opt, 2, 200)
    reasons = opt.stop()
    assert reasons and opt.is_behavior_learning_done()
    assert all(isinstance(k, str) for k in reasons)
