"""DMPs: imitate a demonstration, then change goal and duration (meta-parameters).

Also saves the model to YAML and loads it back. Writes ``dmp_imitation.png``
to ``--out`` (a new temporary folder by default).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bolero_core.representation import DMPBehavior  # noqa: E402


def main(out: Path) -> None:
    T = np.linspace(0.0, 1.0, 101)
    s = 10 * T**3 - 15 * T**4 + 6 * T**5  # minimum-jerk timing: starts and ends at rest
    demo = np.column_stack((s, 0.5 * np.sin(2 * np.pi * s)))  # (n_steps, 2)
    dmp = DMPBehavior(execution_time=1.0, dt=0.01, n_features=30)
    dmp.init(6, 6)  # 2 task dimensions: positions, velocities, accelerations
    dmp.imitate(demo)
    X = dmp.trajectory()[0]
    print(f"largest imitation error: {np.abs(X - demo).max():.4f} m")

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(demo[:, 0], demo[:, 1], "k--", lw=3, label="demonstration")
    ax.plot(X[:, 0], X[:, 1], label="imitated")
    for goal in ([1.0, 0.3], [0.8, -0.3], [1.2, 0.0]):
        dmp.set_meta_parameters(["g"], [np.array(goal)])
        Xg = dmp.trajectory()[0]
        ax.plot(Xg[:, 0], Xg[:, 1], label=f"goal {goal}")
    dmp.set_meta_parameters(["g", "execution_time"], [demo[-1], 2.0])
    print(f"with execution_time 2 s the DMP takes {len(dmp.trajectory()[0])} steps")

    dmp.save(out / "dmp.yaml")
    loaded = DMPBehavior.load(out / "dmp.yaml")
    assert np.array_equal(loaded.trajectory()[0], dmp.trajectory()[0])
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "dmp_imitation.png", dpi=100)
    print(f"wrote {out / 'dmp_imitation.png'} and {out / 'dmp.yaml'}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=None, help="output folder (default: temporary)")
    args = parser.parse_args()
    out = args.out or Path(tempfile.mkdtemp(prefix="bolero-dmp-"))
    out.mkdir(parents=True, exist_ok=True)
    main(out)
