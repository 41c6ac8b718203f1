"""Simple behaviours: constant, pass-through of parameters, random outputs."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import BoleroError
from .base import BlackBoxBehavior
from .validation import check_random_state, check_vector

__all__ = ["ConstantBehavior", "DummyBehavior", "RandomBehavior", "ParamsNotSetError"]


class ParamsNotSetError(BoleroError):
    """A :class:`DummyBehavior` without initial parameters was asked for them before
    :meth:`~DummyBehavior.set_params`."""


def _reject_meta_parameters(owner: str, keys: Sequence[str]) -> None:
    # NotImplementedError as in BOLeRo: these behaviours have no meta-parameters at all
    if len(keys) > 0:
        raise NotImplementedError(
            f"{owner} does not accept any meta parameters, got {list(keys)}")


def _vector_or_zeros(values, name: str, n: int) -> np.ndarray:
    """``values`` checked to shape (n,), or zeros when None."""
    return np.zeros(n) if values is None else check_vector(values, name, n)


class _NoParamsMixin:
    """A behaviour without tunable parameters (zero-length parameter vector) that ignores
    its inputs and meta-parameters and writes its outputs from ``values_``."""

    def set_meta_parameters(self, keys: Sequence[str], meta_parameters: Sequence) -> None:
        _reject_meta_parameters(type(self).__name__, keys)

    def set_inputs(self, inputs: np.ndarray) -> None:
        """Inputs are ignored."""

    def get_outputs(self, outputs: np.ndarray) -> None:
        outputs[:] = self.values_

    def get_n_params(self) -> int:
        return 0

    def get_params(self) -> np.ndarray:
        return np.empty(0)

    def set_params(self, params: np.ndarray) -> None:
        if len(params) > 0:
            raise BoleroError(f"{type(self).__name__} has no parameters: Length of parameter "
                              f"vector must be 0, got {len(params)}")

    def reset(self) -> None:
        """Nothing to reset."""


class ConstantBehavior(_NoParamsMixin, BlackBoxBehavior):
    """Writes the same outputs in every step.

    Parameters
    ----------
    outputs : array-like, shape (n_outputs,), optional (default: zeros)
        The constant outputs.

    Attributes
    ----------
    n_outputs_ : int
        Number of outputs, set by :meth:`init`.
    """

    def __init__(self, outputs: Sequence[float] | np.ndarray | None = None) -> None:
        self.outputs = outputs

    def init(self, n_inputs: int, n_outputs: int) -> None:
        self.n_outputs_ = int(n_outputs)
        self.values_ = _vector_or_zeros(self.outputs, "outputs", self.n_outputs_)

    def step(self) -> None:
        """Nothing to compute."""


class DummyBehavior(BlackBoxBehavior):
    """Passes its parameter vector to the environment as the action.

    For environments that need parameters rather than a behaviour (the catapult
    takes a velocity and an angle): the optimizer's candidate becomes the
    environment's input directly.

    Parameters
    ----------
    initial_params : array-like, shape (n_outputs,), optional
        Parameters before the first :meth:`set_params`. Without them,
        :meth:`get_params` and :meth:`get_outputs` raise
        :class:`ParamsNotSetError` until :meth:`set_params` is called.

    Attributes
    ----------
    params_ : array, shape (n_outputs,), or None
        Current parameters (= outputs); ``None`` until they are set.
    """

    def __init__(self, initial_params: Sequence[float] | np.ndarray | None = None) -> None:
        self.initial_params = initial_params

    def init(self, n_inputs: int, n_outputs: int) -> None:
        self.n_outputs_ = int(n_outputs)
        if self.initial_params is not None:
            self.params_ = check_vector(self.initial_params, "initial_params", self.n_outputs_)
        else:  # no outputs: the empty vector is the only parameter vector
            self.params_ = np.empty(0) if self.n_outputs_ == 0 else None

    def set_meta_parameters(self, keys: Sequence[str], meta_parameters: Sequence) -> None:
        _reject_meta_parameters("DummyBehavior", keys)

    def get_n_params(self) -> int:
        return self.n_outputs_

    def _params(self) -> np.ndarray:
        if self.params_ is None:
            raise ParamsNotSetError("DummyBehavior: parameters have not been set; pass "
                                    "initial_params or call set_params first")
        return self.params_

    def get_params(self) -> np.ndarray:
        return self._params().copy()

    def set_params(self, params: np.ndarray) -> None:
        self.params_ = check_vector(params, "params", self.n_outputs_)

    def set_inputs(self, inputs: np.ndarray) -> None:
        """Inputs are ignored."""

    def get_outputs(self, outputs: np.ndarray) -> None:
        outputs[:] = self._params()

    def step(self) -> None:
        """Nothing to compute."""

    def reset(self) -> None:
        """Nothing to reset."""


class RandomBehavior(_NoParamsMixin, BlackBoxBehavior):
    """Draws every output from a standard normal distribution in each step.

    Parameters
    ----------
    random_state : int, Generator or None, optional
        Seed or generator for the outputs.
    """

    def __init__(self, random_state: int | np.random.Generator | None = None) -> None:
        self.random_state = random_state

    def init(self, n_inputs: int, n_outputs: int) -> None:
        self.n_outputs_ = int(n_outputs)
        self.rng_ = check_random_state(self.random_state)
        self.values_ = np.zeros(self.n_outputs_)

    def step(self) -> None:
        self.values_ = self.rng_.standard_normal(self.n_outputs_)
