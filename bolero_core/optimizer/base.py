"""BOLeRo's optimizer interfaces (ask/tell, rewards maximised)."""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any

import numpy as np

__all__ = ["Optimizer", "ContextualOptimizer", "BatchOptimizerMixin"]


class Optimizer(ABC):
    """Black-box optimizer over a parameter vector; feedback is maximised."""

    @abstractmethod
    def init(self, n_params: int) -> None:
        """Prepare for ``n_params`` parameters."""

    @abstractmethod
    def get_next_parameters(self, params: np.ndarray) -> None:
        """Write the next candidate into ``params``, shape (n_params,), in place."""

    @abstractmethod
    def set_evaluation_feedback(self, feedbacks: np.ndarray) -> None:
        """Report the rewards of the last candidate (summed if several)."""

    @abstractmethod
    def is_behavior_learning_done(self) -> bool:
        """True when a stop criterion holds."""

    def stop(self) -> dict[str, Any]:
        """The stop criteria that hold now, pycma style: criterion -> its threshold.

        Empty while the search goes on. This default has none (the budget decides);
        an optimizer with criteria of its own overrides it (CMA-ES forwards pycma's),
        and its :meth:`is_behavior_learning_done` is ``bool(self.stop())``.
        """
        return {}

    @abstractmethod
    def get_best_parameters(self) -> np.ndarray:
        """Best parameters seen so far, shape (n_params,)."""


class ContextualOptimizer(ABC):
    """Optimizer of a context-dependent upper-level policy."""

    @abstractmethod
    def init(self, n_params: int, n_context_dims: int) -> None:
        """Prepare for ``n_params`` parameters and ``n_context_dims`` context dimensions."""

    @abstractmethod
    def get_desired_context(self) -> np.ndarray | None:
        """Context to evaluate next, or ``None`` to let the environment choose."""

    @abstractmethod
    def set_context(self, context: np.ndarray) -> None:
        """Context used for the next candidate."""

    @abstractmethod
    def get_next_parameters(self, params: np.ndarray, explore: bool = True) -> None:
        """Write the next candidate for the current context into ``params``."""

    @abstractmethod
    def set_evaluation_feedback(self, feedbacks: np.ndarray) -> None:
        """Report the rewards of the last candidate."""

    @abstractmethod
    def best_policy(self):
        """Best upper-level policy: a callable context -> parameters."""

    @abstractmethod
    def is_behavior_learning_done(self) -> bool:
        """True when a stop criterion holds."""

    def stop(self) -> dict[str, Any]:
        """The stop criteria that hold now (see :meth:`Optimizer.stop`); none by default."""
        return {}


class BatchOptimizerMixin:
    """Optional batch interface: ask for and tell a whole population at once."""

    def get_next_parameter_batch(self, n: int | None = None) -> np.ndarray:
        """Return candidates, shape (n, n_params); ``n`` defaults to the population size."""
        raise NotImplementedError

    def set_evaluation_feedback_batch(self, feedbacks: np.ndarray) -> None:
        """Report rewards, shape (n,), for the last batch in order."""
        raise NotImplementedError
