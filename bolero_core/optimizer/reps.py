"""Relative Entropy Policy Search (REPS) as a black-box optimizer."""

from __future__ import annotations

from collections import deque

import numpy as np
from scipy.optimize import brentq
from scipy.special import logsumexp

from ._population import PopulationOptimizer
from ._weighted import gaussian_kl, gaussian_samples, weighted_mean_and_covariance
from .validation import check_initial_params

__all__ = ["REPSOptimizer", "solve_dual_reps"]


def solve_dual_reps(R, epsilon: float, min_eta: float) -> tuple[np.ndarray, float]:
    """Solve the dual of episodic REPS for the temperature ``eta``.

    The returns are normalised to [0, 1] first, so ``epsilon`` does not depend
    on their scale.

    Parameters
    ----------
    R : array-like, shape (n_samples,)
        Returns of the samples (maximised).
    epsilon : float
        Bound on the KL divergence between successive search distributions.
    min_eta : float
        Lower bound of ``eta`` (0 is numerically unstable).

    Returns
    -------
    d : array, shape (n_samples,)
        Sample weights, summing to 1.
    eta : float
        Temperature (NaN when all returns are equal).
    """
    R = np.asarray(R, dtype=float)
    if R.ndim != 1:
        raise ValueError(f"returns must be a flat array, got shape {R.shape}")
    r_min, r_max = R.min(), R.max()
    if r_max == r_min:
        return np.full(len(R), 1.0 / len(R)), float("nan")
    R = (R - r_min) / (r_max - r_min)

    def d_dual(log_eta: float) -> float:
        """Derivative of the (convex) dual g(eta) = eta epsilon + eta log mean exp(R / eta)."""
        eta = np.exp(log_eta)
        log_z = logsumexp(R / eta, b=1.0 / len(R))
        w = np.exp((R - R.max()) / eta)
        return epsilon + log_z - w @ (R / eta) / w.sum()

    # g is convex in eta, so its minimum is the root of g' (or the lower bound)
    lo, hi = np.log(min_eta), np.log(max(min_eta, 1.0))
    if d_dual(lo) >= 0.0:
        eta = float(min_eta)
    else:
        while d_dual(hi) < 0.0:
            hi += 2.0
        eta = float(np.exp(brentq(d_dual, lo, hi, xtol=1e-12)))
    log_d = R / eta
    d = np.exp(log_d - log_d.max())
    return d / d.sum(), eta


