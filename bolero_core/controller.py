"""The learning controller: runs episodes of an environment with a behaviour search.

:class:`Controller` connects an :class:`~bolero_core.environment.Environment` and a
:class:`~bolero_core.behavior_search.BehaviorSearch`: per episode it gets a
behaviour, steps it in the environment and reports the feedback (rewards,
maximised). :class:`ContextualController` does the same with a contextual
environment and search, negotiating the context of every episode.

Batch evaluation: a behaviour search that also has ``get_next_behavior_batch()``
and ``set_evaluation_feedback_batch(feedbacks)`` offers whole batches; the
controller then evaluates a batch with an :class:`~bolero_core.evaluation.Evaluator`
(``evaluator`` option; in process by default) through a picklable
:class:`EpisodeTask` instead of stepping the behaviours one by one.
"""

from __future__ import annotations

import sys
import warnings
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from .behavior_search.base import BehaviorSearch, ContextualBehaviorSearch
from .controller_options import (  # the option table; re-exported here, where BOLeRo has it
    CONTEXTUAL_OPTIONS,
    CONTROLLER_ALIASES,
    CONTROLLER_OPTIONS,
    canonical_options,
    option_problem,
)
from .environment.base import ContextualEnvironment, Environment
from .errors import ConfigError
from .evaluation import EvaluationResult, Evaluator, InProcessEvaluator
from .optimizer.validation import check_feedback
from .representation.base import Behavior

__all__ = [
    "Controller",
    "ContextualController",
    "EpisodeTask",
    "run_episode",
    "CONTROLLER_OPTIONS",
    "CONTROLLER_ALIASES",
    "canonical_options",
    "option_problem",
]

def _offer_input_names(receiver: Any, environment: Environment) -> None:
    """Tell a behaviour search (or behaviour) the names of the environment's outputs, when
    the environment names them (``observation_names``) and the receiver can use them
    (``set_input_names``): a graph then reads its inputs by name, not by position."""
    names = getattr(environment, "observation_names", None)
    offer = getattr(receiver, "set_input_names", None)
    if names is not None and callable(offer):
        offer(list(names))


def run_episode(environment: Environment, behavior: Behavior, meta_parameter_keys=(),
                meta_parameters=(), record_inputs: list | None = None,
                record_outputs: list | None = None) -> np.ndarray:
    """Step ``behavior`` in ``environment`` for one episode and return its feedback.

    Parameters
    ----------
    environment : Environment
        An initialised environment.
    behavior : Behavior
        An initialised behaviour.
    meta_parameter_keys, meta_parameters : sequence
        Meta-parameters given to the behaviour first.
    record_inputs, record_outputs : list, optional
        The environment's inputs (actions) and outputs (observations) of every
        step are appended to these lists.

    Returns
    -------
    feedbacks : array, shape (n_feedbacks,)
        The environment's rewards of the episode.
    """
    behavior.set_meta_parameters(list(meta_parameter_keys), list(meta_parameters))
    environment.reset()
    actions = np.zeros(environment.get_num_inputs())
    observations = np.zeros(environment.get_num_outputs())
    environment.get_outputs(observations)
    while not environment.is_evaluation_done():
        behavior.set_inputs(observations)
        if behavior.can_step():
            behavior.step()
            behavior.get_outputs(actions)
        environment.set_inputs(actions)
        environment.step_action()
        environment.get_outputs(observations)
        if record_inputs is not None:
            record_inputs.append(actions.copy())
        if record_outputs is not None:
            record_outputs.append(observations.copy())
    return np.atleast_1d(np.asarray(environment.get_feedback(), dtype=float))


