"""A linear (affine) mapping from inputs to outputs."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import BoleroError
from .base import BlackBoxBehavior
from .validation import check_vector

__all__ = ["LinearBehavior"]


class LinearBehavior(BlackBoxBehavior):
    """Affine policy ``outputs = W @ [inputs, 1]``.

    The parameter vector is ``W.ravel()`` (row-major), so it has
    ``n_outputs * (n_inputs + 1)`` entries; the last column of ``W`` is the bias.

    Parameters
    ----------
    initial_params : array-like, shape (n_outputs * (n_inputs + 1),), optional
        Initial weights (default: zeros).

    Attributes
    ----------
    W : array, shape (n_outputs, n_inputs + 1)
        Weights, set by :meth:`init`.
    """

    def __init__(self, initial_params: Sequence[float] | np.ndarray | None = None) -> None:
        self.initial_params = initial_params

    def init(self, n_inputs: int, n_outputs: int) -> None:
        self.n_inputs_ = int(n_inputs)
        self.n_outputs_ = int(n_outputs)
        self.W = np.zeros((self.n_outputs_, self.n_inputs_ + 1))
        if self.initial_params is not None:
            self.set_params(self.initial_params)
        self.inputs_ = np.full(self.n_inputs_ + 1, np.nan)
        self.inputs_[-1] = 1.0
        self.outputs_ = np.full(self.n_outputs_, np.nan)

    def set_meta_parameters(self, keys: Sequence[str], meta_parameters: Sequence) -> None:
        if len(keys) > 0:
            raise BoleroError(f"LinearBehavior accepts no meta-parameters, got {list(keys)}")

    def set_inputs(self, inputs: np.ndarray) -> None:
        self.inputs_[:-1] = inputs

    def get_outputs(self, outputs: np.ndarray) -> None:
        outputs[:] = self.outputs_

    def step(self) -> None:
        self.outputs_[:] = self.W @ self.inputs_

    def get_n_params(self) -> int:
        return self.W.size

    def get_params(self) -> np.ndarray:
        return self.W.ravel().copy()

    def set_params(self, params: np.ndarray) -> None:
        self.W[:, :] = check_vector(params, "params", self.W.size).reshape(self.W.shape)

    def reset(self) -> None:
        self.outputs_[:] = np.nan
