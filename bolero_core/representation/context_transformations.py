"""Context features for contextual upper-level policies.

A context transformation maps a context ``s``, shape (n_context_dims,), to a
feature vector ``phi(s)``. Polynomial features are ordered by decreasing degree,
within a degree by decreasing power of the last context dimension, then of the one
before it (BOLeRo's order, so that policy weights carry over: ``affine([s1, s2])``
is ``[s2, s1, 1]``), and always end with the constant 1 (the bias), which
:class:`~bolero_core.representation.ul_policies.LinearGaussianPolicy` expects in
the last position.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable

import numpy as np

from bagel.errors import did_you_mean

from ..errors import BoleroError

__all__ = [
    "constant",
    "linear",
    "affine",
    "quadratic",
    "cubic",
    "polynomial",
    "CONTEXT_TRANSFORMATIONS",
    "get_context_transformation",
]


def constant(context: np.ndarray) -> np.ndarray:
    """Feature ``[1]``: the policy ignores the context."""
    return np.ones(1)


def linear(context: np.ndarray) -> np.ndarray:
    """The context itself, shape (n_context_dims,)."""
    return np.asarray(context, dtype=float).ravel().copy()


def polynomial(context: np.ndarray, n_degrees: int = 2) -> np.ndarray:
    """All monomials of the context up to degree ``n_degrees``.

    Parameters
    ----------
    context : array-like, shape (n_context_dims,)
        Context.
    n_degrees : int, optional (default: 2)
        Highest total degree.

    Returns
    -------
    features : array, shape (binom(n_context_dims + n_degrees, n_degrees),)
        Monomials of degree ``n_degrees`` first, then lower degrees (see the
        module docstring for the order within a degree); the last feature is the
        constant 1.
    """
    s = np.asarray(context, dtype=float).ravel()
    return np.array([np.prod(s ** np.array(powers)) for powers in _monomials(len(s), n_degrees)])


def _monomials(n_dims: int, n_degrees: int) -> list[tuple[int, ...]]:
    """Exponent tuples of every monomial up to ``n_degrees``, in the feature order."""
    powers = [p for p in itertools.product(range(n_degrees + 1), repeat=n_dims)
              if sum(p) <= n_degrees]
    # highest degree first; ties: higher power of the last dimension, then the one before
    return sorted(powers, key=lambda p: (-sum(p), *(-e for e in reversed(p))))


def affine(context: np.ndarray) -> np.ndarray:
    """``[s_n, ..., s_1, 1]``."""
    return polynomial(context, 1)


def quadratic(context: np.ndarray) -> np.ndarray:
    """Monomials up to degree 2, ending with 1."""
    return polynomial(context, 2)


def cubic(context: np.ndarray) -> np.ndarray:
    """Monomials up to degree 3, ending with 1."""
    return polynomial(context, 3)


CONTEXT_TRANSFORMATIONS: dict[str, Callable[[np.ndarray], np.ndarray]] = {
    "constant": constant,
    "linear": linear,
    "affine": affine,
    "quadratic": quadratic,
    "cubic": cubic,
}


def get_context_transformation(
    transformation: str | Callable[[np.ndarray], np.ndarray] | None,
) -> Callable[[np.ndarray], np.ndarray]:
    """Return the transformation named ``transformation`` (``None`` means affine).

    A callable is returned unchanged; it must be picklable (a module-level
    function) for the policy to be picklable.
    """
    if transformation is None:
        return affine
    if callable(transformation):
        return transformation
    if transformation in CONTEXT_TRANSFORMATIONS:
        return CONTEXT_TRANSFORMATIONS[transformation]
    raise BoleroError(
        f"unknown context transformation {transformation!r}, use one of "
        f"{sorted(CONTEXT_TRANSFORMATIONS)}{did_you_mean(str(transformation), CONTEXT_TRANSFORMATIONS)}"
    )
