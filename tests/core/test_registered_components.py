"""Every registered component (entry-point group ``bolero.components``) constructs with
defaults, follows its protocol, gives the same result twice with the same seed and survives
pickling (DESIGN.md section 11, habit 7).

A name that does not resolve (its module does not import, its class is gone) fails its
tests; components that need constructor arguments take them from :data:`ARGUMENTS`.
"""

from __future__ import annotations

import inspect
import pickle

import numpy as np
import pytest

from bolero_core import registry
from bolero_core.behavior_search.base import BehaviorSearch, ContextualBehaviorSearch
from bolero_core.environment.base import ContextualEnvironment, Environment
from bolero_core.optimizer.base import ContextualOptimizer, Optimizer
from bolero_core.representation.base import Behavior, BlackBoxBehavior


def _contextual_objective():
    return registry.make("contextual_objective_function", random_state=0)


# name -> factory of constructor arguments (fresh objects for every construction)
ARGUMENTS = {
    "set_context": lambda: {"contextual_environment": _contextual_objective(), "context": [0.5]},
    "black_box_search": lambda: {"behavior": {"type": "linear_behavior"},
                                 "optimizer": {"type": "cmaes_optimizer", "random_state": 0}},
    "just_optimizer": lambda: {"optimizer": {"type": "cmaes_optimizer", "random_state": 0}},
    "contextual_black_box_search": lambda: {
        "behavior": {"type": "linear_behavior"},
        "optimizer": {"type": "creps_optimizer", "random_state": 0}},
    "just_contextual_optimizer": lambda: {"optimizer": {"type": "ccmaes_optimizer",
                                                        "random_state": 0}},
    "monte_carlo_rl": lambda: {"action_space": 4, "random_state": 0},
    "gymnasium_environment": lambda: {"env_name": "CartPole-v1", "seed": 0},
    "dmp_behavior": lambda: {"n_features": 5},
    "cartesian_dmp_behavior": lambda: {"n_features": 5},
    "dmp_sequence": lambda: {"n_dmps": 2, "execution_times": [0.2, 0.3], "n_features": 5},
    "promp_behavior": lambda: {"n_features": 5},
    "dummy_behavior": lambda: {"initial_params": [0.5, -0.5]},  # none until they are given
    "sabre_behavior_search": lambda: {"population_size": 3},  # compiling graphs is slow
    # the shipped CPG (the default, an empty graph, is the BOLeRo conformance case)
    "graph_behavior": lambda: {"graph": "easy4_cpg.yml"},
    "open_loop_graph_behavior": lambda: {"graph": "easy4_cpg.yml"},
}
# name -> (n_inputs, n_outputs) for behaviours with fixed sizes
BEHAVIOR_SIZES = {"dmp_behavior": (6, 6), "cartesian_dmp_behavior": (7, 7),
                  "dmp_sequence": (6, 6), "promp_behavior": (4, 4), "dummy_behavior": (0, 2),
                  "graph_behavior": (0, 16),  # the CPG has no inputs and 16 joint targets
                  "open_loop_graph_behavior": (3, 16)}  # any observations, ignored
# name -> environment (registered name, arguments) a behaviour search is run in
SEARCH_ENVIRONMENTS = {
    "monte_carlo_rl": ("gymnasium_environment", {"env_name": "FrozenLake-v1", "seed": 0,
                                                 "env_kwargs": {"is_slippery": False}}),
    "contextual_black_box_search": ("contextual_objective_function", {"random_state": 0}),
    "just_contextual_optimizer": ("contextual_objective_function", {"random_state": 0}),
    # SABRE's default graph has 16 outputs and no inputs: 16 parameters, one step
    "sabre_behavior_search": ("objective_function", {"n_params": 16, "random_state": 0}),
}
# alias -> the registered name it duplicates (the paper's Listing 2 misspelling)
ALIASES = {"sabre_behaivor_search": "sabre_behavior_search"}
# name -> episodes a behaviour search learns in the protocol (default 8)
SEARCH_EPISODES = {"sabre_behavior_search": 3}
# name -> why it does not conform yet (reported to its owner; xfail, not strict)
KNOWN_FAILURES: dict[str, str] = {}
MAX_STEPS = 60  # environment steps per protocol run (long episodes are cut)
SEED_NAMES = ("random_state", "seed")


def build(name):
    """Construct ``name`` with its arguments and a fixed seed where it takes one."""
    factory = registry.lookup(name)  # a failed lookup fails the test
    kwargs = ARGUMENTS.get(name, dict)()
    try:
        params = inspect.signature(factory).parameters
    except (TypeError, ValueError):
        params = {}
    for seed_name in SEED_NAMES:
        if seed_name in params and seed_name not in kwargs:
            kwargs[seed_name] = 0
    return factory(**kwargs)


@pytest.mark.parametrize("alias", sorted(ALIASES))
def test_an_alias_names_the_same_component_as_its_target(alias):
    # aliases are not run through the protocol twice: they must be the very same factory
    assert registry.lookup(alias) is registry.lookup(ALIASES[alias])


