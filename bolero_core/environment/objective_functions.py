"""Black-box benchmark environments: the 24 BBOB functions as an Environment.

An episode is a single step: the behaviour's outputs are the parameters ``x``
and the feedback is the function value ``f_opt - f(x)`` (maximised). No plotting
library is imported here.
"""

from __future__ import annotations

import numpy as np

from bagel.errors import did_you_mean

from ..errors import ConfigError
from .base import Environment
from .bbob import (  # noqa: F401  (re-exported, as in BOLeRo's module)
    FUNCTIONS,
    ILL_CONDITIONED_FUNCTIONS,
    MODERATE_FUNCTIONS,
    MULTIMODAL_STRUCTURED_FUNCTIONS,
    MULTIMODAL_WEAKLY_STRUCTURED_FUNCTIONS,
    SEPARABLE_FUNCTIONS,
    UNIMODAL_FUNCTIONS,
    BBOBFunction,
    Rastrigin,
    Rosenbrock,
    Sphere,
)

__all__ = ["ObjectiveFunction", "FUNCTIONS", "BBOBFunction", "make_function"]


class _OneStepEpisode:
    """The one-step episode of the benchmark-function environments (mixin).

    The action is the parameter vector (``n_params`` values, no observation); the episode
    ends when it is set, and :meth:`step_action` of the subclass writes the reward to ``f``.
    """

    n_params: int

    def _start_episodes(self) -> None:
        self.params = np.empty(int(self.n_params))
        self.f = np.nan
        self.done = False

    def reset(self) -> None:
        """Start a new (one-step) episode."""
        self.done = False

    def get_num_inputs(self) -> int:
        return int(self.n_params)

    def get_num_outputs(self) -> int:
        return 0

    def get_outputs(self, values: np.ndarray) -> None:
        """Nothing to observe."""

    def set_inputs(self, values: np.ndarray) -> None:
        """The parameters ``x``, shape (n_params,)."""
        self.params[:] = values
        self.done = True

    def is_evaluation_done(self) -> bool:
        return self.done

    def get_feedback(self) -> np.ndarray:
        """The reward of the parameters, shape (1,)."""
        return np.array([self.f])

    def is_behavior_learning_done(self) -> bool:
        return False


def make_function(name: str, n_dims: int, random_state=None) -> BBOBFunction:
    """Build the BBOB function called ``name`` (a key of :data:`FUNCTIONS`)."""
    if name not in FUNCTIONS:
        raise ConfigError(f"Unknown function {name!r}{did_you_mean(name, FUNCTIONS)}")
    return FUNCTIONS[name](random_state, n_dims)


class ObjectiveFunction(_OneStepEpisode, Environment):
    """A BBOB benchmark function as a one-step environment.

    Parameters
    ----------
    name : str, optional (default: 'Sphere')
        One of :data:`FUNCTIONS` ('Sphere', 'Ellipsoidal', 'Rastrigin', ...,
        'LunacekBiRastrigin').
    n_params : int, optional (default: 2)
        Number of dimensions.
    random_state : int or numpy.random.Generator, optional
        Seed of the instance (optimum and offset).

    Attributes
    ----------
    objective : BBOBFunction
        The function instance (after ``init``).
    """

    def __init__(self, name: str = "Sphere", n_params: int = 2, random_state=None) -> None:
        self.name = name
        self.n_params = n_params
        self.random_state = random_state

    def init(self) -> None:
        """Draw the function instance."""
        if int(self.n_params) <= 0:
            raise ValueError(f"Number of parameters ({self.n_params}) must be > 0")
        self.objective = make_function(self.name, int(self.n_params), self.random_state)
        self._start_episodes()

    def step_action(self) -> None:
        """Compute the reward ``f_opt - f(x)``."""
        self.f = self.objective.feedback(self.params)

    def get_maximum_feedback(self) -> float:
        """``f_opt``, the reward at the optimum."""
        return float(self.objective.f_opt)
