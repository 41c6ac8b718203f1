"""What every back-end shares: running a chunk of evaluations and the retry policy.

The policy lives here, not in each back-end, so that a timed-out or lost
evaluation ends the same way whichever back-end ran it (DESIGN.md section 10).
"""

from __future__ import annotations

import logging
import math
import os
import signal
import traceback
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

from ..evaluation import EvaluationResult, Task
from .errors import ParallelError

__all__ = [
    "DEFAULT_FAILURE_FITNESS",
    "EvaluatorStats",
    "LazyBatch",
    "Ledger",
    "THREADS_VARIABLE",
    "available_cores",
    "check_batch",
    "evaluate_chunk",
    "failure_fitness_of",
    "chunk_plan",
    "even_chunks",
    "guided_chunks",
    "has_batch_method",
    "terminal_signals_blocked",
    "worker_threads",
]

# One logger for every back-end: a command line shows its warnings as one line each.
logger = logging.getLogger("bolero_core.parallel")

#: Fitness of an evaluation that did not complete (timed out, killed its worker,
#: raised), when the task has no ``failure_fitness`` attribute. Worse than any
#: locomotion fitness: a collision scores at most 1e8 (DESIGN.md section 6).
DEFAULT_FAILURE_FITNESS = 1e9

#: Environment variable telling a task how many threads one evaluation batch may
#: use in this process (set to 1 inside pool and Dask workers, which already use
#: one process per core).
THREADS_VARIABLE = "BOLERO_EVAL_THREADS"


