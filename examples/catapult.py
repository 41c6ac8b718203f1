"""The catapult: throws on a random surface, and CMA-ES learning a throw per target.

Writes ``catapult.png`` (surface, throws at 10 m/s, learning curves) to
``--out`` (a new temporary folder by default).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bolero_core.behavior_search import JustOptimizer  # noqa: E402
from bolero_core.controller import Controller  # noqa: E402
from bolero_core.environment import Catapult  # noqa: E402
from bolero_core.environment.set_context import SetContext  # noqa: E402
from bolero_core.optimizer import CMAESOptimizer  # noqa: E402


def main(out: Path, n_episodes: int = 100) -> None:
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    surface = Catapult(segments=10, random_state=0)
    surface.init()
    surface.plot(left)
    left.set_title("Surface and throws at 10 m/s")
    left.set_xlabel("x [m]")
    for target in (0.25, 0.5, 0.75):  # contexts: normalised targets in [2, 10] m
        env = SetContext(Catapult(segments=10, random_state=0), np.array([target]))
        search = JustOptimizer(CMAESOptimizer(initial_params=[7.5, 0.7], variance=1.0,
                                              random_state=0))
        controller = Controller(environment=env, behavior_search=search, n_episodes=n_episodes)
        returns = np.array([np.sum(r) for r in controller.learn()])
        v, theta = search.get_best_behavior().get_params()
        best = env.get_maximum_feedback()
        print(f"target {2 + 8 * target:4.1f} m: learnt v = {v:.2f} m/s, theta = "
              f"{np.rad2deg(theta):.1f} deg, reward {returns.max():.3f} (best possible {best:.3f})")
        right.plot(np.maximum.accumulate(returns), label=f"target {2 + 8 * target:.0f} m")
    right.set_xlabel("Episode")
    right.set_ylabel("Best reward so far")
    right.set_title("JustOptimizer + CMA-ES per target")
    right.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(out / "catapult.png", dpi=100)
    print(f"wrote {out / 'catapult.png'}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=None, help="output folder (default: temporary)")
    args = parser.parse_args()
    out = args.out or Path(tempfile.mkdtemp(prefix="bolero-catapult-"))
    out.mkdir(parents=True, exist_ok=True)
    main(out)
