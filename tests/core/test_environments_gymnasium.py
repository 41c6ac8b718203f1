"""GymnasiumEnvironment: spaces, seeding, episodes; CartPole learned with CMA-ES."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from numpy.testing import assert_array_equal

from bolero_core.behavior_search import BlackBoxSearch
from bolero_core.environment import GymnasiumEnvironment
from bolero_core.errors import BoleroError
from bolero_core.optimizer import CMAESOptimizer
from bolero_core.registry import make
from bolero_core.representation import ConstantBehavior, LinearBehavior, RandomBehavior

pytest.importorskip("gymnasium")


def episode(env, behavior):
    """One episode in BOLeRo's control loop; returns the rewards and the observations."""
    env.reset()
    outputs = np.zeros(env.get_num_outputs())
    inputs = np.zeros(env.get_num_inputs())
    env.get_outputs(outputs)
    observations = [outputs.copy()]
    while not env.is_evaluation_done():
        behavior.set_inputs(outputs)
        if behavior.can_step():
            behavior.step()
            behavior.get_outputs(inputs)
        env.set_inputs(inputs)
        env.step_action()
        env.get_outputs(outputs)
        observations.append(outputs.copy())
    return env.get_feedback(), np.asarray(observations)


def test_box_and_discrete_spaces():
    env = GymnasiumEnvironment("CartPole-v1", seed=0)
    env.init()
    assert (env.get_num_inputs(), env.get_num_outputs()) == (1, 4)
    assert env.get_maximum_feedback() == 475.0
    assert env.get_discrete_action_space() == [0, 1]
    lake = GymnasiumEnvironment("FrozenLake-v1", env_kwargs={"is_slippery": False})
    lake.init()
    assert (lake.get_num_inputs(), lake.get_num_outputs()) == (1, 1)
    pendulum = GymnasiumEnvironment("Pendulum-v1", seed=0)
    pendulum.init()
    assert (pendulum.get_num_inputs(), pendulum.get_num_outputs()) == (1, 3)
    with pytest.raises(BoleroError, match="does not have a discrete action space"):
        pendulum.get_discrete_action_space()
    # a Box action is clipped to its bounds: a huge torque is applied as 2 N m
    behavior = ConstantBehavior(outputs=[1e6])
    behavior.init(3, 1)
    rewards, _ = episode(pendulum, behavior)
    assert len(rewards) == 200  # the registered time limit ends the episode


def test_discrete_actions_move_on_frozen_lake():
    lake = GymnasiumEnvironment("FrozenLake-v1", env_kwargs={"is_slippery": False})
    lake.init()
    right = ConstantBehavior(outputs=[2.0])  # action 2 = right
    right.init(1, 1)
    rewards, states = episode(lake, right)
    assert_array_equal(states[:4, 0], [0, 1, 2, 3])  # walks along the top row


def test_seeding_makes_runs_reproducible():
    runs = []
    for _ in range(2):
        env = GymnasiumEnvironment("CartPole-v1", seed=42)
        env.init()
        behavior = RandomBehavior(random_state=0)
        behavior.init(4, 1)
        runs.append([episode(env, behavior)[1] for _ in range(3)])
    for a, b in zip(*runs, strict=True):
        assert_array_equal(a, b)
    assert not np.array_equal(runs[0][0][0], runs[0][1][0])  # later resets differ


def test_unknown_environment_suggests_names():
    with pytest.raises(BoleroError, match="did you mean 'CartPole-v1'"):
        GymnasiumEnvironment("CartPole-v9").init()


def test_picklable_and_registered():
    env = make("gymnasium_environment", env_name="CartPole-v1", seed=1)
    env.init()
    copy = pickle.loads(pickle.dumps(env))
    assert copy.get_num_outputs() == 4
    behavior = ConstantBehavior(outputs=[0.0])
    behavior.init(4, 1)
    assert_array_equal(episode(copy, behavior)[1], episode(env, behavior)[1])


def test_cartpole_learned_with_linear_behavior_and_cmaes():
    """Gymnasium's criterion: a mean return of at least 475 over fresh episodes."""
    env = GymnasiumEnvironment("CartPole-v1", seed=0)
    env.init()
    judge = GymnasiumEnvironment("CartPole-v1", seed=1000)  # fresh episodes, own stream
    judge.init()
    search = BlackBoxSearch(LinearBehavior(), CMAESOptimizer(variance=1.0, random_state=0))
    search.init(env.get_num_outputs(), env.get_num_inputs())
    threshold = env.get_maximum_feedback()
    scores = []
    for n_episodes in range(1, 301):
        rewards, _ = episode(env, search.get_next_behavior())
        search.set_evaluation_feedback(rewards)
        if n_episodes % 50 == 0:
            best = search.get_best_behavior()
            scores.append(np.mean([episode(judge, best)[0].sum() for _ in range(20)]))
            if scores[-1] >= threshold:
                break
    assert scores[-1] >= threshold, f"mean returns of the best behaviour every 50 episodes: {scores}"
