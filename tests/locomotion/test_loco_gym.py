"""The Gymnasium adapter bolero/Easy4-v0."""

from __future__ import annotations

import warnings

import gymnasium
import numpy as np

import locomotion_env as le

CFG = {"MaxTime": 1500, "EvaluationCountdown": 500}


def test_make_after_import_and_episode_info_has_the_paper_fitness():
    env = gymnasium.make("bolero/Easy4-v0", config=CFG)
    obs, info = env.reset(seed=3)
    assert obs.shape == env.observation_space.shape == (43,)
    assert env.action_space.shape == (16,)
    total, steps, done = 0.0, 0, False
    while not done:
        obs, reward, terminated, truncated, info = env.step(np.zeros(16))
        total += reward
        steps += 1
        done = terminated or truncated
    assert truncated and not terminated and steps == 150
    fitness, metrics = le.evaluate(lambda t, o: np.zeros(16), CFG)
    assert info["paper_fitness"] == fitness
    assert info["metrics"] == metrics.as_dict()
    assert abs(total) < 1e-3  # standing still: no progress, little effort
    env.close()


def test_walking_earns_more_reward_than_standing():
    trot = le.sine_trot().fn
    env = gymnasium.make("bolero/Easy4-v0", config={"MaxTime": 4000})
    env.reset(seed=0)
    total, done, t = 0.0, False, 0.0
    while not done:
        action = np.array([v[0] for v in _ordered(trot(np.array([t])), env.unwrapped.action_names)])
        _, reward, terminated, truncated, _ = env.step(action)
        total += reward
        t += 0.01
        done = terminated or truncated
    assert total > 0.03  # standing scores about 0 (first test)


def _ordered(targets: dict, names) -> list:
    return [targets.get(n, np.zeros(1)) for n in names]


def test_collision_terminates_with_the_penalty():
    env = le.Easy4Env(config={"MaxTime": 3000})
    env.reset(seed=0)
    action = np.array([-1.5 if n.endswith("hip_pitch") else 0.0 for n in env.action_names])
    terminated = truncated = False
    while not (terminated or truncated):
        _, reward, terminated, truncated, info = env.step(action)
    assert terminated and reward == -1.0 and info["metrics"]["collided"] == 1.0


def test_passes_the_gymnasium_env_checker():
    from gymnasium.utils.env_checker import check_env

    with warnings.catch_warnings():
        # advisory only: the spaces are joint angles in rad and unbounded observations
        warnings.filterwarnings("ignore", message=".*(symmetric and normalized|infinity).*")
        check_env(le.Easy4Env(config=CFG), skip_render_check=True)
