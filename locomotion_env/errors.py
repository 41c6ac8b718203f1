"""Exception hierarchy of locomotion_env (DESIGN.md section 11, habit 1).

Every error caused by bad user input (a configuration, a robot file, a controller
that does not fit the robot) derives from :class:`LocomotionError`, a ``ValueError``,
so that the ``bolero`` command line prints it as one line and exits with status 2.
"""

from __future__ import annotations

from bolero_core.errors import KeyedError

__all__ = [
    "LocomotionError",
    "EnvConfigError",
    "RobotModelError",
    "ControllerError",
]


class LocomotionError(ValueError):
    """Root of the errors that locomotion_env raises on bad input."""


class EnvConfigError(KeyedError, LocomotionError):
    """A configuration key or value is wrong; the message names the key (and file and line).

    Its ``key`` (:class:`bolero_core.errors.KeyedError`) is the CamelCase key at fault
    (``"MaxTime"``), so that a caller that knows where the key was written (a learning
    configuration) can name that file and line.
    """


class RobotModelError(LocomotionError):
    """A robot or ground MJCF file cannot be loaded or does not fit the environment."""


class ControllerError(LocomotionError):
    """A controller does not fit the robot (unknown output or input names, wrong shapes)."""

