"""Upper-level policies: distributions over a behaviour's parameters.

An upper-level policy ``pi(theta | s)`` draws the parameters ``theta`` of a
lower-level behaviour (a DMP's weights, ...), optionally given a context ``s``.
Contextual policy search (C-REPS, C-CMA-ES) fits them by weighted maximum
likelihood (Deisenroth, Neumann, Peters: A Survey on Policy Search for
Robotics, 2013, p. 131).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable

import numpy as np

from ..errors import BoleroError
from .context_transformations import get_context_transformation
from .scaling import NoScaling, Scaling
from .validation import check_random_state, check_vector

__all__ = [
    "UpperLevelPolicy",
    "ConstantGaussianPolicy",
    "LinearGaussianPolicy",
    "ContextTransformationPolicy",
    "BoundedScalingPolicy",
]


def _check_weights(weights, n_samples: int) -> np.ndarray:
    """Copy of the sample weights with zeros lifted so no sample is dropped entirely."""
    w = np.array(weights, dtype=float).ravel()
    if len(w) != n_samples:
        raise BoleroError(f"expected weights of shape ({n_samples},), got ({len(w)},)")
    if np.any(w < 0) or not np.all(np.isfinite(w)):
        raise BoleroError("sample weights must be finite and non-negative")
    w[w == 0] = np.finfo(float).eps
    return w


def _weighted_covariance(residuals: np.ndarray, w: np.ndarray, full: bool) -> np.ndarray:
    """Unbiased weighted covariance of ``residuals``, shape (n_samples, n_params)."""
    norm = (w.sum() ** 2 - (w**2).sum()) / w.sum()
    if full:
        cov = (w[:, np.newaxis] * residuals).T @ residuals
    else:
        cov = np.diag(w @ residuals**2)
    cov = cov / (norm + 1e-10)
    if not np.all(np.isfinite(cov)):
        raise BoleroError("computed a non-finite covariance matrix")
    return 0.5 * (cov + cov.T)


class UpperLevelPolicy(ABC):
    """Distribution over lower-level parameters, maybe conditioned on a context."""

    @abstractmethod
    def __call__(self, context: np.ndarray | None = None, explore: bool = True) -> np.ndarray:
        """Draw parameters (``explore``) or return the mean, shape (n_params,)."""

    @abstractmethod
    def fit(
        self,
        X: np.ndarray | None,
        Y: np.ndarray,
        weights: np.ndarray,
        context_transform: bool = True,
    ) -> None:
        """Weighted maximum likelihood.

        Parameters
        ----------
        X : array, shape (n_samples, n_context_dims)
            Contexts (or context features when ``context_transform`` is False).
        Y : array, shape (n_samples, n_params)
            Parameter vectors.
        weights : array, shape (n_samples,)
            Non-negative sample weights.
        context_transform : bool, optional (default: True)
            Transform ``X`` to context features first (where the policy has a
            transformation).
        """

    def transform_context(self, context: np.ndarray) -> np.ndarray:
        """Context features; the identity unless the policy transforms contexts."""
        return np.asarray(context, dtype=float)


class ConstantGaussianPolicy(UpperLevelPolicy):
    """Gaussian ``N(mean, Sigma)`` that ignores the context.

    Parameters
    ----------
    n_weights : int
        Number of lower-level parameters.
    covariance : {"full", "diag"}, optional (default: "full")
        Which covariance :meth:`fit` estimates.
    mean : array-like, shape (n_weights,), optional (default: zeros)
        Initial mean.
    covariance_scale : float, optional (default: 1)
        Initial covariance is ``covariance_scale * I``.
    random_state : int, Generator or None, optional
        Seed or generator for sampling.

    Attributes
    ----------
    mean : array, shape (n_weights,)
        Mean of the distribution.
    Sigma : array, shape (n_weights, n_weights)
        Covariance of the distribution.
    """

    def __init__(
        self,
        n_weights: int,
        covariance: str = "full",
        mean: np.ndarray | None = None,
        covariance_scale: float = 1.0,
        random_state: int | np.random.Generator | None = None,
    ) -> None:
        if covariance not in ("full", "diag"):
            raise BoleroError(f"covariance must be 'full' or 'diag', got {covariance!r}")
        self.n_weights = int(n_weights)
        self.covariance = covariance
        self.random_state = check_random_state(random_state)
        self.mean = (
            np.zeros(self.n_weights) if mean is None else check_vector(mean, "mean", self.n_weights)
        )
        self.Sigma = np.eye(self.n_weights) * float(covariance_scale)

    def __call__(self, context: np.ndarray | None = None, explore: bool = True) -> np.ndarray:
        if not explore:
            return self.mean.copy()
        return self.random_state.multivariate_normal(self.mean, self.Sigma)

    def fit(self, X, Y, weights, context_transform: bool = True) -> None:
        Y = np.asarray(Y, dtype=float)
        w = _check_weights(weights, len(Y))
        self.mean = w @ Y / w.sum()
        self.Sigma = _weighted_covariance(Y - self.mean, w, self.covariance == "full")

    def probabilities(self, Y: np.ndarray) -> np.ndarray:
        """Densities of parameter vectors ``Y``, shape (n_samples, n_weights) -> (n_samples,)."""
        from scipy.stats import multivariate_normal

        return np.atleast_1d(
            multivariate_normal(mean=self.mean, cov=self.Sigma, allow_singular=True).pdf(Y)
        )


class LinearGaussianPolicy(UpperLevelPolicy):
    """Gaussian ``N(W s, Sigma)`` whose mean is linear in the context (features) ``s``.

    Parameters
    ----------
    n_params : int
        Number of lower-level parameters.
    n_context_dims : int
        Number of context features (the last one is assumed to be a constant bias).
    mean : array-like, shape (n_params,), optional
        Initial mean: the bias column ``W[:, -1]`` (other columns start at 0).
    covariance_scale : float, optional (default: 1)
        Initial covariance is ``covariance_scale * I``.
    gamma : float, optional (default: 0)
        Ridge regularisation of the weighted least squares fit of ``W``.
    random_state : int, Generator or None, optional
        Seed or generator for sampling.

    Attributes
    ----------
    W : array, shape (n_params, n_context_dims)
        Linear map from context features to the mean.
    Sigma : array, shape (n_params, n_params)
        Context-independent covariance.
    """

    def __init__(
        self,
        n_params: int,
        n_context_dims: int,
        mean: np.ndarray | None = None,
        covariance_scale: float = 1.0,
        gamma: float = 0.0,
        random_state: int | np.random.Generator | None = None,
    ) -> None:
        self.n_params = int(n_params)
        self.n_context_dims = int(n_context_dims)
        self.gamma = float(gamma)
        self.covariance_scale = float(covariance_scale)
        self.random_state = check_random_state(random_state)
        self.W = np.zeros((self.n_params, self.n_context_dims))
        if mean is not None:
            self.W[:, -1] = check_vector(mean, "mean", self.n_params)
        self.Sigma = np.eye(self.n_params) * self.covariance_scale

    def __call__(self, context: np.ndarray | None = None, explore: bool = True) -> np.ndarray:
        s = check_vector(context, "context", self.n_context_dims)
        mean = self.W @ s
        if not explore:
            return mean
        return self.random_state.multivariate_normal(mean, self.Sigma)

    def fit(self, X, Y, weights, context_transform: bool = True) -> None:
        X = np.atleast_2d(np.asarray(X, dtype=float))
        Y = np.asarray(Y, dtype=float)
        if X.shape != (len(Y), self.n_context_dims):
            raise BoleroError(
                f"expected contexts of shape ({len(Y)}, {self.n_context_dims}), got {X.shape}"
            )
        w = _check_weights(weights, len(Y))
        # the covariance first, around the mean of the policy that drew the samples (as
        # BOLeRo): residuals from the refitted mean are smaller and made C-REPS converge
        # far from the optimum, the old mean keeps the spread in the direction of progress
        self.Sigma = _weighted_covariance(Y - X @ self.W.T, w, full=True)
        XtD = X.T * w
        A = XtD @ X + self.gamma * np.eye(self.n_context_dims)
        self.W = (np.linalg.pinv(A) @ XtD @ Y).T


class ContextTransformationPolicy(UpperLevelPolicy):
    """Wraps a policy class and feeds it context features instead of contexts.

    Parameters
    ----------
    PolicyClass : type
        Upper-level policy class built as
        ``PolicyClass(n_params, n_features, *args, **kwargs)``.
    n_params : int
        Number of lower-level parameters.
    n_context_dims : int
        Number of context dimensions.
    context_transformation : str or callable, optional (default: "affine")
        "constant", "linear", "affine", "quadratic", "cubic" or a function
        context -> features.

    Attributes
    ----------
    n_features : int
        Number of context features.
    policy : UpperLevelPolicy
        The wrapped policy.
    """

    def __init__(
        self,
        PolicyClass: type,
        n_params: int,
        n_context_dims: int,
        context_transformation: str | Callable[[np.ndarray], np.ndarray] | None = "affine",
        *args,
        **kwargs,
    ) -> None:
        self.context_transformation = context_transformation
        self.ct = get_context_transformation(context_transformation)
        self.n_context_dims = int(n_context_dims)
        self.n_features = len(self.transform_context(np.zeros(self.n_context_dims)))
        self.policy = PolicyClass(n_params, self.n_features, *args, **kwargs)

    @property
    def W(self) -> np.ndarray:
        """Linear map of the wrapped policy."""
        return self.policy.W

    @W.setter
    def W(self, W: np.ndarray) -> None:
        self.policy.W = W

    @property
    def Sigma(self) -> np.ndarray:
        """Covariance of the wrapped policy."""
        return self.policy.Sigma

    @Sigma.setter
    def Sigma(self, Sigma: np.ndarray) -> None:
        self.policy.Sigma = Sigma

    def transform_context(self, context: np.ndarray) -> np.ndarray:
        return np.asarray(self.ct(np.asarray(context, dtype=float)), dtype=float)

    def __call__(self, context: np.ndarray | None = None, explore: bool = True) -> np.ndarray:
        return self.policy(self.transform_context(context), explore)

    def fit(self, X, Y, weights, context_transform: bool = True) -> None:
        X = np.atleast_2d(np.asarray(X, dtype=float))
        if context_transform:
            X = np.array([self.transform_context(x) for x in X])
        self.policy.fit(X, Y, weights)


class BoundedScalingPolicy(UpperLevelPolicy):
    """Scales a policy's output to the parameter space and clips it to bounds.

    Parameters
    ----------
    upper_level_policy : UpperLevelPolicy
        Policy in the (scaled) search space.
    scaling : Scaling, "auto", "none" or None
        Search-to-parameter scaling. "auto" uses a diagonal scaling whose
        standard deviation is half of each parameter's range (needs ``bounds``).
    bounds : array-like, shape (n_params, 2), optional
        Lower and upper bound of each parameter.
    """

    def __init__(
        self,
        upper_level_policy: UpperLevelPolicy,
        scaling: Scaling | NoScaling | str | None,
        bounds: np.ndarray | None = None,
    ) -> None:
        self.upper_level_policy = upper_level_policy
        self.bounds = None if bounds is None else np.asarray(bounds, dtype=float)
        if self.bounds is not None and (self.bounds.ndim != 2 or self.bounds.shape[1] != 2):
            raise BoleroError(f"expected bounds of shape (n_params, 2), got {self.bounds.shape}")
        if isinstance(scaling, str) and scaling == "auto":
            if self.bounds is None:
                raise BoleroError("scaling='auto' requires boundaries: pass bounds")
            scaling = Scaling(covariance=0.5 * (self.bounds[:, 1] - self.bounds[:, 0]))
        elif scaling is None or (isinstance(scaling, str) and scaling == "none"):
            scaling = NoScaling()
        elif isinstance(scaling, str):
            raise BoleroError(f"scaling must be 'auto', 'none' or a Scaling, got {scaling!r}")
        self.scaling = scaling

    @property
    def W(self) -> np.ndarray:
        """Linear map of the wrapped policy."""
        return self.upper_level_policy.W

    @W.setter
    def W(self, W: np.ndarray) -> None:
        self.upper_level_policy.W = W

    def transform_context(self, context: np.ndarray) -> np.ndarray:
        return self.upper_level_policy.transform_context(context)

    def __call__(self, context: np.ndarray | None = None, explore: bool = True) -> np.ndarray:
        params = np.array(self.scaling.scale(self.upper_level_policy(context, explore)), float)
        if self.bounds is not None:
            np.clip(params, self.bounds[:, 0], self.bounds[:, 1], out=params)
        return params

    def fit(self, X, Y, weights=None, context_transform: bool = True) -> None:
        Y = np.asarray(Y, dtype=float)
        Y = np.asarray(self.scaling.inv_scale(Y.T)).T
        self.upper_level_policy.fit(X, Y, weights, context_transform)
