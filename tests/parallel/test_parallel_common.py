"""Retry policy, chunk evaluation, in-process back-end and the factory."""

from __future__ import annotations

import pytest
from parallel_helpers import expected, fitnesses

from bolero_core.evaluation import EvaluationResult
from bolero_core.parallel import (
    DEFAULT_FAILURE_FITNESS,
    ParallelError,
    ProcessPoolEvaluator,
    SerialEvaluator,
    evaluate_chunk,
    make_evaluator,
    parse_dask_address,
    worker_threads,
)
from bolero_core.parallel.common import (
    EvaluatorStats,
    Ledger,
    chunk_plan,
    even_chunks,
    failure_fitness_of,
    guided_chunks,
)
from bolero_core.parallel.testing import BatchQuadraticTask, ProbeTask, QuadraticTask


def _ledger(n=5, chunk=1, retries=1, max_losses=2):
    return Ledger(n=n, chunk_size=chunk, timeout=2.0, retries=retries, max_losses=max_losses,
                  failure_fitness=7.0, stats=EvaluatorStats())


def test_ledger_chunks_and_completes_in_order():
    ledger = _ledger(n=5, chunk=2)
    jobs = [ledger.next_job() for _ in range(3)]
    assert jobs == [(0, 1), (2, 3), (4,)]
    assert ledger.next_job() is None
    for job in reversed(jobs):
        ledger.complete(job, [EvaluationResult(float(i)) for i in job])
    assert ledger.done
    assert [r.fitness for r in ledger.results] == [0.0, 1.0, 2.0, 3.0, 4.0]
    assert ledger.deadline((0, 1)) == 4.0


def test_ledger_retries_a_timeout_once_then_fails():
    ledger = _ledger(n=1)
    job = ledger.next_job()
    ledger.timed_out(job)
    assert ledger.next_job() == job and not ledger.done
    ledger.timed_out(job)
    assert ledger.done
    (result,) = ledger.results
    assert result.failed and result.fitness == 7.0 and "2 attempts" in result.error


def test_ledger_splits_a_chunk_whose_worker_died_without_blame():
    ledger = _ledger(n=3, chunk=3, max_losses=1)
    ledger.lost(ledger.next_job(), "signal 9")
    assert [ledger.next_job() for _ in range(3)] == [(0,), (1,), (2,)]
    assert not ledger.done
    ledger.lost((1,), "signal 9")
    assert ledger.results[1].failed and "signal 9" in ledger.results[1].error


def test_ledger_splits_a_timed_out_chunk_and_gives_each_its_own_attempts():
    ledger = _ledger(n=2, chunk=2, retries=1)
    ledger.timed_out(ledger.next_job())
    assert [ledger.next_job(), ledger.next_job()] == [(0,), (1,)]
    ledger.timed_out((0,))
    assert ledger.next_job() == (0,) and not ledger.done  # the chunk's timeout did not count
    assert ledger.stats.timeouts == 2


def test_ledger_fails_at_once_when_the_engine_retried_already():
    ledger = _ledger(n=1, max_losses=5)
    ledger.lost(ledger.next_job(), "gave up", final=True)
    assert ledger.done and ledger.results[0].failed


def test_evaluate_chunk_isolates_exceptions(tmp_path):
    task = ProbeTask(tmp_path, raise_on=1.0)
    results = evaluate_chunk(task, [0.0, 1.0, 2.0], [1, 2, 3], failure_fitness=99.0)
    assert [r.failed for r in results] == [False, True, False]
    assert results[1].fitness == 99.0 and "candidate 1 is broken" in results[1].error


class _BrokenBatch(BatchQuadraticTask):
    def evaluate_batch(self, candidates, seeds):
        if 2.0 in candidates:
            raise FloatingPointError("diverged")
        return super().evaluate_batch(candidates, seeds)


def test_evaluate_chunk_finds_the_culprit_of_a_failing_batch():
    results = evaluate_chunk(_BrokenBatch(), [1.0, 2.0, 3.0], [4, 5, 6], failure_fitness=50.0)
    assert [r.failed for r in results] == [False, True, False]
    assert "FloatingPointError: diverged" in results[1].error
    assert fitnesses([results[0], results[2]]) == expected([1.0, 3.0], [4, 6])


