"""BOLeRo's environment interfaces.

Feedback is a reward everywhere in bolero_core: it is maximised.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

__all__ = ["Environment", "ContextualEnvironment"]


class Environment(ABC):
    """A learning problem: the world that a behaviour acts in.

    The controller calls ``init`` once, then per episode ``reset`` and a loop of
    ``get_outputs`` (observations for the behaviour), ``set_inputs`` (its action),
    ``step_action`` until ``is_evaluation_done``; then ``get_feedback``.
    """

    @abstractmethod
    def init(self) -> None:
        """Initialise the environment (load models, allocate buffers)."""

    @abstractmethod
    def reset(self) -> None:
        """Start a new episode."""

    @abstractmethod
    def get_num_inputs(self) -> int:
        """Number of values the environment takes per step (the action size)."""

    @abstractmethod
    def get_num_outputs(self) -> int:
        """Number of values the environment gives per step (the observation size)."""

    @abstractmethod
    def get_outputs(self, values: np.ndarray) -> None:
        """Write the current observation into ``values``, shape (n_outputs,), in place."""

    @abstractmethod
    def set_inputs(self, values: np.ndarray) -> None:
        """Take the action ``values``, shape (n_inputs,), for the next step."""

    @abstractmethod
    def step_action(self) -> None:
        """Advance the environment by one control step with the last action."""

    @abstractmethod
    def is_evaluation_done(self) -> bool:
        """True when the current episode has ended."""

    @abstractmethod
    def get_feedback(self) -> np.ndarray:
        """Rewards of the finished episode, shape (n_feedbacks,); summed when accumulated."""

    @abstractmethod
    def is_behavior_learning_done(self) -> bool:
        """True when the problem counts as solved and learning may stop."""

    def get_maximum_feedback(self) -> float:
        """Highest reward that can be reached (``inf`` when unknown)."""
        return float("inf")


class ContextualEnvironment(Environment):
    """An environment whose task is parameterised by a context vector."""

    @abstractmethod
    def request_context(self, context: np.ndarray | None) -> np.ndarray:
        """Set the desired context (or draw one when ``None``) and return the one in use."""

    @abstractmethod
    def get_num_context_dims(self) -> int:
        """Number of context dimensions."""

    def get_maximum_feedback(self, context: np.ndarray | None = None) -> float:
        """Highest reward reachable in ``context`` (default: the current one; ``inf`` if unknown)."""
        return float("inf")
