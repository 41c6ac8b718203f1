"""The local process pool: equal results, chunks, real worker kills, timeouts."""

from __future__ import annotations

import os
import signal

import pytest
from parallel_helpers import Background, expected, fitnesses, started_pids, wait_for

from bolero_core.parallel import ParallelError, ProcessPoolEvaluator
from bolero_core.parallel.testing import BatchQuadraticTask, ProbeTask, QuadraticTask


@pytest.fixture(scope="module")
def pool():
    """One two-worker pool of the plain task, shared by the cheap tests."""
    with ProcessPoolEvaluator(QuadraticTask(), n_workers=2) as ev:
        yield ev


def test_results_equal_the_serial_results_in_input_order(pool, batch):
    candidates, seeds = batch
    assert fitnesses(pool.map(candidates, seeds)) == expected(candidates, seeds)
    assert pool.map([], []) == []
    assert pool.stats.max_in_flight <= 2


def test_each_worker_loads_the_task_once(pool, batch):
    pids = pool.worker_pids()
    assert len(set(pids)) == 2 and os.getpid() not in pids
    pool.map(*batch)
    assert pool.worker_pids() == pids  # no worker was replaced


def test_a_long_run_streams_without_growing(pool):
    candidates = [float(c % 7) for c in range(400)]
    for generation in range(5):
        seeds = list(range(generation * 400, (generation + 1) * 400))
        assert fitnesses(pool.map(candidates, seeds)) == expected(candidates, seeds)
    assert pool.stats.max_in_flight <= pool.n_workers
    assert all(w.job is None for w in pool._workers)


@pytest.mark.parametrize("chunk_size", [None, 1, 5])
def test_a_batch_task_gets_chunks_with_unchanged_results(tmp_path, batch, chunk_size):
    candidates, seeds = batch
    with ProcessPoolEvaluator(BatchQuadraticTask(tmp_path), n_workers=2,
                              chunk_size=chunk_size) as ev:
        assert fitnesses(ev.map(candidates, seeds)) == expected(candidates, seeds)
    sizes = sorted(int(n) for log in tmp_path.glob("batches-*.txt") for n in log.read_text().split())
    assert sum(sizes) == 12
    assert max(sizes) == {None: 3, 1: 1, 5: 5}[chunk_size]


class _EvenChunks(BatchQuadraticTask):
    """Prefers one chunk per worker (as the locomotion task does for closed-loop graphs)."""

    def chunk_sizes(self, candidates, workers):
        from bolero_core.parallel.common import even_chunks

        return even_chunks(len(candidates), workers)


def test_a_task_that_prefers_even_chunks_gets_them(tmp_path, batch):
    candidates, seeds = batch
    with ProcessPoolEvaluator(_EvenChunks(tmp_path), n_workers=2) as ev:
        assert fitnesses(ev.map(candidates, seeds)) == expected(candidates, seeds)
    sizes = sorted(int(n) for log in tmp_path.glob("batches-*.txt") for n in log.read_text().split())
    assert sizes == [6, 6]


def test_a_killed_worker_costs_only_time(tmp_path, batch):
    candidates, seeds = batch
    with ProcessPoolEvaluator(ProbeTask(tmp_path, block_on=5.0), n_workers=2) as ev:
        before = set(ev.worker_pids())
        run = Background(ev, candidates, seeds)
        (victim,) = wait_for(lambda: started_pids(tmp_path, 5.0), what="candidate 5 to start")
        assert victim in before
        os.kill(victim, signal.SIGKILL)
        # The gate opens only once candidate 5 runs again, on another process.
        wait_for(lambda: set(started_pids(tmp_path, 5.0)) - {victim}, what="the re-run")
        (tmp_path / "gate").touch()
        results = run.join()
        assert fitnesses(results) == expected(candidates, seeds)
        assert not any(r.failed for r in results)
        assert results[5].metrics["pid"] != victim
        assert ev.stats.worker_losses == 1 and ev.stats.worker_starts == 3
        assert victim not in ev.worker_pids() and len(ev.worker_pids()) == 2


def test_a_hung_evaluation_is_retried_once_then_failed(tmp_path, batch):
    candidates, seeds = batch
    task = ProbeTask(tmp_path, hang_on=3.0, hang_seconds=60.0)
    with ProcessPoolEvaluator(task, n_workers=2, timeout=1.0, failure_fitness=4e9) as ev:
        results = ev.map(candidates, seeds)
        assert len(started_pids(tmp_path, 3.0)) == 2  # first attempt and one retry
        assert results[3].failed and results[3].fitness == 4e9
        assert "timed out after 1 s (2 attempts)" in results[3].error
        others = [r for i, r in enumerate(results) if i != 3]
        assert not any(r.failed for r in others)
        assert fitnesses(others) == expected(candidates[:3] + candidates[4:], seeds[:3] + seeds[4:])
        assert ev.stats.timeouts == 2
        # The hung workers were killed: the next batch runs on live ones.
        assert fitnesses(ev.map([1.0], [2])) == expected([1.0], [2])


