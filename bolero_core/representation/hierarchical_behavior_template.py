"""Behaviour template = upper-level policy + black-box behaviour."""

from __future__ import annotations

import inspect
from collections.abc import Callable

import numpy as np

from ..errors import BoleroError
from .base import BehaviorTemplate, BlackBoxBehavior

__all__ = ["HierarchicalBehaviorTemplate"]


def _takes_explore(policy: Callable) -> bool:
    """True if ``policy`` accepts an ``explore`` argument (an upper-level policy does)."""
    try:
        parameters = inspect.signature(policy).parameters
    except (TypeError, ValueError):
        return False
    return "explore" in parameters or any(
        p.kind is inspect.Parameter.VAR_KEYWORD for p in parameters.values()
    )


class HierarchicalBehaviorTemplate(BehaviorTemplate):
    """Chooses a black-box behaviour's parameters for a context with an upper-level policy.

    Parameters
    ----------
    upper_level_policy : callable
        ``upper_level_policy(context, explore=...) -> params``, shape (n_params,)
        (``explore`` is passed only if accepted); an
        :class:`~bolero_core.representation.ul_policies.UpperLevelPolicy` or what a
        contextual optimizer's ``best_policy()`` returns.
    behavior : BlackBoxBehavior
        Initialised behaviour whose parameters are set per context.
    explore : bool, optional (default: False)
        Sample from the policy instead of taking its mean.
    """

    def __init__(
        self,
        upper_level_policy: Callable[[np.ndarray, bool], np.ndarray],
        behavior: BlackBoxBehavior,
        explore: bool = False,
    ) -> None:
        if not isinstance(behavior, BlackBoxBehavior):
            raise BoleroError(
                f"the behaviour must be of type 'BlackBoxBehavior', got {behavior!r} "
                f"(type {type(behavior).__name__})"
            )
        self.upper_level_policy = upper_level_policy
        self.behavior = behavior
        self.explore = explore

    def get_behavior(self, context: np.ndarray) -> BlackBoxBehavior:
        """Set the behaviour's parameters for ``context``, shape (n_context_dims,), and return it."""
        context = np.asarray(context, dtype=float)
        if _takes_explore(self.upper_level_policy):
            params = self.upper_level_policy(context, explore=self.explore)
        else:
            params = self.upper_level_policy(context)
        params = np.asarray(params, dtype=float)
        self.behavior.set_params(params)
        self.behavior.reset()
        return self.behavior
