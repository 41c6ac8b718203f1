"""Behaviours that match BOLeRo's (issue 18): seeds, empty searches, bounds, exception types."""

from __future__ import annotations

import sys
import types

import numpy as np
import pytest
from numpy.testing import assert_array_equal

from bolero_core.behavior_search import BlackBoxSearch, JustOptimizer
from bolero_core.environment import ObjectiveFunction
from bolero_core.optimizer import (
    CMAESOptimizer,
    IPOPCMAESOptimizer,
    NoOptimizer,
    RandomOptimizer,
    SkOptOptimizer,
)
from bolero_core.optimizer.validation import check_bounds, check_context, check_feedback
from bolero_core.representation import (
    BlackBoxBehavior,
    ConstantBehavior,
    DummyBehavior,
    HierarchicalBehaviorTemplate,
    LinearGaussianPolicy,
    RandomBehavior,
)
from bolero_core.representation.validation import check_random_state


def test_a_random_state_is_accepted_and_shares_its_stream():
    legacy = np.random.RandomState(3)
    rng = check_random_state(legacy)
    assert isinstance(rng, np.random.Generator)
    before = legacy.get_state()[1].copy()
    rng.random()
    assert not np.array_equal(before, legacy.get_state()[1])  # one stream, two views
    # the same RandomState seed gives the same run
    runs = []
    for _ in range(2):
        env = ObjectiveFunction("Sphere", n_params=2, random_state=np.random.RandomState(0))
        env.init()
        policy = LinearGaussianPolicy(1, 2, random_state=np.random.RandomState(1))
        runs.append((env.objective.x_opt.copy(), policy(np.ones(2))))
    assert_array_equal(runs[0][0], runs[1][0])
    assert_array_equal(runs[0][1], runs[1][1])
    with pytest.raises(ValueError, match="RandomState"):
        check_random_state("seed")


def test_a_search_without_parameters_runs_with_the_baseline_optimizers():
    for optimizer in (NoOptimizer(), RandomOptimizer(random_state=0)):
        search = BlackBoxSearch(ConstantBehavior(outputs=[1.0, 2.0]), optimizer)
        search.init(3, 2)
        behavior = search.get_next_behavior()
        outputs = np.empty(2)
        behavior.step()
        behavior.get_outputs(outputs)
        assert_array_equal(outputs, [1.0, 2.0])
        search.set_evaluation_feedback(np.array([0.5]))
        assert search.get_best_behavior().get_params().shape == (0,)
    # an optimizer with a search distribution still says it needs a parameter
    with pytest.raises(ValueError, match="must be positive"):
        CMAESOptimizer().init(0)


def test_one_pair_of_bounds_holds_for_every_parameter():
    assert_array_equal(check_bounds([[-5, 5]], 3), [[-5, 5]] * 3)
    assert_array_equal(check_bounds([-1, 2], 2), [[-1, 2]] * 2)
    with pytest.raises(ValueError, match="shape"):
        check_bounds([[-1, 1], [-2, 2]], 3)
    opt = IPOPCMAESOptimizer(np.zeros(2), bounds=np.array([[-0.5, 0.5]]), random_state=0)
    opt.init(2)
    x = np.empty(2)
    for _ in range(30):
        opt.get_next_parameters(x)
        assert np.all(np.abs(x) <= 0.5)
        opt.set_evaluation_feedback([-np.sum((x - 3.0) ** 2)])


def test_a_component_of_the_wrong_kind_is_a_type_error():
    with pytest.raises(TypeError, match="expects instance of Optimizer"):
        BlackBoxSearch(ConstantBehavior(), object()).init(0, 1)
    with pytest.raises(TypeError, match="expects instance of BlackBoxBehavior"):
        BlackBoxSearch(object(), NoOptimizer()).init(0, 1)
    with pytest.raises(ValueError, match="must be of type 'BlackBoxBehavior'"):
        HierarchicalBehaviorTemplate(lambda s, explore=False: s, object())


