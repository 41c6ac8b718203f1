"""Tabular Monte Carlo control (MonteCarloRL) on Gymnasium's FrozenLake.

Writes ``frozen_lake.png`` (success rate over the episodes) to ``--out`` (a new
temporary folder by default).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bolero_core.behavior_search import MonteCarloRL  # noqa: E402
from bolero_core.controller import Controller  # noqa: E402
from bolero_core.environment import GymnasiumEnvironment  # noqa: E402


def main(out: Path, n_episodes: int = 5000) -> None:
    env = GymnasiumEnvironment("FrozenLake-v1", seed=1)  # slippery: moves are stochastic
    env.init()
    search = MonteCarloRL(env.get_discrete_action_space(), gamma=0.9, epsilon=0.1,
                          random_state=1)
    controller = Controller(environment=env, behavior_search=search, n_episodes=n_episodes)
    returns = np.array([np.sum(r) for r in controller.learn()])
    greedy = search.get_best_behavior()
    success = np.mean([np.sum(controller.episode_with(greedy)) for _ in range(500)])
    print(f"success while learning (epsilon-greedy): first 500 episodes "
          f"{returns[:500].mean():.3f}, last 500 {returns[-500:].mean():.3f}; "
          f"greedy policy {success:.3f}")
    window = 250
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(np.convolve(returns, np.ones(window) / window, mode="valid"))
    ax.axhline(success, c="k", ls="--", label="greedy policy after learning")
    ax.set_xlabel("Episode")
    ax.set_ylabel(f"Success rate (moving average over {window})")
    ax.set_title("FrozenLake-v1, tabular Monte Carlo control")
    ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(out / "frozen_lake.png", dpi=100)
    print(f"wrote {out / 'frozen_lake.png'}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=None, help="output folder (default: temporary)")
    args = parser.parse_args()
    out = args.out or Path(tempfile.mkdtemp(prefix="bolero-frozenlake-"))
    out.mkdir(parents=True, exist_ok=True)
    main(out)
