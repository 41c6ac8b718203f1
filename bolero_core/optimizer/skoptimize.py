"""Bayesian optimization through scikit-optimize (optional dependency)."""

from __future__ import annotations

import numbers

import numpy as np

from ..errors import BoleroError
from .base import Optimizer
from .validation import check_feedback, check_random_state

__all__ = ["SkOptOptimizer", "MissingDependencyError", "BASE_ESTIMATORS"]

#: Surrogate models that skopt knows by name.
BASE_ESTIMATORS = ("GP", "RF", "ET", "GBRT", "DUMMY")


class MissingDependencyError(BoleroError, ImportError):
    """An optional package is not installed; the message gives the install command."""


def _import_skopt():
    try:
        import skopt
    except ImportError as exc:
        raise MissingDependencyError(
            "SkOptOptimizer needs scikit-optimize: pip install scikit-optimize") from exc
    return skopt


class SkOptOptimizer(Optimizer):
    """Bayesian optimization with :class:`skopt.Optimizer` (ask/tell).

    Parameters
    ----------
    dimensions : list, optional
        Search space, one entry per parameter: a ``(low, high)`` tuple or a
        skopt ``Dimension``. Default: ``(-5.0, 5.0)`` for every parameter.
    base_estimator : str or regressor, optional (default: 'GP')
        Surrogate model: 'GP', 'RF', 'ET', 'GBRT' or a skopt-compatible regressor.
    maximize : bool, optional (default: True)
        Feedback is a reward (True) or a cost (False).
    n_random_starts : int, optional (default: 10)
        Random evaluations before the surrogate is used.
    acq_func : str, optional (default: 'LCB')
        Acquisition function: 'LCB', 'EI', 'PI' or 'gp_hedge'.
    acq_optimizer : str, optional (default: 'auto')
        'sampling', 'lbfgs' or 'auto' (lbfgs for a GP, sampling for the tree models).
    random_state : int, numpy.random.Generator or RandomState, optional
        Seed: an int or a RandomState is skopt's own (the same samples as
        BOLeRo's wrapper); a Generator gives skopt a seed drawn from it.

    Raises
    ------
    ValueError
        If ``base_estimator`` is a name that skopt does not know (checked here,
        not only in :meth:`init`).
    """

    def __init__(self, dimensions=None, base_estimator="GP", maximize: bool = True,
                 n_random_starts: int = 10, acq_func: str = "LCB", acq_optimizer: str = "auto",
                 random_state=None) -> None:
        if isinstance(base_estimator, str) and base_estimator.upper() not in BASE_ESTIMATORS:
            raise ValueError(f"unknown base_estimator parameter {base_estimator!r}, use one of "
                             f"{list(BASE_ESTIMATORS)} or a regressor")
        self.dimensions = dimensions
        self.base_estimator = base_estimator
        self.maximize = maximize
        self.n_random_starts = n_random_starts
        self.acq_func = acq_func
        self.acq_optimizer = acq_optimizer
        self.random_state = random_state

    def init(self, n_params: int) -> None:
        skopt = _import_skopt()
        dimensions = self.dimensions or [(-5.0, 5.0)] * n_params
        if len(dimensions) != n_params:
            raise ValueError(f"Number of dimensions ({n_params}) does not match the search "
                             f"space ({len(dimensions)} dimensions)")
        seed = self._skopt_seed()
        self.opt_ = skopt.Optimizer(
            dimensions, base_estimator=self.base_estimator,
            n_initial_points=int(self.n_random_starts), acq_func=self.acq_func,
            acq_optimizer=self.acq_optimizer, random_state=seed)
        self.n_params_ = n_params
        self.best_params_ = None
        self.best_reward_ = -np.inf
        self.params_ = None

    def _skopt_seed(self):
        # an int (or a RandomState) goes to skopt as it is, so a seed gives skopt's own
        # stream, as in BOLeRo; a Generator gives a seed drawn from it
        if self.random_state is None or isinstance(
                self.random_state, numbers.Integral | np.random.RandomState):
            return self.random_state
        return int(check_random_state(self.random_state).integers(2**31 - 1))

    def get_next_parameters(self, params: np.ndarray) -> None:
        self.params_ = np.asarray(self.opt_.ask(), dtype=float)
        params[:] = self.params_

    def set_evaluation_feedback(self, feedbacks) -> None:
        reward = check_feedback(feedbacks, compute_sum=True)
        if not self.maximize:
            reward = -reward
        self.opt_.tell(self.params_.tolist(), -reward)  # skopt minimises
        if reward > self.best_reward_:
            self.best_reward_ = reward
            self.best_params_ = self.params_.copy()

    def is_behavior_learning_done(self) -> bool:
        return False

    def get_best_parameters(self) -> np.ndarray:
        if self.best_params_ is None:
            raise RuntimeError("no evaluation yet")
        return self.best_params_.copy()

    def get_best_fitness(self) -> float:
        """The best feedback so far, as reported: the highest reward, or with
        ``maximize=False`` the lowest cost."""
        if self.best_params_ is None:
            raise RuntimeError("no evaluation yet")
        return self.best_reward_ if self.maximize else -self.best_reward_
