"""Exponential natural evolution strategies (xNES)."""

from __future__ import annotations

import numpy as np

from ._population import PopulationOptimizer
from .cmaes import default_population_size
from .validation import check_initial_params

__all__ = ["XNESOptimizer"]

_EPS = np.finfo(float).eps


class XNESOptimizer(PopulationOptimizer):
    """Exponential Natural Evolution Strategies (Glasmachers et al., 2010; Wierstra et al., 2014).

    The search distribution ``N(mean, A A^T)`` follows the natural gradient of
    the expected fitness-shaped utility; ``A`` is updated multiplicatively
    through a matrix exponential, so it stays non-singular.

    Parameters
    ----------
    initial_params : array-like, shape (n_params,), optional (default: zeros)
        Initial mean.
    variance : float, optional (default: 1.0)
        Initial exploration variance.
    covariance : array-like, shape (n_params,) or (n_params, n_params), optional
        Initial covariance (identity by default).
    n_samples_per_update : int, optional (default: 4 + int(3 ln n_params))
        Population size.
    bounds : array-like, shape (n_params, 2), optional
        Samples are clipped to these bounds.
    maximize : bool, optional (default: True)
        Feedback is a reward (True) or a cost (False).
    min_variance : float, optional (default: 2 eps^2)
        Stop when the largest variance falls below this.
    min_fitness_dist : float, optional (default: 2 eps)
        Stop when the returns of a generation lie closer together than this.
    max_condition : float, optional (default: 1e7)
        Stop when the ratio of the largest to the smallest variance exceeds this.
    log_to_stdout : bool, optional (default: False)
        Accepted for BOLeRo compatibility; nothing is printed.
    random_state : int or numpy.random.Generator, optional
        Seed or generator for sampling.

    Attributes
    ----------
    mean_ : array, shape (n_params,)
        Mean of the search distribution.
    A_ : array, shape (n_params, n_params)
        Square root of its covariance.
    """

    def __init__(self, initial_params=None, variance: float = 1.0, covariance=None,
                 n_samples_per_update: int | None = None, bounds=None, maximize: bool = True,
                 min_variance: float = 2 * _EPS**2, min_fitness_dist: float = 2 * _EPS,
                 max_condition: float = 1e7, log_to_stdout: bool = False,
                 random_state=None) -> None:
        self.initial_params = initial_params
        self.variance = variance
        self.covariance = covariance
        self.n_samples_per_update = n_samples_per_update
        self.bounds = bounds
        self.maximize = maximize
        self.min_variance = min_variance
        self.min_fitness_dist = min_fitness_dist
        self.max_condition = max_condition
        self.log_to_stdout = log_to_stdout
        self.random_state = random_state

    def init(self, n_params: int) -> None:
        """Prepare for ``n_params`` parameters."""
        x0 = check_initial_params(self.initial_params, n_params)
        cov = self._init_search(n_params)
        try:
            self.A_ = np.linalg.cholesky(cov)
        except np.linalg.LinAlgError as exc:
            raise ValueError("xNES needs a positive definite initial covariance") from exc
        self.mean_ = x0.copy()
        lam = int(self.n_samples_per_update or default_population_size(n_params))
        self.n_samples_per_update_ = lam
        self.learning_rate_ = 0.6 * (3.0 + np.log(n_params)) / (n_params * np.sqrt(n_params))
        # fitness shaping: utilities of the ranks, worst first, summing to zero
        u = np.maximum(np.log1p(lam / 2.0) - np.log(lam - np.arange(lam)), 0.0)
        self.utilities_ = u / u.sum() - 1.0 / lam
        self._start(x0)

    def _sample_population(self) -> np.ndarray:
        self.noise_ = self.rng_.standard_normal((self.n_samples_per_update_, len(self.mean_)))
        return self._clip(self.mean_ + self.noise_ @ self.A_.T)

    def _update(self, samples: np.ndarray, rewards: np.ndarray) -> None:
        u = self.utilities_[np.argsort(np.argsort(rewards))]
        self.mean_ = self.mean_ + self.A_ @ (u @ self.noise_)
        gradient = (u[:, None] * self.noise_).T @ self.noise_
        # the gradient is symmetric: its matrix exponential via an eigendecomposition
        eigvals, eigvecs = np.linalg.eigh(0.5 * self.learning_rate_ * (gradient + gradient.T) / 2)
        self.A_ = self.A_ @ ((eigvecs * np.exp(eigvals)) @ eigvecs.T)

    def _mean(self) -> np.ndarray:
        return self.mean_

    def stop(self) -> dict[str, float]:
        """Stop criteria that hold now (empty: keep going)."""
        reasons: dict[str, float] = {}
        if len(self.last_rewards_) == 0:
            return reasons
        variances = np.sum(self.A_**2, axis=1)
        if not (np.all(np.isfinite(variances)) and np.all(np.isfinite(self.mean_))):
            return {"nan": 1.0}
        if self.min_variance is not None and np.max(variances) <= self.min_variance:
            reasons["min_variance"] = float(self.min_variance)
        if self.min_fitness_dist is not None and np.ptp(self.last_rewards_) < self.min_fitness_dist:
            reasons["min_fitness_dist"] = float(self.min_fitness_dist)
        if (self.max_condition is not None
                and np.max(variances) > self.max_condition * np.min(variances)):
            reasons["max_condition"] = float(self.max_condition)
        return reasons

    def is_behavior_learning_done(self) -> bool:
        """True when a stop criterion holds (see :meth:`stop`)."""
        return bool(self.stop())
