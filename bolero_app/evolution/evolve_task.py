"""The evaluation task of ``bolero evolve``: graphs on the locomotion benchmark.

:class:`GraphLocomotionTask` is a picklable front of
:class:`locomotion_env.LocomotionTask` for process pools and Dask: its model and
rollout threads are made lazily in each process. The environment already groups
the open-loop graphs of a batch by structure (one stacked compiled run each) and
keeps compiled code per structure, so nothing is compiled here; an earlier
per-graph evaluator cache in this class cost about 15 % of a batch for nothing.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

__all__ = ["GraphLocomotionTask"]


class GraphLocomotionTask:
    """Scores BAGEL graphs with the paper's fitness; picklable for the process pool.

    Parameters
    ----------
    env_config : locomotion_env.EnvConfig or mapping
        The environment.
    nthread : int, optional
        ``mujoco.rollout`` threads per batch; default
        :func:`bolero_core.parallel.worker_threads` (1 in a pool worker, all cores in
        the main process).

    Attributes
    ----------
    failure_fitness : float
        Fitness of an evaluation that failed (``locomotion_env.FAILURE_FITNESS``).
    evaluations_ : int
        Graphs evaluated so far in this process.
    """

    def __init__(self, env_config: Any, nthread: int | None = None) -> None:
        from locomotion_env import FAILURE_FITNESS, EnvConfig

        self.env_config = (env_config if isinstance(env_config, EnvConfig)
                           else EnvConfig.from_mapping(env_config))
        self.nthread = nthread
        self.failure_fitness = float(FAILURE_FITNESS)
        self._reset_state()

    def _reset_state(self) -> None:
        self._task = None
        self.evaluations_ = 0

    def __getstate__(self) -> dict:
        return {"env_config": self.env_config, "nthread": self.nthread,
                "failure_fitness": self.failure_fitness}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._reset_state()

    @property
    def task(self) -> Any:
        """The ``locomotion_env.LocomotionTask`` of this process."""
        if self._task is None:
            from bolero_core.parallel import worker_threads
            from locomotion_env import LocomotionTask

            n = worker_threads() if self.nthread is None else self.nthread
            self._task = LocomotionTask(self.env_config, nthread=n)
        return self._task

    def close(self) -> None:
        """Stop the rollout threads of this process."""
        if self._task is not None:
            self._task.close()

    def evaluate_batch(self, candidates: Sequence[Any], seeds: Sequence[int]) -> list:
        """Score graphs, results in input order (see ``LocomotionTask.evaluate_batch``)."""
        self.evaluations_ += len(candidates)
        return self.task.evaluate_batch(candidates, seeds)

    def __call__(self, candidate: Any, seed: int) -> Any:
        """Score one graph."""
        return self.evaluate_batch([candidate], [seed])[0]
