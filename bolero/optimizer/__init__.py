"""BOLeRo's ``bolero.optimizer``: the optimizers of :mod:`bolero_core.optimizer`."""

import importlib.util

from bolero_core.optimizer import (
    ACMESOptimizer,
    BIPOPCMAESOptimizer,
    CCMAESOptimizer,
    CEMOptimizer,
    CMAESOptimizer,
    ContextualOptimizer,
    CREPSOptimizer,
    IPOPCMAESOptimizer,
    NoOptimizer,
    Optimizer,
    RandomOptimizer,
    REPSOptimizer,
    RestartCMAESOptimizer,
    SkOptOptimizer,
    XNESOptimizer,
    fmin,
)

from .._aliases import alias_modules

#: True when scikit-optimize (needed by :class:`SkOptOptimizer`) is installed.
skopt_available = importlib.util.find_spec("skopt") is not None

alias_modules(__name__, {
    "optimizer": "bolero_core.optimizer.base",
    "baseline": "bolero_core.optimizer.baseline",
    "cmaes": "bolero_core.optimizer.cmaes",
    "reps": "bolero_core.optimizer.reps",
    "creps": "bolero_core.optimizer.creps",
    "acmes": "bolero_core.optimizer.acmes",
    "ccmaes": "bolero_core.optimizer.ccmaes",
    "nes": "bolero_core.optimizer.nes",
    "cem": "bolero_core.optimizer.cem",
    "skoptimize": "bolero_core.optimizer.skoptimize",
})

__all__ = [
    "Optimizer",
    "ContextualOptimizer",
    "NoOptimizer",
    "RandomOptimizer",
    "CMAESOptimizer",
    "RestartCMAESOptimizer",
    "IPOPCMAESOptimizer",
    "BIPOPCMAESOptimizer",
    "fmin",
    "ACMESOptimizer",
    "CCMAESOptimizer",
    "REPSOptimizer",
    "CREPSOptimizer",
    "XNESOptimizer",
    "CEMOptimizer",
    "SkOptOptimizer",
    "skopt_available",
]
