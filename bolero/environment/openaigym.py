"""BOLeRo's ``OpenAiGym`` environment: :class:`GymnasiumEnvironment` with BOLeRo's constructor."""

from __future__ import annotations

import importlib.util
import warnings

from bolero_core.environment.gymnasium_env import GymnasiumEnvironment

__all__ = ["OpenAiGym", "gym_available"]

#: True when Gymnasium (the maintained successor of OpenAI Gym) is installed.
gym_available = importlib.util.find_spec("gymnasium") is not None


class OpenAiGym(GymnasiumEnvironment):
    """A Gymnasium environment under BOLeRo's name and constructor.

    Parameters
    ----------
    env_name : str, optional (default: 'CartPole-v0')
        Registered Gymnasium id. Gymnasium renamed most of Gym's ``-v0`` ids
        (``Pendulum-v1``, ``FrozenLake-v1``); an old id gives an error that
        names the close matches.
    render : bool, optional (default: False)
        Show the environment (Gymnasium's ``render_mode="human"``).
    log_to_file, log_to_stdout : bool or str, optional (default: False)
        Accepted for BOLeRo scripts; this wrapper writes no log, and says so
        with a warning when either is set.
    seed : int, optional
        Seed of the first reset and of the action space.
    """

    def __init__(self, env_name: str = "CartPole-v0", render: bool = False,
                 log_to_file: bool | str = False, log_to_stdout: bool = False,
                 seed: int | None = None) -> None:
        super().__init__(env_name=env_name, seed=seed,
                         render_mode="human" if render else None)
        self.render = render
        self.log_to_file = log_to_file
        self.log_to_stdout = log_to_stdout
        if log_to_file or log_to_stdout:
            warnings.warn("OpenAiGym: log_to_file and log_to_stdout are ignored; "
                          "record the episodes with the Controller instead", stacklevel=2)
