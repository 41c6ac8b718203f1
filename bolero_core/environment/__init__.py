"""Learning problems (environments) of bolero_core."""

from .base import ContextualEnvironment, Environment
from .catapult import Catapult
from .contextual_objective_functions import ContextualObjectiveFunction
from .gymnasium_env import GymnasiumEnvironment
from .objective_functions import ObjectiveFunction
from .optimum_trajectory import OptimumTrajectory, OptimumTrajectoryCurbingObstacles
from .set_context import SetContext

__all__ = [
    "Environment",
    "ContextualEnvironment",
    "Catapult",
    "GymnasiumEnvironment",
    "OptimumTrajectory",
    "OptimumTrajectoryCurbingObstacles",
    "ObjectiveFunction",
    "ContextualObjectiveFunction",
    "SetContext",
]
