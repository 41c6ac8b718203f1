"""ProMPBehavior: imitation of several demonstrations, conditioning, parameters."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from bolero_core.errors import BoleroError
from bolero_core.representation import ProMPBehavior


def demonstrations(n_demos=10, seed=0):
    """Sine-shaped 2-D demonstrations, shape (n_demos, 101, 2)."""
    rng = np.random.default_rng(seed)
    T = np.linspace(0.0, 1.0, 101)
    return np.stack([np.column_stack((a * np.sin(np.pi * T) + b * T, a * T))
                     for a, b in rng.uniform(0.5, 1.5, (n_demos, 2))])


def test_imitation_from_several_demonstrations():
    demos = demonstrations()
    beh = ProMPBehavior(n_features=20)
    beh.init(4, 4)
    beh.imitate(demos.transpose(2, 1, 0))  # BOLeRo's layout (n_task_dims, n_steps, n_demos)
    Y, Yd, cov = beh.trajectory()
    assert Y.shape == (101, 2) and cov.shape == (101, 4, 4)
    assert np.abs(Y - demos.mean(axis=0)).max() < 0.02
    # the spread of the demonstrations at the end is learnt
    assert_allclose(np.sqrt(np.diag(cov[-1])[:2]), demos[:, -1].std(axis=0), rtol=0.05)
    # velocities are time derivatives of the positions (m/s)
    assert np.abs(np.gradient(Y[:, 1], 0.01) - Yd[:, 1])[5:-5].max() < 0.05


def test_conditioning_on_goal_matches_movement_primitives():
    beh = ProMPBehavior(n_features=20)
    beh.init(4, 4)
    beh.imitate(demonstrations().transpose(2, 1, 0))
    goal = np.array([1.8, 0.9])
    beh.set_meta_parameters(["g"], [goal])
    Y, _, cov = beh.trajectory()
    assert_allclose(Y[-1], goal, atol=1e-4)
    assert np.all(np.sqrt(np.diag(cov[-1])[:2]) < 2e-3)
    mean, weight_cov = beh.conditioned_distribution()
    reference = beh.promp_.condition_position(goal, y_cov=1e-6 * np.eye(2), t=1.0, t_max=1.0)
    assert_allclose(mean, reference.weight_mean, atol=1e-9)
    assert_allclose(weight_cov, reference.weight_cov, atol=1e-9)


def test_conditioning_on_start_goal_and_goal_velocity():
    beh = ProMPBehavior(n_features=20)
    beh.init(2, 2)
    beh.set_meta_parameters(["x0", "g", "gd"], [[0.5], [2.0], [1.0]])
    Y, Yd, _ = beh.trajectory()
    assert_allclose([Y[0, 0], Y[-1, 0], Yd[-1, 0]], [0.5, 2.0, 1.0], atol=1e-3)


def test_steps_output_mean_and_covariance():
    beh = ProMPBehavior(n_features=10, use_covar=True)
    beh.init(4, 4 + 16)
    beh.set_meta_parameters(["x0"], [[0.2, -0.1]])
    beh.set_inputs(np.zeros(4))
    with pytest.raises(BoleroError, match="weights are not set"):
        beh.step()  # as BOLeRo: no movement before the weights are given
    beh.set_params(beh.get_params())
    Y, Yd, cov = beh.trajectory()
    outputs = np.zeros(20)
    rows = []
    while beh.can_step():
        beh.set_inputs(np.zeros(4))
        beh.step()
        beh.get_outputs(outputs)
        rows.append(outputs.copy())
    rows = np.asarray(rows)
    assert len(rows) == 101
    assert_allclose(rows[:, :2], Y)
    assert_allclose(rows[:, 2:4], Yd)
    assert_allclose(rows[:, 4:].reshape(-1, 4, 4), cov)
    with pytest.raises(BoleroError, match="outputs"):
        ProMPBehavior(use_covar=True).init(4, 4)


@pytest.mark.parametrize("learn_covariance", [False, True])
def test_parameters_round_trip(learn_covariance):
    beh = ProMPBehavior(n_features=5, learn_covariance=learn_covariance)
    beh.init(4, 4)
    n_w = 10
    assert beh.get_n_params() == (n_w + n_w * (n_w + 1) // 2 if learn_covariance else n_w)
    params = beh.get_params() + np.random.default_rng(0).uniform(0.1, 0.5, beh.get_n_params())
    beh.set_params(params)
    assert_allclose(beh.get_params(), params, atol=1e-9)
    # any parameter vector gives a valid (positive semi-definite) covariance
    assert np.linalg.eigvalsh(beh.promp_.weight_cov).min() >= -1e-12


def test_save_load_and_pickle(tmp_path):
    beh = ProMPBehavior(n_features=10)
    beh.init(4, 4)
    beh.imitate(demonstrations(5).transpose(2, 1, 0))
    beh.set_meta_parameters(["g"], [[1.0, 1.0]])
    beh.save(tmp_path / "promp.yaml")
    loaded = ProMPBehavior.load(tmp_path / "promp.yaml")
    for a, b in zip(beh.trajectory(), loaded.trajectory(), strict=True):
        assert_allclose(a, b, atol=1e-12)
    copy = pickle.loads(pickle.dumps(beh))
    assert_array_equal(copy.trajectory()[0], beh.trajectory()[0])
    samples = beh.sample_trajectories(4, random_state=0)
    assert samples.shape == (4, 101, 2)
    assert_array_equal(samples, beh.sample_trajectories(4, random_state=0))
