"""The paper's Listing 1 and Figure 3: a DMP learns to avoid three obstacles with CMA-ES.

A DMP with 10 weights per dimension moves from (0, 0) to (1, 1) in 1 s; CMA-ES
(initial variance 100^2) tunes its weights for 500 episodes against penalties
for the distance to the goal (weight 1), the obstacles (1000) and the
acceleration (1). Writes ``obstacle_avoidance.png`` (learning curve, obstacles,
final and intermediate paths) to ``--out`` (a new temporary folder by default).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from bolero_core.behavior_search import BlackBoxSearch
from bolero_core.controller import Controller
from bolero_core.environment import OptimumTrajectory
from bolero_core.optimizer import CMAESOptimizer
from bolero_core.representation import DMPBehavior

OBSTACLES = [np.array([0.5, 0.5]), np.array([0.6, 0.8]), np.array([0.8, 0.6])]


def listing_1(n_episodes: int = 500, random_state: int = 0):
    """Run the paper's Listing 1.

    Returns
    -------
    rewards : array, shape (n_episodes,)
        Return of every learning episode.
    paths : list of array, shape (n_steps, 6)
        States (positions, velocities, accelerations) sent to the environment
        in every episode; the last one is the best behaviour's.
    env : OptimumTrajectory
        The environment (for plotting).
    final_reward : float
        Return of the best behaviour in a last episode.
    """
    x0 = np.zeros(2)  # initial state
    g = np.ones(2)  # goal state
    execution_time = 1.0
    dt = 0.01
    beh = DMPBehavior(execution_time, dt, n_features=10)
    env = OptimumTrajectory(
        x0, g, execution_time, dt,
        obstacles=OBSTACLES,
        penalty_goal_dist=1.0,
        penalty_obstacle=1000.0,
        penalty_acc=1.0,
    )
    opt = CMAESOptimizer(variance=100.0**2, random_state=random_state)
    bs = BlackBoxSearch(beh, opt)
    controller = Controller(
        environment=env, behavior_search=bs, n_episodes=n_episodes, record_inputs=True)
    rewards = controller.learn(["x0", "g"], [x0, g])
    final = controller.episode_with(bs.get_best_behavior(), ["x0", "g"], [x0, g])
    # get last trajectory
    paths = [np.asarray(inputs) for inputs in controller.inputs]
    return _returns(rewards), paths, env, float(np.sum(final))


def _returns(rewards) -> np.ndarray:
    """One return per episode, whether the controller gives sums or per-step rewards."""
    return np.array([np.sum(r) for r in rewards], dtype=float)


def plot(rewards: np.ndarray, paths: list[np.ndarray], env: OptimumTrajectory,
         filename: Path) -> None:
    """Figure 3: learning curve (left), obstacles and paths (right)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.5))
    left.plot(np.arange(1, len(rewards) + 1), rewards, lw=0.8, label="episode")
    left.plot(np.arange(1, len(rewards) + 1), np.maximum.accumulate(rewards), lw=2,
              label="best so far")
    # rare episodes through all obstacles cost 1e5 or more; keep them off the scale
    left.set_ylim(np.percentile(rewards, 5), 0.8 * rewards.max())
    left.set_xlabel("Episode")
    left.set_ylabel("Reward")
    left.set_title("Learning curve")
    left.legend(loc="lower right")
    right.set_aspect("equal")
    env.plot(right)
    n_learning = len(rewards)
    step = max(1, n_learning // 10)
    for i in range(0, n_learning, step):
        right.plot(paths[i][:, 0], paths[i][:, 1], c="k", ls="--", lw=1.5,
                   alpha=0.2 + 0.6 * i / n_learning)
    final = paths[-1]
    right.plot(final[:, 0], final[:, 1], c="b", lw=4, label="final path")
    right.set_xlim(-0.1, 1.1)
    right.set_ylim(-0.1, 1.1)
    right.set_title(f"Paths (dashed: every {step} episodes)")
    right.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(filename, dpi=100)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=None, help="output folder (default: temporary)")
    parser.add_argument("--episodes", type=int, default=500)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    out = args.out or Path(tempfile.mkdtemp(prefix="bolero-obstacles-"))
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    rewards, paths, env, final = listing_1(args.episodes, args.seed)
    print(f"{args.episodes} episodes in {time.perf_counter() - start:.1f} s")
    print(f"reward of the first episode {rewards[0]:.1f}, best learning episode "
          f"{rewards.max():.1f}, best behaviour {final:.1f}; its path ends at "
          f"{paths[-1][-1, :2].round(3)}")
    plot(rewards, paths, env, out / "obstacle_avoidance.png")
    print(f"wrote {out / 'obstacle_avoidance.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
