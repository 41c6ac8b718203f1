"""Upper-level policies and context transformations."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from bolero_core.errors import BoleroError
from bolero_core.representation import (
    BoundedScalingPolicy,
    ConstantGaussianPolicy,
    ContextTransformationPolicy,
    LinearGaussianPolicy,
    Scaling,
)
from bolero_core.representation.context_transformations import (
    CONTEXT_TRANSFORMATIONS,
    affine,
    get_context_transformation,
    polynomial,
)


@pytest.mark.parametrize(("name", "n_features"),
                         [("constant", 1), ("linear", 2), ("affine", 3), ("quadratic", 6),
                          ("cubic", 10)])
def test_context_feature_counts_end_with_bias(name, n_features):
    features = CONTEXT_TRANSFORMATIONS[name](np.array([2.0, 3.0]))
    assert len(features) == n_features
    if name not in ("linear",):
        assert features[-1] == 1.0


def test_polynomial_features_are_the_monomials():
    # BOLeRo's order: by degree, then by the power of the last context dimension first
    assert_array_equal(polynomial(np.array([2.0, 3.0]), 2), [9.0, 6.0, 4.0, 3.0, 2.0, 1.0])
    assert_array_equal(affine(np.array([1.0, 2.0])), [2.0, 1.0, 1.0])
    assert_array_equal(polynomial(np.array([2.0, 3.0, 5.0]), 1), [5.0, 3.0, 2.0, 1.0])
    assert len(polynomial(np.array([2.0, 3.0]), 3)) == 10
    with pytest.raises(BoleroError, match="did you mean 'affine'"):
        get_context_transformation("afine")


@pytest.mark.parametrize("covariance", ["full", "diag"])
def test_constant_gaussian_weighted_maximum_likelihood(covariance):
    rng = np.random.default_rng(0)
    Y = rng.multivariate_normal([1.0, -2.0], [[1.0, 0.6], [0.6, 2.0]], size=5000)
    policy = ConstantGaussianPolicy(2, covariance=covariance, random_state=0)
    policy.fit(None, Y, np.ones(len(Y)))
    assert_allclose(policy.mean, [1.0, -2.0], atol=0.05)
    expected = [[1.0, 0.6], [0.6, 2.0]] if covariance == "full" else [[1.0, 0.0], [0.0, 2.0]]
    assert_allclose(policy.Sigma, expected, atol=0.1)
    # weights select samples: all weight on the positive half moves the mean
    weights = (Y[:, 0] > 1.0).astype(float)
    policy.fit(None, Y, weights)
    assert policy.mean[0] > 1.5
    assert_array_equal(policy(explore=False), policy.mean)
    assert len(policy.probabilities(Y[:3])) == 3


def test_linear_gaussian_recovers_linear_map():
    rng = np.random.default_rng(1)
    W = np.array([[1.0, -0.5, 2.0], [0.3, 0.8, -1.0]])
    S = np.column_stack((rng.uniform(1, 2, (500, 2)), np.ones(500)))
    Y = S @ W.T + 0.01 * rng.standard_normal((500, 2))
    policy = LinearGaussianPolicy(2, 3, random_state=0)
    policy.fit(S, Y, np.ones(500))
    assert_allclose(policy.W, W, atol=0.02)
    # BOLeRo's order: the covariance is about the map that drew the samples (W = 0 here),
    # so it holds the whole step; a second fit, about the learned map, gives the noise
    assert_allclose(policy.Sigma, Y.T @ Y / (500 - 1), rtol=1e-6)
    policy.fit(S, Y, np.ones(500))
    assert_allclose(np.diag(policy.Sigma), 1e-4, rtol=0.3)
    assert_allclose(policy(S[0], explore=False), W @ S[0], atol=0.01)


def test_context_transformation_policy_fits_quadratic_map():
    rng = np.random.default_rng(2)
    contexts = rng.uniform(1, 2, (300, 1))
    Y = np.column_stack((contexts[:, 0] ** 2, 1.0 - contexts[:, 0]))
    policy = ContextTransformationPolicy(LinearGaussianPolicy, 2, 1, "quadratic",
                                         random_state=0)
    assert policy.n_features == 3
    policy.fit(contexts, Y, np.ones(300))
    assert_allclose(policy(np.array([1.5]), explore=False), [2.25, -0.5], atol=1e-6)


def test_sampling_is_seeded_and_picklable():
    a = ContextTransformationPolicy(LinearGaussianPolicy, 3, 2, "affine", random_state=5)
    b = ContextTransformationPolicy(LinearGaussianPolicy, 3, 2, "affine", random_state=5)
    s = np.array([1.2, 1.7])
    assert_array_equal(a(s), b(s))
    copy = pickle.loads(pickle.dumps(a))
    assert_array_equal(copy(s), a(s))


def test_bounded_scaling_policy():
    inner = ConstantGaussianPolicy(2, mean=np.array([0.5, -10.0]), random_state=0)
    bounds = np.array([[0.0, 4.0], [-1.0, 1.0]])
    policy = BoundedScalingPolicy(inner, "auto", bounds)
    # auto scaling: standard deviation of half the range, here (2, 1)
    assert_allclose(policy(explore=False), [1.0, -1.0])  # scaled, then clipped
    samples = np.array([policy() for _ in range(200)])
    assert np.all(samples >= bounds[:, 0]) and np.all(samples <= bounds[:, 1])
    Y = np.array([[2.0, 0.5], [2.0, 0.5]])
    policy.fit(None, Y, np.ones(2))
    assert_allclose(inner.mean, [1.0, 0.5])  # fitted in the search space: [2 / 2, 0.5 / 1]
    scaling = Scaling(covariance=np.array([[2.0, 0.0], [0.0, 4.0]]))
    assert_allclose(scaling.inv_scale(scaling.scale(np.array([1.0, 1.0]))), [1.0, 1.0])
    with pytest.raises(BoleroError, match="requires boundaries"):
        BoundedScalingPolicy(inner, "auto")
