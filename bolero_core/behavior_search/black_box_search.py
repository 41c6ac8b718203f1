"""Black-box searches: an optimizer tunes a black-box behaviour's parameter vector."""

from __future__ import annotations

import inspect
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..errors import BoleroError
from ..optimizer.base import ContextualOptimizer, Optimizer
from ..representation.base import BlackBoxBehavior
from ..representation.baseline import DummyBehavior, ParamsNotSetError
from ..representation.hierarchical_behavior_template import HierarchicalBehaviorTemplate
from .base import BehaviorSearch, ContextualBehaviorSearch, PickleResultsMixin

__all__ = [
    "BlackBoxSearch",
    "JustOptimizer",
    "ContextualBlackBoxSearch",
    "JustContextualOptimizer",
    "build_component",
]


def build_component(spec: Any, base: type, role: str, **defaults: Any) -> Any:
    """Return ``spec`` itself, or build it from a ``{"type": name, ...}`` mapping.

    Parameters
    ----------
    spec : object or mapping
        A component, or a mapping whose ``type`` is a registered name or a
        dotted path and whose other items are constructor arguments.
    base : type
        Class the component must be an instance of.
    role : str
        What the component is for, used in error messages.
    **defaults
        Constructor arguments added when the mapping does not give them and the
        constructor accepts them (as BOLeRo passes a behaviour's parameters to
        an optimizer's ``initial_params``).

    Raises
    ------
    BoleroError
        If the mapping has no ``type``.
    TypeError
        If the result is not a ``base`` (as BOLeRo raises).
    """
    if isinstance(spec, Mapping):
        from ..registry import lookup

        kwargs = dict(spec)
        if "type" not in kwargs:
            raise BoleroError(f"the {role} mapping needs a 'type' key, got keys {sorted(kwargs)}")
        factory = lookup(str(kwargs.pop("type")))
        try:
            accepted = inspect.signature(factory).parameters
        except (TypeError, ValueError):
            accepted = {}
        for key, value in defaults.items():
            if key in accepted and kwargs.get(key) is None:
                kwargs[key] = value
        spec = factory(**kwargs)
    if not isinstance(spec, base):
        raise TypeError(
            f"the search expects instance of {base.__name__} as its {role}, got {spec!r} "
            f"({type(spec).__name__})"
        )
    return spec


class _BlackBoxMixin:
    """Behaviour handling shared by the plain and the contextual black-box search."""

    input_names: list[str] | None = None

    def set_input_names(self, names: Sequence[str]) -> None:
        """The environment's output names, passed on to a behaviour that reads its inputs by
        name (:meth:`bolero_core.representation.GraphBehavior.set_input_names`)."""
        self.input_names = list(names)

    def _init_behavior(self, n_inputs: int, n_outputs: int) -> None:
        self.behavior = build_component(self.behavior, BlackBoxBehavior, "behaviour")
        offer = getattr(self.behavior, "set_input_names", None)
        if self.input_names is not None and callable(offer):
            offer(self.input_names)
        self.behavior.init(n_inputs, n_outputs)
        self.behavior.set_meta_parameters(
            list(self.metaparameter_keys), list(self.metaparameter_values)
        )
        self.n_params_ = self.behavior.get_n_params()
        self.params_ = np.zeros(self.n_params_)

    def _behavior_params(self) -> np.ndarray | None:
        """The behaviour's current parameters, or None when it has none yet."""
        try:
            return self.behavior.get_params()
        except ParamsNotSetError:
            return None

    def get_next_behavior(self) -> BlackBoxBehavior:
        """The behaviour with the optimizer's next candidate as parameters."""
        self.optimizer.get_next_parameters(self.params_)
        self.behavior.set_params(self.params_)
        self.behavior.reset()
        return self.behavior

    def set_evaluation_feedback(self, feedbacks: np.ndarray) -> None:
        """Pass the last episode's rewards to the optimizer."""
        self.optimizer.set_evaluation_feedback(feedbacks)

    def is_behavior_learning_done(self) -> bool:
        return bool(self.optimizer.is_behavior_learning_done())


