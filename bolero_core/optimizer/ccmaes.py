"""Contextual CMA-ES (Abdolmaleki et al., 2017)."""

from __future__ import annotations

import itertools

import numpy as np

from ._contextual import LinearPolicyOptimizer
from .validation import check_covariance, check_feedback

__all__ = ["CCMAESOptimizer"]


def _polynomial_features(S: np.ndarray, degree: int) -> np.ndarray:
    """Monomials of the contexts of degree 1..degree, shape (n_samples, n_features)."""
    columns = []
    for d in range(1, degree + 1):
        for idx in itertools.combinations_with_replacement(range(S.shape[1]), d):
            columns.append(np.prod(S[:, list(idx)], axis=1))
    return np.column_stack(columns)


def _ridge_residuals(X: np.ndarray, y: np.ndarray, alpha: float) -> np.ndarray:
    """Residuals of a ridge regression with an unpenalised intercept."""
    x_mean, y_mean = X.mean(axis=0), y.mean()
    Xc, yc = X - x_mean, y - y_mean
    beta = np.linalg.solve(Xc.T @ Xc + alpha * np.eye(X.shape[1]), Xc.T @ yc)
    return yc - Xc @ beta


def _inv_sqrt(cov: np.ndarray) -> np.ndarray:
    eigvals, eigvecs = np.linalg.eigh(0.5 * (cov + cov.T))
    return (eigvecs / np.sqrt(np.maximum(eigvals, np.finfo(float).eps))) @ eigvecs.T