class EpisodeTask:
    """Evaluation task ``task(behavior, seed) -> EvaluationResult`` for an :class:`Evaluator`.

    Runs one episode of the behaviour in its (initialised) environment. In other
    processes the environment is a pickled copy. Before the episode the seed is
    handed to ``environment.seed_episode(seed)`` when the environment has that
    method, so stochastic environments give the same result on any back-end.
    The fitness is minus the summed rewards; ``metrics`` holds every reward as
    ``feedback_<i>``.
    """

    def __init__(self, environment: Environment, meta_parameter_keys=(), meta_parameters=()):
        self.environment = environment
        self.meta_parameter_keys = list(meta_parameter_keys)
        self.meta_parameters = list(meta_parameters)

    def __call__(self, behavior: Behavior, seed: int) -> EvaluationResult:
        seed_episode = getattr(self.environment, "seed_episode", None)
        if callable(seed_episode):
            seed_episode(int(seed))
        feedbacks = run_episode(self.environment, behavior, self.meta_parameter_keys,
                                self.meta_parameters)
        total = float(np.sum(feedbacks))
        if not np.isfinite(total):
            return EvaluationResult(fitness=np.inf, failed=True, error="non-finite feedback")
        metrics = {f"feedback_{i}": float(f) for i, f in enumerate(feedbacks)}
        return EvaluationResult(fitness=-total, metrics=metrics)


def _feedbacks_of(result: EvaluationResult) -> np.ndarray:
    keys = sorted((k for k in result.metrics if k.startswith("feedback_")),
                  key=lambda k: int(k.split("_", 1)[1]))
    if keys and not result.failed:
        return np.array([result.metrics[k] for k in keys])
    return np.array([result.reward])


