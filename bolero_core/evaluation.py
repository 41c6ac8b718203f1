"""The batch evaluation interface (DESIGN.md section 8).

An :class:`Evaluator` maps a batch of candidates (graphs, behaviours, parameter
vectors) to :class:`EvaluationResult` records with a picklable *task*: a callable
``task(candidate, seed) -> EvaluationResult``. Back-ends (in process, local
processes, Dask) differ only in where the task runs; each evaluation carries its
own seed, so results never depend on the back-end or the worker count.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

__all__ = ["EvaluationResult", "Evaluator", "InProcessEvaluator", "Task"]


@dataclass
class EvaluationResult:
    """Outcome of one evaluation.

    Attributes
    ----------
    fitness : float
        Cost, minimised (as the paper's fitness). The reward is ``-fitness``.
    metrics : dict of str to float
        Every term the evaluation measured.
    failed : bool
        True when the evaluation did not complete (diverged, crashed, timed out).
    error : str
        Why it failed; empty otherwise.
    """

    fitness: float
    metrics: dict[str, float] = field(default_factory=dict)
    failed: bool = False
    error: str = ""

    @property
    def reward(self) -> float:
        """Feedback in bolero_core's convention (maximised)."""
        return -self.fitness

    def __post_init__(self) -> None:
        self.fitness = float(self.fitness)
        if math.isnan(self.fitness):
            raise ValueError("an evaluation's fitness must not be NaN; mark it failed instead")


Task = Callable[[Any, int], EvaluationResult]


class Evaluator(ABC):
    """Maps a batch of candidates to evaluation results, in input order.

    Parameters
    ----------
    task : callable
        ``task(candidate, seed) -> EvaluationResult``; must be picklable for
        back-ends that run it in other processes.
    """

    def __init__(self, task: Task) -> None:
        self.task = task

    @abstractmethod
    def map(self, candidates: Sequence[Any], seeds: Sequence[int]) -> list[EvaluationResult]:
        """Evaluate ``candidates[i]`` with ``seeds[i]``; results in the same order."""

    def close(self) -> None:
        """Release workers and other resources."""
        return None

    def __enter__(self) -> Evaluator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class InProcessEvaluator(Evaluator):
    """Runs every evaluation in the calling process, one after another."""

    def map(self, candidates: Sequence[Any], seeds: Sequence[int]) -> list[EvaluationResult]:
        if len(candidates) != len(seeds):
            raise ValueError(f"got {len(candidates)} candidates but {len(seeds)} seeds")
        return [self.task(c, int(s)) for c, s in zip(candidates, seeds, strict=True)]
