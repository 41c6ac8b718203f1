"""Contextual policy search: C-REPS and C-CMA-ES learn x*(s) = s on [-1, 1].

The reward of parameters ``x`` in context ``s`` is ``-(x - s)^2``; both
optimizers learn a linear upper-level policy ``x = W (s, 1)``. Afterwards the
learned policy is evaluated (without exploration) on a grid of contexts.

    python examples/optimizers_contextual.py
"""

from __future__ import annotations

import numpy as np

from bolero_core.optimizer import CCMAESOptimizer, CREPSOptimizer


def learn(optimizer, n_evals: int, seed: int = 0) -> float:
    """Learn for ``n_evals`` episodes with random contexts; return the mean test regret."""
    rng = np.random.default_rng(seed)
    optimizer.init(1, 1)
    x = np.empty(1)
    for _ in range(n_evals):
        s = optimizer.get_desired_context()
        if s is None:
            s = rng.uniform(-1.0, 1.0, 1)
        optimizer.set_context(s)
        optimizer.get_next_parameters(x)
        optimizer.set_evaluation_feedback(-(x[0] - s[0]) ** 2)
    policy = optimizer.best_policy()
    contexts = np.linspace(-1.0, 1.0, 21)
    return float(np.mean([-(policy(np.array([s]))[0] - s) ** 2 for s in contexts]))


def main() -> dict[str, float]:
    results = {
        "C-REPS": learn(CREPSOptimizer(random_state=0), 300),
        "C-CMA-ES": learn(CCMAESOptimizer(random_state=0), 1000),
    }
    for name, regret in results.items():
        print(f"{name:>8}: mean regret of the learned policy {regret:.2e}")
    return results


if __name__ == "__main__":
    main()
