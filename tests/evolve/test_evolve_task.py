"""The evolve task gives exactly the environment's own results and pickles cleanly."""

from __future__ import annotations

import pickle

import numpy as np

import bagel
from bagel.cpg import add_kernel
from bolero_app.evolution.evolve_task import GraphLocomotionTask
from locomotion_env import EnvConfig, LocomotionTask

ENV = EnvConfig(max_time_ms=1000.0, countdown_ms=500.0)


def _variants():
    g = bagel.load_graph(_graph_path())
    rng = np.random.default_rng(0)
    out = [g]
    for _ in range(2):
        h = g.copy()
        view = bagel.ParameterView(h, declared_only=True)
        x = view.get() + rng.normal(0.0, 0.01, len(view)) * (view.upper - view.lower)
        view.set(np.clip(x, view.lower, view.upper))
        out.append(h)
    grown = g.copy()
    add_kernel(grown, "fl_knee", 0.05, 0.3, 0.1, 0.1)
    return out + [grown, out[1]]  # a repeat of one structure inside the batch


def _graph_path():
    from bolero_data import graphs_dir

    return graphs_dir() / "easy4_cpg.yml"


def test_task_evaluation_equals_direct_evaluation():
    graphs = _variants()
    seeds = list(range(len(graphs)))
    direct = LocomotionTask(ENV, nthread=1)
    cached = GraphLocomotionTask(ENV, nthread=1)
    try:
        want = direct.evaluate_batch(graphs, seeds)
        first = cached.evaluate_batch(graphs, seeds)
        again = cached.evaluate_batch(graphs[::-1], seeds[::-1])[::-1]
    finally:
        direct.close()
        cached.close()
    assert [r.fitness for r in first] == [r.fitness for r in want]
    assert [r.metrics for r in again] == [r.metrics for r in want]
    assert len({r.fitness for r in want}) >= 4  # the variants differ
    assert cached.evaluations_ == 2 * len(graphs)


def test_task_pickles_without_its_cache():
    task = GraphLocomotionTask(ENV, nthread=1)
    task(bagel.load_graph(_graph_path()), 0)
    clone = pickle.loads(pickle.dumps(task))
    assert clone.evaluations_ == 0 and clone.env_config == ENV
    assert clone.failure_fitness == task.failure_fitness
    task.close()
