"""The four panels of the paper's Figure 5 for one joint of a CPG controller."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..errors import BagelError, did_you_mean
from .probe import controller_legs, gait_frequency, leg_joints, probe_signals

__all__ = ["resolve_leg_joint", "plot_cpg"]


def resolve_leg_joint(graph, leg: str | int | None = None,
                      joint: str | int | None = None) -> tuple[str, str]:
    """Pick a leg and one of its joints by name or 0-based index.

    Without ``leg`` the first leg is used; without ``joint`` the leg's joint whose pattern
    has the largest range over a cycle. A joint name may be the full output name
    (``fl_knee``) or the part after the leg (``knee``).

    Returns
    -------
    leg, joint : str
        Leg name and output name.
    """
    legs = controller_legs(graph)
    if not legs:
        raise BagelError("the graph is not a CPG controller (no {leg}_pulse / {leg}_slope nodes)")
    if leg is None:
        leg = legs[0]
    elif isinstance(leg, int) or str(leg).isdigit():
        i = int(leg)
        if not 0 <= i < len(legs):
            raise BagelError(f"leg index {i} out of range (legs: {', '.join(legs)})")
        leg = legs[i]
    elif leg not in legs:
        raise BagelError(f"no leg {leg!r}{did_you_mean(str(leg), legs)}")
    joints = leg_joints(graph, leg)
    if not joints:
        raise BagelError(f"leg {leg!r} drives no output")
    if joint is None:
        n = _cycle_steps(graph, 1)
        sig = probe_signals(graph, n, legs=[leg])
        cols = [sig["joint_names"].index(j) for j in joints]
        ranges = np.ptp(sig["joints"][:, cols], axis=0)
        return leg, joints[int(np.argmax(ranges))]
    if isinstance(joint, int) or str(joint).isdigit():
        i = int(joint)
        if not 0 <= i < len(joints):
            raise BagelError(f"joint index {i} out of range (joints of {leg}: {', '.join(joints)})")
        return leg, joints[i]
    for candidate in (str(joint), f"{leg}_{joint}"):
        if candidate in joints:
            return leg, candidate
    raise BagelError(f"no joint {joint!r} on leg {leg!r}{did_you_mean(str(joint), joints)}")


def _cycle_steps(graph, cycles: float) -> int:
    f = gait_frequency(graph)
    dt_node = graph.node_by_name("phase")
    dt = float(dt_node.inputs[dt_node.input_index("dt")].bias)
    if not (f > 0 and dt > 0):
        raise BagelError(f"cannot plot a controller with frequency {f} Hz and dt {dt} s")
    # stop one step short of the last wrap, so the curves do not end on a jump
    return max(2, math.ceil(cycles / (f * dt)) - 1)


def plot_cpg(graph, path: str | Path, leg: str | int | None = None,
             joint: str | int | None = None, cycles: float = 2.0, dpi: int = 120) -> Path:
    """Draw global phase, pulse, local phase and joint pattern over ``cycles`` gait cycles.

    Parameters
    ----------
    graph : bagel.Graph
        A CPG controller (see :mod:`bagel.cpg.generator`).
    path : str or Path
        Image file to write (format from the suffix, e.g. ``.png``, ``.pdf``).
    leg, joint : str or int, optional
        See :func:`resolve_leg_joint`.
    cycles : float
        Number of gait cycles shown.
    dpi : int
        Resolution of raster formats.

    Returns
    -------
    path : Path
        The file written.
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    leg, joint = resolve_leg_joint(graph, leg, joint)
    dt_node = graph.node_by_name("phase")
    dt = float(dt_node.inputs[dt_node.input_index("dt")].bias)
    n = _cycle_steps(graph, cycles)
    sig = probe_signals(graph, n, legs=[leg])
    t = dt * np.arange(1, n + 1)
    q = sig["joints"][:, sig["joint_names"].index(joint)]
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(7, 7), constrained_layout=True)
    rows = [
        (sig["phase"], "global phase $\\phi$", "C0"),
        (sig["pulse"][:, 0], f"pulse $p_{{{leg}}}$", "C1"),
        (sig["local_phase"][:, 0], f"local phase $\\psi_{{{leg}}}$", "C2"),
        (q, f"{joint} (rad)", "C3"),
    ]
    on = sig["pulse"][:, 0] > 0.5
    for ax, (y, label, color) in zip(axes, rows, strict=True):
        ax.fill_between(t, 0, 1, where=on, transform=ax.get_xaxis_transform(), color="0.92",
                        step="mid", linewidth=0)
        ax.plot(t, y, color=color, drawstyle="steps-mid" if "pulse" in label else "default")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    for ax in axes[:3]:
        ax.set_ylim(-0.05, 1.05)
    axes[-1].set_xlabel("time (s)")
    axes[0].set_title(f"CPG of leg {leg}, joint {joint} "
                      f"({gait_frequency(graph):g} Hz; shaded: pulse on)")
    path = Path(path)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path