@pytest.mark.parametrize("behavior", [ConstantBehavior(), RandomBehavior(random_state=0),
                                      DummyBehavior(initial_params=[1.0])])
def test_behaviours_without_meta_parameters_say_it_is_not_implemented(behavior):
    behavior.init(0, 1)
    behavior.set_meta_parameters([], [])  # nothing to set is fine
    with pytest.raises(NotImplementedError, match="does not accept any meta parameters"):
        behavior.set_meta_parameters(["key"], [0.0])


def test_just_optimizer_starts_a_dummy_behaviour_without_parameters():
    search = JustOptimizer(NoOptimizer())
    search.init(0, 2)
    assert_array_equal(search.get_next_behavior().get_params(), [0.0, 0.0])
    assert isinstance(search.behavior, BlackBoxBehavior)


def test_feedback_checks_can_be_switched_off_one_by_one():
    assert np.isinf(check_feedback([0.0, np.inf], check_inf=False))
    assert np.isnan(check_feedback([0.0, np.nan], check_nan=False))
    with pytest.raises(ValueError, match="inf"):
        check_feedback([0.0, np.inf], check_nan=False)
    with pytest.raises(ValueError, match="NaN"):
        check_feedback([np.nan], check_inf=False)
    assert_array_equal(check_feedback([1, 2], compute_sum=False), [1.0, 2.0])


def test_a_context_of_any_length_unless_one_is_required():
    assert_array_equal(check_context([0, 1, 2]), [0.0, 1.0, 2.0])
    assert isinstance(check_context((1,)), np.ndarray)
    with pytest.raises(ValueError, match="None"):
        check_context(None)
    with pytest.raises(ValueError, match=r"shape \(2,\)"):
        check_context([0, 1, 2], 2)


def test_skopt_rejects_an_unknown_surrogate_at_construction():
    with pytest.raises(ValueError, match="base_estimator parameter"):
        SkOptOptimizer(base_estimator="unknown")
    SkOptOptimizer(base_estimator="gbrt")  # skopt's names are case-insensitive


class _FakeSkoptOptimizer:
    """Proposes fixed points and records what it is told (stands in for skopt.Optimizer)."""

    points = [[0.5, 0.5], [0.0, 0.0], [1.0, 1.0]]

    def __init__(self, dimensions, **kwargs):
        self.told, self.i, self.kwargs = [], 0, kwargs

    def ask(self):
        point = self.points[self.i % len(self.points)]
        self.i += 1
        return list(point)

    def tell(self, x, y):
        self.told.append((list(x), y))


@pytest.mark.parametrize("maximize", [True, False])
def test_skopt_best_fitness_is_reported_in_the_callers_sign(monkeypatch, maximize):
    monkeypatch.setitem(sys.modules, "skopt", types.SimpleNamespace(Optimizer=_FakeSkoptOptimizer))
    opt = SkOptOptimizer(dimensions=[(-1.0, 1.0)] * 2, maximize=maximize, random_state=0)
    opt.init(2)
    x = np.empty(2)
    sign = 1.0 if maximize else -1.0
    for _ in range(3):
        opt.get_next_parameters(x)
        opt.set_evaluation_feedback([sign * -np.linalg.norm(x - 0.5)])
    assert opt.get_best_fitness() == 0.0
    assert_array_equal(opt.get_best_parameters(), [0.5, 0.5])
    # skopt minimises: it is told the cost in both cases
    assert [y for _, y in opt.opt_.told] == pytest.approx([0.0, np.sqrt(0.5), np.sqrt(0.5)])


