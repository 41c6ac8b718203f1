"""Tabular on-policy Monte Carlo control for discrete states and actions."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import BoleroError
from ..representation.base import Behavior
from ..representation.validation import check_random_state
from .base import BehaviorSearch, PickleResultsMixin

__all__ = ["MonteCarloRL", "EpsilonGreedyPolicy"]


class _QTable:
    """State-action values with a default of 0 for unseen states (picklable)."""

    def __init__(self, n_actions: int) -> None:
        self.n_actions = n_actions
        self.values: dict[int, np.ndarray] = {}
        self.counts: dict[int, np.ndarray] = {}

    def __getitem__(self, state: int) -> np.ndarray:
        if state not in self.values:
            self.values[state] = np.zeros(self.n_actions)
            self.counts[state] = np.zeros(self.n_actions, dtype=int)
        return self.values[state]


class EpsilonGreedyPolicy(Behavior):
    """Takes a random action with probability ``epsilon``, else a best one.

    Inputs and outputs are one value each: the state index and the action.
    Ties between best actions are broken at random.

    Parameters
    ----------
    Q : _QTable
        State-action values (shared with the search that learns them).
    action_space : sequence
        The actions.
    epsilon : float, optional (default: 0.1)
        Exploration probability.
    random_state : int, Generator or None, optional
        Seed or generator for exploration and tie-breaking.

    Attributes
    ----------
    visited_states, actions_taken : list
        States and actions of the current episode, one per step.
    """

    def __init__(
        self,
        Q: _QTable,
        action_space: Sequence,
        epsilon: float = 0.1,
        random_state: int | np.random.Generator | None = None,
    ) -> None:
        self.Q = Q
        self.action_space = list(action_space)
        self.epsilon = float(epsilon)
        self.rng = check_random_state(random_state)
        self.visited_states: list[int] = []
        self.actions_taken: list[int] = []
        self.state = 0
        self.action_index = 0

    def init(self, n_inputs: int, n_outputs: int) -> None:
        if n_inputs != 1 or n_outputs != 1:
            raise BoleroError(
                f"tabular Monte Carlo needs one discrete state input and one action output, "
                f"got {n_inputs} inputs and {n_outputs} outputs"
            )
        self.visited_states = []
        self.actions_taken = []

    def set_meta_parameters(self, keys: Sequence[str], meta_parameters: Sequence) -> None:
        if len(keys) > 0:
            raise BoleroError(f"EpsilonGreedyPolicy accepts no meta-parameters, got {list(keys)}")

    def set_inputs(self, inputs: np.ndarray) -> None:
        self.state = int(inputs[0])

    def step(self) -> None:
        if self.epsilon > 0 and self.rng.random() < self.epsilon:
            self.action_index = int(self.rng.integers(len(self.action_space)))
        else:
            values = self.Q[self.state]
            best = np.flatnonzero(values == values.max())
            self.action_index = int(best[0] if len(best) == 1 else self.rng.choice(best))
        self.visited_states.append(self.state)
        self.actions_taken.append(self.action_index)

    def get_outputs(self, outputs: np.ndarray) -> None:
        outputs[0] = self.action_space[self.action_index]


class MonteCarloRL(PickleResultsMixin, BehaviorSearch):
    """Every-visit, epsilon-soft, on-policy Monte Carlo control (Sutton & Barto, ch. 5).

    ``Q(s, a)`` is the average discounted return observed after taking ``a``
    in ``s``; the behaviour is epsilon-greedy in ``Q``.

    Parameters
    ----------
    action_space : sequence or int
        The actions (an int ``n`` means ``range(n)``); see
        :meth:`~bolero_core.environment.GymnasiumEnvironment.get_discrete_action_space`.
    gamma : float, optional (default: 0.9)
        Discount factor.
    epsilon : float, optional (default: 0.1)
        Exploration probability.
    convergence_threshold : float, optional (default: 1e-3)
        Learning is done when a rewarded episode changes no ``Q`` value by more
        than this.
    random_state : int, Generator or None, optional
        Seed or generator for exploration.

    Attributes
    ----------
    Q : _QTable
        Learnt state-action values; ``Q[s]`` is an array, shape (n_actions,).
    """

    def __init__(
        self,
        action_space: Sequence | int,
        gamma: float = 0.9,
        epsilon: float = 0.1,
        convergence_threshold: float = 1e-3,
        random_state: int | np.random.Generator | None = None,
    ) -> None:
        self.action_space = (
            list(range(action_space)) if isinstance(action_space, int) else list(action_space)
        )
        if not self.action_space:
            raise BoleroError("the action space is empty")
        self.gamma = float(gamma)
        self.epsilon = float(epsilon)
        self.convergence_threshold = float(convergence_threshold)
        self.random_state = random_state

    def init(self, n_inputs: int, n_outputs: int) -> None:
        self.rng_ = check_random_state(self.random_state)
        self.Q = _QTable(len(self.action_space))
        self.policy_ = EpsilonGreedyPolicy(self.Q, self.action_space, self.epsilon, self.rng_)
        self.policy_.init(n_inputs, n_outputs)
        self.n_inputs_, self.n_outputs_ = n_inputs, n_outputs
        self.done_ = False

    def get_next_behavior(self) -> EpsilonGreedyPolicy:
        self.policy_.init(self.n_inputs_, self.n_outputs_)
        return self.policy_

    def set_evaluation_feedback(self, feedbacks: np.ndarray) -> None:
        """Update ``Q`` with the returns of the last episode; ``feedbacks`` one reward per step."""
        rewards = np.asarray(feedbacks, dtype=float).ravel()
        states, actions = self.policy_.visited_states, self.policy_.actions_taken
        if not (len(rewards) == len(states) == len(actions)):
            raise BoleroError(
                f"expected one reward per step ({len(states)} steps), got {len(rewards)}"
            )
        returns = np.empty(len(rewards))
        ret = 0.0
        for t in range(len(rewards) - 1, -1, -1):
            ret = rewards[t] + self.gamma * ret
            returns[t] = ret
        max_change = 0.0
        for s, a, ret in zip(states, actions, returns, strict=True):
            values = self.Q[s]
            counts = self.Q.counts[s]
            counts[a] += 1
            change = (ret - values[a]) / counts[a]
            values[a] += change
            max_change = max(max_change, abs(change))
        self.done_ = bool(np.any(rewards > 0)) and max_change < self.convergence_threshold

    def is_behavior_learning_done(self) -> bool:
        return self.done_

    def get_best_behavior(self) -> EpsilonGreedyPolicy:
        """Greedy policy in the learnt ``Q`` (shares the table)."""
        policy = EpsilonGreedyPolicy(self.Q, self.action_space, epsilon=0.0, random_state=0)
        policy.init(self.n_inputs_, self.n_outputs_)
        return policy