def run_optimizer(opt):
    opt.init(2)
    assert not opt.is_behavior_learning_done()
    params, trace = np.empty(2), []
    for _ in range(12):
        opt.get_next_parameters(params)
        assert np.all(np.isfinite(params))
        trace.append(params.copy())
        opt.set_evaluation_feedback(np.array([-float(np.sum((params - 0.5) ** 2))]))
    best = opt.get_best_parameters()
    assert best.shape == (2,) and np.all(np.isfinite(best))
    return np.array(trace)


def run_contextual_optimizer(opt):
    opt.init(1, 1)
    params, trace = np.empty(1), []
    for i in range(12):
        context = opt.get_desired_context()
        if context is None:
            context = np.array([np.sin(i)])
        opt.set_context(context)
        opt.get_next_parameters(params)
        assert np.all(np.isfinite(params))
        trace.append(params.copy())
        opt.set_evaluation_feedback(np.array([-float((params[0] - context[0]) ** 2)]))
    assert not opt.is_behavior_learning_done()
    assert np.all(np.isfinite(opt.best_policy()(np.array([0.2]))))
    return np.array(trace)


def run_environment(env):
    env.init()
    if isinstance(env, ContextualEnvironment):
        context = env.request_context(None)
        assert len(context) == env.get_num_context_dims()
    env.reset()
    observations = np.zeros(env.get_num_outputs())
    actions = np.zeros(env.get_num_inputs())
    trace = []
    for _ in range(MAX_STEPS):
        if env.is_evaluation_done():
            break
        env.get_outputs(observations)
        trace.append(observations.copy())
        env.set_inputs(actions)
        env.step_action()
    if env.is_evaluation_done():
        feedback = np.asarray(env.get_feedback(), dtype=float)
        assert feedback.ndim == 1 and np.all(np.isfinite(feedback))
        trace.append(feedback)
    return trace


def run_behavior(behavior, name):
    n_inputs, n_outputs = BEHAVIOR_SIZES.get(name, (3, 2))
    behavior.init(n_inputs, n_outputs)
    behavior.set_meta_parameters([], [])
    if isinstance(behavior, BlackBoxBehavior):  # a ProMP runs only once it has weights
        behavior.set_params(behavior.get_params())
    outputs, trace = np.zeros(n_outputs), []
    for t in range(20):
        behavior.set_inputs(np.full(n_inputs, 0.1 * t))
        if behavior.can_step():
            behavior.step()
            behavior.get_outputs(outputs)
        trace.append(outputs.copy())
    return np.array(trace)


def run_search(search, name, tmp_path):
    from bolero_core.controller import ContextualController, Controller

    env_name, env_args = SEARCH_ENVIRONMENTS.get(name, ("objective_function", {"random_state": 0}))
    env = registry.make(env_name, **env_args)
    cls = ContextualController if isinstance(search, ContextualBehaviorSearch) else Controller
    controller = cls(environment=env, behavior_search=search,
                     n_episodes=SEARCH_EPISODES.get(name, 8))
    history = controller.learn()
    if isinstance(search, ContextualBehaviorSearch):
        template = search.get_best_behavior_template()
        assert template.get_behavior(np.zeros(env.get_num_context_dims())) is not None
    else:
        assert search.get_best_behavior() is not None
    search.write_results(tmp_path)
    best = None if isinstance(search, ContextualBehaviorSearch) else search.get_best_behavior()
    expected = best.get_params().copy() if hasattr(best, "get_params") else None
    fresh = build(name)  # restoring into a new search must give the same best behaviour
    restored = fresh.get_behavior_from_results(tmp_path)
    assert restored is not None
    if expected is not None:
        np.testing.assert_array_equal(restored.get_params(), expected)
    return np.asarray(history, dtype=float)


def protocol(obj, name, tmp_path):
    if isinstance(obj, Optimizer):
        return run_optimizer(obj)
    if isinstance(obj, ContextualOptimizer):
        return run_contextual_optimizer(obj)
    if isinstance(obj, Environment):
        return run_environment(obj)
    if isinstance(obj, Behavior):
        return run_behavior(obj, name)
    if isinstance(obj, BehaviorSearch | ContextualBehaviorSearch):
        return run_search(obj, name, tmp_path)
    pytest.fail(f"{name}: {type(obj).__name__} is none of bolero_core's component kinds")


def same(a, b):
    if isinstance(a, list):
        return len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))
    return np.array_equal(a, b)


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=pytest.mark.xfail(reason=KNOWN_FAILURES[n], strict=False))
    if n in KNOWN_FAILURES else n for n in registry.registered_names() if n not in ALIASES])
def test_registered_component(name, tmp_path):
    first = protocol(build(name), name, tmp_path / "a")
    second = protocol(build(name), name, tmp_path / "b")
    assert same(first, second), f"{name}: two runs with the same seed differ"
    obj = build(name)
    protocol(obj, name, tmp_path / "c")
    clone = pickle.loads(pickle.dumps(obj))
    assert type(clone) is type(obj)
