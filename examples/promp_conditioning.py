"""ProMPs: learn a trajectory distribution from demonstrations and condition it on goals.

Writes ``promp_conditioning.png`` to ``--out`` (a new temporary folder by default).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bolero_core.representation import ProMPBehavior  # noqa: E402


def main(out: Path) -> None:
    rng = np.random.default_rng(0)
    T = np.linspace(0.0, 1.0, 101)
    demos = np.stack([np.column_stack((T, a * np.sin(np.pi * T) + b * T))
                      for a, b in rng.uniform(0.3, 1.0, (15, 2))])  # (n_demos, n_steps, 2)
    promp = ProMPBehavior(execution_time=1.0, dt=0.01, n_features=15)
    promp.init(4, 4)  # positions and velocities of 2 task dimensions
    promp.imitate(demos.transpose(2, 1, 0))  # BOLeRo's layout (n_task_dims, n_steps, n_demos)

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, goal in zip(axes, (None, np.array([1.0, 1.6])), strict=True):
        if goal is not None:
            promp.set_meta_parameters(["g"], [goal])
        Y, _, cov = promp.trajectory()
        std = np.sqrt(cov[:, 1, 1])
        for sample in promp.sample_trajectories(10, random_state=1):
            ax.plot(sample[:, 0], sample[:, 1], c="grey", lw=0.5)
        ax.fill_between(Y[:, 0], Y[:, 1] - 2 * std, Y[:, 1] + 2 * std, alpha=0.3)
        ax.plot(Y[:, 0], Y[:, 1], lw=2, label="mean")
        ax.set_title("learnt distribution" if goal is None else f"conditioned on goal {goal}")
        ax.set_xlabel("x [m]")
        print(f"{ax.get_title()}: end {Y[-1].round(3)}, end std {std[-1]:.4f} m")
    for demo in demos:
        axes[0].plot(demo[:, 0], demo[:, 1], "k:", lw=0.8)
    axes[0].set_ylabel("y [m]")
    fig.tight_layout()
    fig.savefig(out / "promp_conditioning.png", dpi=100)
    print(f"wrote {out / 'promp_conditioning.png'}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=None, help="output folder (default: temporary)")
    args = parser.parse_args()
    out = args.out or Path(tempfile.mkdtemp(prefix="bolero-promp-"))
    out.mkdir(parents=True, exist_ok=True)
    main(out)
