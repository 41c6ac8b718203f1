"""LinearBehavior, ConstantBehavior, DummyBehavior, RandomBehavior, HierarchicalBehaviorTemplate."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from numpy.testing import assert_array_equal

from bolero_core.errors import BoleroError
from bolero_core.registry import make
from bolero_core.representation import (
    ConstantBehavior,
    DummyBehavior,
    HierarchicalBehaviorTemplate,
    LinearBehavior,
    LinearGaussianPolicy,
    RandomBehavior,
)


def step(behavior, inputs, n_outputs):
    outputs = np.empty(n_outputs)
    behavior.set_inputs(np.asarray(inputs, dtype=float))
    behavior.step()
    behavior.get_outputs(outputs)
    return outputs


def test_linear_behavior_is_affine():
    beh = LinearBehavior()
    beh.init(3, 2)
    assert beh.get_n_params() == 8
    W = np.arange(8.0).reshape(2, 4)
    beh.set_params(W.ravel())
    assert_array_equal(beh.get_params(), W.ravel())
    x = np.array([1.0, -2.0, 0.5])
    assert_array_equal(step(beh, x, 2), W[:, :3] @ x + W[:, 3])
    with pytest.raises(BoleroError, match="no meta-parameters"):
        beh.set_meta_parameters(["g"], [1.0])


def test_constant_behavior():
    beh = ConstantBehavior(outputs=[1.0, 2.0])
    beh.init(5, 2)
    assert beh.get_n_params() == 0
    assert_array_equal(step(beh, np.zeros(5), 2), [1.0, 2.0])
    zeros = ConstantBehavior()
    zeros.init(0, 3)
    assert_array_equal(step(zeros, [], 3), 0.0)
    with pytest.raises(BoleroError, match="shape \\(3,\\)"):
        ConstantBehavior(outputs=[1.0]).init(0, 3)


def test_dummy_behavior_outputs_its_parameters():
    beh = DummyBehavior(initial_params=[7.5, 0.7])
    beh.init(0, 2)
    assert_array_equal(beh.get_params(), [7.5, 0.7])
    beh.set_params(np.array([9.0, 0.3]))
    assert_array_equal(step(beh, [], 2), [9.0, 0.3])
    unset = DummyBehavior()
    unset.init(0, 3)
    with pytest.raises(ValueError, match="parameters have not been set"):
        unset.get_params()  # as in BOLeRo: no made-up zeros
    with pytest.raises(ValueError, match="parameters have not been set"):
        unset.get_outputs(np.empty(3))
    unset.set_params(np.array([1.0, 2.0, 3.0]))
    assert_array_equal(step(unset, [], 3), [1.0, 2.0, 3.0])


def test_random_behavior_is_seeded():
    a, b = RandomBehavior(random_state=3), RandomBehavior(random_state=3)
    a.init(0, 4)
    b.init(0, 4)
    first = [step(a, [], 4) for _ in range(3)]
    assert_array_equal(first, [step(b, [], 4) for _ in range(3)])
    assert not np.array_equal(first[0], first[1])
    copy = pickle.loads(pickle.dumps(a))
    assert_array_equal(step(copy, [], 4), step(a, [], 4))


def test_hierarchical_template_sets_parameters_per_context():
    beh = DummyBehavior()
    beh.init(0, 2)
    policy = LinearGaussianPolicy(2, 2, random_state=0)
    policy.W = np.array([[1.0, 0.5], [-1.0, 2.0]])
    template = HierarchicalBehaviorTemplate(policy, beh)
    assert_array_equal(template.get_behavior(np.array([2.0, 1.0])).get_params(), [2.5, 0.0])
    # plain functions of the context work too
    template = HierarchicalBehaviorTemplate(lambda s: 3.0 * s, beh)
    assert_array_equal(template.get_behavior(np.array([1.0, 2.0])).get_params(), [3.0, 6.0])
    with pytest.raises(BoleroError, match="BlackBoxBehavior"):
        HierarchicalBehaviorTemplate(policy, object())


@pytest.mark.parametrize("name", ["linear_behavior", "constant_behavior", "dummy_behavior",
                                  "random_behavior"])
def test_registered(name):
    beh = make(name)
    beh.init(2, 2)
    pickle.loads(pickle.dumps(beh))