class Controller:
    """Runs learning episodes of an environment with a behaviour search (BOLeRo's Controller).

    Parameters
    ----------
    config : mapping, optional
        A configuration with the sections ``Environment``, ``BehaviorSearch``
        and ``Controller`` (see :mod:`bolero_core.config`); sections may hold
        built objects or ``type:`` specifications.
    environment : Environment, optional
        Overrides the config's ``Environment``.
    behavior_search : BehaviorSearch, optional
        Overrides the config's ``BehaviorSearch``. Without one, only
        :meth:`episode_with` can run.
    **options
        Override the config's ``Controller`` section; BOLeRo's names or the
        CamelCase aliases of :data:`CONTROLLER_ALIASES` (``MaxEvaluations``, ...):

        n_episodes : int (default 10)
            Episodes that :meth:`learn` runs.
        record_inputs, record_outputs, record_feedbacks : bool (default False)
            Keep every step's environment inputs (actions) and outputs
            (observations) and every episode's feedbacks in ``inputs_``,
            ``outputs_`` and ``feedbacks_``.
        accumulate_feedbacks : bool (default True)
            :meth:`learn` returns the summed feedback of each episode.
        n_episodes_before_test : int or None (default None)
            Evaluate the best behaviour every this many episodes; the regrets
            (feedback minus maximum feedback, <= 0) go to ``test_results_``.
        finish_after_convergence : bool (default False)
            Stop when the search or the environment says learning is done.
        verbose : int (default 0)
            1: one line per episode on stderr; 2: also its feedback.
        log_results : bool (default True)
            Whether ``bolero run`` stores the search's results (``LogResults``).
        evaluator : callable, optional
            ``evaluator(task) -> Evaluator`` for batches; in process by default.
        seed : int (default 0)
            Base of the per-evaluation seeds of batches.

    Attributes
    ----------
    inputs_, outputs_ : list of list of arrays
        Recorded environment inputs and outputs per episode (also as ``inputs``
        and ``outputs``, the names of the paper's Listing 1).
    feedbacks_ : list of arrays
        Recorded feedbacks per episode.
    test_results_ : list
        Regrets of the periodic tests.
    episode_cnt : int
        Number of episodes so far.
    """

    _contextual = False

    def __init__(self, config: Mapping | None = None, environment: Environment | None = None,
                 behavior_search: BehaviorSearch | None = None, **options: Any) -> None:
        config = {} if config is None else dict(config)
        if any(isinstance(v, Mapping) and "type" in v for v in config.values()):
            from .components import from_dict

            config = from_dict(config)
        if environment is None:
            environment = config.get("Environment")
        if environment is None:
            raise ConfigError("Environment specification is missing.")
        if behavior_search is None:
            behavior_search = config.get("BehaviorSearch")
        self.environment = environment
        self.behavior_search = behavior_search
        self._check()

        from_config = canonical_options(config.get("Controller") or {}, self._contextual)
        given = canonical_options(options, self._contextual, where="Controller keyword")
        for name in sorted(set(from_config) & set(given)):
            if from_config[name] != given[name]:
                warnings.warn(f"keyword argument {name}={given[name]!r} overrides {name}="
                              f"{from_config[name]!r} of the configuration", stacklevel=2)
        defaults = dict(CONTROLLER_OPTIONS)
        if self._contextual:
            defaults.update(CONTEXTUAL_OPTIONS)
        self.options = {**defaults, **from_config, **given}
        for name, value in self.options.items():
            setattr(self, name, value)
        self.n_episodes = int(self.n_episodes)
        self.verbose = int(self.verbose)

        _initialise("Environment", self.environment, self.environment.init)
        self.n_inputs = self.environment.get_num_inputs()
        self.n_outputs = self.environment.get_num_outputs()
        _initialise("BehaviorSearch", self.behavior_search, self._init_behavior_search)

        self.inputs_: list = []
        self.outputs_: list = []
        self.feedbacks_: list = []
        self.test_results_: list = []
        self.episode_cnt = 0
        self.do_test = self.n_episodes_before_test is not None
        self._evaluator: Evaluator | None = None
        self._log(1, f"initialised with {self.n_inputs} inputs and {self.n_outputs} outputs")

    # -- set up ---------------------------------------------------------------------
    def _check(self) -> None:
        if not isinstance(self.environment, Environment):
            raise TypeError("Controller requires subclass of 'Environment', got "
                            f"{type(self.environment).__name__}")
        if self.behavior_search is not None and not isinstance(self.behavior_search,
                                                               BehaviorSearch):
            raise TypeError("Controller requires subclass of 'BehaviorSearch', got "
                            f"{type(self.behavior_search).__name__}")

    def _init_behavior_search(self) -> None:
        if self.behavior_search is not None:
            _offer_input_names(self.behavior_search, self.environment)
            # the behaviour reads the environment's outputs and writes its inputs
            self.behavior_search.init(self.n_outputs, self.n_inputs)

    @property
    def inputs(self) -> list:
        """Recorded environment inputs per episode (the name of the paper's Listing 1)."""
        return self.inputs_

    @property
    def outputs(self) -> list:
        """Recorded environment outputs per episode."""
        return self.outputs_

    def _log(self, level: int, message: str) -> None:
        if self.verbose >= level:
            print(f"[Controller] {message}", file=sys.stderr)

    def _require_search(self) -> None:
        if self.behavior_search is None:
            raise ConfigError("A BehaviorSearch is required to execute an episode without "
                              "specifying a behavior.")

    # -- learning -------------------------------------------------------------------
    def learn(self, meta_parameter_keys: Sequence[str] = (), meta_parameters: Sequence = (),
              callback: Callable[[int, Any], None] | None = None):
        """Run up to ``n_episodes`` learning episodes.

        Parameters
        ----------
        meta_parameter_keys, meta_parameters : sequence
            Meta-parameters of the behaviours (e.g. a DMP's ``x0`` and ``g``).
        callback : callable, optional
            ``callback(episode_index, feedback)`` after every episode (progress).

        Returns
        -------
        feedback_history : array, shape (n_episodes,) or (n_episodes, n_feedbacks)
            Feedback of each episode (summed when ``accumulate_feedbacks``);
            shorter when learning finished early. A list when episodes have
            different numbers of feedbacks.
        """
        self._require_search()
        history: list = []
        while len(history) < self.n_episodes:
            if self._offers_batch():
                new = self.batch_episode(meta_parameter_keys, meta_parameters)
            else:
                new = [self.episode(meta_parameter_keys, meta_parameters)]
            for feedback in new:
                history.append(feedback)
                if callback is not None:
                    callback(len(history) - 1, feedback)
            if self.finish_after_convergence and self._converged():
                break
        self._log(2, "terminated: behavior_search done "
                     f"{self.behavior_search.is_behavior_learning_done()}, environment done "
                     f"{self.environment.is_behavior_learning_done()}")
        return _stack(history)

    def _converged(self) -> bool:
        return bool(self.behavior_search.is_behavior_learning_done()
                    or self.environment.is_behavior_learning_done())

    def _offers_batch(self) -> bool:
        bs = self.behavior_search
        return (callable(getattr(bs, "get_next_behavior_batch", None))
                and callable(getattr(bs, "set_evaluation_feedback_batch", None)))

    def episode(self, meta_parameter_keys: Sequence[str] = (), meta_parameters: Sequence = ()):
        """Run one learning episode and return its feedback (summed when accumulated)."""
        self._require_search()
        self._log(1, f"episode #{self.episode_cnt + 1}")
        behavior = self.behavior_search.get_next_behavior()
        feedbacks = self.episode_with(behavior, meta_parameter_keys, meta_parameters)
        self.behavior_search.set_evaluation_feedback(feedbacks)
        return self._after_episode(feedbacks, meta_parameter_keys, meta_parameters)

    def batch_episode(self, meta_parameter_keys: Sequence[str] = (),
                      meta_parameters: Sequence = ()) -> list:
        """Evaluate the search's next batch with the evaluator; feedback per episode."""
        self._require_search()
        behaviors = list(self.behavior_search.get_next_behavior_batch())
        self._log(1, f"episodes #{self.episode_cnt + 1} to #{self.episode_cnt + len(behaviors)}"
                     " (batch)")
        seeds = [int(self.seed) + self.episode_cnt + i for i in range(len(behaviors))]
        results = self._batch_evaluator(meta_parameter_keys, meta_parameters).map(behaviors,
                                                                                  seeds)
        all_feedbacks = [_feedbacks_of(r) for r in results]
        self.behavior_search.set_evaluation_feedback_batch(all_feedbacks)
        out = []
        for feedbacks in all_feedbacks:
            if self.record_feedbacks:
                self.feedbacks_.append(feedbacks)
            out.append(self._after_episode(feedbacks, meta_parameter_keys, meta_parameters))
        return out

    def _batch_evaluator(self, meta_parameter_keys, meta_parameters) -> Evaluator:
        task = EpisodeTask(self.environment, meta_parameter_keys, meta_parameters)
        if self._evaluator is not None:
            self._evaluator.task = task
            return self._evaluator
        factory = self.evaluator or InProcessEvaluator
        self._evaluator = factory(task)
        return self._evaluator

    def close(self) -> None:
        """Release the batch evaluator's workers."""
        if self._evaluator is not None:
            self._evaluator.close()
            self._evaluator = None

    def _after_episode(self, feedbacks, meta_parameter_keys, meta_parameters):
        feedbacks = check_feedback(feedbacks, compute_sum=False)
        self.episode_cnt += 1
        if self.accumulate_feedbacks:
            self._log(2, f"accumulated feedback: {np.sum(feedbacks):g}")
        else:
            self._log(2, f"feedbacks: {np.array_str(feedbacks, precision=4)}")
        if self.do_test and self.episode_cnt % int(self.n_episodes_before_test) == 0:
            self.test_results_.append(self._perform_test(meta_parameter_keys, meta_parameters))
        return float(np.sum(feedbacks)) if self.accumulate_feedbacks else feedbacks

    def episode_with(self, behavior: Behavior, meta_parameter_keys: Sequence[str] = (),
                     meta_parameters: Sequence = (), record: bool = True) -> np.ndarray:
        """Run ``behavior`` for one episode (no learning) and return its feedbacks.

        Parameters
        ----------
        behavior : Behavior
            The behaviour to execute.
        meta_parameter_keys, meta_parameters : sequence
            Its meta-parameters.
        record : bool, optional (default: True)
            Record inputs, outputs and feedbacks when the options ask for it.

        Returns
        -------
        feedbacks : array, shape (n_feedbacks,)
            The environment's rewards of the episode.
        """
        inputs = [] if record and self.record_inputs else None
        outputs = [] if record and self.record_outputs else None
        feedbacks = run_episode(self.environment, behavior, meta_parameter_keys,
                                meta_parameters, inputs, outputs)
        if inputs is not None:
            self.inputs_.append(inputs)
        if outputs is not None:
            self.outputs_.append(outputs)
        if record and self.record_feedbacks:
            self.feedbacks_.append(feedbacks)
        return feedbacks

    def _perform_test(self, meta_parameter_keys, meta_parameters) -> float:
        behavior = self.behavior_search.get_best_behavior()
        performance = float(np.sum(self.episode_with(behavior, meta_parameter_keys,
                                                     meta_parameters, record=False)))
        regret = performance - float(self.environment.get_maximum_feedback())
        self._log(1, f"test regret: {regret:g}")
        return regret


