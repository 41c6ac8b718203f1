"""BOLeRo's ``bolero.behavior_search``: the searches of :mod:`bolero_core.behavior_search`."""

from bolero_core.behavior_search import (
    BehaviorSearch,
    BlackBoxSearch,
    ContextualBehaviorSearch,
    ContextualBlackBoxSearch,
    JustContextualOptimizer,
    JustOptimizer,
    MonteCarloRL,
)

from .._aliases import alias_modules

alias_modules(__name__, {
    "behavior_search": "bolero_core.behavior_search.base",
    "black_box_search": "bolero_core.behavior_search.black_box_search",
    "monte_carlo_rl": "bolero_core.behavior_search.monte_carlo_rl",
})

__all__ = ["BehaviorSearch", "ContextualBehaviorSearch", "BlackBoxSearch",
           "ContextualBlackBoxSearch", "JustOptimizer", "JustContextualOptimizer",
           "MonteCarloRL"]
