"""Hung and stopped workers, Ctrl-C at the workers, and what the back-ends say about faults.

A worker stopped with SIGSTOP answers nothing and acts on no signal but SIGKILL;
its evaluation must time out and run again on a fresh worker with the same result.
"""

from __future__ import annotations

import logging
import os
import signal

import pytest
from parallel_helpers import Background, expected, fitnesses, started_pids, wait_for

from bolero_core.parallel import DaskEvaluator, ProcessPoolEvaluator
from bolero_core.parallel.testing import ProbeTask, QuadraticTask


def _alive(pid: int) -> bool:
    """True while ``pid`` runs (a zombie that waits to be reaped counts as gone)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def _stop_one_mid_evaluation(ev, tmp_path, batch):
    """Start the batch, SIGSTOP the worker that runs candidate 5, return (victim, results)."""
    candidates, seeds = batch
    run = Background(ev, candidates, seeds)
    (victim,) = wait_for(lambda: started_pids(tmp_path, 5.0), what="candidate 5 to start")
    os.kill(victim, signal.SIGSTOP)
    (tmp_path / "gate").touch()  # the re-run of candidate 5 does not wait
    return victim, run.join(timeout=90)


def _messages(caplog) -> list[str]:
    return [r.getMessage() for r in caplog.records if r.name == "bolero_core.parallel"]


def test_a_stopped_pool_worker_times_out_and_its_evaluation_runs_again(tmp_path, batch, caplog):
    caplog.set_level(logging.WARNING, logger="bolero_core.parallel")
    with ProcessPoolEvaluator(ProbeTask(tmp_path, block_on=5.0), n_workers=2, timeout=2.0) as ev:
        victim, results = _stop_one_mid_evaluation(ev, tmp_path, batch)
        assert fitnesses(results) == expected(*batch)  # the same numbers as without the fault
        assert not any(r.failed for r in results) and results[5].metrics["pid"] != victim
        assert ev.stats.timeouts == 1
        assert not _alive(victim)  # killed, not left stopped
    assert _messages(caplog) == ["an evaluation ran past its 2 s timeout; its worker was "
                                 "stopped and it runs again on a new one"]


def test_a_stopped_dask_worker_times_out_and_its_evaluation_runs_again(client, tmp_path, batch,
                                                                       caplog):
    caplog.set_level(logging.WARNING, logger="bolero_core.parallel")
    task = ProbeTask(tmp_path, block_on=5.0)
    with DaskEvaluator(task, client, timeout=2.0, poll_interval=0.1) as ev:
        victim, results = _stop_one_mid_evaluation(ev, tmp_path, batch)
        assert fitnesses(results) == expected(*batch)
        assert not any(r.failed for r in results) and results[5].metrics["pid"] != victim
        assert ev.stats.timeouts == 1
    wait_for(lambda: not _alive(victim), timeout=30, what="the stopped worker to be killed")
    assert "an evaluation ran past its 2 s timeout; its worker was stopped and it runs again " \
           "on a new one" in _messages(caplog)


def test_a_killed_worker_is_one_line_saying_nothing_was_lost(tmp_path, batch, caplog):
    caplog.set_level(logging.WARNING, logger="bolero_core.parallel")
    candidates, seeds = batch
    with ProcessPoolEvaluator(ProbeTask(tmp_path, block_on=5.0), n_workers=2) as ev:
        run = Background(ev, candidates, seeds)
        (victim,) = wait_for(lambda: started_pids(tmp_path, 5.0), what="candidate 5 to start")
        os.kill(victim, signal.SIGKILL)
        (tmp_path / "gate").touch()
        assert fitnesses(run.join()) == expected(candidates, seeds)
    assert _messages(caplog) == ["a worker process died (signal 9); its evaluation runs again "
                                 "on another worker, no results are lost"]


@pytest.mark.parametrize("kind", ["pool", "dask"])
def test_workers_do_not_take_ctrl_c(kind, request, batch):
    """A terminal's Ctrl-C reaches every process of its group: the workers must not die of it."""
    if kind == "pool":
        ev = ProcessPoolEvaluator(QuadraticTask(), n_workers=2)
        pids = set(ev.worker_pids())
    else:
        ev = DaskEvaluator(QuadraticTask(), request.getfixturevalue("client"))
        pids = set(ev.worker_pids().values())
    with ev:
        for pid in pids:
            os.kill(pid, signal.SIGINT)
        assert fitnesses(ev.map(*batch)) == expected(*batch)
        now = set(ev.worker_pids()) if kind == "pool" else set(ev.worker_pids().values())
        assert now == pids and ev.stats.worker_losses == 0
