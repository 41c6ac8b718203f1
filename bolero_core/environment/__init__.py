"""Learning problems (environments) of bolero_core."""

from .base import ContextualEnvironment, Environment
from .catapult import Catapult
from .gymnasium_env import GymnasiumEnvironment
from .optimum_trajectory import OptimumTrajectory, OptimumTrajectoryCurbingObstacles

__all__ = [
    "Environment",
    "ContextualEnvironment",
    "Catapult",
    "GymnasiumEnvironment",
    "OptimumTrajectory",
    "OptimumTrajectoryCurbingObstacles",
]
