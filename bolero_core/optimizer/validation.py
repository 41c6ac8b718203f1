"""Input checks shared by the optimizers (DESIGN.md section 11, habit 3).

Each ``check_*`` helper coerces its input, validates it and returns it; none uses
``assert``, so the checks survive ``python -O``.
"""

from __future__ import annotations

import numpy as np

# one seed check for the whole package (its errors are BoleroErrors, ValueErrors)
from ..representation.validation import check_random_state

__all__ = [
    "check_random_state",
    "check_feedback",
    "check_initial_params",
    "check_covariance",
    "check_bounds",
    "check_context",
]


def check_feedback(feedback, compute_sum: bool = True, check_inf: bool = True,
                   check_nan: bool = True) -> float | np.ndarray:
    """Check rewards reported by an environment.

    Parameters
    ----------
    feedback : float or array-like, shape (n_feedbacks,)
        Rewards of one episode (maximised).
    compute_sum : bool, optional (default: True)
        Return the sum of the rewards (the return) instead of the array.
    check_inf : bool, optional (default: True)
        Reject infinite rewards.
    check_nan : bool, optional (default: True)
        Reject NaN rewards.

    Returns
    -------
    feedback : float or array, shape (n_feedbacks,)
        The return, or the rewards as a float array.

    Raises
    ------
    ValueError
        If a reward is NaN or infinite (unless that check is switched off).
    """
    values = np.atleast_1d(np.asarray(feedback, dtype=float))
    if values.ndim != 1:
        raise ValueError(f"expected feedback of shape (n_feedbacks,), got {values.shape}")
    if check_inf and np.any(np.isinf(values)):
        raise ValueError(f"received illegal feedback {values!r} (inf); check the environment")
    if check_nan and np.any(np.isnan(values)):
        raise ValueError(f"received illegal feedback {values!r} (NaN); check the environment")
    if compute_sum:
        return float(np.sum(values))
    return values


def check_initial_params(initial_params, n_params: int, allow_empty: bool = False) -> np.ndarray:
    """Return a float copy of ``initial_params`` (zeros when ``None``).

    Parameters
    ----------
    initial_params : array-like, shape (n_params,), or None
        Start of the search.
    n_params : int
        Number of parameters.
    allow_empty : bool, optional (default: False)
        Accept ``n_params == 0`` (a behaviour without parameters, such as
        :class:`~bolero_core.representation.ConstantBehavior`); only optimizers
        that need no search distribution can do that.

    Raises
    ------
    ValueError
        If the length differs from ``n_params`` ("Number of dimensions ...").
    """
    n_params = int(n_params)
    if n_params < 0 or (n_params == 0 and not allow_empty):
        raise ValueError(f"Number of dimensions must be {'non-negative' if allow_empty else 'positive'}, "
                         f"got {n_params}")
    if initial_params is None:
        return np.zeros(n_params)
    x = np.array(initial_params, dtype=float).ravel()
    if len(x) != n_params:
        raise ValueError(
            f"Number of dimensions ({n_params}) does not match number of initial "
            f"parameters ({len(x)})")
    if not np.all(np.isfinite(x)):
        raise ValueError(f"initial parameters must be finite, got {x!r}")
    return x


def check_covariance(covariance, n_params: int) -> np.ndarray:
    """Return a full covariance matrix, shape (n_params, n_params).

    Parameters
    ----------
    covariance : array-like, shape (n_params,) or (n_params, n_params), or None
        A diagonal, a full symmetric positive semi-definite matrix, or ``None``
        for the identity.
    """
    if covariance is None:
        return np.eye(n_params)
    cov = np.array(covariance, dtype=float)
    if cov.ndim == 1:
        cov = np.diag(cov)
    if cov.shape != (n_params, n_params):
        raise ValueError(
            f"expected covariance of shape ({n_params},) or ({n_params}, {n_params}), "
            f"got {np.shape(covariance)}")
    if not np.all(np.isfinite(cov)):
        raise ValueError("covariance must be finite")
    cov = 0.5 * (cov + cov.T)
    if np.min(np.linalg.eigvalsh(cov)) < -1e-12 * max(1.0, np.max(np.abs(cov))):
        raise ValueError("covariance must be positive semi-definite")
    return cov


def check_bounds(bounds, n_params: int) -> np.ndarray | None:
    """Return bounds as an array of shape (n_params, 2) or ``None``.

    ``bounds[:, 0]`` are the lower and ``bounds[:, 1]`` the upper bounds. Bounds
    of shape (2,) or (1, 2) hold for every parameter.
    """
    if bounds is None:
        return None
    b = np.array(bounds, dtype=float)
    if b.shape in ((2,), (1, 2)):
        b = np.tile(b.reshape(1, 2), (n_params, 1))
    if b.shape != (n_params, 2):
        raise ValueError(f"expected bounds of shape ({n_params}, 2), (1, 2) or (2,), "
                         f"got {b.shape}")
    if np.any(b[:, 0] >= b[:, 1]):
        raise ValueError(f"every lower bound must be below its upper bound, got {b.tolist()}")
    return b


def check_context(context, n_context_dims: int | None = None) -> np.ndarray:
    """Return a context vector as a float array of shape (n_context_dims,).

    Parameters
    ----------
    context : array-like, shape (n_context_dims,)
        The context.
    n_context_dims : int, optional
        Required length (any length when ``None``).

    Raises
    ------
    ValueError
        If the context is ``None`` or of the wrong length.
    """
    if context is None:
        raise ValueError("context is None")
    c = np.atleast_1d(np.asarray(context, dtype=float)).ravel()
    if n_context_dims is not None and len(c) != n_context_dims:
        raise ValueError(f"expected a context of shape ({n_context_dims},), got {np.shape(context)}")
    return c
