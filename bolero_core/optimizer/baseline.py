"""Baseline optimizers: no optimization and pure random search."""

from __future__ import annotations

import numpy as np

from .base import Optimizer
from .validation import check_covariance, check_feedback, check_initial_params, check_random_state

__all__ = ["NoOptimizer", "RandomOptimizer"]


class NoOptimizer(Optimizer):
    """Always proposes the initial parameters (a baseline; also for evaluating a fixed behaviour).

    Parameters
    ----------
    initial_params : array-like, shape (n_params,), optional (default: zeros)
        The parameters.
    """

    def __init__(self, initial_params=None, **kwargs) -> None:
        self.initial_params = initial_params

    def init(self, n_params: int) -> None:
        self.params_ = check_initial_params(self.initial_params, n_params, allow_empty=True)

    def get_next_parameters(self, params: np.ndarray) -> None:
        params[:] = self.params_

    def set_evaluation_feedback(self, feedbacks) -> None:
        check_feedback(feedbacks)

    def is_behavior_learning_done(self) -> bool:
        return False

    def get_best_parameters(self) -> np.ndarray:
        return self.params_.copy()


class RandomOptimizer(Optimizer):
    """Random search: samples ``N(initial_params, covariance)`` independently each time.

    Parameters
    ----------
    initial_params : array-like, shape (n_params,), optional (default: zeros)
        Mean of the samples.
    covariance : array-like, shape (n_params,) or (n_params, n_params), optional
        Covariance of the samples (identity by default).
    random_state : int or numpy.random.Generator, optional
        Seed or generator for sampling.

    Attributes
    ----------
    best_params_ : array, shape (n_params,)
        Best sample so far.
    best_reward_ : float
        Its reward.
    """

    def __init__(self, initial_params=None, covariance=None, random_state=None, **kwargs) -> None:
        self.initial_params = initial_params
        self.covariance = covariance
        self.random_state = random_state

    def init(self, n_params: int) -> None:
        self.mean_ = check_initial_params(self.initial_params, n_params, allow_empty=True)
        cov = check_covariance(self.covariance, n_params)
        eigvals, eigvecs = np.linalg.eigh(cov)
        self.root_ = eigvecs * np.sqrt(np.maximum(eigvals, 0.0))
        self.rng_ = check_random_state(self.random_state)
        self.best_params_ = self.mean_.copy()
        self.best_reward_ = -np.inf
        self.params_ = self.mean_.copy()

    def get_next_parameters(self, params: np.ndarray) -> None:
        self.params_ = self.mean_ + self.root_ @ self.rng_.standard_normal(len(self.mean_))
        params[:] = self.params_

    def set_evaluation_feedback(self, feedbacks) -> None:
        reward = check_feedback(feedbacks, compute_sum=True)
        if reward > self.best_reward_:
            self.best_reward_ = reward
            self.best_params_ = self.params_.copy()

    def is_behavior_learning_done(self) -> bool:
        return False

    def get_best_parameters(self) -> np.ndarray:
        return self.best_params_.copy()
