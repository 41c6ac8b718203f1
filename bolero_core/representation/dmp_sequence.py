"""A sequence of DMPs through subgoals, tuned as one black-box behaviour."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import BoleroError
from ._mp import StateLayout, import_movement_primitives, store_meta_parameters
from .base import BlackBoxBehavior
from .validation import check_vector

__all__ = ["DMPSequence"]


class DMPSequence(StateLayout, BlackBoxBehavior):
    """Consecutive DMPs from ``subgoals[i]`` to ``subgoals[i + 1]``.

    Each DMP starts from the state in which its predecessor ended (the sequence
    integrates from the reported state), so positions and velocities are
    continuous across subgoals. The parameters are the weights of all DMPs,
    then the intermediate subgoals and, with ``learn_goal_velocities``, the
    velocities at all subgoals. Inputs and outputs follow BOLeRo's layout:
    positions, velocities, accelerations.

    Parameters
    ----------
    n_dmps : int, optional (default: 1)
        Number of DMPs.
    execution_times : array-like, shape (n_dmps,), optional (default: ones)
        Duration of each DMP in seconds (rounded to whole steps of ``dt``).
    dt : float, optional (default: 0.01)
        Time between two steps in seconds.
    n_features : int or array-like of int, shape (n_dmps,), optional (default: 50)
        Weights per task dimension of each DMP.
    subgoals : array-like, shape (n_dmps + 1, n_task_dims), optional (default: zeros)
        Start, intermediate subgoals and final goal.
    learn_goal_velocities : bool, optional (default: False)
        Also tune the velocities at the subgoals (uses the final-velocity DMP
        formulation).
    initial_weights : list of array-like, optional
        Initial weights of each DMP, shape (n_task_dims * n_features[i],).

    Attributes
    ----------
    subgoals : list of array, shape (n_task_dims,)
        ``n_dmps + 1`` subgoals (start and goal included).
    subgoal_velocities : list of array, shape (n_task_dims,)
        Velocities at the subgoals.
    execution_times : array, shape (n_dmps,)
        Durations in seconds, after :meth:`init` (the defaults filled in).
    n_features : array of int, shape (n_dmps,)
        Weights per task dimension of each DMP, after :meth:`init`.
    dmps_ : list
        The movement primitives.
    """

    def __init__(
        self,
        n_dmps: int = 1,
        execution_times: Sequence[float] | None = None,
        dt: float = 0.01,
        n_features: int | Sequence[int] | None = None,
        subgoals: Sequence[Sequence[float]] | None = None,
        learn_goal_velocities: bool = False,
        initial_weights: Sequence[np.ndarray] | None = None,
    ) -> None:
        if n_dmps < 1:
            raise BoleroError(f"a DMP sequence needs at least one DMP, got n_dmps={n_dmps}")
        self.n_dmps = int(n_dmps)
        self.execution_times = execution_times
        self.dt = float(dt)
        self.n_features = n_features
        self.subgoals = subgoals
        self.learn_goal_velocities = bool(learn_goal_velocities)
        self.initial_weights = initial_weights
        self.x0: np.ndarray | None = None
        self.g: np.ndarray | None = None

    def init(self, n_inputs: int, n_outputs: int) -> None:
        if n_inputs != n_outputs or n_inputs % 3 != 0:
            raise BoleroError(
                f"Input and output dimensions must match and be 3 * n_task_dims values "
                f"(a DMP sequence), got {n_inputs} and {n_outputs}"
            )
        n = self.n_task_dims = n_inputs // 3
        times = np.ones(self.n_dmps) if self.execution_times is None else self.execution_times
        times = check_vector(times, "execution_times", self.n_dmps)
        features = 50 if self.n_features is None else self.n_features
        features = np.broadcast_to(np.asarray(features, dtype=int), (self.n_dmps,)).copy()
        # the resolved values, as BOLeRo shows them (init again gives the same)
        self.execution_times, self.n_features = times, features
        self.n_steps_per_dmp_ = np.maximum(1, np.round(times / self.dt).astype(int))
        self.first_step_ = np.concatenate(([0], np.cumsum(self.n_steps_per_dmp_)))
        if self.subgoals is None:
            goals = [np.zeros(n) for _ in range(self.n_dmps + 1)]
        else:
            goals = [check_vector(s, "subgoal", n) for s in self.subgoals]
            if len(goals) != self.n_dmps + 1:
                raise BoleroError(
                    f"expected {self.n_dmps + 1} subgoals (start and goal included), got {len(goals)}"
                )
        self.subgoals = goals
        self.subgoal_velocities = [np.zeros(n) for _ in range(self.n_dmps + 1)]
        mp = import_movement_primitives("dmp")
        cls = mp.DMPWithFinalVelocity if self.learn_goal_velocities else mp.DMP
        self.dmps_ = [
            cls(n, execution_time=float(self.n_steps_per_dmp_[i] * self.dt), dt=self.dt,
                n_weights_per_dim=int(features[i]))
            for i in range(self.n_dmps)
        ]
        if self.initial_weights is not None:
            if len(self.initial_weights) != self.n_dmps:
                raise BoleroError(
                    f"expected initial weights for {self.n_dmps} DMPs, got {len(self.initial_weights)}"
                )
            for dmp, w in zip(self.dmps_, self.initial_weights, strict=True):
                dmp.set_weights(check_vector(w, "initial_weights", dmp.n_weights))
        self._apply_meta_parameters()
        self.reset()

    def _apply_meta_parameters(self) -> None:
        if self.x0 is not None:
            self.subgoals[0] = check_vector(self.x0, "x0", self.n_task_dims)
        if self.g is not None:
            self.subgoals[-1] = check_vector(self.g, "g", self.n_task_dims)

    def set_meta_parameters(self, keys: Sequence[str], meta_parameters: Sequence) -> None:
        """Set the start ``x0`` or the final goal ``g``, shape (n_task_dims,)."""
        store_meta_parameters(self, keys, meta_parameters, ("x0", "g"), "DMPSequence",
                              none_unsets=False)
        if hasattr(self, "dmps_"):
            self._apply_meta_parameters()

    @property
    def n_steps(self) -> int:
        """Number of steps of the whole sequence (its start included)."""
        return int(self.first_step_[-1]) + 1

    def set_inputs(self, inputs: np.ndarray) -> None:
        n = self.n_task_dims
        self.last_y_[:] = inputs[:n]
        self.last_yd_[:] = inputs[n : 2 * n]

    def step(self) -> None:
        k = self.step_index_
        if k == 0:
            self.y_[:] = self.subgoals[0]
            self.yd_[:] = self.subgoal_velocities[0]
            self.ydd_[:] = 0.0
        elif k < self.n_steps:
            i = int(np.searchsorted(self.first_step_, k, side="left")) - 1
            dmp = self.dmps_[i]
            dmp.configure(
                start_y=self.subgoals[i], start_yd=self.subgoal_velocities[i],
                goal_y=self.subgoals[i + 1], goal_yd=self.subgoal_velocities[i + 1],
            )
            self._integrate(dmp, (k - 1 - self.first_step_[i]) * self.dt)
        else:
            self._hold()
        self.step_index_ = k + 1

    def can_step(self) -> bool:
        return self.step_index_ < self.n_steps

    def reset(self) -> None:
        n = self.n_task_dims
        self.last_y_ = self.subgoals[0].copy()
        self.last_yd_ = self.subgoal_velocities[0].copy()
        self.y_, self.yd_, self.ydd_ = np.zeros(n), np.zeros(n), np.zeros(n)
        self.step_index_ = 0

    @property
    def weights(self) -> list[np.ndarray]:
        """Weights of each DMP, shape (n_task_dims * n_features[i],) (copies)."""
        return [d.get_weights().copy() for d in self.dmps_]

    @property
    def n_weights(self) -> int:
        """Number of weights of all DMPs together."""
        return int(sum(d.n_weights for d in self.dmps_))

    def _check_subgoal_index(self, index: int) -> int:
        if not -len(self.subgoals) <= index < len(self.subgoals):
            raise BoleroError(f"subgoal index {index} out of range: there are "
                              f"{len(self.subgoals)} subgoals (start and goal included)")
        return int(index)

    def get_subgoal(self, index: int) -> np.ndarray:
        """Subgoal ``index`` (0: start, ``n_dmps``: goal), shape (n_task_dims,)."""
        return self.subgoals[self._check_subgoal_index(index)].copy()

    def set_subgoal(self, index: int, value) -> None:
        """Replace subgoal ``index`` (0: start, ``n_dmps``: goal)."""
        self.subgoals[self._check_subgoal_index(index)] = check_vector(
            value, "subgoal", self.n_task_dims)

    def get_subgoal_velocity(self, index: int) -> np.ndarray:
        """Velocity at subgoal ``index``, shape (n_task_dims,)."""
        return self.subgoal_velocities[self._check_subgoal_index(index)].copy()

    def set_subgoal_velocity(self, index: int, value) -> None:
        """Replace the velocity at subgoal ``index``."""
        self.subgoal_velocities[self._check_subgoal_index(index)] = check_vector(
            value, "subgoal velocity", self.n_task_dims)

    def get_n_params(self) -> int:
        n_params = self.n_weights + (self.n_dmps - 1) * self.n_task_dims
        if self.learn_goal_velocities:
            n_params += (self.n_dmps + 1) * self.n_task_dims
        return int(n_params)

    def get_params(self) -> np.ndarray:
        """Weights of every DMP, intermediate subgoals, (subgoal velocities)."""
        parts = [d.get_weights() for d in self.dmps_] + list(self.subgoals[1:-1])
        if self.learn_goal_velocities:
            parts += list(self.subgoal_velocities)
        return np.concatenate(parts)

    def set_params(self, params: np.ndarray) -> None:
        params = check_vector(params, "params", self.get_n_params())
        offset = 0
        for dmp in self.dmps_:
            dmp.set_weights(params[offset : offset + dmp.n_weights])
            offset += int(dmp.n_weights)
        n = self.n_task_dims
        for i in range(1, self.n_dmps):
            self.subgoals[i] = params[offset : offset + n].copy()
            offset += n
        if self.learn_goal_velocities:
            for i in range(self.n_dmps + 1):
                self.subgoal_velocities[i] = params[offset : offset + n].copy()
                offset += n

    def trajectory(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Open-loop positions, velocities, accelerations, each shape (n_steps, n_task_dims)."""
        return self._open_loop_from(self.subgoals[0])
