"""A short evolution gives the same logbook, bit for bit, on every back-end."""

from __future__ import annotations

import numpy as np
import pytest

from bolero_core.parallel import DaskEvaluator, ProcessPoolEvaluator, SerialEvaluator
from bolero_core.parallel.testing import QuadraticTask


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
    assert serial == pool == dask
    assert serial[-1]["min"] < serial[0]["min"]  # it did evolve


@pytest.mark.parametrize("n_workers", [2, 3])
def test_the_worker_count_does_not_change_results(n_workers):
    task = QuadraticTask()
    with SerialEvaluator(task) as ev:
        serial = evolve(ev, generations=2)
    with ProcessPoolEvaluator(task, n_workers=n_workers) as ev:
        assert evolve(ev, generations=2) == serial
