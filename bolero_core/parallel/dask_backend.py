"""Evaluation on a Dask cluster (``--dask tcp://HOST:PORT`` or ``--dask local:N``).

The task reaches each worker once, as a worker plugin, which the scheduler also
hands to workers that join later or restart after a crash. Chunks of a batch
are streamed: at most ``max_in_flight`` futures exist at a time and each is
released as soon as its results are read, so a population larger than the
cluster never becomes one huge graph and scheduler memory stays flat.

Dask re-runs the tasks of a lost worker by itself (up to
``distributed.scheduler.allowed-failures`` times); an evaluation Dask gives up
on gets one more such round under a new key (it may have been a bystander),
then is recorded as failed. An evaluation past its timeout is cancelled, the
worker running it is killed (its nanny starts a new one) and the evaluation
retried, then recorded as failed.
"""

from __future__ import annotations

import logging
import os
import pickle
import queue
import time
import uuid
from collections.abc import Sequence
from typing import Any

import dask
from distributed import Client, KilledWorker, LocalCluster, WorkerPlugin, get_worker

from ..evaluation import EvaluationResult, Evaluator, Task
from .common import (
    THREADS_VARIABLE,
    EvaluatorStats,
    Ledger,
    check_batch,
    evaluate_chunk,
    failure_fitness_of,
    has_batch_method,
)
from .dask_address import parse_dask_address
from .errors import ParallelError

__all__ = ["DaskEvaluator", "LOCAL_CLUSTER_CONFIG"]

logger = logging.getLogger(__name__)

# Settings of a cluster started for ``local:N``: the same cores run the scheduler, the client
# and the workers here, so the background sampling Dask does by default (profiler every 10 ms,
# event-loop ticks every 20 ms, work stealing every 100 ms) is turned down. docs/cluster.md
# gives the same settings for clusters users start themselves.
LOCAL_CLUSTER_CONFIG = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
    "distributed.scheduler.work-stealing": False,
    # Assign a worker only the task it runs: a task merely queued on a worker that dies
    # would count that death against itself (Dask's allowed-failures).
    "distributed.scheduler.worker-saturation": 1.0,
}

# key -> monotonic start time of the chunks running in this worker process
_RUNNING: dict[str, float] = {}


class _TaskPlugin(WorkerPlugin):
    """Holds the task on each worker, so it is shipped and unpickled once per worker."""

    def __init__(self, task: Task) -> None:
        self.task = task

    def setup(self, worker: Any) -> None:
        # A Dask worker thread is one core already; a batch must not start more threads.
        os.environ[THREADS_VARIABLE] = "1"


def _run_chunk(payload: bytes, plugin: str, failure_fitness: float) -> list:
    """Evaluate a chunk on a worker (the function each Dask task runs).

    The candidates come pickled, as bytes: the scheduler unpickles task
    arguments, which for a large graph costs as much as a short evaluation.
    """
    worker = get_worker()
    key = str(worker.get_current_task())
    _RUNNING[key] = time.monotonic()
    try:
        candidates, seeds = pickle.loads(payload)
        return evaluate_chunk(worker.plugins[plugin].task, candidates, seeds, failure_fitness)
    finally:
        _RUNNING.pop(key, None)


def _running_for() -> dict[str, float]:
    """Seconds each chunk has been running in this worker (run by ``Client.run``)."""
    now = time.monotonic()
    return {key: now - start for key, start in list(_RUNNING.items())}


async def _exit_worker() -> None:
    # A coroutine, so that ``Client.run(..., wait=False)`` accepts it; it never returns.
    os._exit(1)


