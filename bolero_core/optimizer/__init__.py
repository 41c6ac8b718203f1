"""Policy-search optimizers of bolero_core (rewards are maximised).

pycma is imported only when a CMA-ES optimizer is initialised and
scikit-optimize only when :class:`SkOptOptimizer` is.
"""

from .acmes import ACMESOptimizer
from .base import BatchOptimizerMixin, ContextualOptimizer, Optimizer
from .baseline import NoOptimizer, RandomOptimizer
from .ccmaes import CCMAESOptimizer
from .cem import CEMOptimizer
from .cmaes import (
    BIPOPCMAESOptimizer,
    CMAESOptimizer,
    IPOPCMAESOptimizer,
    RestartCMAESOptimizer,
    fmin,
)
from .creps import CREPSOptimizer
from .nes import XNESOptimizer
from .reps import REPSOptimizer
from .skoptimize import SkOptOptimizer

__all__ = [
    "Optimizer",
    "ContextualOptimizer",
    "BatchOptimizerMixin",
    "NoOptimizer",
    "RandomOptimizer",
    "CMAESOptimizer",
    "RestartCMAESOptimizer",
    "IPOPCMAESOptimizer",
    "BIPOPCMAESOptimizer",
    "fmin",
    "ACMESOptimizer",
    "REPSOptimizer",
    "CREPSOptimizer",
    "CCMAESOptimizer",
    "XNESOptimizer",
    "CEMOptimizer",
    "SkOptOptimizer",
]
