"""Behaviour searches of bolero_core."""

from .base import BehaviorSearch, ContextualBehaviorSearch, PickleResultsMixin
from .black_box_search import (
    BlackBoxSearch,
    ContextualBlackBoxSearch,
    JustContextualOptimizer,
    JustOptimizer,
)
from .monte_carlo_rl import EpsilonGreedyPolicy, MonteCarloRL

__all__ = [
    "BehaviorSearch",
    "ContextualBehaviorSearch",
    "PickleResultsMixin",
    "BlackBoxSearch",
    "JustOptimizer",
    "ContextualBlackBoxSearch",
    "JustContextualOptimizer",
    "MonteCarloRL",
    "EpsilonGreedyPolicy",
]