def available_cores() -> int:
    """Number of cores this process may run on (CPU affinity, e.g. under SLURM)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def worker_threads() -> int:
    """Threads one batch of evaluations may use here (for ``mujoco.rollout``'s ``nthread``).

    Returns
    -------
    n_threads : int
        1 inside a pool or Dask worker, all available cores in the main process.
    """
    value = os.environ.get(THREADS_VARIABLE, "")
    return int(value) if value.isdigit() and int(value) > 0 else available_cores()


@contextmanager
def terminal_signals_blocked() -> Iterator[None]:
    """Block Ctrl-C (SIGINT) in this thread while worker processes or their threads start.

    A terminal sends Ctrl-C to every process of its foreground group, workers
    included. A signal mask is inherited by threads and child processes and
    survives ``exec``, so a worker started inside never sees Ctrl-C, not even
    while it imports (the main process handles it and stops the workers itself).
    A Ctrl-C that arrives meanwhile is delivered when the block ends.
    """
    if not hasattr(signal, "pthread_sigmask"):  # Windows: no signal masks
        yield
        return
    # Starting multiprocessing's resource tracker unblocks SIGINT in the calling thread
    # (CPython does so after it spawned the tracker): start it first, once.
    from multiprocessing import resource_tracker

    resource_tracker.ensure_running()
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def failure_fitness_of(task: Task, failure_fitness: float | None = None) -> float:
    """The fitness recorded for a failed evaluation.

    Parameters
    ----------
    task : callable
        Its ``failure_fitness`` attribute, when it has one, is the default.
    failure_fitness : float, optional
        Overrides the task's value.
    """
    if failure_fitness is None:
        failure_fitness = getattr(task, "failure_fitness", DEFAULT_FAILURE_FITNESS)
    value = float(failure_fitness)
    if math.isnan(value):
        raise ParallelError("failure_fitness must be a number, got NaN")
    return value


def has_batch_method(task: Task) -> bool:
    """True when the task evaluates whole chunks (``task.evaluate_batch``)."""
    return callable(getattr(task, "evaluate_batch", None))


def guided_chunks(n: int, workers: int) -> list[int]:
    """Chunk sizes for a batch task: large first, single candidates last.

    Each chunk takes ``1 / (2 workers)`` of what is left, so the first chunks share the
    set-up of a batch (one compiled evaluator, one rollout) and the last ones, of one
    candidate each, even out the workers' finishing times at the end of a generation.
    A task's results do not depend on its chunks (:func:`evaluate_chunk`).

    Parameters
    ----------
    n : int
        Candidates in the batch.
    workers : int
        Workers (or worker threads) that evaluate it.

    Returns
    -------
    sizes : list of int
        Adding up to ``n``.
    """
    sizes, left = [], int(n)
    while left > 0:
        size = max(1, math.ceil(left / (2 * max(1, workers))))
        sizes.append(size)
        left -= size
    return sizes


def even_chunks(n: int, workers: int) -> list[int]:
    """One chunk per worker, sizes differing by at most one (adding up to ``n``).

    For a task whose cost per candidate falls with the chunk's size (a batched closed-loop
    evaluation shares every control step's overhead among the chunk's candidates).
    """
    parts = max(1, min(int(n), int(workers)))
    base, extra = divmod(int(n), parts)
    return [base + 1] * extra + [base] * (parts - extra)


def chunk_plan(task: Task, candidates: Sequence[Any], workers: int) -> int | list[int]:
    """How a back-end cuts a batch when its ``chunk_size`` is not set.

    A task without ``evaluate_batch`` takes one candidate at a time. A task may say how
    its batch is best cut: ``task.chunk_sizes(candidates, workers)`` returns the sizes, or
    None for no preference. Otherwise :func:`guided_chunks`. The chunks never change a
    result (:func:`evaluate_chunk`), only the time.
    """
    if not has_batch_method(task):
        return 1
    preferred = getattr(task, "chunk_sizes", None)
    sizes = preferred(candidates, workers) if callable(preferred) else None
    return list(sizes) if sizes is not None else guided_chunks(len(candidates), workers)


class LazyBatch(Sequence):
    """The candidates of a batch, each made from its item when first needed.

    ``LazyBatch(genomes, to_candidate)[i]`` is ``to_candidate(genomes[i])``, computed
    once. A back-end that sends chunks as workers become free makes the candidates of
    the first chunks, sends them, and makes the others while those are evaluated,
    instead of making them all before the first evaluation starts.

    Parameters
    ----------
    items : sequence
    convert : callable
        ``convert(item) -> candidate``.
    """

    def __init__(self, items: Sequence[Any], convert: Callable[[Any], Any]) -> None:
        self._items = list(items)
        self._convert = convert
        self._made: list[Any] = [_NOT_MADE] * len(self._items)

    def __len__(self) -> int:
        return len(self._items)

    def __getitem__(self, i):  # type: ignore[override]
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(len(self)))]
        if self._made[i] is _NOT_MADE:
            self._made[i] = self._convert(self._items[i])
        return self._made[i]

    def peek(self, i: int) -> Any:
        """Candidate ``i`` if it was made already, else None (nothing is made)."""
        made = self._made[i]
        return None if made is _NOT_MADE else made


_NOT_MADE = object()


def check_batch(candidates: Sequence[Any], seeds: Sequence[int]) -> list[int]:
    """Validate a batch and return its seeds as Python ints."""
    if len(candidates) != len(seeds):
        raise ValueError(f"got {len(candidates)} candidates but {len(seeds)} seeds")
    return [int(s) for s in seeds]


def _failed(fitness: float, error: str) -> EvaluationResult:
    return EvaluationResult(fitness, {}, failed=True, error=error)


def _describe(exc: BaseException) -> str:
    last = traceback.extract_tb(exc.__traceback__)[-1:] if exc.__traceback__ else []
    where = f" (at {last[0].filename}:{last[0].lineno})" if last else ""
    return f"{type(exc).__name__}: {exc}{where}"


def _checked(result: Any, fitness: float) -> EvaluationResult:
    if isinstance(result, EvaluationResult):
        return result
    return _failed(fitness, f"the task returned {type(result).__name__}, not an EvaluationResult")


def evaluate_chunk(
    task: Task, candidates: Sequence[Any], seeds: Sequence[int], failure_fitness: float
) -> list[EvaluationResult]:
    """Evaluate a chunk where the task lives; an exception fails only its evaluation.

    A task with ``evaluate_batch`` always gets its candidates through it, even a
    chunk of one, so that results do not depend on how a batch was chunked.
    If the batch call raises, its candidates are evaluated one by one to find
    the culprit.

    Parameters
    ----------
    task : callable
        ``task(candidate, seed) -> EvaluationResult``.
    candidates : sequence, length n
    seeds : sequence of int, length n
    failure_fitness : float
        Fitness of an evaluation that raised.

    Returns
    -------
    results : list of EvaluationResult, length n
    """
    if has_batch_method(task):
        try:
            results = list(task.evaluate_batch(list(candidates), [int(s) for s in seeds]))
        except Exception:  # isolate the evaluation that raised below
            results = None
        if results is not None and len(results) == len(candidates):
            return [_checked(r, failure_fitness) for r in results]
        if len(candidates) > 1:
            return [
                r
                for c, s in zip(candidates, seeds, strict=True)
                for r in evaluate_chunk(task, [c], [s], failure_fitness)
            ]
        try:
            results = list(task.evaluate_batch([candidates[0]], [int(seeds[0])]))
        except Exception as exc:
            return [_failed(failure_fitness, _describe(exc))]
        if len(results) != 1:
            return [_failed(failure_fitness, f"evaluate_batch returned {len(results)} results for 1")]
        return [_checked(results[0], failure_fitness)]
    out = []
    for c, s in zip(candidates, seeds, strict=True):
        try:
            out.append(_checked(task(c, int(s)), failure_fitness))
        except Exception as exc:
            out.append(_failed(failure_fitness, _describe(exc)))
    return out


@dataclass
class EvaluatorStats:
    """Counters of one evaluator's infrastructure events, since it was built.

    Attributes
    ----------
    evaluations : int
        Results returned.
    timeouts : int
        Attempts stopped because they ran past the timeout.
    worker_losses : int
        Chunks whose worker process died under them.
    worker_starts : int
        Worker processes started, replacements included.
    failed : int
        Evaluations recorded as failed by the back-end (not by the task).
    max_in_flight : int
        Most chunks submitted and not yet returned at one time.
    busy_seconds : float
        Wall time workers spent evaluating the chunks they returned (s; the pool only),
        to tell time lost waiting for stragglers from time spent evaluating.
    """

    evaluations: int = 0
    timeouts: int = 0
    worker_losses: int = 0
    worker_starts: int = 0
    failed: int = 0
    max_in_flight: int = 0
    busy_seconds: float = 0.0


@dataclass
class Ledger:
    """Bookkeeping of one batch: what is pending, what is done, what to retry.

    A chunk (several indices) that times out or loses its worker is split into
    single evaluations, since the culprit is unknown. A single evaluation gets
    ``retries`` more attempts after a timeout, and is failed once it has lost
    ``max_losses`` workers (a candidate that crashes the simulator must not
    stall the run).

    Parameters
    ----------
    n : int
        Batch size.
    chunk_size : int or sequence of int
        Indices per job at the start: one size for all, or the size of each job in turn.
    timeout : float or None
        Seconds per evaluation.
    retries : int
        Extra attempts after a timeout.
    max_losses : int
        Worker deaths one evaluation may cause before it is failed.
    failure_fitness : float
    stats : EvaluatorStats
        Updated in place.
    """

    n: int
    chunk_size: int | Sequence[int]
    timeout: float | None
    retries: int
    max_losses: int
    failure_fitness: float
    stats: EvaluatorStats
    results: list[EvaluationResult | None] = field(init=False)
    pending: deque[tuple[int, ...]] = field(init=False)
    _timeouts: list[int] = field(init=False)
    _losses: list[int] = field(init=False)
    _left: int = field(init=False)

    def __post_init__(self) -> None:
        self.results = [None] * self.n
        if isinstance(self.chunk_size, int):
            step = max(1, self.chunk_size)
            sizes = [step] * math.ceil(self.n / step)
        else:
            sizes = [max(1, int(k)) for k in self.chunk_size]
        self.pending = deque()
        start = 0
        for size in sizes:
            if start < self.n:
                self.pending.append(tuple(range(start, min(start + size, self.n))))
                start += size
        if start < self.n:
            self.pending.append(tuple(range(start, self.n)))
        self._timeouts = [0] * self.n
        self._losses = [0] * self.n
        self._left = self.n

    @property
    def done(self) -> bool:
        """True when every index has a result."""
        return self._left == 0

    def next_job(self) -> tuple[int, ...] | None:
        """The next chunk of indices to run, or None."""
        return self.pending.popleft() if self.pending else None

    def take(self, k: int) -> tuple[int, ...]:
        """Remove and return the ``k``-th pending chunk (0 is the next)."""
        job = self.pending[k]
        del self.pending[k]
        return job

    def deadline(self, job: tuple[int, ...]) -> float | None:
        """Seconds a job may run (the timeout per evaluation times its size)."""
        return None if self.timeout is None else self.timeout * len(job)

    def complete(self, job: tuple[int, ...], results: Sequence[EvaluationResult]) -> None:
        """Record the results of a job, in its order."""
        if len(results) != len(job):
            raise ParallelError(f"a worker returned {len(results)} results for {len(job)}")
        for i, r in zip(job, results, strict=True):
            self._set(i, r)

    def timed_out(self, job: tuple[int, ...]) -> None:
        """A job ran past its deadline and was stopped."""
        self.stats.timeouts += 1
        if self._split(job):
            logger.warning("%d evaluations ran past their %g s; their worker was stopped and "
                           "they run again one by one", len(job), self.deadline(job))
            return
        (i,) = job
        self._timeouts[i] += 1
        if self._timeouts[i] > self.retries:
            self._fail(i, f"timed out after {self.timeout:g} s ({self._timeouts[i]} attempts)")
            logger.warning("an evaluation timed out %d times (%g s each); it is recorded as "
                           "failed", self._timeouts[i], self.timeout)
        else:
            self.pending.appendleft(job)
            logger.warning("an evaluation ran past its %g s timeout; its worker was stopped and "
                           "it runs again on a new one", self.timeout)

    def lost(self, job: tuple[int, ...], reason: str, final: bool = False) -> None:
        """The worker running a job died; ``final`` when the engine retried already."""
        self.stats.worker_losses += 1
        if self._split(job):
            logger.warning("a worker process died (%s) while it ran %d evaluations; they run "
                           "again one by one, no results are lost", reason, len(job))
            return
        (i,) = job
        self._losses[i] += 1
        if final or self._losses[i] >= self.max_losses:
            self._fail(i, f"its worker process died ({reason})")
            logger.warning("an evaluation is recorded as failed: its worker process died %d "
                           "times (%s)", self._losses[i], reason)
        else:
            self.pending.appendleft(job)
            logger.warning("a worker process died (%s); its evaluation runs again on another "
                           "worker, no results are lost", reason)

    def _split(self, job: tuple[int, ...]) -> bool:
        if len(job) == 1:
            return False
        self.pending.extendleft((i,) for i in reversed(job))
        return True

    def _fail(self, i: int, error: str) -> None:
        self.stats.failed += 1
        self._set(i, _failed(self.failure_fitness, error))

    def _set(self, i: int, result: EvaluationResult) -> None:
        if self.results[i] is None:
            self._left -= 1
            self.stats.evaluations += 1
        self.results[i] = result
