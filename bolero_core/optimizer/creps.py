"""Contextual Relative Entropy Policy Search (C-REPS)."""

from __future__ import annotations

from collections import deque

import numpy as np
from scipy.optimize import minimize
from scipy.special import logsumexp

from ._contextual import (
    LinearPolicyOptimizer,
    _BestPolicy,  # noqa: F401 - its old home, named in existing pickles
)
from .validation import check_bounds, check_covariance, check_feedback

__all__ = ["CREPSOptimizer", "solve_dual_contextual_reps"]


def solve_dual_contextual_reps(S, R, epsilon: float, min_eta: float
                               ) -> tuple[np.ndarray, float, np.ndarray]:
    """Solve the dual of C-REPS for the temperature and a linear reward baseline.

    Parameters
    ----------
    S : array-like, shape (n_samples, n_context_features)
        Context features of the samples.
    R : array-like, shape (n_samples,)
        Returns (maximised).
    epsilon : float
        Bound on the KL divergence between successive distributions.
    min_eta : float
        Lower bound of the temperature.

    Returns
    -------
    d : array, shape (n_samples,)
        Sample weights, summing to 1.
    eta : float
        Temperature.
    nu : array, shape (n_context_features,)
        Coefficients of the baseline ``V(s) = nu^T phi(s)``.
    """
    S = np.atleast_2d(np.asarray(S, dtype=float))
    R = np.asarray(R, dtype=float)
    if S.shape[0] != R.shape[0]:
        raise ValueError(f"Number of contexts ({S.shape[0]}) must equal number of returns "
                         f"({R.shape[0]}).")
    s_mean = S.mean(axis=0)

    def dual(x):
        eta, nu = x[0], x[1:]
        advantage = (R - S @ nu) / eta
        log_z = logsumexp(advantage, b=1.0 / len(R))
        w = np.exp(advantage - advantage.max())
        w_sum = w.sum()
        g = eta * (epsilon + log_z) + nu @ s_mean
        d_eta = epsilon + log_z - w @ advantage / w_sum
        d_nu = s_mean - w @ S / w_sum
        return g, np.concatenate(([d_eta], d_nu))

    x0 = np.ones(1 + S.shape[1])
    bounds = [(min_eta, None)] + [(None, None)] * S.shape[1]
    res = minimize(dual, x0, jac=True, method="L-BFGS-B", bounds=bounds)
    eta, nu = float(res.x[0]), res.x[1:]
    log_d = (R - S @ nu) / eta
    d = np.exp(log_d - log_d.max())
    return d / d.sum(), eta, nu


class CREPSOptimizer(LinearPolicyOptimizer):
    """Contextual REPS (Kupcsik et al., 2017) with a linear Gaussian upper-level policy.

    Learns ``pi(theta | s) = N(W phi(s), Sigma)``; every ``train_freq``
    evaluations it is refitted by weighted maximum likelihood on the last
    ``n_samples_per_update`` samples, weighted by the C-REPS dual with a
    baseline linear in ``phi(s)``.

    Parameters
    ----------
    initial_params : array-like, shape (n_params,), optional (default: zeros)
        Initial mean for every context.
    variance : float, optional (default: 1.0)
        Initial exploration variance.
    covariance : array-like, shape (n_params,) or (n_params, n_params), optional
        Initial covariance (identity by default).
    epsilon : float, optional (default: 2.0)
        Bound on the KL divergence of successive distributions.
    min_eta : float, optional (default: 1e-8)
        Lower bound of the temperature.
    train_freq : int, optional (default: 25)
        Evaluations between updates.
    n_samples_per_update : int, optional (default: 100)
        Number of most recent samples used in an update.
    context_features : str or callable, optional (default: 'affine')
        Features ``phi(s)``: 'constant', 'linear', 'affine', 'quadratic',
        'cubic' or a picklable function.
    gamma : float, optional (default: 1e-4)
        Ridge regularisation of the policy fit.
    bounds : array-like, shape (n_params, 2), optional
        Parameters are clipped to these bounds.
    log_to_stdout : bool, optional (default: False)
        Accepted for BOLeRo compatibility; nothing is printed.
    random_state : int or numpy.random.Generator, optional
        Seed or generator for sampling.

    Attributes
    ----------
    policy_ : ContextTransformationPolicy
        The upper-level policy.
    weights_ : array, shape (n_samples,)
        Sample weights of the last update.
    """

    def __init__(self, initial_params=None, variance: float = 1.0, covariance=None,
                 epsilon: float = 2.0, min_eta: float = 1e-8, train_freq: int = 25,
                 n_samples_per_update: int = 100, context_features=None, gamma: float = 1e-4,
                 bounds=None, log_to_stdout: bool = False, random_state=None) -> None:
        self.initial_params = initial_params
        self.variance = variance
        self.covariance = covariance
        self.epsilon = epsilon
        self.min_eta = min_eta
        self.train_freq = train_freq
        self.n_samples_per_update = n_samples_per_update
        self.context_features = context_features
        self.gamma = gamma
        self.bounds = bounds
        self.log_to_stdout = log_to_stdout
        self.random_state = random_state

    def init(self, n_params: int, n_context_dims: int) -> None:
        """Prepare for ``n_params`` parameters and ``n_context_dims`` context dimensions."""
        x0 = self._start(n_params, n_context_dims)
        self.bounds_ = check_bounds(self.bounds, n_params)
        self.policy_ = self._new_policy(x0)
        self.policy_.Sigma = float(self.variance) * check_covariance(self.covariance, n_params)
        maxlen = int(self.n_samples_per_update)
        self.history_theta_ = deque(maxlen=maxlen)
        self.history_R_ = deque(maxlen=maxlen)
        self.history_phi_s_ = deque(maxlen=maxlen)
        self.weights_ = np.zeros(0)

    def _policy_output(self, context, explore: bool) -> np.ndarray:
        params = np.asarray(self.policy_(context, explore=explore), dtype=float)
        if self.bounds_ is not None:
            params = np.clip(params, self.bounds_[:, 0], self.bounds_[:, 1])
        return params

    def set_evaluation_feedback(self, feedbacks) -> None:
        """Report the rewards of the last parameters (summed)."""
        self._check_asked()
        self.history_theta_.append(self.params_)
        self.history_R_.append(check_feedback(feedbacks, compute_sum=True))
        self.history_phi_s_.append(self.policy_.transform_context(self.context_))
        self.it_ += 1
        if self.it_ % int(self.train_freq) == 0:
            phi_s = np.asarray(self.history_phi_s_)
            self.weights_ = solve_dual_contextual_reps(
                phi_s, np.asarray(self.history_R_), self.epsilon, self.min_eta)[0]
            self.policy_.fit(phi_s, np.asarray(self.history_theta_), self.weights_,
                             context_transform=False)

    def is_behavior_learning_done(self) -> bool:
        """C-REPS has no stop criterion; the budget decides."""
        return False