class BlackBoxSearch(_BlackBoxMixin, PickleResultsMixin, BehaviorSearch):
    """Combines a black-box optimizer with a black-box behaviour.

    Parameters
    ----------
    behavior : BlackBoxBehavior or mapping
        The behaviour, or a ``{"type": ..., ...}`` mapping to build it.
    optimizer : Optimizer or mapping
        The optimizer, or a mapping to build it; a mapping without
        ``initial_params`` starts from the behaviour's current parameters.
    metaparameter_keys, metaparameter_values : sequence, optional
        Meta-parameters set on the behaviour in :meth:`init`.

    Attributes
    ----------
    n_params_ : int
        Number of tuned parameters.
    """

    def __init__(
        self,
        behavior: BlackBoxBehavior | Mapping,
        optimizer: Optimizer | Mapping,
        metaparameter_keys: Sequence[str] = (),
        metaparameter_values: Sequence = (),
    ) -> None:
        self.behavior = behavior
        self.optimizer = optimizer
        self.metaparameter_keys = list(metaparameter_keys)
        self.metaparameter_values = list(metaparameter_values)

    def init(self, n_inputs: int, n_outputs: int) -> None:
        self._init_behavior(n_inputs, n_outputs)
        self.optimizer = build_component(
            self.optimizer, Optimizer, "optimizer", initial_params=self._behavior_params()
        )
        self.optimizer.init(self.n_params_)

    def get_best_behavior(self) -> BlackBoxBehavior:
        """The behaviour with the best parameters found so far."""
        self.behavior.set_params(np.asarray(self.optimizer.get_best_parameters(), dtype=float))
        self.behavior.reset()
        return self.behavior


class JustOptimizer(BlackBoxSearch):
    """An optimizer whose candidates go to the environment directly.

    The behaviour is a :class:`~bolero_core.representation.DummyBehavior`: its
    outputs are the parameter vector (for example the catapult's velocity and
    angle).

    Parameters
    ----------
    optimizer : Optimizer or mapping
        The optimizer; its ``initial_params`` (if any) start the behaviour.
    """

    def __init__(self, optimizer: Optimizer | Mapping) -> None:
        initial = optimizer.get("initial_params") if isinstance(optimizer, Mapping) else getattr(
            optimizer, "initial_params", None
        )
        super().__init__(DummyBehavior(initial_params=initial), optimizer)


class ContextualBlackBoxSearch(_BlackBoxMixin, PickleResultsMixin, ContextualBehaviorSearch):
    """Combines a contextual optimizer with a black-box behaviour.

    Parameters
    ----------
    behavior : BlackBoxBehavior or mapping
        The behaviour, or a mapping to build it.
    optimizer : ContextualOptimizer or mapping
        The contextual optimizer, or a mapping to build it.
    metaparameter_keys, metaparameter_values : sequence, optional
        Meta-parameters set on the behaviour in :meth:`init`.
    """

    def __init__(
        self,
        behavior: BlackBoxBehavior | Mapping,
        optimizer: ContextualOptimizer | Mapping,
        metaparameter_keys: Sequence[str] = (),
        metaparameter_values: Sequence = (),
    ) -> None:
        self.behavior = behavior
        self.optimizer = optimizer
        self.metaparameter_keys = list(metaparameter_keys)
        self.metaparameter_values = list(metaparameter_values)

    def init(self, n_inputs: int, n_outputs: int, n_context_dims: int) -> None:
        self._init_behavior(n_inputs, n_outputs)
        self.n_context_dims_ = int(n_context_dims)
        self.optimizer = build_component(
            self.optimizer, ContextualOptimizer, "contextual optimizer",
            initial_params=self._behavior_params(),
        )
        self.optimizer.init(self.n_params_, self.n_context_dims_)

    def get_desired_context(self) -> np.ndarray | None:
        return self.optimizer.get_desired_context()

    def set_context(self, context: np.ndarray) -> None:
        self.optimizer.set_context(context)

    def get_best_behavior_template(self) -> HierarchicalBehaviorTemplate:
        """The optimizer's best upper-level policy with the behaviour."""
        return HierarchicalBehaviorTemplate(self.optimizer.best_policy(), self.behavior)


class JustContextualOptimizer(ContextualBlackBoxSearch):
    """A contextual optimizer whose candidates go to the environment directly.

    Parameters
    ----------
    optimizer : ContextualOptimizer or mapping
        The contextual optimizer.
    """

    def __init__(self, optimizer: ContextualOptimizer | Mapping) -> None:
        initial = optimizer.get("initial_params") if isinstance(optimizer, Mapping) else getattr(
            optimizer, "initial_params", None
        )
        super().__init__(DummyBehavior(initial_params=initial), optimizer)
