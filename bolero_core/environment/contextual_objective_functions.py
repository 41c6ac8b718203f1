"""Contextual benchmark functions: optimum or offset depend on a context ``s``.

``LinearContextualSphere`` shifts the optimal value linearly with ``s``;
``QuadraticContextualSphere`` and ``QuadraticContextualRastrigin`` move the
optimum quadratically with ``s``. :class:`ContextualObjectiveFunction` wraps them
as a one-step :class:`ContextualEnvironment`.
"""

from __future__ import annotations

import numpy as np

from bagel.errors import did_you_mean

from ..errors import ConfigError
from ..optimizer.validation import check_context, check_random_state
from .base import ContextualEnvironment
from .bbob import Rastrigin, Sphere
from .objective_functions import _OneStepEpisode

__all__ = [
    "ContextualFunction",
    "LinearContextualSphere",
    "QuadraticContextualSphere",
    "QuadraticContextualRastrigin",
    "CONTEXTUAL_FUNCTIONS",
    "ContextualObjectiveFunction",
]


class ContextualFunction:
    """Base of the contextual functions (rewards, maximised).

    Parameters
    ----------
    random_state : int, numpy.random.Generator or None
        Seed or generator of the instance.
    n_dims : int
        Number of parameters.
    n_context_dims : int
        Number of context dimensions.
    """

    def __init__(self, random_state, n_dims: int, n_context_dims: int) -> None:
        self.rng = check_random_state(random_state)
        self.n_dims = int(n_dims)
        self.n_context_dims = int(n_context_dims)

    def feedback(self, x, s) -> float:
        """Reward of parameters ``x``, shape (n_dims,), in context ``s``, shape (n_context_dims,)."""
        raise NotImplementedError

    def x_opt(self, s) -> np.ndarray:
        """Optimal parameters in context ``s``, shape (n_dims,)."""
        raise NotImplementedError

    def f_opt(self, s) -> float:
        """Maximum reward in context ``s``."""
        raise NotImplementedError


class LinearContextualSphere(ContextualFunction):
    """Sphere whose optimal value depends linearly on the context: ``w^T s + sphere(x)``."""

    def __init__(self, random_state, n_dims, n_context_dims):
        super().__init__(random_state, n_dims, n_context_dims)
        self.sphere = Sphere(self.rng, self.n_dims)
        self.w = self.rng.standard_normal(self.n_context_dims)

    def feedback(self, x, s):
        return float(self.w @ np.asarray(s, dtype=float)) + self.sphere.feedback(x)

    def x_opt(self, s):
        return self.sphere.x_opt.copy()

    def f_opt(self, s):
        return float(self.w @ np.asarray(s, dtype=float)) + self.sphere.f_opt


class _QuadraticContextual(ContextualFunction):
    """A BBOB function whose optimum moves by ``s^T W_d s`` and whose value by ``s^T V s``."""

    base_function = Sphere

    def __init__(self, random_state, n_dims, n_context_dims, respect_bounds: bool = False):
        super().__init__(random_state, n_dims, n_context_dims)
        self.function = self.base_function(self.rng, self.n_dims)
        k = self.n_context_dims
        self.V = self.rng.standard_normal((k, k)) * (0.1 / k)
        self.W = self.rng.standard_normal((self.n_dims, k, k)) / k
        self.respect_bounds = respect_bounds
        # halve the shifts until the optimum stays inside [-5, 5] for contexts in [-5, 5]
        corners = [np.full(k, -5.0), np.full(k, 5.0)]
        while any(np.any(np.abs(self.function.x_opt + self._x_offset(c)) >= 5.0) for c in corners):
            self.W /= 2.0

    def _x_offset(self, s):
        s = np.asarray(s, dtype=float)
        return np.einsum("i,dij,j->d", s, self.W, s)

    def _f_offset(self, s):
        s = np.asarray(s, dtype=float)
        return float(s @ self.V @ s)

    def feedback(self, x, s):
        return self.function.feedback(x, x_opt_offset=self._x_offset(s)) + self._f_offset(s)

    def x_opt(self, s):
        x = self.function.x_opt + self._x_offset(s)
        return np.clip(x, -5.0, 5.0) if self.respect_bounds else x

    def f_opt(self, s):
        if self.respect_bounds:
            return self.feedback(self.x_opt(s), s)
        return self.function.f_opt + self._f_offset(s)


class QuadraticContextualSphere(_QuadraticContextual):
    """Sphere whose optimum depends quadratically on the context."""

    base_function = Sphere


class QuadraticContextualRastrigin(_QuadraticContextual):
    """Rastrigin (BBOB f3) whose optimum depends quadratically on the context."""

    base_function = Rastrigin


CONTEXTUAL_FUNCTIONS: dict[str, type[ContextualFunction]] = {
    "LinearContextualSphere": LinearContextualSphere,
    "QuadraticContextualSphere": QuadraticContextualSphere,
    "QuadraticContextualRastrigin": QuadraticContextualRastrigin,
}


class ContextualObjectiveFunction(_OneStepEpisode, ContextualEnvironment):
    """A contextual benchmark function as a one-step contextual environment.

    Parameters
    ----------
    name : str, optional (default: 'LinearContextualSphere')
        One of :data:`CONTEXTUAL_FUNCTIONS`.
    n_params : int, optional (default: 1)
        Number of parameters.
    n_context_dims : int, optional (default: 1)
        Number of context dimensions.
    random_state : int or numpy.random.Generator, optional
        Seed of the instance; also draws the contexts when none is requested
        (uniformly from [-5, 5]^n_context_dims).
    **kwargs
        Further arguments of the function (``respect_bounds``).
    """

    def __init__(self, name: str = "LinearContextualSphere", n_params: int = 1,
                 n_context_dims: int = 1, random_state=None, **kwargs) -> None:
        self.name = name
        self.n_params = n_params
        self.n_context_dims = n_context_dims
        self.random_state = random_state
        self.kwargs = kwargs

    def init(self) -> None:
        if int(self.n_params) <= 0:
            raise ValueError(f"Number of parameters ({self.n_params}) must be > 0")
        if int(self.n_context_dims) <= 0:
            raise ValueError(f"Number of context dimensions ({self.n_context_dims}) must be > 0")
        if self.name not in CONTEXTUAL_FUNCTIONS:
            raise ConfigError(f"Unknown function {self.name!r} (contextual)"
                              f"{did_you_mean(self.name, CONTEXTUAL_FUNCTIONS)}")
        self.rng_ = check_random_state(self.random_state)
        self.objective = CONTEXTUAL_FUNCTIONS[self.name](
            self.rng_, int(self.n_params), int(self.n_context_dims), **self.kwargs)
        self.context = np.zeros(int(self.n_context_dims))
        self._start_episodes()

    def step_action(self) -> None:
        """Compute the reward of the parameters in the current context."""
        self.f = self.objective.feedback(self.params, self.context)

    def request_context(self, context=None) -> np.ndarray:
        """Use ``context`` (shape (n_context_dims,)) or draw one from [-5, 5]^n_context_dims."""
        if context is None:
            self.context = self.rng_.uniform(-5.0, 5.0, int(self.n_context_dims))
        else:
            self.context = check_context(context, int(self.n_context_dims))
        return self.context.copy()

    def get_num_context_dims(self) -> int:
        return int(self.n_context_dims)

    def get_maximum_feedback(self, context=None) -> float:
        """Maximum reward in ``context`` (the current one by default)."""
        return float(self.objective.f_opt(self.context if context is None else context))
