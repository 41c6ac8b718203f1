"""BOLeRo's behaviour interfaces."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence

import numpy as np

__all__ = ["Behavior", "BlackBoxBehavior", "BehaviorTemplate"]


class Behavior(ABC):
    """A policy: maps the environment's outputs to its inputs, step by step."""

    @abstractmethod
    def init(self, n_inputs: int, n_outputs: int) -> None:
        """Set the number of values the behaviour reads and writes per step."""

    @abstractmethod
    def set_meta_parameters(self, keys: Sequence[str], meta_parameters: Sequence) -> None:
        """Set meta-parameters (for example a DMP's goal) by name."""

    @abstractmethod
    def set_inputs(self, inputs: np.ndarray) -> None:
        """Give the behaviour the current observation, shape (n_inputs,)."""

    @abstractmethod
    def get_outputs(self, outputs: np.ndarray) -> None:
        """Write the behaviour's action into ``outputs``, shape (n_outputs,), in place."""

    @abstractmethod
    def step(self) -> None:
        """Compute the next action from the last inputs."""

    def can_step(self) -> bool:
        """True while the behaviour can produce further steps."""
        return True


class BlackBoxBehavior(Behavior):
    """A behaviour with a flat parameter vector that an optimizer can tune."""

    @abstractmethod
    def get_n_params(self) -> int:
        """Number of parameters."""

    @abstractmethod
    def get_params(self) -> np.ndarray:
        """Current parameters, shape (n_params,)."""

    @abstractmethod
    def set_params(self, params: np.ndarray) -> None:
        """Replace the parameters, shape (n_params,)."""

    @abstractmethod
    def reset(self) -> None:
        """Reset the internal state before a new episode."""


class BehaviorTemplate(ABC):
    """Produces a behaviour for a context (contextual policy search)."""

    @abstractmethod
    def get_behavior(self, context: np.ndarray) -> Behavior:
        """Return the behaviour to use in ``context``, shape (n_context_dims,)."""
