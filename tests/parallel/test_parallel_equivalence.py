"""A short evolution gives the same logbook, bit for bit, on every back-end."""

from __future__ import annotations

import numpy as np
import pytest

from bolero_core.parallel import DaskEvaluator, ProcessPoolEvaluator, SerialEvaluator
from bolero_core.parallel.testing import QuadraticTask


def bits(value):
    """``value`` with every float replaced by its exact hex text (so NaN equals NaN)."""
    if isinstance(value, float):
        return value.hex()
    if isinstance(value, dict):
        return {k: bits(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [bits(v) for v in value]
    return value


def evolve(evaluator, generations: int = 4, population: int = 16, seed: int = 3) -> list[dict]:
    """A (4 + 16) evolution strategy whose every evaluation has its own seed."""
    rng = np.random.default_rng(seed)
    parents = rng.normal(size=(4, 3))
    logbook = []
    for generation in range(generations):
        offspring = parents[rng.integers(0, len(parents), population)]
        offspring = offspring + rng.normal(scale=0.5, size=offspring.shape)
        seeds = rng.integers(0, 2**31, population).tolist()
        results = evaluator.map(list(offspring), seeds)
        fitness = np.array([r.fitness for r in results])
        order = np.argsort(fitness, kind="stable")
        parents = offspring[order[:4]]
        logbook.append({"gen": generation, "min": float(fitness.min()),
                        "mean": float(fitness.mean()), "best": parents[0].tolist(),
                        "metrics": [r.metrics for r in results]})
    return logbook


def test_serial_pool_and_dask_logbooks_are_identical(client):
    task = QuadraticTask()
    with SerialEvaluator(task) as ev:
        serial = evolve(ev)
    with ProcessPoolEvaluator(task, n_workers=2) as ev:
        pool = evolve(ev)
    with DaskEvaluator(task, client) as ev:
        dask = evolve(ev)
    assert bits(serial) == bits(pool) == bits(dask)
    assert serial[-1]["min"] < serial[0]["min"]  # it did evolve


@pytest.mark.parametrize("n_workers", [2, 3])
def test_the_worker_count_does_not_change_results(n_workers):
    task = QuadraticTask()
    with SerialEvaluator(task) as ev:
        serial = evolve(ev, generations=2)
    with ProcessPoolEvaluator(task, n_workers=n_workers) as ev:
        assert bits(evolve(ev, generations=2)) == bits(serial)


def _sabre_run(evaluator, task_kind: str):
    """A short SABRE evolution; returns its logbook and last population's metrics."""
    from sabre.algorithm import Sabre

    if task_kind == "signal":
        from sabre.tasks import pattern_graph

        initial = pattern_graph([(0.2, 0.5, 0.1, 0.1)], 0.0)
        config = {"seed": 5, "population_size": 16, "max_generations": 4,
                  "max_evaluations": None}
    else:
        import bagel
        from bolero_data import graphs_dir

        initial = bagel.load_graph(str(graphs_dir() / "easy4_cpg.yml"))
        config = {"seed": 2, "population_size": 6, "max_generations": 2, "max_evaluations": None}
    run = Sabre(config, initial)
    run.run(evaluator)
    return [dict(record) for record in run.logbook], [g.metrics for g in run.population]


def _signal_task():
    from sabre.tasks import SignalFitTask, target_pattern

    phase = np.linspace(0.0, 1.0, 50, endpoint=False)
    return SignalFitTask(target_pattern(phase, [(0.4, 0.3, 0.1, 0.1)], 0.1), phase)


def _compare_back_ends(task, task_kind: str, client) -> list:
    with SerialEvaluator(task) as ev:
        serial = _sabre_run(ev, task_kind)
    with ProcessPoolEvaluator(task, n_workers=2) as ev:
        pool = _sabre_run(ev, task_kind)
    with DaskEvaluator(task, client) as ev:
        dask = _sabre_run(ev, task_kind)
    assert bits(pool) == bits(serial), "the 2-worker pool differs from the serial run"
    assert bits(dask) == bits(serial), "the 2-worker Dask cluster differs from the serial run"
    return serial[0]


def test_sabre_logbooks_are_identical_on_every_back_end(client):
    logbook = _compare_back_ends(_signal_task(), "signal", client)
    assert len(logbook) == 4 and logbook[-1]["min"] <= logbook[0]["min"]


@pytest.mark.slow
def test_sabre_locomotion_logbooks_are_identical_on_every_back_end(client):
    import locomotion_env

    task = locomotion_env.LocomotionTask({"MaxTime": 2000, "EvaluationCountdown": 500}, nthread=1)
    logbook = _compare_back_ends(task, "locomotion", client)
    assert len(logbook) == 2 and all(np.isfinite(r["min"]) for r in logbook)
