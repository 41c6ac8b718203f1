"""BOLeRo's ``bolero.environment``: the environments of :mod:`bolero_core.environment`.

``OpenAiGym`` is BOLeRo's name (and constructor) for the Gymnasium wrapper,
:class:`bolero_core.environment.GymnasiumEnvironment`; see :mod:`.openaigym`.
"""

from bolero_core.environment import (
    Catapult,
    ContextualEnvironment,
    ContextualObjectiveFunction,
    Environment,
    ObjectiveFunction,
    OptimumTrajectory,
    OptimumTrajectoryCurbingObstacles,
    SetContext,
)

from .._aliases import alias_modules
from . import objective_functions  # noqa: F401  (BOLeRo's module of the BBOB functions)
from .openaigym import OpenAiGym, gym_available

alias_modules(__name__, {
    "environment": "bolero_core.environment.base",
    "set_context": "bolero_core.environment.set_context",
    "contextual_objective_functions": "bolero_core.environment.contextual_objective_functions",
    "optimum_trajectory": "bolero_core.environment.optimum_trajectory",
    "catapult": "bolero_core.environment.catapult",
})

__all__ = [
    "Environment", "ContextualEnvironment", "SetContext", "ObjectiveFunction",
    "ContextualObjectiveFunction", "OptimumTrajectory", "OptimumTrajectoryCurbingObstacles",
    "Catapult", "OpenAiGym", "gym_available",
]
