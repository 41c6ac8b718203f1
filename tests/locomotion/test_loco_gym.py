"""The Gymnasium adapter bolero/Easy4-v0."""

from __future__ import annotations

import subprocess
import sys
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.seeding import np_random

import locomotion_env as le
from locomotion_env.gym_env import DEFAULT_START_POSE_NOISE, RATE_BOUND

CFG = {"MaxTime": 1500, "EvaluationCountdown": 500}


def _episode_seed(seed: int) -> int:
    """The start-pose seed ``reset(seed=seed)`` gives the simulation."""
    return int(np_random(seed)[0].integers(2**31))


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
    # the same episode as the benchmark's, from the start pose the seed drew
    noisy = {**CFG, "StartPoseNoise": DEFAULT_START_POSE_NOISE}
    fitness, metrics = le.evaluate(lambda t, o: np.zeros(16), noisy, seed=_episode_seed(3))
    assert info["paper_fitness"] == fitness
    assert info["metrics"] == metrics.as_dict()
    assert abs(total) < 0.025  # standing still (settling from the noisy pose): little progress
    env.close()


def test_make_with_the_module_prefix_needs_no_import_first():
    # Gymnasium 1.x has no plugin entry point: "module:id" imports the module itself
    code = ("import sys, gymnasium\n"
            "from gymnasium.error import NamespaceNotFound\n"
            "try:\n"
            "    gymnasium.make('bolero/Easy4-v0')\n"
            "except NamespaceNotFound:\n"
            "    print('not registered before the import')\n"
            "assert 'locomotion_env' not in sys.modules\n"
            "env = gymnasium.make('locomotion_env:bolero/Easy4-v0', config={'MaxTime': 1500})\n"
            "print(env.spec.id, env.reset(seed=0)[0].shape)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120, cwd=Path(__file__).parent)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split("\n")[-2] == "bolero/Easy4-v0 (43,)"


def test_the_seed_of_reset_sets_the_start_pose():
    env = le.Easy4Env(config=CFG)
    assert env.config.start_pose_noise == DEFAULT_START_POSE_NOISE
    joints = slice(1, 17)
    a, b, c = (env.reset(seed=s)[0][joints] for s in (1, 1, 2))
    np.testing.assert_array_equal(a, b)
    assert 0.01 < np.abs(a - c).max() < 0.3
    want = le.load_robot(env.config).start_state(_episode_seed(1))
    np.testing.assert_array_equal(a, want[1 + env.robot.qpos_adr])
    # the config's own noise is kept; 0.0 starts every episode from the same pose
    assert le.Easy4Env(config={**CFG, "StartPoseNoise": 0.1}).config.start_pose_noise == 0.1
    still = le.Easy4Env(config=CFG, start_pose_noise=0.0)
    a, c = (still.reset(seed=s)[0] for s in (1, 2))
    np.testing.assert_array_equal(a, c)


def test_actions_are_normalised_onto_the_control_range():
    env = le.Easy4Env(config=CFG)
    assert np.all(env.action_space.low == -1.0) and np.all(env.action_space.high == 1.0)
    lo, hi = env.robot.ctrl_range.T
    np.testing.assert_allclose(env.action_to_targets(np.ones(16)), hi)
    np.testing.assert_allclose(env.action_to_targets(-np.ones(16)), lo)
    q = np.linspace(-1.0, 1.0, 16)
    np.testing.assert_allclose(env.action_to_targets(env.targets_to_action(q)), q)
    raw = le.Easy4Env(config=CFG, normalize_actions=False)
    np.testing.assert_array_equal(raw.action_space.low, lo)
    np.testing.assert_array_equal(raw.action_to_targets(q), q)


def test_normalised_actions_need_a_control_range(tmp_path):
    text = Path(le.load_robot(le.EnvConfig()).robot_path).read_text(encoding="utf-8")
    assert text.count(' ctrlrange="-3.14159 3.14159"') == 1  # the actuators' default class
    robot = tmp_path / "no_ctrlrange.xml"
    robot.write_text(text.replace(' ctrlrange="-3.14159 3.14159"', ""), encoding="utf-8")
    config = {**CFG, "RobotScene": str(robot)}
    with pytest.raises(le.LocomotionError, match="has no ctrlrange.*normalize_actions=False"):
        le.Easy4Env(config=config)
    assert np.isinf(le.Easy4Env(config=config, normalize_actions=False).action_space.high).all()


def test_observations_stay_inside_their_real_bounds():
    env = le.Easy4Env(config={"MaxTime": 3000})
    space = env.observation_space
    names = env.observation_names
    bound = dict(zip(names, zip(space.low, space.high, strict=True), strict=True))
    assert bound["time"] == (0.0, 3.0)
    assert bound["fl_knee_pos"] == tuple(env.robot.joint_range[3])
    assert bound["pitch"] == (-np.pi / 2, np.pi / 2) and bound["yaw"] == (-np.pi, np.pi)
    assert bound["fl_knee_vel"] == (-RATE_BOUND, RATE_BOUND)
    assert bound["fl_contact"] == (0.0, 1.0)
    assert np.isfinite(space.low).all() and np.isfinite(space.high).all()
    env.action_space.seed(0)
    for seed in (0, 1):
        obs, _ = env.reset(seed=seed)
        done = False
        while not done:
            assert obs in space
            obs, _, terminated, truncated, _ = env.step(env.action_space.sample())
            done = terminated or truncated
        assert obs in space


def test_walking_earns_more_reward_than_standing():
    trot = le.sine_trot().fn
    env = gymnasium.make("bolero/Easy4-v0", config={"MaxTime": 4000})
    env.reset(seed=0)
    names = env.unwrapped.action_names
    total, done, t = 0.0, False, 0.0
    while not done:
        targets = np.array([v[0] for v in _ordered(trot(np.array([t])), names)])
        _, reward, terminated, truncated, _ = env.step(env.unwrapped.targets_to_action(targets))
        total += reward
        t += 0.01
        done = terminated or truncated
    assert total > 0.05, total  # standing scores about 0 (first test)


def _ordered(targets: dict, names) -> list:
    return [targets.get(n, np.zeros(1)) for n in names]


def test_collision_terminates_with_the_penalty():
    env = le.Easy4Env(config={"MaxTime": 3000}, normalize_actions=False)
    env.reset(seed=0)
    action = np.array([-1.5 if n.endswith("hip_pitch") else 0.0 for n in env.action_names])
    terminated = truncated = False
    while not (terminated or truncated):
        _, reward, terminated, truncated, info = env.step(action)
    assert terminated and reward == -1.0 and info["metrics"]["collided"] == 1.0


@pytest.mark.parametrize("made", ["class", "gymnasium.make"])
def test_passes_the_gymnasium_env_checker_without_a_warning(made):
    from gymnasium.utils.env_checker import check_env

    env = (le.Easy4Env(config=CFG) if made == "class"
           else gymnasium.make("bolero/Easy4-v0", config=CFG).unwrapped)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # any warning of the checker fails the test
        check_env(env, skip_render_check=True)
