"""Contextual objectives of Abdolmaleki et al. (2017), section 6.1.

The optimum moves linearly with the context: ``x = theta + G s`` with a random
matrix ``G``, so an upper-level policy with affine context features can
represent it exactly. Returns are maximised (negative costs).
"""

from __future__ import annotations

import numpy as np

__all__ = ["ContextualSphere", "ContextualRosenbrock", "rosenbrock", "OBJECTIVES"]


def rosenbrock(x: np.ndarray) -> float:
    """Rosenbrock's function, minimum 0 at ``x = (1, ..., 1)``."""
    x = np.asarray(x, dtype=float)
    return float(np.sum(100.0 * (x[1:] - x[:-1] ** 2) ** 2 + (1.0 - x[:-1]) ** 2))


class ContextualSphere:
    """Return ``-|theta + G s|^2``.

    Parameters
    ----------
    rng : numpy.random.Generator
        Draws ``G``, shape (n_dims, n_context_dims), from a standard normal.
    n_dims, n_context_dims : int
        Sizes of ``theta`` and ``s``.
    """

    def __init__(self, rng: np.random.Generator, n_dims: int, n_context_dims: int) -> None:
        self.G = rng.standard_normal((n_dims, n_context_dims))

    def feedback(self, theta: np.ndarray, s: np.ndarray) -> float:
        x = theta + self.G @ s
        return -float(x @ x)


class ContextualRosenbrock(ContextualSphere):
    """Return ``-rosenbrock(theta + G s)``."""

    def feedback(self, theta: np.ndarray, s: np.ndarray) -> float:
        return -rosenbrock(theta + self.G @ s)


OBJECTIVES = {"sphere": ContextualSphere, "rosenbrock": ContextualRosenbrock}
