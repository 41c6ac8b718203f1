"""The options of the learning controller: names, BOLeRo's aliases, defaults and value rules.

One table for :class:`~bolero_core.controller.Controller`, the configuration reader and
``bolero evolve``: :func:`canonical_options` maps the names a user may write (snake_case or
the CamelCase of BOLeRo's C++ configurations, the paper's Listing 2) to the canonical ones
and checks every value (:func:`option_problem`).
"""

from __future__ import annotations

import numbers
from collections.abc import Mapping
from typing import Any

import numpy as np

from bagel.errors import did_you_mean

from .errors import ConfigError, brief

__all__ = [
    "CONTROLLER_OPTIONS",
    "CONTEXTUAL_OPTIONS",
    "CONTROLLER_ALIASES",
    "canonical_options",
    "option_problem",
]

#: Options of :class:`Controller` and their defaults (BOLeRo's names).
CONTROLLER_OPTIONS: dict[str, Any] = {
    "n_episodes": 10,
    "record_inputs": False,
    "record_outputs": False,
    "record_feedbacks": False,
    "accumulate_feedbacks": True,
    "n_episodes_before_test": None,
    "finish_after_convergence": False,
    "verbose": 0,
    "log_results": True,
    "evaluator": None,
    "seed": 0,
}

#: Options that only :class:`ContextualController` accepts.
CONTEXTUAL_OPTIONS: dict[str, Any] = {"record_contexts": False, "test_contexts": None}

#: CamelCase keys of BOLeRo's C++ configs (the paper's Listing 2) and what they mean here.
CONTROLLER_ALIASES: dict[str, str] = {
    "MaxEvaluations": "n_episodes",
    "GenerateFitnessLog": "record_feedbacks",
    "LogResults": "log_results",
    "RecordInputs": "record_inputs",
    "RecordOutputs": "record_outputs",
    "RecordFeedbacks": "record_feedbacks",
    "AccumulateFeedbacks": "accumulate_feedbacks",
    "EvaluationsBeforeTest": "n_episodes_before_test",
    "FinishAfterConvergence": "finish_after_convergence",
    "Verbose": "verbose",
    "Seed": "seed",
    "RecordContexts": "record_contexts",
    "TestContexts": "test_contexts",
}


def canonical_options(options: Mapping[str, Any], contextual: bool = False,
                      where: str = "Controller") -> dict[str, Any]:
    """Map option names (snake_case or CamelCase aliases) to the canonical names, and check
    their values (:func:`option_problem`).

    Raises
    ------
    ConfigError
        For an unknown option (with close matches), an option given twice or a bad value;
        its ``key`` is the option as written, for the caller to add file and line.
    """
    known = dict(CONTROLLER_OPTIONS)
    if contextual:
        known.update(CONTEXTUAL_OPTIONS)
    out: dict[str, Any] = {}
    written: dict[str, str] = {}
    for key, value in options.items():
        name = CONTROLLER_ALIASES.get(key, key)
        if name not in known:
            candidates = list(known) + [a for a, n in CONTROLLER_ALIASES.items() if n in known]
            raise ConfigError(f"{where}: unknown key {brief(key)}"
                              f"{did_you_mean(str(key), candidates)}", key=str(key))
        if name in out:
            raise ConfigError(f"{where}: {key!r} sets {name!r} a second time (also "
                              f"{written[name]!r})", key=key)
        problem = option_problem(name, value)
        if problem:
            raise ConfigError(f"{where}: {key}: {problem}", key=key)
        out[name] = value
        written[name] = key
    return out


_FLAGS = ("record_inputs", "record_outputs", "record_feedbacks", "accumulate_feedbacks",
          "finish_after_convergence", "log_results", "record_contexts")


def _is_int(value: Any) -> bool:
    return isinstance(value, numbers.Integral) and not isinstance(value, bool | np.bool_)


def option_problem(name: str, value: Any) -> str | None:
    """What is wrong with ``value`` for the controller option ``name``, or None.

    ``n_episodes`` is a positive integer, ``n_episodes_before_test`` one or null, ``seed``
    and ``verbose`` non-negative integers, the ``record_*``/``*_feedbacks``/``log_results``/
    ``finish_after_convergence`` options true or false, ``evaluator`` a callable (Python only).
    """
    if name == "n_episodes" or (name == "n_episodes_before_test" and value is not None):
        if not _is_int(value) or value < 1:
            return f"expected a positive integer, got {brief(value)}"
    elif name in ("seed", "verbose"):
        if not (_is_int(value) or (name == "verbose" and isinstance(value, bool))) or value < 0:
            return f"expected a non-negative integer, got {brief(value)}"
    elif name in _FLAGS:
        if not isinstance(value, bool | np.bool_):
            return f"expected true or false, got {brief(value)}"
    elif name == "evaluator" and value is not None and not callable(value):
        return ("expected an evaluator factory (a callable, given from Python; bolero run "
                f"--workers N sets one), got {brief(value)}")
    return None
