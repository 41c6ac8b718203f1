"""BBOB benchmark functions, the contextual functions and their environments."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from bolero_core.environment.bbob import FUNCTIONS, t_asy, t_osc
from bolero_core.environment.contextual_objective_functions import (
    CONTEXTUAL_FUNCTIONS,
    ContextualObjectiveFunction,
    LinearContextualSphere,
)
from bolero_core.environment.objective_functions import ObjectiveFunction
from bolero_core.environment.set_context import SetContext
from bolero_core.errors import ConfigError


@pytest.mark.parametrize("name", sorted(FUNCTIONS))
@pytest.mark.parametrize("n_dims", [2, 5, 10])
def test_maximum_is_at_x_opt(name, n_dims):
    f = FUNCTIONS[name](0, n_dims)
    assert f.feedback(f.x_opt) == pytest.approx(f.f_opt, abs=1e-8)
    rng = np.random.default_rng(1)
    for scale in (1e-3, 0.1, 1.0):
        for _ in range(10):
            x = f.x_opt + scale * rng.standard_normal(n_dims)
            assert f.feedback(x) <= f.f_opt + 1e-9


@pytest.mark.parametrize("name", sorted(FUNCTIONS))
def test_instances_are_seeded(name):
    a, b, c = FUNCTIONS[name](3, 4), FUNCTIONS[name](3, 4), FUNCTIONS[name](4, 4)
    x = np.linspace(-1, 1, 4)
    assert a.feedback(x) == b.feedback(x)
    np.testing.assert_array_equal(a.x_opt, b.x_opt)
    assert a.f_opt != c.f_opt or not np.array_equal(a.x_opt, c.x_opt)
    assert np.all(np.abs(a.x_opt) <= 5.0)
    assert -1000.0 <= a.f_opt <= 1000.0


# BBOB ids of functions whose instance is only x_opt (and a rotation R for 10, 11, 14)
REFERENCE = {1: "Sphere", 2: "Ellipsoidal", 3: "Rastrigin", 4: "BuecheRastrigin",
             5: "LinearSlope", 8: "Rosenbrock", 10: "EllipsoidalRotated", 11: "Discus",
             12: "BentCigar", 14: "DifferentPowers"}


@pytest.mark.parametrize("fid", sorted(REFERENCE))
def test_matches_pycma_bbob_reference(fid):
    """Same instance data as the BBOB team's Python code (shipped with pycma) gives the same values."""
    bbob = pytest.importorskip("cma.bbobbenchmarks")
    n_dims = 6
    ref = getattr(bbob, f"F{fid}")(iinstance=2)
    ref(np.zeros(n_dims))  # draws its instance
    mine = FUNCTIONS[REFERENCE[fid]](0, n_dims)
    mine.x_opt = np.array(ref.xopt, dtype=float)
    mine.f_opt = -float(ref.fopt)
    if hasattr(mine, "R"):
        mine.R = np.asarray(ref.rotation).T  # pycma multiplies row vectors from the left
    if hasattr(mine, "slopes"):
        mine.slopes = np.sign(mine.x_opt) * 10.0 ** np.linspace(0, 1, n_dims)
    rng = np.random.default_rng(0)
    for x in rng.uniform(-6.0, 6.0, (30, n_dims)):
        expected = -float(ref(x))
        assert mine.feedback(x) == pytest.approx(expected, rel=1e-12, abs=1e-9)


def test_transformations():
    x = np.array([-2.0, 0.0, 0.5, 3.0])
    np.testing.assert_array_equal(np.sign(t_osc(x)), np.sign(x))
    assert t_osc(np.array([1.0]))[0] == pytest.approx(1.0)
    np.testing.assert_array_equal(t_asy(np.array([-1.0, -2.0]), 0.5), [-1.0, -2.0])


def test_objective_function_environment_protocol():
    env = ObjectiveFunction("Rosenbrock", n_params=3, random_state=0)
    env.init()
    assert (env.get_num_inputs(), env.get_num_outputs()) == (3, 0)
    env.reset()
    assert not env.is_evaluation_done()
    env.get_outputs(np.empty(0))
    env.set_inputs(env.objective.x_opt)
    env.step_action()
    assert env.is_evaluation_done()
    assert env.get_feedback()[0] == pytest.approx(env.get_maximum_feedback())
    assert not env.is_behavior_learning_done()


def test_unknown_function_suggests_name():
    with pytest.raises(ConfigError, match="did you mean 'Rosenbrock'"):
        ObjectiveFunction("Rosenbrok").init()


@pytest.mark.parametrize("name", sorted(CONTEXTUAL_FUNCTIONS))
def test_contextual_functions_maximum(name):
    f = CONTEXTUAL_FUNCTIONS[name](0, 3, 2)
    rng = np.random.default_rng(0)
    for s in rng.uniform(-5, 5, (5, 2)):
        x_opt = f.x_opt(s)
        assert f.feedback(x_opt, s) == pytest.approx(f.f_opt(s), abs=1e-8)
        assert np.all(np.abs(x_opt) < 5.0)
        assert f.feedback(x_opt + 0.1, s) < f.f_opt(s)


def test_linear_contextual_sphere_is_linear_in_context():
    f = LinearContextualSphere(0, 2, 2)
    x = np.zeros(2)
    s1, s2 = np.array([1.0, 0.0]), np.array([0.0, 1.0])
    base = f.feedback(x, np.zeros(2))
    assert f.feedback(x, s1) - base == pytest.approx(f.w[0])
    assert f.feedback(x, s2) - base == pytest.approx(f.w[1])


def test_contextual_environment_and_set_context():
    env = ContextualObjectiveFunction("QuadraticContextualSphere", n_params=2,
                                      n_context_dims=1, random_state=0)
    env.init()
    drawn = env.request_context(None)
    assert drawn.shape == (1,) and -5 <= drawn[0] <= 5
    np.testing.assert_array_equal(env.request_context([0.5]), [0.5])
    fixed = SetContext(ContextualObjectiveFunction("QuadraticContextualSphere", n_params=2,
                                                   n_context_dims=1, random_state=0), [0.5])
    fixed.init()
    fixed.reset()
    x_opt = fixed.contextual_environment.objective.x_opt([0.5])
    fixed.set_inputs(x_opt)
    fixed.step_action()
    assert fixed.get_feedback()[0] == pytest.approx(fixed.get_maximum_feedback())


def test_no_matplotlib_or_pycma_at_import():
    code = ("import sys, bolero_core.environment.objective_functions, "
            "bolero_core.environment.contextual_objective_functions, "
            "bolero_core.environment.set_context, bolero_core.optimizer; "
            "print(sorted(m for m in ('matplotlib', 'cma') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