def test_dmp_sequence_shows_its_resolved_sizes_and_subgoals():
    from bolero_core.representation import DMPSequence

    seq = DMPSequence(3, None, 0.01, None, [[0.0], [0.5], [1.0], [2.0]],
                      learn_goal_velocities=True)
    seq.init(3, 3)
    assert_array_equal(seq.execution_times, [1.0, 1.0, 1.0])
    assert_array_equal(seq.n_features, [50, 50, 50])
    assert seq.n_weights == 150 and len(seq.weights) == 3
    assert seq.get_n_params() == 150 + 2 + 4
    seq.set_subgoal(2, [0.7])
    assert_array_equal(seq.get_subgoal(2), [0.7])
    assert_array_equal(seq.get_params()[151:152], [0.7])  # the tuned subgoal is that one
    seq.set_subgoal_velocity(-1, [0.3])
    assert_array_equal(seq.get_subgoal_velocity(3), [0.3])
    with pytest.raises(ValueError, match="subgoal index 4 out of range"):
        seq.get_subgoal(4)
    with pytest.raises(ValueError, match="Input and output dimensions"):
        DMPSequence(2).init(3, 4)


def test_skopt_gets_an_int_seed_as_it_is(monkeypatch):
    monkeypatch.setitem(sys.modules, "skopt", types.SimpleNamespace(Optimizer=_FakeSkoptOptimizer))
    opt = SkOptOptimizer(random_state=7)
    opt.init(2)
    assert opt.opt_.kwargs["random_state"] == 7  # skopt's own stream, as BOLeRo's wrapper
    opt = SkOptOptimizer(random_state=np.random.default_rng(0))
    opt.init(2)
    assert isinstance(opt.opt_.kwargs["random_state"], int)


def test_cartesian_dmp_defaults_layout_and_config_as_bolero(tmp_path):
    from bolero_core.representation import CartesianDMPBehavior

    beh = CartesianDMPBehavior(n_features=5)
    beh.init(7, 7)
    assert_array_equal(beh.q0, [0.0, 1.0, 0.0, 0.0])  # BOLeRo's default orientation
    assert_array_equal(beh.trajectory()[-1], [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="Number of outputs must be 7"):
        CartesianDMPBehavior().init(7, 6)
    # BOLeRo's (7, n_steps) demonstration layout and (n_steps, 7) give the same weights
    poses = np.tile([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0], (101, 1))
    poses[:, 0] = np.linspace(0.0, 1.0, 101) ** 2
    beh.imitate(poses.T)
    bolero_layout = beh.get_params()
    beh.imitate(poses)
    assert_array_equal(beh.get_params(), bolero_layout)
    beh.set_meta_parameters(["x0", "g", "execution_time"], [[1.0, 2.0, 3.0], [0.0, 0.0, 1.0], 0.5])
    beh.save_config(tmp_path / "config.yaml")
    other = CartesianDMPBehavior(n_features=5)
    other.init(7, 7)
    other.load_config(tmp_path / "config.yaml")
    assert other.execution_time == 0.5
    assert_array_equal(other.x0, [1.0, 2.0, 3.0])
    assert_array_equal(other.qg, [1.0, 0.0, 0.0, 0.0])


def test_messages_carry_bolero_key_phrases():
    from bolero_core.environment import Catapult
    from bolero_core.representation import DMPBehavior

    with pytest.raises(ValueError, match="Input and output dimensions must match"):
        DMPBehavior().init(3, 6)
    beh = DMPBehavior()
    beh.init(3, 3)
    with pytest.raises(ValueError, match="Meta parameter 'unknown' is not allowed"):
        beh.set_meta_parameters(["unknown"], [None])
    env = Catapult(segments=[(0, 0), (5, 0)], context_interval=(0, 10), random_state=0)
    env.init()
    env.reset()
    env.set_inputs(np.array([10.0, np.deg2rad(45)]))
    with pytest.raises(ValueError, match="Could not intersect trajectory and surface"):
        env.step_action()


def test_search_results_are_named_after_the_search(tmp_path):
    search = BlackBoxSearch(ConstantBehavior(), NoOptimizer())
    search.init(2, 2)
    search.write_results(tmp_path)
    assert [p.name for p in tmp_path.iterdir()] == ["BlackBoxSearch.pickle"]  # as BOLeRo
    assert search.get_behavior_from_results(tmp_path).get_n_params() == 0