def test_evaluate_chunk_rejects_a_wrong_return_type():
    (result,) = evaluate_chunk(lambda c, s: 1.0, [0.0], [0], failure_fitness=3.0)
    assert result.failed and "not an EvaluationResult" in result.error


def test_failure_fitness_comes_from_the_task_or_the_default():
    task = QuadraticTask()
    assert failure_fitness_of(task) == DEFAULT_FAILURE_FITNESS > 1e8
    task.failure_fitness = 5e8
    assert failure_fitness_of(task) == 5e8
    assert failure_fitness_of(task, 1.0) == 1.0
    with pytest.raises(ParallelError, match="NaN"):
        failure_fitness_of(task, float("nan"))


def test_serial_evaluator_matches_the_task_and_uses_the_batch_method(batch, tmp_path):
    candidates, seeds = batch
    with SerialEvaluator(BatchQuadraticTask(tmp_path)) as ev:
        assert fitnesses(ev.map(candidates, seeds)) == expected(candidates, seeds)
        assert ev.map([], []) == []
        with pytest.raises(ValueError, match="12 candidates but 1 seeds"):
            ev.map(candidates, [0])
    (log,) = tmp_path.glob("batches-*.txt")
    assert log.read_text().split() == ["12"]


def test_serial_evaluator_warns_that_it_cannot_time_out():
    with pytest.warns(UserWarning, match="cannot stop a hung evaluation"):
        SerialEvaluator(QuadraticTask(), timeout=1.0)


def test_worker_threads_reads_the_worker_setting(monkeypatch):
    monkeypatch.setenv("BOLERO_EVAL_THREADS", "1")
    assert worker_threads() == 1
    monkeypatch.setenv("BOLERO_EVAL_THREADS", "junk")
    assert worker_threads() >= 1


@pytest.mark.parametrize(
    ("address", "parsed"),
    [("local:3", ("local", 3)), ("tcp://10.0.0.5:8786", ("remote", None)),
     (" tls://node-1.cluster:8786 ", ("remote", None))],
)
def test_parse_dask_address(address, parsed):
    assert parse_dask_address(address) == parsed


@pytest.mark.parametrize("address", ["local:0", "local:x", "10.0.0.5", "tcp://host", "http://h:1"])
def test_parse_dask_address_rejects_bad_values(address):
    with pytest.raises(ParallelError, match="--dask"):
        parse_dask_address(address)


def test_make_evaluator_picks_the_back_end():
    task = QuadraticTask()
    assert isinstance(make_evaluator(task, workers=1), SerialEvaluator)
    with make_evaluator(task, workers=2, timeout=5.0) as ev:
        assert isinstance(ev, ProcessPoolEvaluator) and ev.n_workers == 2 and ev.timeout == 5.0
    with pytest.raises(ParallelError, match="exclude each other"):
        make_evaluator(task, workers=2, dask="local:2")
    with pytest.raises(ParallelError, match="at least 1"):
        make_evaluator(task, workers=0)
    with pytest.raises(ParallelError, match="neither"):
        make_evaluator(task, dask="somewhere")


def test_even_chunks_give_each_worker_one_chunk():
    assert even_chunks(8, 2) == [4, 4]
    assert even_chunks(17, 2) == [9, 8]
    assert even_chunks(3, 4) == [1, 1, 1]
    assert even_chunks(0, 2) == [0]
    assert sum(even_chunks(61, 3)) == 61


class _Prefers(BatchQuadraticTask):
    def __init__(self, sizes):
        super().__init__()
        self.sizes = sizes

    def chunk_sizes(self, candidates, workers):
        return self.sizes


def test_chunk_plan_asks_the_task_then_guides():
    assert chunk_plan(QuadraticTask(), [1.0] * 12, 2) == 1  # no batch method
    assert chunk_plan(BatchQuadraticTask(), [1.0] * 12, 2) == guided_chunks(12, 2)
    assert chunk_plan(_Prefers([6, 6]), [1.0] * 12, 2) == [6, 6]
    assert chunk_plan(_Prefers(None), [1.0] * 12, 2) == guided_chunks(12, 2)
