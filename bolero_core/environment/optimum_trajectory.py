"""Trajectory optimisation problems: reach a goal, avoid obstacles, move smoothly."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.spatial.distance import cdist

from ..errors import BoleroError
from ..representation.validation import check_vector
from .base import Environment

__all__ = ["OptimumTrajectory", "OptimumTrajectoryCurbingObstacles"]


class OptimumTrajectory(Environment):
    """Find a trajectory that is short, smooth, reaches the goal and avoids obstacles.

    The environment executes the desired states perfectly: its outputs in a
    step are the inputs of the previous step (positions, velocities,
    accelerations, BOLeRo's layout ``x x v v a a``). The episode has
    ``1 + int(execution_time / dt)`` steps; the feedback is one non-positive
    reward per step: minus the weighted penalties below.

    Parameters
    ----------
    x0 : array-like, shape (n_task_dims,), optional (default: (0, 0))
        Start position.
    g : array-like, shape (n_task_dims,), optional (default: (1, 1))
        Goal position.
    execution_time : float, optional (default: 1)
        Duration in seconds.
    dt : float, optional (default: 0.01)
        Time between steps in seconds.
    obstacles : array-like, shape (n_obstacles, n_task_dims), optional
        Centres of circular obstacles.
    obstacle_dist : float, optional (default: 0.1)
        Obstacle radius; the penalty of a step is ``sum(max(0, 1 - d / radius))``
        over the obstacles at distance ``d``.
    penalty_start_dist : float, optional (default: 0)
        Weight of the distance of the first position to ``x0`` (first step).
    penalty_goal_dist : float, optional (default: 0)
        Weight of the distance of the last position to ``g`` (last step).
    penalty_length : float, optional (default: 0)
        Weight of the path length (charged in every step, as BOLeRo).
    penalty_vel : float, optional (default: 0)
        Weight of the speed in each step.
    penalty_acc : float, optional (default: 0)
        Weight of the norm of the acceleration in each step.
    penalty_obstacle : float, optional (default: 0)
        Weight of the obstacle penalty in each step.
    hide_acc_from_interface : bool, optional (default: False)
        Exchange only positions and velocities; accelerations are then
        differences of consecutive velocities.
    use_covar : bool, optional (default: False)
        Also accept a flattened state covariance after the state in the inputs
        (what :class:`~bolero_core.representation.ProMPBehavior` writes with
        ``use_covar``); it is ignored.

    Attributes
    ----------
    X, Xd, Xdd : array, shape (n_steps, n_task_dims)
        Positions, velocities and accelerations of the current episode (NaN for
        steps not yet taken).
    """

    def __init__(
        self,
        x0: Sequence[float] | np.ndarray = (0.0, 0.0),
        g: Sequence[float] | np.ndarray = (1.0, 1.0),
        execution_time: float = 1.0,
        dt: float = 0.01,
        obstacles: Sequence[Sequence[float]] | np.ndarray | None = None,
        obstacle_dist: float = 0.1,
        penalty_start_dist: float = 0.0,
        penalty_goal_dist: float = 0.0,
        penalty_length: float = 0.0,
        penalty_vel: float = 0.0,
        penalty_acc: float = 0.0,
        penalty_obstacle: float = 0.0,
        hide_acc_from_interface: bool = False,
        use_covar: bool = False,
    ) -> None:
        self.x0 = check_vector(x0, "x0")
        self.g = check_vector(g, "g", len(self.x0))
        if execution_time <= 0 or dt <= 0:
            raise BoleroError(f"execution_time and dt must be positive, got {execution_time}, {dt}")
        self.execution_time = float(execution_time)
        self.dt = float(dt)
        n = len(self.x0)
        if obstacles is None or len(obstacles) == 0:
            self.obstacles = np.empty((0, n))
        else:
            self.obstacles = np.atleast_2d(np.asarray(obstacles, dtype=float))
            if self.obstacles.shape[1] != n:
                raise BoleroError(
                    f"expected obstacles of shape (n_obstacles, {n}), got {self.obstacles.shape}"
                )
        self.obstacle_dist = float(obstacle_dist)
        self.penalty_start_dist = float(penalty_start_dist)
        self.penalty_goal_dist = float(penalty_goal_dist)
        self.penalty_length = float(penalty_length)
        self.penalty_vel = float(penalty_vel)
        self.penalty_acc = float(penalty_acc)
        self.penalty_obstacle = float(penalty_obstacle)
        self.hide_acc_from_interface = bool(hide_acc_from_interface)
        self.use_covar = bool(use_covar)

    @property
    def n_task_dims(self) -> int:
        """Number of task-space dimensions."""
        return len(self.x0)

    def init(self) -> None:
        n_steps = 1 + int(self.execution_time / self.dt + 1e-9)
        n = self.n_task_dims
        self.X = np.full((n_steps, n), np.nan)
        self.Xd = np.full((n_steps, n), np.nan)
        self.Xdd = np.full((n_steps, n), np.nan)
        self.recent_inputs_ = np.full(self._n_state(), np.nan)
        self.reset()

    def reset(self) -> None:
        self.t = 0
        self.X[:] = np.nan
        self.Xd[:] = np.nan
        self.Xdd[:] = np.nan
        self.recent_inputs_[:] = np.nan

    def _n_state(self) -> int:
        return self.n_task_dims * (2 if self.hide_acc_from_interface else 3)

    def get_num_inputs(self) -> int:
        n = self._n_state()
        return n + (n * n if self.use_covar else 0)

    def get_num_outputs(self) -> int:
        return self._n_state()

    def get_outputs(self, values: np.ndarray) -> None:
        """Last executed state (the start, at rest, before the first step)."""
        n = self.n_task_dims
        if self.t == 0:
            values[:n] = self.x0
            values[n:] = 0.0
            return
        values[:n] = self.X[self.t - 1]
        values[n : 2 * n] = self.Xd[self.t - 1]
        if not self.hide_acc_from_interface:
            values[2 * n : 3 * n] = self.Xdd[self.t - 1]

    def set_inputs(self, values: np.ndarray) -> None:
        self.recent_inputs_[:] = values[: self._n_state()]

    def step_action(self) -> None:
        """Execute the last desired state perfectly."""
        if self.t >= len(self.X):
            raise BoleroError("the episode is over; call reset() first")
        n = self.n_task_dims
        self.X[self.t] = self.recent_inputs_[:n]
        self.Xd[self.t] = self.recent_inputs_[n : 2 * n]
        if self.hide_acc_from_interface:
            self.Xdd[self.t] = 0.0 if self.t == 0 else self.Xd[self.t] - self.Xd[self.t - 1]
        else:
            self.Xdd[self.t] = self.recent_inputs_[2 * n : 3 * n]
        self.recent_inputs_[:] = np.nan  # an action is executed only once
        self.t += 1

    def is_evaluation_done(self) -> bool:
        return self.t >= len(self.X)

    # -- penalty terms ------------------------------------------------------------------

    def get_start_dist(self) -> float:
        """Distance of the first position to ``x0``."""
        return float(np.linalg.norm(self.x0 - self.X[0]))

    def get_goal_dist(self) -> float:
        """Distance of the last executed position to ``g``."""
        return float(np.linalg.norm(self.g - self.X[self.t - 1]))

    def get_length(self) -> float:
        """Length of the executed path."""
        return float(np.linalg.norm(np.diff(self.X[: self.t], axis=0), axis=1).sum())

    def get_speed(self) -> np.ndarray:
        """Speed in each executed step, shape (n_steps,)."""
        return np.linalg.norm(self.Xd[: self.t], axis=1)

    def get_acceleration(self) -> np.ndarray:
        """Norm of the acceleration in each executed step, shape (n_steps,)."""
        return np.linalg.norm(self.Xdd[: self.t], axis=1)

    def get_collision(self) -> np.ndarray:
        """Obstacle penalty in each executed step, shape (n_steps,), in [0, n_obstacles]."""
        if len(self.obstacles) == 0:
            return np.zeros(self.t)
        distances = cdist(self.X[: self.t], self.obstacles)
        return np.maximum(0.0, 1.0 - distances / self.obstacle_dist).sum(axis=1)

    def get_num_obstacles(self) -> int:
        return len(self.obstacles)

    def get_feedback(self) -> np.ndarray:
        """Reward per executed step, shape (n_steps,), all non-positive."""
        rewards = np.zeros(self.t)
        if self.t == 0:
            return rewards
        if self.penalty_start_dist > 0:
            rewards[0] -= self.penalty_start_dist * self.get_start_dist()
        if self.penalty_goal_dist > 0:
            rewards[-1] -= self.penalty_goal_dist * self.get_goal_dist()
        if self.penalty_length > 0:
            rewards -= self.penalty_length * self.get_length()
        if self.penalty_vel > 0:
            rewards -= self.penalty_vel * self.get_speed()
        if self.penalty_acc > 0:
            rewards -= self.penalty_acc * self.get_acceleration()
        if self.penalty_obstacle > 0 and len(self.obstacles) > 0:
            rewards -= self.penalty_obstacle * self.get_collision()
        return rewards

    def is_behavior_learning_done(self) -> bool:
        return False

    def get_maximum_feedback(self) -> float:
        return 0.0

    def plot(self, ax) -> None:
        """Draw start (red), goal (green) and obstacles on a matplotlib axis (2-D only)."""
        if self.n_task_dims != 2:
            raise BoleroError(f"can only plot 2-D problems, this one has {self.n_task_dims} dims")
        from matplotlib.patches import Circle

        ax.add_patch(Circle(tuple(self.x0), 0.02, ec="black", color="r", zorder=3))
        ax.add_patch(Circle(tuple(self.g), 0.02, ec="black", color="g", zorder=3))
        for obstacle in self.obstacles:
            ax.add_patch(Circle(tuple(obstacle), self.obstacle_dist, ec="none", color="r",
                                alpha=0.8))


class OptimumTrajectoryCurbingObstacles(OptimumTrajectory):
    """:class:`OptimumTrajectory` in which obstacles slow the movement down.

    After a step that ends inside ``k`` obstacles, the next desired state is
    blended with the current one: ``executed = c * current + (1 - c) * desired``
    with ``c = min(1, k * curbing_obstacles)``; ``c = 1`` stops the movement.

    Parameters
    ----------
    curbing_obstacles : float, optional (default: 0.5)
        Damping per obstacle hit, in [0, 1].
    obstacles : array-like, shape (n_obstacles, n_task_dims), optional
        Default: one obstacle at (0.5, 0.5).
    **kwargs
        Other arguments of :class:`OptimumTrajectory`.
    """

    def __init__(
        self,
        x0: Sequence[float] | np.ndarray = (0.0, 0.0),
        g: Sequence[float] | np.ndarray = (1.0, 1.0),
        execution_time: float = 1.0,
        dt: float = 0.01,
        obstacles: Sequence[Sequence[float]] | np.ndarray | None = ((0.5, 0.5),),
        obstacle_dist: float = 0.1,
        curbing_obstacles: float = 0.5,
        **kwargs,
    ) -> None:
        super().__init__(x0=x0, g=g, execution_time=execution_time, dt=dt, obstacles=obstacles,
                         obstacle_dist=obstacle_dist, **kwargs)
        if not 0.0 <= curbing_obstacles <= 1.0:
            raise BoleroError(f"curbing_obstacles must be in [0, 1], got {curbing_obstacles}")
        self.curbing_obstacles = float(curbing_obstacles)

    def reset(self) -> None:
        super().reset()
        self.damping_ = 0.0

    def step_action(self) -> None:
        if self.damping_ > 0 and self.t > 0:
            n = self.n_task_dims
            current = [self.X[self.t - 1], self.Xd[self.t - 1], self.Xdd[self.t - 1]]
            desired = self.recent_inputs_
            for i, value in enumerate(current[: len(desired) // n]):
                part = slice(i * n, (i + 1) * n)
                desired[part] = self.damping_ * value + (1.0 - self.damping_) * desired[part]
        super().step_action()
        if self.curbing_obstacles > 0 and len(self.obstacles) > 0:
            hits = int((cdist(self.X[self.t - 1 : self.t], self.obstacles)
                        < self.obstacle_dist).sum())
            self.damping_ = min(1.0, hits * self.curbing_obstacles)
