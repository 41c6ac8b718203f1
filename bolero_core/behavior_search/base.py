"""BOLeRo's behaviour-search interfaces."""

from __future__ import annotations

from abc import ABC, abstractmethod
from pathlib import Path

import numpy as np

from ..errors import BoleroError
from ..representation.base import Behavior, BehaviorTemplate

__all__ = ["BehaviorSearch", "ContextualBehaviorSearch", "PickleResultsMixin"]


class BehaviorSearch(ABC):
    """Proposes behaviours and learns from their feedback (rewards, maximised)."""

    @abstractmethod
    def init(self, n_inputs: int, n_outputs: int) -> None:
        """Set the sizes of the behaviours' inputs and outputs."""

    @abstractmethod
    def get_next_behavior(self) -> Behavior:
        """Return the next behaviour to evaluate."""

    @abstractmethod
    def set_evaluation_feedback(self, feedbacks: np.ndarray) -> None:
        """Report the rewards of the last behaviour's episode."""

    @abstractmethod
    def get_best_behavior(self) -> Behavior:
        """Return the best behaviour found so far."""

    @abstractmethod
    def is_behavior_learning_done(self) -> bool:
        """True when the search has converged or used its budget."""

    @abstractmethod
    def write_results(self, result_path: str | Path) -> None:
        """Store what is needed to restore the best behaviour in ``result_path``."""

    @abstractmethod
    def get_behavior_from_results(self, result_path: str | Path) -> Behavior:
        """Restore the best behaviour (and the search state) from ``result_path``."""


class ContextualBehaviorSearch(ABC):
    """Behaviour search over a context-dependent family of behaviours."""

    @abstractmethod
    def init(self, n_inputs: int, n_outputs: int, n_context_dims: int) -> None:
        """Set the sizes of inputs, outputs and the context."""

    @abstractmethod
    def get_desired_context(self) -> np.ndarray | None:
        """Context the search wants to be evaluated in next, or ``None`` for any."""

    @abstractmethod
    def set_context(self, context: np.ndarray) -> None:
        """Context the environment actually uses for the next behaviour."""

    @abstractmethod
    def get_next_behavior(self) -> Behavior:
        """Return the next behaviour to evaluate."""

    @abstractmethod
    def set_evaluation_feedback(self, feedbacks: np.ndarray) -> None:
        """Report the rewards of the last behaviour's episode."""

    @abstractmethod
    def get_best_behavior_template(self) -> BehaviorTemplate:
        """Return the best context-to-behaviour mapping found so far."""

    @abstractmethod
    def is_behavior_learning_done(self) -> bool:
        """True when the search has converged or used its budget."""

    @abstractmethod
    def write_results(self, result_path: str | Path) -> None:
        """Store what is needed to restore the search in ``result_path``."""

    @abstractmethod
    def get_behavior_from_results(self, result_path: str | Path) -> BehaviorTemplate:
        """Restore the best behaviour template from ``result_path``."""


class PickleResultsMixin:
    """``write_results``/``get_behavior_from_results`` by pickling the whole search.

    The file, ``<ClassName>.pickle`` as in BOLeRo (``BlackBoxSearch.pickle``), is
    written atomically (temporary file, then rename), so an interrupted write never
    leaves a half-written result behind.
    """

    @property
    def results_file(self) -> str:
        """Name of the results file in the results folder."""
        return f"{type(self).__name__}.pickle"

    def write_results(self, result_path: str | Path) -> None:
        import os
        import pickle
        import tempfile

        folder = Path(result_path)
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-")
        with os.fdopen(fd, "wb") as f:
            pickle.dump(self, f)
        os.replace(tmp, folder / self.results_file)

    def get_behavior_from_results(self, result_path: str | Path):
        from ..safe_pickle import load

        # a results folder may come from anyone: only our, numpy's and pycma's classes
        restored = load(Path(result_path) / self.results_file)
        if not isinstance(restored, type(self)):
            raise BoleroError(f"{Path(result_path) / self.results_file}: holds a "
                              f"{type(restored).__name__}, not a {type(self).__name__}")
        self.__dict__.update(restored.__dict__)
        if hasattr(self, "get_best_behavior"):
            return self.get_best_behavior()
        return self.get_best_behavior_template()
