"""A local pool of worker processes, one per core by default.

Each worker is a process with its own pipe, so the parent always knows which
evaluations a worker runs: a worker that dies (killed, segfault) costs only its
own evaluations, which run again on a replacement; a worker that runs past its
deadline is killed and replaced, and its evaluation retried. The task is sent
once per worker process, so a model loaded lazily by the task loads once per
process. (``concurrent.futures.ProcessPoolExecutor`` breaks as a whole when
one worker dies, cannot say which work was lost, and has no way to stop one
hung worker before Python 3.14.)
"""

from __future__ import annotations

import itertools
import math
import multiprocessing
import os
import pickle
import signal
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from multiprocessing.connection import Connection, wait
from typing import Any

from ..evaluation import EvaluationResult, Evaluator, Task
from .common import (
    THREADS_VARIABLE,
    EvaluatorStats,
    LazyBatch,
    Ledger,
    available_cores,
    check_batch,
    chunk_plan,
    evaluate_chunk,
    failure_fitness_of,
    terminal_signals_blocked,
)
from .errors import ParallelError

__all__ = ["ProcessPoolEvaluator", "default_start_method"]

# Give up when this many worker processes in a row die before loading the task.
_MAX_START_FAILURES = 3

# One process per core already: BLAS/OpenMP thread pools in each worker would only compete
# (Dask's nanny sets the same). Set where a worker starts, unless the user chose a value.
_WORKER_ENVIRONMENT = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
                       "MKL_NUM_THREADS": "1", THREADS_VARIABLE: "1"}


@contextmanager
def _worker_environment() -> Iterator[None]:
    """Environment of worker processes started inside (a forkserver keeps the one it got)."""
    added = {k: v for k, v in _WORKER_ENVIRONMENT.items() if k not in os.environ}
    os.environ.update(added)
    try:
        yield
    finally:
        for key in added:
            os.environ.pop(key, None)


# Jobs looked at when choosing what an idle worker runs next, and structures remembered
# per worker (a task caches a bounded number of compiled structures).
_AFFINITY_WINDOW = 3
_STRUCTURES_KEPT = 32


def _structures(candidates: Sequence[Any], job: tuple[int, ...]) -> set[str]:
    """Digests of the packed graphs (:mod:`.packing`) among a job's candidates made so far."""
    peek = candidates.peek if isinstance(candidates, LazyBatch) else candidates.__getitem__
    return {d for i in job if isinstance(d := getattr(peek(i), "digest", None), str)}


def default_start_method() -> str:
    """``forkserver`` where it exists (fast replacements, no fork of a threaded parent), else ``spawn``."""
    return "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"


def _worker_main(conn: Connection, task_bytes: bytes, failure_fitness: float) -> None:
    """Body of a worker process: load the task once, then evaluate chunks until told to stop."""
    # Ctrl-C is the parent's to handle; it then stops the workers. (Started with Ctrl-C
    # blocked; ignoring it also discards one that is pending.)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    os.environ[THREADS_VARIABLE] = "1"
    try:
        task = pickle.loads(task_bytes)
    except BaseException as exc:
        conn.send(("error", f"{type(exc).__name__}: {exc}"))
        return
    conn.send(("ready", os.getpid()))
    while True:
        try:
            message = conn.recv()
        except (EOFError, OSError):
            return
        if message is None:
            return
        job_id, candidates, seeds = message
        started = time.perf_counter()
        results = evaluate_chunk(task, candidates, seeds, failure_fitness)
        try:
            conn.send(("done", job_id, results, time.perf_counter() - started))
        except OSError:  # the parent is gone (killed): nobody waits for the result
            return


class _Worker:
    """One worker process, its pipe and the job it runs."""

    def __init__(self, ctx: Any, task_bytes: bytes, failure_fitness: float) -> None:
        self.conn, child = ctx.Pipe(duplex=True)
        self.process = ctx.Process(
            target=_worker_main, args=(child, task_bytes, failure_fitness), daemon=True,
            name="bolero-eval-worker",
        )
        self.process.start()
        child.close()
        self.ready = False
        self.job: tuple[int, ...] | None = None
        self.job_id = -1
        self.deadline = math.inf
        self.structures: set[str] = set()  # digests of the packed graphs it was sent

    @property
    def pid(self) -> int | None:
        return self.process.pid

    def send(self, job_id: int, job: tuple[int, ...], candidates: list, seeds: list,
             seconds: float | None) -> None:
        self.job, self.job_id = job, job_id
        self.deadline = math.inf if seconds is None else time.monotonic() + seconds
        self.conn.send((job_id, candidates, seeds))

    def kill(self) -> None:
        if self.process.is_alive():
            self.process.kill()
        self.process.join(timeout=5.0)
        self.conn.close()

    def stop(self) -> None:
        try:
            self.conn.send(None)
        except OSError:
            pass
        self.process.join(timeout=2.0)
        self.kill()


