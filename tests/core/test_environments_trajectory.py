"""OptimumTrajectory and OptimumTrajectoryCurbingObstacles."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from bolero_core.environment import OptimumTrajectory, OptimumTrajectoryCurbingObstacles
from bolero_core.errors import BoleroError
from bolero_core.registry import make


def execute(env, positions, velocities=None, accelerations=None):
    """Send a state per step; return the outputs seen before each step and the feedback."""
    env.init()
    n_steps, n = positions.shape
    velocities = np.zeros_like(positions) if velocities is None else velocities
    accelerations = np.zeros_like(positions) if accelerations is None else accelerations
    outputs = np.zeros(env.get_num_outputs())
    seen = []
    for t in range(n_steps):
        env.get_outputs(outputs)
        seen.append(outputs.copy())
        env.set_inputs(np.hstack((positions[t], velocities[t], accelerations[t])))
        env.step_action()
    assert env.is_evaluation_done()
    return np.asarray(seen), env.get_feedback()


def straight_line(n_steps=101):
    s = np.linspace(0.0, 1.0, n_steps)[:, np.newaxis]
    return s * np.ones(2)


def test_executes_states_perfectly():
    env = OptimumTrajectory(x0=[0, 0], g=[1, 1])
    X = straight_line()
    V = np.full_like(X, 1.0)
    seen, rewards = execute(env, X, V)
    assert env.get_num_inputs() == env.get_num_outputs() == 6
    assert_array_equal(seen[0], np.zeros(6))
    assert_array_equal(seen[1:, :2], X[:-1])
    assert_array_equal(seen[1:, 2:4], V[:-1])
    assert len(rewards) == 101
    assert_array_equal(rewards, 0.0)  # no penalty weights
    assert env.get_maximum_feedback() == 0.0


def test_penalties():
    obstacle = np.array([0.5, 0.5])
    env = OptimumTrajectory(x0=[0, 0], g=[1, 1], obstacles=[obstacle], obstacle_dist=0.1,
                            penalty_start_dist=1.0, penalty_goal_dist=2.0, penalty_length=0.5,
                            penalty_vel=0.1, penalty_acc=0.01, penalty_obstacle=10.0)
    X = straight_line() + np.array([0.1, 0.0])  # shifted: misses start and goal by 0.1
    V = np.full_like(X, 1.0)
    A = np.full_like(X, 3.0)
    _, rewards = execute(env, X, V, A)
    length = np.sqrt(2.0)
    distance = np.linalg.norm(X - obstacle, axis=1)
    expected = (-0.5 * length - 0.1 * np.sqrt(2.0) - 0.01 * np.sqrt(18.0)
                - 10.0 * np.maximum(0.0, 1.0 - distance / 0.1))
    expected[0] -= 0.1
    expected[-1] -= 2.0 * 0.1
    assert_allclose(rewards, expected)
    assert rewards.sum() < 0


def test_hidden_accelerations_are_velocity_differences():
    env = OptimumTrajectory(hide_acc_from_interface=True, penalty_acc=1.0)
    assert env.get_num_inputs() == env.get_num_outputs() == 4
    X = straight_line()
    V = np.outer(np.arange(101.0), [1.0, 0.0])
    env.init()
    for t in range(101):
        env.set_inputs(np.hstack((X[t], V[t])))
        env.step_action()
    assert_allclose(env.get_feedback()[1:], -1.0)
    assert env.get_feedback()[0] == 0.0


def test_bad_obstacles_and_finished_episode():
    with pytest.raises(BoleroError, match="n_obstacles, 2"):
        OptimumTrajectory(obstacles=[[1.0, 2.0, 3.0]])
    env = OptimumTrajectory(execution_time=0.02, dt=0.01)
    execute(env, straight_line(3))
    with pytest.raises(BoleroError, match="episode is over"):
        env.step_action()


def test_curbing_obstacles_slow_the_movement():
    X = straight_line()
    free = OptimumTrajectoryCurbingObstacles(obstacles=None)
    curbed = OptimumTrajectoryCurbingObstacles(obstacles=[[0.5, 0.5]], curbing_obstacles=0.5)
    execute(free, X)
    execute(curbed, X)
    assert_allclose(free.X, X)
    lag = (X - curbed.X) @ np.array([1.0, 1.0]) / np.sqrt(2.0)
    assert lag.max() > 0.005  # inside the obstacle it falls behind the desired state
    assert lag.min() > -1e-12 and lag[-1] == 0.0  # never ahead; free again after it
    stopped = OptimumTrajectoryCurbingObstacles(obstacles=[[0.5, 0.5]], curbing_obstacles=1.0)
    execute(stopped, X)
    inside = np.argmax(np.linalg.norm(stopped.X - 0.5, axis=1) < 0.1)
    assert_allclose(stopped.X[inside:], np.tile(stopped.X[inside], (101 - inside, 1)))  # it stays


def test_registered_and_picklable():
    env = make("optimum_trajectory", obstacles=[[0.5, 0.5]], penalty_obstacle=1.0)
    env.init()
    copy = pickle.loads(pickle.dumps(env))
    assert copy.get_num_obstacles() == 1
    make("optimum_trajectory_curbing_obstacles").init()
