"""Compare bolero_core's optimizers on the 2-D Rosenbrock function (BBOB f8).

Each optimizer gets the same budget and reports the best regret (reward minus
the maximum, so 0 is optimal) it reached. Runs in a few seconds:

    python examples/optimizers_rosenbrock.py
"""

from __future__ import annotations

import numpy as np

from bolero_core.environment.bbob import Rosenbrock
from bolero_core.optimizer import (
    ACMESOptimizer,
    BIPOPCMAESOptimizer,
    CEMOptimizer,
    CMAESOptimizer,
    RandomOptimizer,
    REPSOptimizer,
    XNESOptimizer,
)


def best_regret(optimizer, n_evals: int = 1000, n_dims: int = 2) -> float:
    """Run ``optimizer`` for ``n_evals`` evaluations; return the best regret (<= 0)."""
    objective = Rosenbrock(0, n_dims)
    x = np.zeros(n_dims)
    optimizer.init(n_dims)
    best = -np.inf
    for _ in range(n_evals):
        optimizer.get_next_parameters(x)
        reward = objective.feedback(x)
        optimizer.set_evaluation_feedback(reward)
        best = max(best, reward - objective.f_opt)
    return best


def main(names: list[str] | None = None) -> dict[str, float]:
    """Print and return the best regret of each optimizer (or of those in ``names``)."""
    optimizers = {
        "CMA-ES": CMAESOptimizer(random_state=0),
        "active CMA-ES": CMAESOptimizer(active=True, random_state=0),
        "BIPOP-CMA-ES": BIPOPCMAESOptimizer(random_state=0),
        "ACM-ES": ACMESOptimizer(random_state=0),
        "xNES": XNESOptimizer(random_state=0),
        "REPS": REPSOptimizer(random_state=0),
        "CEM": CEMOptimizer(extra_noise=1e-3, random_state=0),
        "Random": RandomOptimizer(random_state=0),
    }
    results = {name: best_regret(opt) for name, opt in optimizers.items()
               if names is None or name in names}
    for name, regret in results.items():
        print(f"{name:>14}: best regret {regret:.2e}")
    return results


if __name__ == "__main__":
    main()