class DaskEvaluator(Evaluator):
    """Evaluates batches on a Dask cluster.

    Parameters
    ----------
    task : callable
        ``task(candidate, seed) -> EvaluationResult``; the workers must be able
        to import its module (install pybolero and your code on them).
    address : str, Client or cluster
        ``"local:N"`` starts a LocalCluster of N single-threaded worker
        processes on 127.0.0.1; ``"tcp://HOST:PORT"`` connects to a running
        scheduler; a ``distributed.Client`` or a cluster object (e.g. a
        dask-jobqueue ``SLURMCluster``) is used as it is.
    timeout : float, optional
        Seconds one evaluation may run (measured on the worker); then it is
        retried ``retries`` times and recorded as failed. Stopping a hung
        evaluation needs workers started with a nanny (the default).
    retries : int
        Extra attempts after a timeout.
    failure_fitness : float, optional
        Default the task's ``failure_fitness`` attribute, else
        :data:`~bolero_core.parallel.common.DEFAULT_FAILURE_FITNESS`.
    chunk_size : int, optional
        Candidates per Dask task; default 1, or ``ceil(n / (2 threads))`` for a
        task with ``evaluate_batch``.
    max_in_flight : int, optional
        Futures submitted and not yet read; default ``max(32, 4 threads)``
        (Dask's per-task cost falls with the window; waiting tasks are
        queued on the scheduler, so a wider window does not unbalance workers).
    poll_interval : float
        Seconds between checks for overdue evaluations (only with a timeout).
    connect_timeout : float
        Seconds to wait for a remote scheduler.

    Attributes
    ----------
    client : distributed.Client
    stats : EvaluatorStats
    """

    def __init__(
        self,
        task: Task,
        address: Any = "local:2",
        timeout: float | None = None,
        retries: int = 1,
        failure_fitness: float | None = None,
        chunk_size: int | None = None,
        max_in_flight: int | None = None,
        poll_interval: float = 0.5,
        connect_timeout: float = 10.0,
    ) -> None:
        super().__init__(task)
        if timeout is not None and not timeout > 0:
            raise ParallelError(f"timeout must be positive seconds, got {timeout}")
        if retries < 0:
            raise ParallelError(f"retries must be >= 0, got {retries}")
        for name, value in (("chunk_size", chunk_size), ("max_in_flight", max_in_flight)):
            if value is not None and value < 1:
                raise ParallelError(f"{name} must be at least 1, got {value}")
        self.timeout, self.retries = timeout, int(retries)
        self.chunk_size, self.max_in_flight = chunk_size, max_in_flight
        self.poll_interval = float(poll_interval)
        self.failure_fitness = failure_fitness_of(task, failure_fitness)
        self.stats = EvaluatorStats()
        self._cluster: Any = None
        self._owns_client = True
        self._closed = False
        self._serial = 0
        self._token = uuid.uuid4().hex[:12]
        self._plugin = f"bolero-task-{self._token}"
        self.client = self._connect(address, connect_timeout)
        try:
            self.client.register_plugin(_TaskPlugin(task), name=self._plugin)
        except Exception as exc:
            self.close()
            raise ParallelError(f"the Dask workers cannot load the task {task!r}: {exc}") from exc

    def _connect(self, address: Any, connect_timeout: float) -> Client:
        if isinstance(address, Client):
            self._owns_client = False
            return address
        if not isinstance(address, str):  # a cluster object (LocalCluster, SLURMCluster, ...)
            return Client(address)
        kind, n = parse_dask_address(address)
        if kind == "local":
            with dask.config.set(LOCAL_CLUSTER_CONFIG):
                self._cluster = LocalCluster(
                    n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                    dashboard_address=None, silence_logs=logging.ERROR,
                )
            return Client(self._cluster)
        try:
            return Client(address, timeout=connect_timeout)
        except (OSError, TimeoutError) as exc:
            raise ParallelError(
                f"cannot reach the Dask scheduler at {address} within {connect_timeout:g} s: {exc}"
            ) from exc

    def worker_pids(self) -> dict[str, int]:
        """Process id of each worker that answers, by worker address."""
        return self.client.run(os.getpid, on_error="ignore")

    def n_threads(self) -> int:
        """Threads of all workers connected now."""
        return sum(self.client.nthreads().values())

    # -- batches ---------------------------------------------------------------------------

    def map(self, candidates: Sequence[Any], seeds: Sequence[int]) -> list[EvaluationResult]:
        if self._closed:
            raise ParallelError("this evaluator is closed")
        seeds = check_batch(candidates, seeds)
        if not candidates:
            return []
        candidates = list(candidates)
        threads = max(1, self.n_threads())
        limit = self.max_in_flight or max(32, 4 * threads)
        chunk = self.chunk_size or 1
        if self.chunk_size is None and has_batch_method(self.task):
            chunk = max(1, -(-len(candidates) // (2 * threads)))
        ledger = Ledger(
            n=len(candidates), chunk_size=chunk, timeout=self.timeout, retries=self.retries,
            max_losses=2, failure_fitness=self.failure_fitness, stats=self.stats,
        )
        done: queue.Queue = queue.Queue()
        in_flight: dict[str, tuple[Any, tuple[int, ...], float]] = {}
        last_check = 0.0
        try:
            while not ledger.done:
                jobs: list[tuple[int, ...]] = []
                while len(in_flight) + len(jobs) < limit and (job := ledger.next_job()) is not None:
                    jobs.append(job)
                if jobs:
                    self._submit(jobs, candidates, seeds, in_flight, done)
                self.stats.max_in_flight = max(self.stats.max_in_flight, len(in_flight))
                wait_for = None if self.timeout is None else self.poll_interval
                ready = []
                try:
                    ready.append(done.get(timeout=wait_for))
                    while not done.empty():  # read every finished chunk in one gather
                        ready.append(done.get_nowait())
                except queue.Empty:
                    pass
                self._collect([in_flight.pop(f.key) for f in ready if f.key in in_flight], ledger)
                if self.timeout is not None and time.monotonic() - last_check > self.poll_interval:
                    last_check = time.monotonic()
                    self._stop_overdue(in_flight, ledger)
        except BaseException:
            for future, _, _ in in_flight.values():
                future.cancel()
            raise
        return list(ledger.results)

    def _submit(self, jobs, candidates, seeds, in_flight, done) -> None:
        """Submit chunks in one message to the scheduler."""
        keys = []
        for _ in jobs:
            self._serial += 1
            keys.append(f"bolero-eval-{self._token}-{self._serial}")
        payloads = [pickle.dumps(([candidates[i] for i in job], [seeds[i] for i in job]),
                                 protocol=pickle.HIGHEST_PROTOCOL) for job in jobs]
        futures = self.client.map(
            _run_chunk, payloads, plugin=self._plugin, failure_fitness=self.failure_fitness,
            key=keys, pure=False,
        )
        now = time.monotonic()
        for key, future, job in zip(keys, futures, jobs, strict=True):
            in_flight[key] = (future, job, now)
            future.add_done_callback(done.put)

    def _collect(self, entries: list[tuple[Any, tuple[int, ...], float]], ledger: Ledger) -> None:
        """Read finished chunks with one gather; handle the failed ones one by one."""
        finished = [e for e in entries if e[0].status == "finished"]
        rest = [e for e in entries if e[0].status != "finished"]
        if finished:
            try:
                values = self.client.gather([future for future, _, _ in finished])
            except Exception:  # e.g. a result lost with its worker before it was read
                rest += finished
            else:
                for (_, job, _), results in zip(finished, values, strict=True):
                    ledger.complete(job, results)
        for entry in rest:
            self._read_one(entry, ledger)

    def _read_one(self, entry: tuple[Any, tuple[int, ...], float], ledger: Ledger) -> None:
        future, job, _ = entry
        try:
            results = future.result()
        except KilledWorker:
            # Dask re-ran it after each death already. It may still be innocent (it ran
            # beside, or was queued on, a worker another task killed): one more round
            # under a new key, then it counts as a candidate that kills its workers.
            logger.warning("evaluations %s were on Dask workers that died repeatedly", list(job))
            ledger.lost(job, "Dask gave up after repeated worker deaths")
        except Exception as error:  # infrastructure only: the task's own errors are results
            logger.warning("evaluations %s were lost (%s: %s); running them again",
                           list(job), type(error).__name__, error)
            ledger.lost(job, f"{type(error).__name__}: {error}")
        else:
            ledger.complete(job, results)

    def _stop_overdue(self, in_flight: dict, ledger: Ledger) -> None:
        """Cancel evaluations running past their deadline and kill their workers."""
        now = time.monotonic()
        suspects = {key for key, (_, job, t0) in in_flight.items()
                    if now - t0 > ledger.deadline(job)}
        if not suspects:
            return
        running = self.client.run(_running_for, on_error="return")
        info = self.client.scheduler_info(n_workers=-1)["workers"]
        to_kill = []
        for address, keys in running.items():
            if not isinstance(keys, dict):
                continue
            for key, seconds in keys.items():
                # A key may show on two workers (an old attempt still running on a worker
                # Dask gave up on): handle it once.
                if key in suspects and key in in_flight \
                        and seconds > ledger.deadline(in_flight[key][1]):
                    future, job, _ = in_flight.pop(key)
                    future.cancel()
                    logger.warning("evaluations %s ran past %g s on %s; stopping them",
                                   list(job), ledger.deadline(job), address)
                    ledger.timed_out(job)
                    to_kill.append(address)
        for address in set(to_kill):
            if info.get(address, {}).get("nanny"):
                self.client.run(_exit_worker, workers=[address], wait=False)
            else:
                logger.warning("worker %s has no nanny: its hung evaluation keeps a thread busy",
                               address)

    def close(self) -> None:
        """Drop the task from the workers; close the client and cluster this evaluator made."""
        if self._closed:
            return
        self._closed = True
        client = getattr(self, "client", None)
        if client is not None and client.status == "running":
            try:
                client.unregister_worker_plugin(self._plugin)
            except Exception:  # the cluster may be gone already
                logger.debug("could not unregister %s", self._plugin, exc_info=True)
            if self._owns_client:
                client.close()
        if self._cluster is not None:
            self._cluster.close()