class CCMAESOptimizer(LinearPolicyOptimizer):
    """Contextual Covariance Matrix Adaptation Evolution Strategy.

    Learns ``pi(theta | s) = N(W phi(s), sigma^2 C)``. After each generation,
    a polynomial ridge regression of the returns on the contexts gives a
    baseline; the advantages are ranked as in CMA-ES, ``W`` is refitted by
    weighted least squares and ``sigma`` and ``C`` follow CMA-ES's evolution
    paths. It adapts its step size much faster than C-REPS.

    Parameters
    ----------
    initial_params : array-like, shape (n_params,), optional (default: zeros)
        Initial mean for every context.
    variance : float, optional (default: 1.0)
        Initial exploration variance ``sigma^2``.
    covariance : array-like, shape (n_params,) or (n_params, n_params), optional
        Initial ``C`` (identity by default).
    n_samples_per_update : int, optional
        Generation size; default ``(4 + int(3 ln(n_params + n_context_dims)))
        * (1 + 2 n_context_dims)``.
    context_features : str or callable, optional (default: 'affine')
        Features ``phi(s)`` of the policy mean.
    baseline_degree : int, optional (default: 2)
        Degree of the polynomial baseline of the returns.
    gamma : float, optional (default: 1e-4)
        Ridge regularisation of the baseline and of the policy fit.
    log_to_stdout : bool, optional (default: False)
        Accepted for BOLeRo compatibility; nothing is printed.
    random_state : int or numpy.random.Generator, optional
        Seed or generator for sampling.

    Attributes
    ----------
    policy_ : ContextTransformationPolicy
        The upper-level policy.
    var_ : float
        Current ``sigma^2``.
    cov_ : array, shape (n_params, n_params)
        Current ``C``.
    """

    def __init__(self, initial_params=None, variance: float = 1.0, covariance=None,
                 n_samples_per_update: int | None = None, context_features=None,
                 baseline_degree: int = 2, gamma: float = 1e-4, log_to_stdout: bool = False,
                 random_state=None) -> None:
        self.initial_params = initial_params
        self.variance = variance
        self.covariance = covariance
        self.n_samples_per_update = n_samples_per_update
        self.context_features = context_features
        self.baseline_degree = baseline_degree
        self.gamma = gamma
        self.log_to_stdout = log_to_stdout
        self.random_state = random_state

    def init(self, n_params: int, n_context_dims: int) -> None:
        """Prepare for ``n_params`` parameters and ``n_context_dims`` context dimensions."""
        x0 = self._start(n_params, n_context_dims)
        n, k = self.n_params_, self.n_context_dims_
        self.cov_ = check_covariance(self.covariance, n)
        self.var_ = float(self.variance)
        self.policy_ = self._new_policy(x0)
        self.policy_.Sigma = self.var_ * self.cov_
        n_total = n + k
        lam = self.n_samples_per_update or (4 + int(3 * np.log(n_total))) * (1 + 2 * k)
        self.n_samples_per_update_ = lam = int(lam)
        mu = lam // 2
        w = np.zeros(lam)
        w[:mu] = np.log(mu + 0.5) - np.log1p(np.arange(mu))
        self.ordered_weights_ = w / w.sum()
        self.mueff_ = 1.0 / np.sum(self.ordered_weights_**2)
        mueff = self.mueff_
        self.c1_ = 2.0 / ((n_total + 1.3) ** 2 + mueff)
        self.cmu_ = min(1.0 - self.c1_, 2.0 * (mueff - 2.0 + 1.0 / mueff)
                        / ((n_total + 2.0) ** 2 + mueff))
        self.cc_ = (4.0 + mueff / n_total) / (4.0 + n_total + 2.0 * mueff / n_total)
        self.c_sigma_ = (mueff + 2.0) / (n_total + mueff + 5.0)
        self.d_sigma_ = (1.0 + 2.0 * max(0.0, np.sqrt((mueff - 1.0) / (n_total + 1.0)) - 1.0)
                         + self.c_sigma_ + np.log(k + 1.0))
        self.chi_n_ = np.sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n**2))
        self.hsig_threshold_ = 2.0 + 4.0 / (n + 1.0)
        self.pc_ = np.zeros(n)
        self.ps_ = np.zeros(n)
        self.invsqrt_cov_ = _inv_sqrt(self.cov_)
        self.history_theta_: list[np.ndarray] = []
        self.history_R_: list[float] = []
        self.history_s_: list[np.ndarray] = []

    def _policy_output(self, context, explore: bool) -> np.ndarray:
        return np.asarray(self.policy_(context, explore=explore), dtype=float)

    def set_evaluation_feedback(self, feedbacks) -> None:
        """Report the rewards of the last parameters (summed)."""
        self._check_asked()
        self.history_theta_.append(self.params_)
        self.history_R_.append(check_feedback(feedbacks, compute_sum=True))
        self.history_s_.append(self.context_)
        self.it_ += 1
        if len(self.history_R_) == self.n_samples_per_update_:
            self._update(np.array(self.history_s_), np.array(self.history_theta_),
                         np.array(self.history_R_))
            self.history_theta_, self.history_R_, self.history_s_ = [], [], []

    def _update(self, s: np.ndarray, theta: np.ndarray, R: np.ndarray) -> None:
        n = self.n_params_
        advantages = _ridge_residuals(_polynomial_features(s, int(self.baseline_degree)), R,
                                      float(self.gamma))
        ranks = np.argsort(np.argsort(-advantages))
        weights = self.ordered_weights_[ranks]

        phi_s = np.array([self.policy_.transform_context(c) for c in s])
        mean_phi = phi_s.mean(axis=0)
        last_mean = self.policy_.W @ mean_phi
        last_means = phi_s @ self.policy_.W.T
        self.policy_.fit(phi_s, theta, weights, context_transform=False)
        mean = self.policy_.W @ mean_phi

        sigma = np.sqrt(self.var_)
        mean_diff = (mean - last_mean) / sigma
        cs, cc = self.c_sigma_, self.cc_
        self.ps_ = (1.0 - cs) * self.ps_ + np.sqrt(cs * (2.0 - cs) * self.mueff_) * (
            self.invsqrt_cov_ @ mean_diff)
        ps_norm_2 = self.ps_ @ self.ps_
        generation = self.it_ / self.n_samples_per_update_
        hsig = float(ps_norm_2 / n / np.sqrt(1.0 - (1.0 - cs) ** (2 * generation))
                     < self.hsig_threshold_)
        self.pc_ = (1.0 - cc) * self.pc_ + hsig * np.sqrt(cc * (2.0 - cc) * self.mueff_) * mean_diff

        noise = (theta - last_means) / sigma
        rank_mu = (weights[:, None] * noise).T @ noise
        c1a = self.c1_ * (1.0 - (1.0 - hsig) * cc * (2.0 - cc))
        self.cov_ = ((1.0 - c1a - self.cmu_) * self.cov_ + self.cmu_ * rank_mu
                     + self.c1_ * np.outer(self.pc_, self.pc_))
        self.cov_ = 0.5 * (self.cov_ + self.cov_.T)
        log_step = (cs / self.d_sigma_) * (np.sqrt(ps_norm_2) / self.chi_n_ - 1.0)
        self.var_ *= np.exp(min(0.6, log_step)) ** 2
        self.invsqrt_cov_ = _inv_sqrt(self.cov_)
        self.policy_.Sigma = self.var_ * self.cov_

    def is_behavior_learning_done(self) -> bool:
        """C-CMA-ES has no stop criterion here; the budget decides."""
        return False