def test_a_candidate_that_crashes_its_worker_is_failed_not_fatal(tmp_path, batch):
    candidates, seeds = batch
    with ProcessPoolEvaluator(ProbeTask(tmp_path, crash_on=2.0), n_workers=2,
                              max_worker_losses=2) as ev:
        results = ev.map(candidates, seeds)
    assert results[2].failed and "exit code 13" in results[2].error
    assert results[2].fitness == ev.failure_fitness
    assert len(started_pids(tmp_path, 2.0)) == 2
    assert sum(r.failed for r in results) == 1


def test_the_task_takes_its_failure_fitness_from_the_task(tmp_path):
    task = ProbeTask(tmp_path, raise_on=1.0)
    task.failure_fitness = 2e8
    with ProcessPoolEvaluator(task, n_workers=2) as ev:
        (result,) = ev.map([1.0], [0])
    assert result.failed and result.fitness == 2e8 and "broken" in result.error


class _Unloadable:
    """Pickles, but cannot be unpickled (like a task whose module a worker lacks)."""

    def __reduce__(self):
        return (_refuse, ())

    def __call__(self, candidate, seed):  # pragma: no cover - never runs
        raise AssertionError


def _refuse():
    raise ImportError("no module named 'my_private_env'")


def test_a_task_workers_cannot_load_is_one_clear_error():
    with pytest.raises(ParallelError, match="could not load the task.*my_private_env"):
        with ProcessPoolEvaluator(_Unloadable(), n_workers=1) as ev:
            ev.map([1.0], [0])


def test_an_unpicklable_task_is_refused_at_once():
    with pytest.raises(ParallelError, match="cannot be pickled"):
        ProcessPoolEvaluator(lambda c, s: None, n_workers=1)


@pytest.mark.parametrize("options", [{"n_workers": 0}, {"timeout": 0.0}, {"retries": -1},
                                     {"chunk_size": 0}, {"start_method": "fork"}])
def test_bad_options(options):
    with pytest.raises(ParallelError):
        ProcessPoolEvaluator(QuadraticTask(), **options)


def test_close_stops_the_workers():
    ev = ProcessPoolEvaluator(QuadraticTask(), n_workers=2)
    processes = [w.process for w in ev._workers]
    ev.map([1.0], [1])
    ev.close()
    ev.close()
    assert not any(p.is_alive() for p in processes)
    with pytest.raises(ParallelError, match="closed"):
        ev.map([1.0], [1])


def test_an_interrupted_batch_leaves_no_stale_results(tmp_path):
    task = ProbeTask(tmp_path, hang_on=1.0, hang_seconds=60.0)

    def interrupt(signum, frame):  # Ctrl-C once candidate 1 hangs in a worker
        if started_pids(tmp_path, 1.0):
            raise KeyboardInterrupt

    with ProcessPoolEvaluator(task, n_workers=2) as ev:
        ev.worker_pids()
        previous = signal.signal(signal.SIGALRM, interrupt)
        try:
            signal.setitimer(signal.ITIMER_REAL, 0.1, 0.1)
            with pytest.raises(KeyboardInterrupt):
                ev.map([0.0, 1.0, 2.0, 3.0], [0, 1, 2, 3])
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)
        hung_pids = set(started_pids(tmp_path, 1.0))
        assert len(ev._workers) < 2  # the busy, hung worker was stopped, not kept
        results = ev.map([4.0, 5.0], [4, 5])
        assert fitnesses(results) == expected([4.0, 5.0], [4, 5])
        assert not hung_pids & set(ev.worker_pids())


def test_workers_keep_blas_to_one_thread_unless_told(monkeypatch):
    psutil = pytest.importorskip("psutil")
    monkeypatch.delenv("OPENBLAS_NUM_THREADS", raising=False)
    monkeypatch.setenv("OMP_NUM_THREADS", "3")
    with ProcessPoolEvaluator(QuadraticTask(), n_workers=1, start_method="spawn") as ev:
        (pid,) = ev.worker_pids()
        environ = psutil.Process(pid).environ()
    assert environ["OPENBLAS_NUM_THREADS"] == "1" and environ["BOLERO_EVAL_THREADS"] == "1"
    assert environ["OMP_NUM_THREADS"] == "3"  # the user's choice stands
    assert "OPENBLAS_NUM_THREADS" not in os.environ  # the parent's environment is restored
