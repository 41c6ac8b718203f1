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
worker running it is killed by its nanny (which starts a new one) and the
evaluation retried, then recorded as failed. A worker that does not answer at
all (stopped with SIGSTOP, or stuck in C code that holds the GIL) sends the
scheduler no heartbeats: the scheduler says what it runs and holds, and no
question to a worker (what it runs, a result it holds) is waited for longer than
``reply_timeout``. Such a worker is killed by its nanny; its overdue evaluations
count as timed out and the results it held are computed again elsewhere.
"""

from __future__ import annotations

import logging
import os
import pickle
import queue
import signal
import threading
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
    chunk_plan,
    evaluate_chunk,
    failure_fitness_of,
    terminal_signals_blocked,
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


def _kill_worker_process(dask_worker: Any) -> int | None:
    """Kill the worker process of this nanny (run by ``Client.run(..., nanny=True)``).

    SIGKILL, because a stopped (SIGSTOP) process acts on no other signal; the
    nanny then starts a new worker process.
    """
    pid = dask_worker.pid
    if pid is not None:
        os.kill(pid, signal.SIGKILL)
    return pid


def _workers_of(dask_scheduler: Any, keys: list[str]) -> dict[str, dict[str, Any]]:
    """Per worker: which of ``keys`` it runs or holds the result of, whether it is silent.

    Run on the scheduler (``Client.run_on_scheduler``), which answers even when a
    worker does not. Silent: no heartbeat for ten heartbeat intervals (the scheduler
    asks for one every 0.5 s on a small cluster), which a stopped (SIGSTOP) or
    GIL-bound worker cannot send.
    """
    from distributed.scheduler import heartbeat_interval

    limit = 10 * heartbeat_interval(len(dask_scheduler.workers))
    now = time.time()
    out: dict[str, dict[str, Any]] = {}

    def entry(ws: Any) -> dict[str, Any]:
        return out.setdefault(ws.address, {"running": [], "holding": [], "nanny": bool(ws.nanny),
                                           "silent": now - ws.last_seen > limit})

    for key in keys:
        ts = dask_scheduler.tasks.get(key)
        if ts is None:
            continue
        if ts.processing_on is not None:
            entry(ts.processing_on)["running"].append(key)
        for ws in ts.who_has or ():
            entry(ws)["holding"].append(key)
    return out


def _bounded(call: Any, seconds: float) -> tuple[str, Any]:
    """``call()`` on a helper thread, waited for at most ``seconds``.

    Returns ``("ok", value)``, ``("error", exception)`` or ``("timeout", None)``. A
    question to a worker that does not answer would otherwise block forever; the
    helper thread ends when the connection to that worker breaks (once it is killed).
    """
    box: list[tuple[str, Any]] = []

    def target() -> None:
        try:
            box.append(("ok", call()))
        except Exception as exc:  # noqa: BLE001 - handed to the caller
            box.append(("error", exc))

    thread = threading.Thread(target=target, daemon=True, name="bolero-dask-question")
    thread.start()
    thread.join(seconds)
    return box[0] if box else ("timeout", None)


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
    reply_timeout : float
        Seconds a worker may take to say what it runs or to hand over a result,
        before the scheduler is asked whether it is silent (then it is killed).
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
        reply_timeout: float = 3.0,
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
        self.poll_interval, self.reply_timeout = float(poll_interval), float(reply_timeout)
        self.failure_fitness = failure_fitness_of(task, failure_fitness)
        self.stats = EvaluatorStats()
        self._cluster: Any = None
        self._owns_client = True
        self._closed = False
        self._serial = 0
        self._token = uuid.uuid4().hex[:12]
        self._plugin = f"bolero-task-{self._token}"
        self._killed: set[str] = set()  # workers this evaluator killed (timeouts)
        self.client = self._connect(address, connect_timeout)
        if self._owns_client:  # a client of the user's keeps its own event handlers
            self.client.subscribe_topic("all", self._on_cluster_event)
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
            # The cluster's event-loop thread starts (and restarts) the worker processes:
            # started with Ctrl-C blocked, neither sees the terminal's Ctrl-C.
            with dask.config.set(LOCAL_CLUSTER_CONFIG), terminal_signals_blocked():
                self._cluster = LocalCluster(
                    n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                    dashboard_address=None, silence_logs=logging.ERROR,
                    # no dashboard; the scheduler's HTTP server (health checks) on a free
                    # loopback port, not 8787, which another cluster may hold (a warning)
                    scheduler_kwargs={"dashboard": False, "dashboard_address": "127.0.0.1:0"},
                )
                return Client(self._cluster)
        try:
            return Client(address, timeout=connect_timeout)
        except (OSError, TimeoutError) as exc:
            raise ParallelError(
                f"cannot reach the Dask scheduler at {address} within {connect_timeout:g} s: {exc}"
            ) from exc

    def _on_cluster_event(self, event: tuple[float, Any]) -> None:
        """Say when a worker that ran our evaluations is lost (called on the client's loop)."""
        msg = event[1]
        if self._closed or not isinstance(msg, dict) or msg.get("action") != "remove-worker" \
                or msg.get("expected") or msg.get("worker") in self._killed:
            return
        prefix = f"bolero-eval-{self._token}-"
        ours = [k for k in msg.get("processing-tasks", ()) if str(k).startswith(prefix)]
        if ours:
            logger.warning("Dask worker %s was lost while it ran %d of our evaluation chunks; "
                           "Dask runs them again on other workers, no results are lost",
                           msg.get("worker"), len(ours))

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
        chunk = self.chunk_size or chunk_plan(self.task, candidates, threads)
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
                self._collect([in_flight.pop(f.key) for f in ready if f.key in in_flight], ledger,
                              in_flight, done)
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

    def _collect(self, entries: list[tuple[Any, tuple[int, ...], float]], ledger: Ledger,
                 in_flight: dict, done: queue.Queue) -> None:
        """Read finished chunks with one gather; handle the failed ones one by one.

        The gather waits at most ``reply_timeout``: results held by a worker that stopped
        answering are recomputed under new keys (and that worker killed); others are read
        again in the next round.
        """
        finished = [e for e in entries if e[0].status == "finished"]
        rest = [e for e in entries if e[0].status != "finished"]
        if finished:
            state, values = _bounded(lambda: self.client.gather([f for f, _, _ in finished]),
                                     self.reply_timeout)
            if state == "ok":
                for (_, job, _), results in zip(finished, values, strict=True):
                    ledger.complete(job, results)
            elif state == "error":  # e.g. a result lost with its worker before it was read
                for future, job, _ in finished:
                    future.cancel()
                    ledger.lost(job, f"its result could not be read: {type(values).__name__}")
            else:
                self._gather_stalled(finished, ledger, in_flight, done)
        for entry in rest:
            self._read_one(entry, ledger)

    def _gather_stalled(self, finished: list, ledger: Ledger, in_flight: dict,
                        done: queue.Queue) -> None:
        keys = [future.key for future, _, _ in finished]
        workers = self.client.run_on_scheduler(_workers_of, keys=keys)
        silent = {a for a, w in workers.items() if w["silent"]}
        readable = {k for a, w in workers.items() if a not in silent for k in w["holding"]}
        for entry in finished:
            future, job, _ = entry
            if future.key in readable:  # slow, not stuck: read it in the next round
                in_flight[future.key] = entry
                done.put(future)
            else:
                future.cancel()
                ledger.lost(job, "its result was on a worker that stopped answering")
        for address in silent:
            self._kill(address, workers[address]["nanny"])

    def _read_one(self, entry: tuple[Any, tuple[int, ...], float], ledger: Ledger) -> None:
        future, job, _ = entry
        try:
            results = future.result()
        except KilledWorker:
            # Dask re-ran it after each death already. It may still be innocent (it ran
            # beside, or was queued on, a worker another task killed): one more round
            # under a new key, then it counts as a candidate that kills its workers.
            ledger.lost(job, "Dask gave up after repeated worker deaths")
        except Exception as error:  # infrastructure only: the task's own errors are results
            ledger.lost(job, f"{type(error).__name__}: {error}")
        else:
            ledger.complete(job, results)

    def _stop_overdue(self, in_flight: dict, ledger: Ledger) -> None:
        """Cancel evaluations running past their deadline and kill their workers."""
        now = time.monotonic()
        suspects = [key for key, (_, job, t0) in in_flight.items()
                    if now - t0 > ledger.deadline(job)]
        if not suspects:
            return
        # Where each runs (one merely queued is not running: its time does not count).
        workers = self.client.run_on_scheduler(_workers_of, keys=suspects)
        for address, worker in workers.items():
            keys = worker["running"]
            if not keys:
                continue
            if worker["silent"]:  # stopped or stuck: everything it runs is overdue
                overdue = keys
            else:
                state, running = _bounded(lambda a=address: self.client.run(
                    _running_for, workers=[a], on_error="return").get(a), self.reply_timeout)
                if state != "ok" or not isinstance(running, dict):
                    continue  # it fell silent just now: the scheduler will say so next time
                # Measured on the worker, so that a chunk queued behind another is not blamed.
                overdue = [k for k in keys if k in running
                           and running[k] > ledger.deadline(in_flight[k][1])]
            # A key may show on two workers (an old attempt still running on a worker
            # Dask gave up on): handle it once.
            overdue = [k for k in overdue if k in in_flight]
            for key in overdue:
                future, job, _ = in_flight.pop(key)
                future.cancel()
                ledger.timed_out(job)
            if overdue:
                self._kill(address, worker["nanny"])

    def _kill(self, address: str, has_nanny: bool) -> None:
        """Kill a worker process through its nanny, which starts a new one."""
        if has_nanny:
            self._killed.add(address)
            self.client.run(_kill_worker_process, workers=[address], nanny=True,
                            on_error="return")
        else:
            logger.warning("Dask worker %s has no nanny: its hung evaluation keeps a thread "
                           "busy", address)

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
                try:  # first, so that the scheduler sends no events to a closing client
                    client.unsubscribe_topic("all")
                except Exception:  # the scheduler may be gone already
                    logger.debug("could not unsubscribe", exc_info=True)
                client.close()
        if self._cluster is not None:
            self._cluster.close()
