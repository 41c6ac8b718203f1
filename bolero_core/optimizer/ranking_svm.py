"""Ranking support vector machine with an RBF kernel (the surrogate of ACM-ES).

Loshchilov, Schoenauer and Sebag (PPSN 2010) fit a ranking SVM on consecutive
pairs of the training samples sorted best first: ``f(x_i) - f(x_{i+1}) >=
epsilon`` with violation costs that are highest for the best samples. The dual
is a box-constrained quadratic programme, solved exactly as a non-negative (or
bounded) least-squares problem.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import solve_triangular
from scipy.optimize import lsq_linear, nnls
from scipy.spatial.distance import cdist, pdist

__all__ = ["RankingSVM"]


class RankingSVM:
    """Rank-preserving regression with an RBF kernel.

    Parameters
    ----------
    epsilon : float, optional (default: 1.0)
        Required margin between consecutive ranks.
    c_base : float, optional (default: 6.0)
        Violation cost of pair i is ``10^c_base * (n_pairs - i)^c_pow``.
    c_pow : float, optional (default: 2.0)
        See ``c_base``.
    c_sigma : float, optional (default: 1.0)
        Kernel width: ``c_sigma`` times the mean distance of training samples.

    Attributes
    ----------
    X_ : array, shape (n_samples, n_features)
        Training samples, best first.
    alpha_ : array, shape (n_samples - 1,)
        Dual coefficients of the pair constraints.
    """

    def __init__(self, epsilon: float = 1.0, c_base: float = 6.0, c_pow: float = 2.0,
                 c_sigma: float = 1.0) -> None:
        self.epsilon = epsilon
        self.c_base = c_base
        self.c_pow = c_pow
        self.c_sigma = c_sigma

    def _kernel(self, A: np.ndarray, B: np.ndarray) -> np.ndarray:
        return np.exp(-cdist(A, B, "sqeuclidean") / self.width_)

    def fit(self, X) -> RankingSVM:
        """Fit on samples ``X``, shape (n_samples, n_features), sorted best first."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        n = len(X)
        if n < 2:
            raise ValueError(f"Expected at least 2 training samples, got {n}")
        self.X_ = X
        sigma = self.c_sigma * np.mean(pdist(X))
        self.width_ = max(2.0 * sigma**2, np.finfo(float).eps ** 2)
        K = self._kernel(X, X)
        # Q_ij = <phi(x_i) - phi(x_{i+1}), phi(x_j) - phi(x_{j+1})>
        Q = K[:-1, :-1] - K[:-1, 1:] - K[1:, :-1] + K[1:, 1:]
        costs = 10.0**self.c_base * np.linspace(n - 1, 1, n - 1) ** self.c_pow
        # min 1/2 a^T Q a - eps 1^T a, 0 <= a <= C, as bounded least squares with Q = L L^T:
        # 1/2 ||L^T a - eps L^-1 1||^2 differs from it by a constant
        jitter = 1e-10 * max(np.trace(Q) / len(Q), np.finfo(float).tiny)
        L = np.linalg.cholesky(Q + jitter * np.eye(n - 1))
        b = self.epsilon * solve_triangular(L, np.ones(n - 1), lower=True)
        alpha = _bounded_least_squares(L.T, b, costs)
        self.alpha_ = alpha
        return self

    def predict(self, X) -> np.ndarray:
        """Ranking values of ``X``, shape (n_test, n_features): higher is better."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        if X.shape[1] != self.X_.shape[1]:
            raise ValueError(f"Expected {self.X_.shape[1]} dimensions, got {X.shape[1]}")
        K = self._kernel(self.X_, X)
        return self.alpha_ @ (K[:-1] - K[1:])


def _bounded_least_squares(A: np.ndarray, b: np.ndarray, upper: np.ndarray,
                           max_rounds: int = 20) -> np.ndarray:
    """``argmin ||A x - b||`` subject to ``0 <= x <= upper``.

    Non-negative least squares (fast, compiled) with an active set on the upper
    bounds: variables above their bound are fixed at it and variables at their
    bound that want to decrease are released, until the KKT conditions hold;
    scipy's BVLS solves the rare cases that do not settle.
    """
    n = A.shape[1]
    at_upper = np.zeros(n, dtype=bool)
    x = np.zeros(n)
    for _ in range(max_rounds):
        free = ~at_upper
        x = np.where(at_upper, upper, 0.0)
        rhs = b - A[:, at_upper] @ upper[at_upper]
        try:
            x[free] = nnls(A[:, free], rhs, maxiter=50 * n)[0] if free.any() else x[free]
        except RuntimeError:  # no convergence: let BVLS do it
            break
        gradient = A.T @ (A @ x - b)
        too_big = free & (x > upper)
        release = at_upper & (gradient > 0)
        if not too_big.any() and not release.any():
            return x
        at_upper = (at_upper | too_big) & ~release
    return lsq_linear(A, b, bounds=(np.zeros(n), upper), method="bvls").x
