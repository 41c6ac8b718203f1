"""Scaling between an optimizer's search space and a behaviour's parameter space."""

from __future__ import annotations

import numpy as np

from ..errors import BoleroError

__all__ = ["Scaling", "NoScaling"]


class Scaling:
    """Multiplies parameters by a scalar, a diagonal or a full matrix.

    ``scale(x) = S x`` maps the search space to the parameter space and
    ``inv_scale(y) = S^-1 y`` maps back, where ``S`` combines ``covariance``
    (a diagonal, shape (n_params,), or a matrix, shape (n_params, n_params))
    and the scalar ``variance``.

    Parameters
    ----------
    variance : float, optional
        Scalar factor.
    covariance : array-like, shape (n_params,) or (n_params, n_params), optional
        Diagonal or full factor.
    compute_inverse : bool, optional (default: True)
        Also compute ``S^-1`` for :meth:`inv_scale`.
    """

    def __init__(
        self,
        variance: float | None = None,
        covariance: np.ndarray | None = None,
        compute_inverse: bool = True,
    ) -> None:
        self.variance = variance
        self.covariance = None if covariance is None else np.asarray(covariance, dtype=float)
        self.compute_inverse = compute_inverse
        factor = 1.0 if variance is None else float(variance)
        if self.covariance is None:
            self.scaling_ = np.asarray(factor)
        elif self.covariance.ndim in (1, 2):
            self.scaling_ = self.covariance * factor
        else:
            raise BoleroError(
                f"covariance must have either 1 or 2 dimensions, got shape {self.covariance.shape}"
            )
        self.inv_scaling_ = None
        if compute_inverse:
            if self.scaling_.ndim == 2:
                self.inv_scaling_ = np.linalg.inv(self.scaling_)
            else:
                self.inv_scaling_ = 1.0 / self.scaling_

    @staticmethod
    def _apply(factor: np.ndarray, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        if factor.ndim == 2:
            return factor @ x
        if factor.ndim == 1 and x.ndim == 2:
            return factor[:, np.newaxis] * x
        return factor * x

    def scale(self, params: np.ndarray) -> np.ndarray:
        """Search space to parameter space; ``params`` shape (n_params,) or (n_params, n)."""
        return self._apply(self.scaling_, params)

    def inv_scale(self, scaled_params: np.ndarray) -> np.ndarray:
        """Parameter space to search space; shape (n_params,) or (n_params, n)."""
        if self.inv_scaling_ is None:
            raise BoleroError("inverse scaling was not computed (compute_inverse=False)")
        return self._apply(self.inv_scaling_, scaled_params)


class NoScaling:
    """Identity scaling."""

    def scale(self, params: np.ndarray) -> np.ndarray:
        """Return ``params`` unchanged."""
        return np.asarray(params, dtype=float)

    def inv_scale(self, scaled_params: np.ndarray) -> np.ndarray:
        """Return ``scaled_params`` unchanged."""
        return np.asarray(scaled_params, dtype=float)
