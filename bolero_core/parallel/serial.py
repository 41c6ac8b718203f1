"""In-process evaluation with the same failure handling as the worker back-ends."""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from typing import Any

from ..evaluation import EvaluationResult, InProcessEvaluator, Task
from .common import EvaluatorStats, check_batch, evaluate_chunk, failure_fitness_of

__all__ = ["SerialEvaluator"]


class SerialEvaluator(InProcessEvaluator):
    """Runs a batch in the calling process (``--workers 1``).

    Unlike :class:`~bolero_core.evaluation.InProcessEvaluator`, a task that
    raises fails only its evaluation (with the failure fitness), and a task with
    ``evaluate_batch`` gets the whole batch at once, so its ``mujoco.rollout``
    threads use every core. Results equal the worker back-ends' results.

    Parameters
    ----------
    task : callable
        ``task(candidate, seed) -> EvaluationResult``.
    failure_fitness : float, optional
        Fitness of an evaluation that raised; default the task's
        ``failure_fitness`` attribute, else
        :data:`~bolero_core.parallel.common.DEFAULT_FAILURE_FITNESS`.
    timeout : float, optional
        Not enforceable in process (a running simulation cannot be stopped
        from inside); a value gives a warning. Use a process pool for it.

    Attributes
    ----------
    stats : EvaluatorStats
    """

    def __init__(
        self, task: Task, failure_fitness: float | None = None, timeout: float | None = None
    ) -> None:
        super().__init__(task)
        self.failure_fitness = failure_fitness_of(task, failure_fitness)
        self.stats = EvaluatorStats()
        if timeout is not None:
            warnings.warn(
                "an in-process evaluator cannot stop a hung evaluation; the timeout is "
                "ignored (use workers >= 2 for timeouts)",
                stacklevel=2,
            )

    def map(self, candidates: Sequence[Any], seeds: Sequence[int]) -> list[EvaluationResult]:
        seeds = check_batch(candidates, seeds)
        if not candidates:
            return []
        results = evaluate_chunk(self.task, list(candidates), seeds, self.failure_fitness)
        self.stats.evaluations += len(results)
        return results
