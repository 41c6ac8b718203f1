"""SABRE end to end on cheap tasks: fitting, structure search, determinism, resume."""

from __future__ import annotations

import pickle
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from sabre_helpers import (
    phase_grid,
    quick_settings,
    start_pattern,
    state_summary,
    two_kernel_task,
)

from bolero_core.evaluation import EvaluationResult, Evaluator, InProcessEvaluator
from sabre import CheckpointError, Sabre, SabreError, evaluation_seed
from sabre.tasks import SignalFitTask, target_pattern

ONE_KERNEL = [(0.5, 0.3, 0.08, 0.12)]
#: Lowest RMSE one kernel can reach on the two-kernel target (CMA-ES and SABRE's
#: fixed-structure mode both converge to it from many starts).
ONE_KERNEL_FLOOR = 0.0713


def one_kernel_task() -> SignalFitTask:
    phase = phase_grid()
    return SignalFitTask(target_pattern(phase, ONE_KERNEL, 0.1), phase)


def test_fits_a_joint_trajectory_within_a_budget():
    # one asymmetric Gaussian (rad over the gait cycle), from a different start kernel
    sabre = Sabre({"seed": 1, "population_size": 30, "max_evaluations": 2000,
                   "target_fitness": 0.01}, start_pattern(1))
    best = sabre.run(InProcessEvaluator(one_kernel_task()))
    assert best.fitness.values[0] <= 0.01
    assert sabre.evaluations_to_target is not None and sabre.evaluations_to_target <= 2000
    assert sabre.stop() == sabre.stop_reasons == {"target_fitness": 0.01}


def test_structure_search_adds_the_kernel_that_fixed_structure_lacks():
    task = two_kernel_task()
    settings = {"seed": 0, "population_size": 40, "max_evaluations": 1200}
    fixed = Sabre({**settings, "fixed_structure": True}, start_pattern(1))
    fixed_best = fixed.run(InProcessEvaluator(task)).fitness.values[0]
    evolved = Sabre(settings, start_pattern(1))
    best = evolved.run(InProcessEvaluator(task))
    assert fixed_best >= ONE_KERNEL_FLOOR - 1e-3  # one kernel cannot do better
    assert best.fitness.values[0] < 0.05 < fixed_best
    import bagel.cpg

    assert len(bagel.cpg.kernels_of(best.graph, "q")) >= 2
    assert all(g.n_nodes == 3 for g in fixed.population)  # fixed mode never changes structure


def test_same_seed_same_run_and_other_seed_other_run():
    task = two_kernel_task()
    a = Sabre(quick_settings(), start_pattern(1))
    b = Sabre(quick_settings(), start_pattern(1))
    c = Sabre(quick_settings(seed=8), start_pattern(1))
    for s in (a, b, c):
        s.run(InProcessEvaluator(task))
    assert state_summary(a) == state_summary(b)
    assert state_summary(a) != state_summary(c)


class ThreadedEvaluator(Evaluator):
    """Evaluates in a thread pool and records the seeds it was given.

    Each call runs on a pickled copy of the task, as a process back-end would.
    """

    def __init__(self, task, workers: int) -> None:
        super().__init__(task)
        self.workers = workers
        self.seeds: list[int] = []

    def map(self, candidates, seeds):
        self.seeds.extend(seeds)
        def run(candidate, seed):
            return pickle.loads(pickle.dumps(self.task))(candidate, seed)

        with ThreadPoolExecutor(self.workers) as pool:
            return list(pool.map(run, candidates, seeds))


def test_results_do_not_depend_on_the_back_end_or_worker_count():
    task = two_kernel_task()
    serial = Sabre(quick_settings(), start_pattern(1))
    serial.run(InProcessEvaluator(task))
    threaded = Sabre(quick_settings(), start_pattern(1))
    ev = ThreadedEvaluator(task, workers=3)
    threaded.run(ev)
    assert state_summary(serial) == state_summary(threaded)
    assert ev.seeds[:3] == [evaluation_seed(7, 0, i) for i in range(3)]
    assert len(set(ev.seeds)) == len(ev.seeds)


class Interrupt(Exception):
    pass


class FailingEvaluator(InProcessEvaluator):
    """Raises (like a killed run) on the ``fail_at``-th call of ``map``."""

    def __init__(self, task, fail_at: int) -> None:
        super().__init__(task)
        self.calls = 0
        self.fail_at = fail_at

    def map(self, candidates, seeds):
        self.calls += 1
        if self.calls == self.fail_at:
            raise Interrupt
        return super().map(candidates, seeds)


def test_interrupted_and_resumed_run_is_bit_identical(tmp_path):
    task = two_kernel_task()
    path = tmp_path / "run.ckpt"
    settings = quick_settings(max_generations=8, checkpoint={"path": str(path)})
    reference = Sabre({**settings, "checkpoint": {"path": None}}, start_pattern(1))
    reference.run(InProcessEvaluator(task))

    interrupted = Sabre(settings, start_pattern(1))
    with pytest.raises(Interrupt):  # dies while evaluating generation 4
        interrupted.run(FailingEvaluator(task, fail_at=5))
    assert path.is_file() and not list(tmp_path.glob(".*.tmp"))
    assert not interrupted.stop()  # nothing said stop: the evaluator raised

    resumed = Sabre.from_checkpoint(path)
    assert resumed.generation == 4
    resumed.run(InProcessEvaluator(task))
    assert state_summary(resumed) == state_summary(reference)
    # the other entry point: run(resume=...) on a fresh object
    again = Sabre(settings, start_pattern(1))
    again.run(InProcessEvaluator(task), resume=path)
    assert state_summary(again) == state_summary(reference)


def test_callback_reports_every_generation():
    reports = []
    sabre = Sabre(quick_settings(max_generations=3), start_pattern(1), callback=reports.append)
    sabre.run(InProcessEvaluator(two_kernel_task()))
    assert [r.generation for r in reports] == [0, 1, 2]
    assert reports[-1].evaluations == sabre.evaluations
    assert reports[-1].best_fitness == sabre.best.fitness.values[0]
    assert set(reports[-1].best_metrics) == {"rmse", "max_error"}
    assert reports[-1].n_species == len(sabre.species) >= 1
    assert reports[0].best_fitness >= reports[-1].best_fitness


def test_failed_evaluations_get_their_defined_fitness_and_do_not_stop_the_run():
    def flaky(graph, seed):
        if seed % 3 == 0:
            return EvaluationResult(1e8, failed=True, error="simulated blow-up")
        return EvaluationResult(float(seed % 1000))

    sabre = Sabre(quick_settings(max_generations=3), start_pattern(1))
    sabre.run(InProcessEvaluator(flaky))
    assert any(g.failed for g in sabre.population)
    assert sabre.best.fitness.values[0] < 1e8


def test_ask_tell_contract():
    sabre = Sabre(quick_settings(), start_pattern(1))
    with pytest.raises(SabreError, match="ask"):
        sabre.tell([])
    todo = sabre.ask()
    assert sabre.ask() == todo and len(todo) == 12
    with pytest.raises(SabreError, match="expected 12 results"):
        sabre.tell([EvaluationResult(0.0)])
    sabre.tell([EvaluationResult(float(i)) for i in range(12)])
    assert sabre.generation == 1 and sabre.best.fitness.values == (0.0,)
    assert all(np.isfinite(g.fitness.values[0]) for g in sabre.population)


def test_missing_checkpoint_is_a_clear_error(tmp_path):
    with pytest.raises(CheckpointError, match="no such checkpoint"):
        Sabre.from_checkpoint(tmp_path / "missing.ckpt")
