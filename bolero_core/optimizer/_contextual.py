"""Shared ask/tell of the contextual optimizers with a linear Gaussian upper-level policy.

C-REPS and C-CMA-ES both learn ``pi(theta | s) = N(W phi(s), Sigma)`` and are asked for the
parameters of one context at a time; this class keeps that protocol (context, last
parameters, the best policy) in one place, the updates stay in the subclasses.
"""

from __future__ import annotations

from abc import abstractmethod

import numpy as np

from ..representation.ul_policies import ContextTransformationPolicy, LinearGaussianPolicy
from .base import ContextualOptimizer
from .validation import check_context, check_initial_params, check_random_state

__all__ = ["LinearPolicyOptimizer"]


class LinearPolicyOptimizer(ContextualOptimizer):
    """Base of the contextual optimizers whose policy is a :class:`LinearGaussianPolicy`.

    Subclasses have the parameters ``initial_params``, ``context_features``, ``gamma`` and
    ``random_state``, call :meth:`_start` first in ``init`` and implement
    :meth:`_policy_output` and ``set_evaluation_feedback`` (calling :meth:`_check_asked`).

    Attributes
    ----------
    n_params_ : int
        Number of parameters.
    n_context_dims_ : int
        Number of context dimensions.
    context_ : array, shape (n_context_dims,) or None
        Context of the next evaluation.
    params_ : array, shape (n_params,) or None
        Parameters last given out.
    it_ : int
        Number of evaluations so far.
    """

    def _start(self, n_params: int, n_context_dims: int) -> np.ndarray:
        """Check the sizes, draw ``rng_``, reset the protocol; return the initial mean."""
        x0 = check_initial_params(self.initial_params, n_params)
        if int(n_context_dims) <= 0:
            raise ValueError(f"n_context_dims must be positive, got {n_context_dims}")
        self.rng_ = check_random_state(self.random_state)
        self.n_params_ = n_params
        self.n_context_dims_ = int(n_context_dims)
        self.context_ = None
        self.params_ = None
        self.it_ = 0
        return x0

    def _new_policy(self, mean: np.ndarray) -> ContextTransformationPolicy:
        """The upper-level policy with mean ``mean`` (shape (n_params,)) in every context."""
        return ContextTransformationPolicy(
            LinearGaussianPolicy, self.n_params_, self.n_context_dims_,
            context_transformation=self.context_features or "affine",
            mean=mean, gamma=self.gamma, random_state=self.rng_)

    @property
    def it(self) -> int:
        """Number of evaluations so far (BOLeRo's name of :attr:`it_`)."""
        return self.it_

    @abstractmethod
    def _policy_output(self, context: np.ndarray, explore: bool) -> np.ndarray:
        """Parameters for ``context``, shape (n_params,), sampled when ``explore``."""

    def _check_asked(self) -> None:
        if self.params_ is None:
            raise RuntimeError("get_next_parameters must be called before set_evaluation_feedback")

    def get_desired_context(self) -> None:
        """C-REPS and C-CMA-ES do not choose contexts."""
        return None

    def set_context(self, context) -> None:
        """Context of the next evaluation, shape (n_context_dims,)."""
        self.context_ = check_context(context, self.n_context_dims_)

    def get_next_parameters(self, params: np.ndarray, explore: bool = True) -> None:
        """Write parameters for the current context into ``params``, shape (n_params,)."""
        if self.context_ is None:
            raise RuntimeError("set_context(context) must be called before get_next_parameters")
        self.params_ = self._policy_output(self.context_, explore)
        params[:] = self.params_

    def best_policy(self) -> _BestPolicy:
        """The current upper-level policy: ``policy(context, explore=False) -> params``."""
        return _BestPolicy(self)


class _BestPolicy:
    """Callable view of a contextual optimizer's policy (the mean unless ``explore``)."""

    def __init__(self, optimizer: LinearPolicyOptimizer) -> None:
        self.optimizer = optimizer

    def __call__(self, context, explore: bool = False) -> np.ndarray:
        context = check_context(context, self.optimizer.n_context_dims_)
        return self.optimizer._policy_output(context, explore)
