"""Gymnasium's CartPole balanced by a linear policy that CMA-ES tunes.

Writes ``cart_pole.png`` (return per episode) to ``--out`` (a new temporary
folder by default).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bolero_core.behavior_search import BlackBoxSearch  # noqa: E402
from bolero_core.controller import Controller  # noqa: E402
from bolero_core.environment import GymnasiumEnvironment  # noqa: E402
from bolero_core.optimizer import CMAESOptimizer  # noqa: E402
from bolero_core.representation import LinearBehavior  # noqa: E402


def main(out: Path, n_episodes: int = 150) -> None:
    env = GymnasiumEnvironment("CartPole-v1", seed=0)
    search = BlackBoxSearch(LinearBehavior(), CMAESOptimizer(variance=1.0, random_state=0))
    controller = Controller(environment=env, behavior_search=search, n_episodes=n_episodes)
    returns = np.array([np.sum(r) for r in controller.learn()])
    best = [np.sum(controller.episode_with(search.get_best_behavior())) for _ in range(10)]
    print(f"first return {returns[0]:.0f}, best {returns.max():.0f}; best behaviour "
          f"averages {np.mean(best):.0f} over 10 episodes (threshold "
          f"{env.get_maximum_feedback():.0f})")
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(np.arange(1, len(returns) + 1), returns)
    ax.axhline(env.get_maximum_feedback(), c="k", ls="--", label="reward threshold")
    ax.set_xlabel("Episode")
    ax.set_ylabel("Return")
    ax.set_title("CartPole-v1, linear policy, CMA-ES")
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(out / "cart_pole.png", dpi=100)
    print(f"wrote {out / 'cart_pole.png'}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=None, help="output folder (default: temporary)")
    args = parser.parse_args()
    out = args.out or Path(tempfile.mkdtemp(prefix="bolero-cartpole-"))
    out.mkdir(parents=True, exist_ok=True)
    main(out)
