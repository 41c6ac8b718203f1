"""Shared ask/tell machinery of the population-based optimizers.

A population optimizer samples a generation of candidates, receives their
feedback one by one (or as a batch) and then updates its search distribution.
Subclasses implement :meth:`_sample_population` and :meth:`_update`; this class
keeps the bookkeeping (current candidate, best candidate, feedback checks) in
one place.
"""

from __future__ import annotations

import numpy as np

from .base import BatchOptimizerMixin, Optimizer
from .validation import check_bounds, check_covariance, check_feedback, check_random_state

__all__ = ["PopulationOptimizer"]


class PopulationOptimizer(BatchOptimizerMixin, Optimizer):
    """Base of optimizers that evaluate a generation before each update.

    Subclasses call :meth:`_start` at the end of ``init`` and implement
    :meth:`_sample_population` and :meth:`_update`. Feedback is a reward
    (maximised) unless the subclass sets ``maximize = False``.

    Attributes
    ----------
    n_params_ : int
        Number of parameters.
    it_ : int
        Number of evaluations so far.
    samples_ : array, shape (n_samples, n_params)
        Candidates of the current generation.
    rewards_ : array, shape (n_samples,)
        Rewards received for the current generation (NaN where still missing).
    last_rewards_ : array, shape (n_samples,)
        Rewards of the last complete generation.
    best_params_ : array, shape (n_params,)
        Best candidate evaluated so far.
    best_reward_ : float
        Its reward (maximised; ``-inf`` before the first evaluation).
    """

    maximize = True

    # -- hooks for subclasses -------------------------------------------------
    def _sample_population(self) -> np.ndarray:
        """Return the candidates of the next generation, shape (n_samples, n_params)."""
        raise NotImplementedError

    def _update(self, samples: np.ndarray, rewards: np.ndarray) -> None:
        """Update the search distribution from a complete generation."""
        raise NotImplementedError

    def _mean(self) -> np.ndarray:
        """Mean of the search distribution, shape (n_params,)."""
        raise NotImplementedError

    # -- helpers of Gaussian search distributions -------------------------------
    def _init_search(self, n_params: int) -> np.ndarray:
        """Draw ``rng_``, check ``bounds_``; return the initial covariance, shape
        (n_params, n_params): ``variance * covariance`` (for subclasses with the parameters
        ``random_state``, ``bounds``, ``variance`` and ``covariance``)."""
        self.rng_ = check_random_state(self.random_state)
        self.bounds_ = check_bounds(self.bounds, n_params)
        return float(self.variance) * check_covariance(self.covariance, n_params)

    def _clip(self, samples: np.ndarray) -> np.ndarray:
        """``samples`` (shape (n_samples, n_params)) clipped in place to ``bounds_``, if any."""
        if self.bounds_ is not None:
            np.clip(samples, self.bounds_[:, 0], self.bounds_[:, 1], out=samples)
        return samples

    # -- common protocol ------------------------------------------------------
    def _start(self, initial_params: np.ndarray) -> None:
        self.n_params_ = len(initial_params)
        self.it_ = 0
        self.best_params_ = np.array(initial_params, dtype=float)
        self.best_reward_ = -np.inf
        self.last_rewards_ = np.empty(0)
        self._new_generation()

    def _new_generation(self) -> None:
        self.samples_ = np.atleast_2d(np.asarray(self._sample_population(), dtype=float))
        self.rewards_ = np.full(len(self.samples_), np.nan)
        self.k_ = 0

    def _check_initialised(self) -> None:
        if not hasattr(self, "samples_"):
            raise RuntimeError(f"{type(self).__name__}.init(n_params) must be called first")

    def get_next_parameters(self, params: np.ndarray) -> None:
        """Write the next candidate into ``params``, shape (n_params,), in place."""
        self._check_initialised()
        params[:] = self.samples_[self.k_]

    def set_evaluation_feedback(self, feedbacks) -> None:
        """Report the rewards of the last candidate; they are summed.

        Parameters
        ----------
        feedbacks : float or array-like, shape (n_feedbacks,)
            Rewards of the episode (costs when ``maximize`` is False).
        """
        self._check_initialised()
        reward = check_feedback(feedbacks, compute_sum=True)
        if not self.maximize:
            reward = -reward
        self.rewards_[self.k_] = reward
        if reward >= self.best_reward_:
            self.best_reward_ = reward
            self.best_params_ = self.samples_[self.k_].copy()
        self.it_ += 1
        self.k_ += 1
        if self.k_ == len(self.samples_):
            self.last_rewards_ = self.rewards_.copy()
            self._update(self.samples_, self.rewards_)
            self._new_generation()

    def get_best_parameters(self, method: str = "best") -> np.ndarray:
        """Best parameters, shape (n_params,).

        Parameters
        ----------
        method : {'best', 'mean'}, optional (default: 'best')
            The best candidate evaluated so far, or the mean of the search
            distribution.
        """
        self._check_initialised()
        if method == "best":
            return self.best_params_.copy()
        if method == "mean":
            return np.array(self._mean(), dtype=float)
        raise ValueError(f"method must be 'best' or 'mean', got {method!r}")

    def get_best_fitness(self) -> float:
        """Best feedback so far (a reward, or a cost when ``maximize`` is False)."""
        return self.best_reward_ if self.maximize else -self.best_reward_

    # -- batch interface ------------------------------------------------------
    def get_next_parameter_batch(self, n: int | None = None) -> np.ndarray:
        """Candidates not yet evaluated in this generation, shape (n, n_params).

        Parameters
        ----------
        n : int, optional
            How many; defaults to the rest of the current generation.
        """
        self._check_initialised()
        remaining = len(self.samples_) - self.k_
        if n is None:
            n = remaining
        if not 0 < n <= remaining:
            raise ValueError(f"can give 1 to {remaining} candidates of this generation, asked for {n}")
        return self.samples_[self.k_:self.k_ + n].copy()

    def set_evaluation_feedback_batch(self, feedbacks) -> None:
        """Report rewards, shape (n,) or (n, n_feedbacks), of the last batch in order."""
        for f in list(feedbacks):
            self.set_evaluation_feedback(f)