class REPSOptimizer(PopulationOptimizer):
    """Episodic Relative Entropy Policy Search (Peters, Muelling and Altun, 2010).

    Learns a Gaussian search distribution; every ``train_freq`` evaluations it
    is refitted by weighted maximum likelihood on the last
    ``n_samples_per_update`` samples, with weights that keep the KL divergence
    between successive distributions below ``epsilon``.

    Two things differ from BOLeRo's REPS, both against its premature convergence
    (docs/optimizers.md has the figures): the covariance is taken about the mean
    that drew the samples, so it keeps the spread in the direction the mean moves;
    and the sample-based bound ``epsilon`` is checked on the fitted Gaussians too:
    an update whose KL divergence from the previous distribution exceeds
    ``kl_bound`` is shortened (mean and covariance interpolated) to that bound.

    Parameters
    ----------
    initial_params : array-like, shape (n_params,), optional (default: zeros)
        Initial mean.
    variance : float, optional (default: 1.0)
        Initial exploration variance.
    covariance : array-like, shape (n_params,) or (n_params, n_params), optional
        Initial covariance (identity by default); the distribution starts at
        ``N(initial_params, variance * covariance)``.
    epsilon : float, optional (default: 2.0)
        Bound on the KL divergence of successive distributions.
    min_eta : float, optional (default: 1e-8)
        Lower bound of the temperature.
    kl_bound : float, optional (default: epsilon / 2)
        Largest KL divergence (nats) of the fitted distribution from the previous
        one; ``numpy.inf`` leaves the fit as the weights give it.
    train_freq : int, optional (default: 25)
        Evaluations between updates.
    n_samples_per_update : int, optional (default: 100)
        Number of most recent samples used in an update.
    bounds : array-like, shape (n_params, 2), optional
        Samples are clipped to these bounds.
    maximize : bool, optional (default: True)
        Feedback is a reward (True) or a cost (False).
    log_to_stdout : bool, optional (default: False)
        Accepted for BOLeRo compatibility; nothing is printed.
    random_state : int or numpy.random.Generator, optional
        Seed or generator for sampling.

    Attributes
    ----------
    mean_ : array, shape (n_params,)
        Mean of the search distribution.
    cov_ : array, shape (n_params, n_params)
        Covariance of the search distribution.
    """

    def __init__(self, initial_params=None, variance: float = 1.0, covariance=None,
                 epsilon: float = 2.0, min_eta: float = 1e-8, train_freq: int = 25,
                 n_samples_per_update: int = 100, bounds=None, maximize: bool = True,
                 log_to_stdout: bool = False, random_state=None,
                 kl_bound: float | None = None) -> None:
        self.initial_params = initial_params
        self.variance = variance
        self.covariance = covariance
        self.epsilon = epsilon
        self.min_eta = min_eta
        self.kl_bound = kl_bound
        self.train_freq = train_freq
        self.n_samples_per_update = n_samples_per_update
        self.bounds = bounds
        self.maximize = maximize
        self.log_to_stdout = log_to_stdout
        self.random_state = random_state

    def init(self, n_params: int) -> None:
        """Prepare for ``n_params`` parameters."""
        x0 = check_initial_params(self.initial_params, n_params)
        if int(self.train_freq) < 1 or int(self.n_samples_per_update) < 2:
            raise ValueError("train_freq must be >= 1 and n_samples_per_update >= 2")
        if not self.epsilon > 0:
            raise ValueError(f"epsilon must be positive, got {self.epsilon}")
        self.kl_bound_ = 0.5 * float(self.epsilon) if self.kl_bound is None else float(
            self.kl_bound)
        if not self.kl_bound_ > 0:
            raise ValueError(f"kl_bound must be positive, got {self.kl_bound}")
        self.cov_ = self._init_search(n_params)
        self.mean_ = x0.copy()
        self.history_theta_ = deque(maxlen=int(self.n_samples_per_update))
        self.history_R_ = deque(maxlen=int(self.n_samples_per_update))
        self._start(x0)

    def _sample_population(self) -> np.ndarray:
        return self._clip(gaussian_samples(self.rng_, self.mean_, self.cov_, int(self.train_freq)))

    def _update(self, samples: np.ndarray, rewards: np.ndarray) -> None:
        self.history_theta_.extend(samples)
        self.history_R_.extend(rewards)
        theta = np.asarray(self.history_theta_)
        weights, _ = solve_dual_reps(np.asarray(self.history_R_), self.epsilon, self.min_eta)
        mean, cov = weighted_mean_and_covariance(theta, weights, center=self.mean_)
        self.mean_, self.cov_ = self._bounded_step(mean, cov)

    def _bounded_step(self, mean: np.ndarray, cov: np.ndarray,
                      n_bisections: int = 40) -> tuple[np.ndarray, np.ndarray]:
        """The fit, moved back towards the previous distribution until its KL divergence
        from it is at most ``kl_bound_`` (bisection on the interpolation factor)."""
        old_mean, old_cov = self.mean_, self.cov_
        if not np.isfinite(self.kl_bound_) or np.linalg.matrix_rank(old_cov) < len(old_mean):
            return mean, cov

        def step(t: float) -> tuple[np.ndarray, np.ndarray]:
            return old_mean + t * (mean - old_mean), (1.0 - t) * old_cov + t * cov

        if gaussian_kl(*step(1.0), old_mean, old_cov) <= self.kl_bound_:
            return mean, cov
        lo, hi = 0.0, 1.0  # the divergence grows with t along this path
        for _ in range(n_bisections):
            mid = 0.5 * (lo + hi)
            if gaussian_kl(*step(mid), old_mean, old_cov) > self.kl_bound_:
                hi = mid
            else:
                lo = mid
        return step(lo)

    def _mean(self) -> np.ndarray:
        return self.mean_

    def is_behavior_learning_done(self) -> bool:
        """REPS has no stop criterion; the budget decides."""
        return False
