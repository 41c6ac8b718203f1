"""Minimum-jerk demonstrations in BOLeRo's layout, from :mod:`movement_primitives.data`."""

from __future__ import annotations

import numpy as np

__all__ = ["make_minimum_jerk"]


def make_minimum_jerk(start, goal, execution_time: float = 1.0, dt: float = 0.01):
    """A minimum-jerk trajectory from ``start`` to ``goal`` (zero velocity and acceleration at both ends).

    Parameters
    ----------
    start, goal : array-like, shape (n_task_dims,)
        Initial and final positions.
    execution_time : float, optional (default: 1)
        Duration in seconds.
    dt : float, optional (default: 0.01)
        Time between steps in seconds; the trajectory has ``1 + execution_time / dt`` steps.

    Returns
    -------
    X, Xd, Xdd : array, shape (n_task_dims, n_steps, 1)
        Positions, velocities and accelerations, one demonstration (BOLeRo's layout).

    Raises
    ------
    ValueError
        If ``start`` and ``goal`` differ in shape.
    """
    from bolero_core.representation._mp import import_movement_primitives

    generate_minimum_jerk = import_movement_primitives("data").generate_minimum_jerk
    start = np.asarray(start, dtype=float)
    goal = np.asarray(goal, dtype=float)
    if start.shape != goal.shape:
        raise ValueError(f"Shape of start {start.shape} and goal {goal.shape} must be equal")
    X, Xd, Xdd = generate_minimum_jerk(start, goal, execution_time, dt)
    return tuple(np.ascontiguousarray(A.T[:, :, np.newaxis]) for A in (X, Xd, Xdd))
