"""Cross-entropy method (CEM)."""

from __future__ import annotations

import numpy as np

from ._population import PopulationOptimizer
from ._weighted import gaussian_samples
from .cmaes import default_population_size
from .validation import check_initial_params

__all__ = ["CEMOptimizer"]

_EPS = np.finfo(float).eps


class CEMOptimizer(PopulationOptimizer):
    """Cross-entropy method (Rubinstein, 1999): refit a Gaussian to the elite.

    Each generation, the best ``elite_frac`` of the samples give the new mean
    and the maximum-likelihood covariance around it (the elite's spread, not
    their sum of squares), plus an optional ``extra_noise`` that keeps the
    distribution from collapsing too early.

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
    elite_frac : float, optional (default: 0.5)
        Fraction of the population in (0, 1) used for the refit.
    extra_noise : float, optional (default: 0.0)
        Variance added to the diagonal of the refitted covariance. Plain CEM
        (0) tends to collapse before it reaches the optimum; a small value in
        the units of the parameters (e.g. 1e-2) keeps it exploring.
    bounds : array-like, shape (n_params, 2), optional
        Samples are clipped to these bounds.
    maximize : bool, optional (default: True)
        Feedback is a reward (True) or a cost (False).
    min_variance : float, optional (default: 2 eps^2)
        Stop when the largest variance falls below this.
    min_fitness_dist : float, optional (default: 2 eps)
        Stop when the returns of a generation lie closer together than this.
    random_state : int or numpy.random.Generator, optional
        Seed or generator for sampling.

    Attributes
    ----------
    mean_ : array, shape (n_params,)
        Mean of the search distribution.
    cov_ : array, shape (n_params, n_params)
        Its covariance.
    """

    def __init__(self, initial_params=None, variance: float = 1.0, covariance=None,
                 n_samples_per_update: int | None = None, elite_frac: float = 0.5,
                 extra_noise: float = 0.0, bounds=None, maximize: bool = True,
                 min_variance: float = 2 * _EPS**2, min_fitness_dist: float = 2 * _EPS,
                 random_state=None) -> None:
        self.initial_params = initial_params
        self.variance = variance
        self.covariance = covariance
        self.n_samples_per_update = n_samples_per_update
        self.elite_frac = elite_frac
        self.extra_noise = extra_noise
        self.bounds = bounds
        self.maximize = maximize
        self.min_variance = min_variance
        self.min_fitness_dist = min_fitness_dist
        self.random_state = random_state

    def init(self, n_params: int) -> None:
        """Prepare for ``n_params`` parameters."""
        x0 = check_initial_params(self.initial_params, n_params)
        if not 0.0 < self.elite_frac < 1.0:
            raise ValueError(f"Elite fraction should be in (0.0, 1.0), got {self.elite_frac}")
        self.cov_ = self._init_search(n_params)
        self.mean_ = x0.copy()
        self.n_samples_per_update_ = int(self.n_samples_per_update
                                         or default_population_size(n_params))
        self.n_elite_ = max(1, int(self.n_samples_per_update_ * self.elite_frac))
        self._start(x0)

    def _sample_population(self) -> np.ndarray:
        return self._clip(gaussian_samples(self.rng_, self.mean_, self.cov_,
                                           self.n_samples_per_update_))

    def _update(self, samples: np.ndarray, rewards: np.ndarray) -> None:
        elite = samples[np.argsort(-rewards)[:self.n_elite_]]
        self.mean_ = elite.mean(axis=0)
        residuals = elite - self.mean_
        self.cov_ = residuals.T @ residuals / len(elite)
        self.cov_ += float(self.extra_noise) * np.eye(len(self.mean_))

    def _mean(self) -> np.ndarray:
        return self.mean_

    def stop(self) -> dict[str, float]:
        """Stop criteria that hold now (empty: keep going)."""
        reasons: dict[str, float] = {}
        if len(self.last_rewards_) == 0:
            return reasons
        if self.min_variance is not None and np.max(np.diag(self.cov_)) <= self.min_variance:
            reasons["min_variance"] = float(self.min_variance)
        if self.min_fitness_dist is not None and np.ptp(self.last_rewards_) < self.min_fitness_dist:
            reasons["min_fitness_dist"] = float(self.min_fitness_dist)
        return reasons

    def is_behavior_learning_done(self) -> bool:
        """True when a stop criterion holds (see :meth:`stop`)."""
        return bool(self.stop())