class ProcessPoolEvaluator(Evaluator):
    """Evaluates batches on local worker processes (the default back-end).

    Parameters
    ----------
    task : callable
        ``task(candidate, seed) -> EvaluationResult``, picklable and importable
        by a fresh interpreter (defined in a module, not in ``__main__`` of an
        interactive session). A task with ``evaluate_batch(candidates, seeds)``
        gets chunks of candidates.
    n_workers : int, optional
        Worker processes; default one per available core.
    timeout : float, optional
        Seconds one evaluation may run before its worker is killed; the
        evaluation is then retried ``retries`` times and recorded as failed.
        None waits forever.
    retries : int
        Extra attempts after a timeout.
    failure_fitness : float, optional
        Fitness of a failed evaluation; default the task's ``failure_fitness``
        attribute, else :data:`~bolero_core.parallel.common.DEFAULT_FAILURE_FITNESS`.
    chunk_size : int, optional
        Candidates per message to a worker. Default 1 for a plain task, and
        ``ceil(n / (2 n_workers))`` for a task with ``evaluate_batch``.
    max_worker_losses : int
        Worker deaths one evaluation may cause before it is recorded as failed.
    start_method : str, optional
        ``"forkserver"`` or ``"spawn"``; default :func:`default_start_method`.
        ``fork`` is refused: MuJoCo and threads do not survive it.

    Attributes
    ----------
    stats : EvaluatorStats
    """

    def __init__(
        self,
        task: Task,
        n_workers: int | None = None,
        timeout: float | None = None,
        retries: int = 1,
        failure_fitness: float | None = None,
        chunk_size: int | None = None,
        max_worker_losses: int = 3,
        start_method: str | None = None,
    ) -> None:
        super().__init__(task)
        self.n_workers = available_cores() if n_workers is None else int(n_workers)
        if self.n_workers < 1:
            raise ParallelError(f"n_workers must be at least 1, got {n_workers}")
        if timeout is not None and not timeout > 0:
            raise ParallelError(f"timeout must be positive seconds, got {timeout}")
        if retries < 0 or max_worker_losses < 1:
            raise ParallelError("retries must be >= 0 and max_worker_losses >= 1")
        if chunk_size is not None and chunk_size < 1:
            raise ParallelError(f"chunk_size must be at least 1, got {chunk_size}")
        self.timeout, self.retries, self.chunk_size = timeout, int(retries), chunk_size
        self.max_worker_losses = int(max_worker_losses)
        self.failure_fitness = failure_fitness_of(task, failure_fitness)
        method = start_method or default_start_method()
        if method not in ("forkserver", "spawn"):
            raise ParallelError(f"start_method must be 'forkserver' or 'spawn', got {method!r}")
        self._ctx = multiprocessing.get_context(method)
        try:
            self._task_bytes = pickle.dumps(task)
        except Exception as exc:
            raise ParallelError(f"the task {task!r} cannot be pickled for worker processes: {exc}") from exc
        self.stats = EvaluatorStats()
        self._workers: list[_Worker] = []
        self._next_job_id = 0
        self._start_failures = 0
        self._closed = False
        self._fill()

    # -- workers ---------------------------------------------------------------------------

    def worker_pids(self, timeout: float = 30.0) -> list[int]:
        """Process ids of the workers, once they have loaded the task."""
        end = time.monotonic() + timeout
        while not all(w.ready for w in self._workers) and time.monotonic() < end:
            self._poll(None, min(0.5, max(0.0, end - time.monotonic())))
        return [w.pid for w in self._workers if w.pid is not None]

    def _fill(self) -> None:
        if len(self._workers) >= self.n_workers:
            return
        # Ctrl-C blocked: a worker (and a forkserver started now) never sees the terminal's.
        with _worker_environment(), terminal_signals_blocked():
            while len(self._workers) < self.n_workers:
                self._workers.append(_Worker(self._ctx, self._task_bytes, self.failure_fitness))
                self.stats.worker_starts += 1

    def _replace(self, worker: _Worker, refill: bool = True) -> None:
        worker.kill()
        self._workers.remove(worker)
        if refill:
            self._fill()

    # -- batches ---------------------------------------------------------------------------

    def map(self, candidates: Sequence[Any], seeds: Sequence[int]) -> list[EvaluationResult]:
        if self._closed:
            raise ParallelError("this evaluator is closed")
        seeds = check_batch(candidates, seeds)
        if not candidates:
            return []
        if not isinstance(candidates, LazyBatch):
            candidates = list(candidates)
        self._fill()
        ledger = Ledger(
            n=len(candidates), chunk_size=self._chunk(candidates), timeout=self.timeout,
            retries=self.retries, max_losses=self.max_worker_losses,
            failure_fitness=self.failure_fitness, stats=self.stats,
        )
        try:
            while not ledger.done:
                self._dispatch(ledger, candidates, seeds)
                for job in ledger.pending:  # made while the workers evaluate (LazyBatch)
                    for i in job:
                        candidates[i]
                self._poll(ledger, None)
        except BaseException:
            # Results of the interrupted batch must not leak into the next one; the next
            # map starts replacements (none are started for a Ctrl-C that ends the run).
            for worker in [w for w in self._workers if w.job is not None]:
                self._replace(worker, refill=False)
            raise
        return list(ledger.results)

    def _chunk(self, candidates: Sequence[Any]) -> int | list[int]:
        if self.chunk_size is not None:
            return self.chunk_size
        return chunk_plan(self.task, candidates, self.n_workers)

    def _dispatch(self, ledger: Ledger, candidates: list, seeds: list[int]) -> None:
        for worker in self._workers:
            if not worker.ready or worker.job is not None:
                continue
            job = self._job_for(worker, ledger, candidates)
            if job is None:
                break
            worker.structures.update(_structures(candidates, job))
            if len(worker.structures) > _STRUCTURES_KEPT:  # as the task's caches forget
                worker.structures.clear()
            self._next_job_id += 1
            try:
                worker.send(self._next_job_id, job, [candidates[i] for i in job],
                            [seeds[i] for i in job], ledger.deadline(job))
            except OSError:  # died between two polls; the sentinel reports it
                pass
        busy = sum(w.job is not None for w in self._workers)
        self.stats.max_in_flight = max(self.stats.max_in_flight, busy)

    def _job_for(self, worker: _Worker, ledger: Ledger, candidates: Sequence[Any]
                 ) -> tuple[int, ...] | None:
        """The next job, or among the next few the one with the fewest graph structures
        this worker has not compiled yet (which worker runs a job never changes a result)."""
        window = list(itertools.islice(ledger.pending, _AFFINITY_WINDOW))
        if len(window) < 2:
            return ledger.next_job()
        new = [len(_structures(candidates, job) - worker.structures) for job in window]
        return ledger.take(new.index(min(new)))

    def _poll(self, ledger: Ledger | None, wait_for: float | None) -> None:
        """Wait for one event (a message, a dead worker, a deadline) and handle it."""
        if wait_for is None:
            soonest = min((w.deadline for w in self._workers), default=math.inf)
            wait_for = None if soonest == math.inf else max(0.0, soonest - time.monotonic())
        by_object: dict[Any, _Worker] = {}
        for w in self._workers:
            by_object[w.conn] = w
            by_object[w.process.sentinel] = w
        ready = wait(list(by_object), timeout=wait_for)
        handled: set[int] = set()
        for obj in ready:
            worker = by_object[obj]
            if id(worker) in handled or worker not in self._workers:
                continue
            handled.add(id(worker))
            self._handle(worker, ledger)
        now = time.monotonic()
        for worker in list(self._workers):
            if worker.job is not None and now > worker.deadline and ledger is not None:
                job = worker.job
                self._replace(worker)
                ledger.timed_out(job)

    def _handle(self, worker: _Worker, ledger: Ledger | None) -> None:
        try:
            message = worker.conn.recv() if worker.conn.poll() else None
        except (EOFError, OSError):
            message = None
        if message is None:
            if worker.process.is_alive():
                return  # a spurious wake-up
            self._on_death(worker, ledger)
            return
        kind = message[0]
        if kind == "ready":
            worker.ready = True
            self._start_failures = 0
        elif kind == "error":
            self.close()
            raise ParallelError(f"a worker process could not load the task: {message[1]}")
        elif kind == "done" and ledger is not None and message[1] == worker.job_id:
            job, worker.job, worker.deadline = worker.job, None, math.inf
            self.stats.busy_seconds += message[3]
            ledger.complete(job, message[2])

    def _on_death(self, worker: _Worker, ledger: Ledger | None) -> None:
        code = worker.process.exitcode
        job, started = worker.job, worker.ready
        self._replace(worker)
        if not started:
            self._start_failures += 1
            if self._start_failures >= _MAX_START_FAILURES:
                self.close()
                raise ParallelError(
                    f"{_MAX_START_FAILURES} worker processes in a row died before loading the "
                    f"task (last exit code {code}); a worker re-imports the main script, so it "
                    "needs an `if __name__ == '__main__':` guard and a file (not stdin)"
                )
        if job is not None and ledger is not None:
            reason = f"signal {-code}" if code is not None and code < 0 else f"exit code {code}"
            ledger.lost(job, reason)

    def close(self) -> None:
        """Stop the worker processes (idempotent)."""
        self._closed = True
        workers, self._workers = self._workers, []
        for worker in workers:
            worker.stop()

    def __del__(self) -> None:
        if not getattr(self, "_closed", True):
            try:
                self.close()
            except Exception:  # at interpreter exit the pipes may be gone already
                pass
