"""locomotion_env: the MuJoCo EASY4-like quadruped benchmark and the paper's fitness.

Quick use::

    import locomotion_env
    fitness, metrics = locomotion_env.evaluate(locomotion_env.sine_trot())

Importing the package registers the Gymnasium environment ``bolero/Easy4-v0``.
"""

from __future__ import annotations

from .binding import BoundController, OpenLoop, bind_controller
from .config import EnvConfig, load_env_config
from .environment import LocomotionEnvironment
from .errors import ControllerError, EnvConfigError, LocomotionError, RobotModelError
from .evaluation import LocomotionTask, evaluate, simulate_episode
from .fitness import (
    COLLISION_FITNESS,
    FAILURE_FITNESS,
    EpisodeMetrics,
    compute_metrics,
    paper_fitness,
)
from .gaits import sine_trot
from .gym_env import ENV_ID, Easy4Env, register_gym
from .mjlog import quiet_mujoco_log
from .robot import RobotModel, load_robot

register_gym()
quiet_mujoco_log()

__all__ = [
    "EnvConfig",
    "load_env_config",
    "LocomotionEnvironment",
    "LocomotionTask",
    "evaluate",
    "simulate_episode",
    "EpisodeMetrics",
    "paper_fitness",
    "compute_metrics",
    "COLLISION_FITNESS",
    "FAILURE_FITNESS",
    "OpenLoop",
    "BoundController",
    "bind_controller",
    "sine_trot",
    "Easy4Env",
    "ENV_ID",
    "RobotModel",
    "load_robot",
    "LocomotionError",
    "EnvConfigError",
    "RobotModelError",
    "ControllerError",
]


def __getattr__(name: str):
    # run_episode: the former name of simulate_episode (a deprecated alias)
    if name == "run_episode":
        from . import evaluation

        return evaluation.__getattr__(name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