class ContextualController(Controller):
    """Controller for a contextual environment and a contextual behaviour search.

    Before each episode the search names a desired context (or none), the
    environment decides the context and the search is told. Takes the options of
    :class:`Controller` and:

    record_contexts : bool (default False)
        Keep every episode's context in ``contexts_``.
    test_contexts : array-like, shape (n_tests, n_context_dims), optional
        Contexts of the periodic tests; ``test_results_`` then holds an array of
        regrets (feedback minus maximum feedback, <= 0) per test.
    """

    _contextual = True

    def __init__(self, config: Mapping | None = None, environment=None, behavior_search=None,
                 **options: Any) -> None:
        super().__init__(config, environment, behavior_search, **options)
        self.contexts_: list[np.ndarray] = []
        if self.do_test and self.test_contexts is None:
            raise ConfigError("Controller: n_episodes_before_test needs test_contexts")

    def _check(self) -> None:
        if not isinstance(self.environment, ContextualEnvironment):
            raise TypeError("ContextualController requires contextual environment (a "
                            "ContextualEnvironment), got "
                            f"{type(self.environment).__name__}")
        if self.behavior_search is not None and not isinstance(self.behavior_search,
                                                               ContextualBehaviorSearch):
            raise TypeError("ContextualController requires contextual behavior search (a "
                            "ContextualBehaviorSearch), got "
                            f"{type(self.behavior_search).__name__}")

    def _init_behavior_search(self) -> None:
        if self.behavior_search is not None:
            _offer_input_names(self.behavior_search, self.environment)
            self.behavior_search.init(self.n_outputs, self.n_inputs,
                                      self.environment.get_num_context_dims())

    def _offers_batch(self) -> bool:
        return False  # each episode negotiates its own context

    def _negotiate_context(self) -> np.ndarray:
        context = self.behavior_search.get_desired_context()
        context = self.environment.request_context(context)
        self.behavior_search.set_context(context)
        if self.record_contexts:
            self.contexts_.append(np.array(context, dtype=float))
        return context

    def episode(self, meta_parameter_keys: Sequence[str] = (), meta_parameters: Sequence = ()):
        """Run one learning episode in a negotiated context."""
        self._require_search()
        context = self._negotiate_context()
        self._log(2, f"context: {context}")
        return super().episode(meta_parameter_keys, meta_parameters)

    def _perform_test(self, meta_parameter_keys, meta_parameters) -> np.ndarray:
        template = self.behavior_search.get_best_behavior_template()
        contexts = np.atleast_2d(np.asarray(self.test_contexts, dtype=float))
        regrets = np.empty(len(contexts))
        for i, context in enumerate(contexts):
            actual = self.environment.request_context(context)
            if not np.allclose(actual, context):
                raise ConfigError(f"could not set context: test context {context} cannot be "
                                  f"set, the environment uses {actual}")
            behavior = template.get_behavior(context)
            current = float(np.sum(self.episode_with(behavior, meta_parameter_keys,
                                                     meta_parameters, record=False)))
            regrets[i] = current - float(self.environment.get_maximum_feedback(context))
        return regrets


def _initialise(section: str, component: Any, init: Callable[[], None]) -> None:
    """Run ``init``; a ValueError becomes a ConfigError that names the section."""
    try:
        init()
    except ConfigError:
        raise
    except ValueError as exc:
        error = ConfigError(f"{section}: cannot initialise {type(component).__name__}: {exc}")
        error.section = section
        raise error from exc


def _stack(history: list):
    try:
        return np.array(history, dtype=float)
    except ValueError:  # episodes with different numbers of feedbacks
        return history
