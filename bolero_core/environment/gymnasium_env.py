"""Any Gymnasium environment through BOLeRo's environment interface."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from bagel.errors import did_you_mean

from ..errors import BoleroError
from .base import Environment

__all__ = ["GymnasiumEnvironment"]


def _import_gymnasium():
    try:
        import gymnasium
    except ImportError as exc:
        raise ImportError(
            "GymnasiumEnvironment needs gymnasium; install it with: python -m pip install gymnasium"
        ) from exc
    return gymnasium


class _BoxSpace:
    """A Box flattened to a vector; actions are clipped to its bounds."""

    def __init__(self, space) -> None:
        self.shape = space.shape
        self.size = int(np.prod(space.shape))
        self.low = np.asarray(space.low, dtype=float).ravel()
        self.high = np.asarray(space.high, dtype=float).ravel()
        self.dtype = space.dtype

    def to_action(self, values: np.ndarray):
        return np.clip(values, self.low, self.high).astype(self.dtype).reshape(self.shape)

    def to_vector(self, observation, out: np.ndarray) -> None:
        out[:] = np.asarray(observation, dtype=float).ravel()


class _DiscreteSpace:
    """A Discrete space as one value: the action is truncated to an int and clipped."""

    size = 1

    def __init__(self, space) -> None:
        self.n = int(space.n)
        self.start = int(space.start)

    def to_action(self, values: np.ndarray) -> int:
        index = int(np.clip(np.floor(values[0]), 0, self.n - 1))
        return self.start + index

    def to_vector(self, observation, out: np.ndarray) -> None:
        out[0] = float(observation)


class GymnasiumEnvironment(Environment):
    """Wraps a Gymnasium environment (``gymnasium.make``) as a bolero_core environment.

    The environment's inputs are the Gymnasium action, its outputs the
    observation, both flattened to float vectors: a ``Box`` becomes its
    flattened values (actions clipped to the bounds); a ``Discrete`` space one
    value (for actions: the behaviour's output truncated to an integer and
    clipped to the valid range). An episode ends when Gymnasium reports
    ``terminated`` or ``truncated``; the feedback is the reward of every step.

    Parameters
    ----------
    env_name : str, optional (default: "CartPole-v1")
        Registered Gymnasium id.
    seed : int, optional
        Seed for the first ``reset`` (later resets continue that stream, so a
        run is reproducible) and for the action space.
    env_kwargs : mapping, optional
        Extra arguments for ``gymnasium.make`` (``is_slippery=False``, ...).
    max_episode_steps : int, optional
        Override the registered episode limit.
    render_mode : str, optional
        Gymnasium render mode ("human", "rgb_array").

    Attributes
    ----------
    env_ : gymnasium.Env
        The wrapped environment, made in :meth:`init`.
    """

    def __init__(
        self,
        env_name: str = "CartPole-v1",
        seed: int | None = None,
        env_kwargs: Mapping[str, Any] | None = None,
        max_episode_steps: int | None = None,
        render_mode: str | None = None,
    ) -> None:
        self.env_name = env_name
        self.seed = seed
        self.env_kwargs = dict(env_kwargs or {})
        self.max_episode_steps = max_episode_steps
        self.render_mode = render_mode
        self.env_ = None

    def init(self) -> None:
        gym = _import_gymnasium()
        if self.env_name not in gym.registry:
            raise BoleroError(
                f"unknown Gymnasium environment {self.env_name!r}"
                f"{did_you_mean(self.env_name, gym.registry.keys())}"
            )
        kwargs = dict(self.env_kwargs)
        if self.max_episode_steps is not None:
            kwargs["max_episode_steps"] = int(self.max_episode_steps)
        self.env_ = gym.make(self.env_name, render_mode=self.render_mode, **kwargs)
        self.action_ = self._space(self.env_.action_space, "action")
        self.observation_ = self._space(self.env_.observation_space, "observation")
        self.outputs_ = np.zeros(self.observation_.size)
        self.inputs_ = np.zeros(self.action_.size)
        self.rewards_: list[float] = []
        self.done_ = False
        self.seeded_ = False
        if self.seed is not None:
            self.env_.action_space.seed(int(self.seed))

    @staticmethod
    def _space(space, role: str):
        from gymnasium import spaces

        if isinstance(space, spaces.Box):
            return _BoxSpace(space)
        if isinstance(space, spaces.Discrete):
            return _DiscreteSpace(space)
        raise BoleroError(
            f"the {role} space {space} is not supported; use a Box or a Discrete space "
            f"(or flatten it with a Gymnasium wrapper)"
        )

    def reset(self) -> None:
        if self.seed is not None and not self.seeded_:
            observation, _ = self.env_.reset(seed=int(self.seed))
            self.seeded_ = True
        else:
            observation, _ = self.env_.reset()
        self.observation_.to_vector(observation, self.outputs_)
        self.rewards_ = []
        self.done_ = False

    def get_num_inputs(self) -> int:
        return self.action_.size

    def get_num_outputs(self) -> int:
        return self.observation_.size

    def get_outputs(self, values: np.ndarray) -> None:
        values[:] = self.outputs_

    def set_inputs(self, values: np.ndarray) -> None:
        self.inputs_[:] = values

    def step_action(self) -> None:
        observation, reward, terminated, truncated, _ = self.env_.step(
            self.action_.to_action(self.inputs_)
        )
        self.observation_.to_vector(observation, self.outputs_)
        self.rewards_.append(float(reward))
        self.done_ = bool(terminated or truncated)

    def is_evaluation_done(self) -> bool:
        return self.done_

    def get_feedback(self) -> np.ndarray:
        """Reward of every step of the finished episode, shape (n_steps,)."""
        return np.asarray(self.rewards_, dtype=float)

    def is_behavior_learning_done(self) -> bool:
        return False

    def get_maximum_feedback(self) -> float:
        """The registered ``reward_threshold`` (``inf`` when there is none)."""
        threshold = self.env_.spec.reward_threshold if self.env_.spec is not None else None
        return float("inf") if threshold is None else float(threshold)

    def get_discrete_action_space(self) -> list[int]:
        """Actions of a Discrete action space (for :class:`~bolero_core.behavior_search.MonteCarloRL`)."""
        if not isinstance(self.action_, _DiscreteSpace):
            raise BoleroError(f"{self.env_name} does not have a discrete action space")
        return list(range(self.action_.n))

    def close(self) -> None:
        """Close the wrapped environment."""
        if self.env_ is not None:
            self.env_.close()

    def __getstate__(self) -> dict:
        # a Gymnasium environment is not reliably picklable: rebuild it on unpickling
        state = self.__dict__.copy()
        state["env_"] = None
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        if "action_" in state:
            self.init()
