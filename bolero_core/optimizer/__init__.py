"""Policy-search optimizers of bolero_core (rewards are maximised)."""

from .base import BatchOptimizerMixin, ContextualOptimizer, Optimizer
from .cmaes import (
    BIPOPCMAESOptimizer,
    CMAESOptimizer,
    IPOPCMAESOptimizer,
    RestartCMAESOptimizer,
    fmin,
)

__all__ = [
    "Optimizer",
    "ContextualOptimizer",
    "BatchOptimizerMixin",
    "CMAESOptimizer",
    "RestartCMAESOptimizer",
    "IPOPCMAESOptimizer",
    "BIPOPCMAESOptimizer",
    "fmin",
]
