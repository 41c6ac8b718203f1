"""Cheap picklable tasks for testing back-ends and checking a cluster.

They live in the package (not in ``tests/``) so that spawned pool workers and
remote Dask workers can import them. Candidates are numbers; the fitness
depends only on the candidate and the seed, so every back-end must return the
same results.
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ..evaluation import EvaluationResult

__all__ = ["BatchQuadraticTask", "ProbeTask", "QuadraticTask", "expected_fitness"]


def expected_fitness(candidate: float | np.ndarray, seed: int) -> float:
    """The fitness :class:`QuadraticTask` gives ``candidate`` with ``seed``.

    Parameters
    ----------
    candidate : float or array, shape (n_params,)
    seed : int
    """
    rng = np.random.default_rng(int(seed))
    x = np.asarray(candidate, dtype=float)
    return float(np.sum((x - 3.0) ** 2) + rng.normal(scale=0.1))


class QuadraticTask:
    """``(candidate - 3)^2`` plus seeded noise, with optional busy work.

    Parameters
    ----------
    work : float
        Seconds of CPU spinning per evaluation (stands in for a simulation).
    """

    def __init__(self, work: float = 0.0) -> None:
        self.work = float(work)

    def __call__(self, candidate: float | np.ndarray, seed: int) -> EvaluationResult:
        if self.work > 0:
            end = time.process_time() + self.work
            while time.process_time() < end:
                pass
        distance = float(np.linalg.norm(np.subtract(candidate, 3.0)))
        return EvaluationResult(expected_fitness(candidate, seed), {"distance": distance})


class BatchQuadraticTask(QuadraticTask):
    """:class:`QuadraticTask` with an ``evaluate_batch`` that logs its chunk sizes.

    Parameters
    ----------
    log_dir : str or Path, optional
        Each batch call appends its size to ``log_dir/batches-<pid>.txt``.
    """

    def __init__(self, log_dir: str | os.PathLike | None = None) -> None:
        super().__init__()
        self.log_dir = None if log_dir is None else str(log_dir)

    def evaluate_batch(
        self, candidates: Sequence[float], seeds: Sequence[int]
    ) -> list[EvaluationResult]:
        """Evaluate a chunk; results equal the single calls'."""
        if self.log_dir is not None:
            with open(Path(self.log_dir) / f"batches-{os.getpid()}.txt", "a") as f:
                f.write(f"{len(candidates)}\n")
        return [self(c, s) for c, s in zip(candidates, seeds, strict=True)]


class ProbeTask(QuadraticTask):
    """A task that misbehaves on chosen candidates, for fault tests.

    Every result reports the process id that computed it (``metrics["pid"]``).

    Parameters
    ----------
    directory : str or Path
        Where the task writes ``started-<candidate>-<pid>`` markers and looks
        for ``gate``.
    block_on : float, optional
        This candidate waits until ``directory/gate`` exists (so a test can
        kill its worker mid-batch, deterministically).
    hang_on : float, optional
        This candidate sleeps ``hang_seconds`` (a hung simulation).
    hang_seconds : float
    raise_on : float, optional
        This candidate raises ``RuntimeError``.
    crash_on : float, optional
        This candidate kills its own process (a simulator segfault).
    """

    def __init__(
        self,
        directory: str | os.PathLike,
        block_on: float | None = None,
        hang_on: float | None = None,
        hang_seconds: float = 600.0,
        raise_on: float | None = None,
        crash_on: float | None = None,
    ) -> None:
        super().__init__()
        self.directory = str(directory)
        self.block_on, self.hang_on, self.hang_seconds = block_on, hang_on, float(hang_seconds)
        self.raise_on, self.crash_on = raise_on, crash_on

    def __call__(self, candidate: float, seed: int) -> EvaluationResult:
        pid = os.getpid()
        Path(self.directory, f"started-{candidate:g}-{pid}").touch()
        if candidate == self.block_on:
            while not Path(self.directory, "gate").exists():
                time.sleep(0.01)
        if candidate == self.hang_on:
            time.sleep(self.hang_seconds)
        if candidate == self.raise_on:
            raise RuntimeError(f"candidate {candidate:g} is broken")
        if candidate == self.crash_on:
            os._exit(13)
        result = super().__call__(candidate, seed)
        result.metrics["pid"] = float(pid)
        return result
