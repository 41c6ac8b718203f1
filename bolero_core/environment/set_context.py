"""Fix the context of a contextual environment, turning it into a plain one."""

from __future__ import annotations

import numpy as np

from .base import ContextualEnvironment, Environment

__all__ = ["SetContext"]


class SetContext(Environment):
    """A contextual environment with a fixed context.

    Parameters
    ----------
    contextual_environment : ContextualEnvironment
        The environment to wrap (in a config: a nested ``type:`` section).
    context : array-like, shape (n_context_dims,)
        The context that every episode uses.
    """

    def __init__(self, contextual_environment: ContextualEnvironment, context) -> None:
        self.contextual_environment = contextual_environment
        self.context = context

    def init(self) -> None:
        if not isinstance(self.contextual_environment, ContextualEnvironment):
            raise ValueError("SetContext needs a ContextualEnvironment, got "
                             f"{type(self.contextual_environment).__name__}")
        self.contextual_environment.init()
        self.context_ = self.contextual_environment.request_context(
            np.asarray(self.context, dtype=float))

    def reset(self) -> None:
        self.contextual_environment.reset()
        # request again: some environments draw a new context in reset
        self.contextual_environment.request_context(self.context_)

    def get_num_inputs(self) -> int:
        return self.contextual_environment.get_num_inputs()

    def get_num_outputs(self) -> int:
        return self.contextual_environment.get_num_outputs()

    def get_outputs(self, values: np.ndarray) -> None:
        self.contextual_environment.get_outputs(values)

    def set_inputs(self, values: np.ndarray) -> None:
        self.contextual_environment.set_inputs(values)

    def step_action(self) -> None:
        self.contextual_environment.step_action()

    def is_evaluation_done(self) -> bool:
        return self.contextual_environment.is_evaluation_done()

    def get_feedback(self) -> np.ndarray:
        return self.contextual_environment.get_feedback()

    def is_behavior_learning_done(self) -> bool:
        return self.contextual_environment.is_behavior_learning_done()

    def get_maximum_feedback(self) -> float:
        """Maximum reward in the fixed context."""
        return float(self.contextual_environment.get_maximum_feedback(self.context_))
