"""Evaluate a small population of controllers in process, on local workers and on Dask.

The population is the default CPG graph (``graphs/easy4_cpg.yml``) with its
frequency perturbed; episodes are shortened to 4 s of simulated time so the
example runs in well under a minute. Every back-end returns the same fitness
values, because each evaluation carries its own seed. See docs/cluster.md.

Run::

    python examples/parallel_evaluation.py
"""

from __future__ import annotations

import time

import numpy as np

import bagel
from bolero_core.parallel import make_evaluator
from bolero_data import graphs_dir
from locomotion_env import LocomotionTask


def population(n: int, rng: np.random.Generator) -> list[bagel.Graph]:
    """``n`` copies of the default graph with its declared parameters nudged a little."""
    graphs = []
    for _ in range(n):
        graph = bagel.load_graph(str(graphs_dir() / "easy4_cpg.yml"))
        view = bagel.ParameterView(graph, declared_only=True)
        values = view.get() + rng.normal(scale=0.01, size=len(view))
        view.set(np.clip(values, view.lower, view.upper))
        graphs.append(graph)
    return graphs


def main() -> None:
    rng = np.random.default_rng(0)
    task = LocomotionTask({"MaxTime": 4000, "EvaluationCountdown": 500})
    graphs = population(6, rng)
    seeds = rng.integers(0, 2**31, len(graphs)).tolist()
    fitness = {}
    for label, options in [("in process", {"workers": 1}), ("2 local workers", {"workers": 2}),
                           ("Dask LocalCluster of 2", {"dask": "local:2"})]:
        start = time.perf_counter()
        with make_evaluator(task, **options) as evaluator:
            results = evaluator.map(graphs, seeds)
        fitness[label] = [r.fitness for r in results]
        print(f"{label:24s} {time.perf_counter() - start:5.1f} s (start-up included)  "
              f"best fitness {min(fitness[label]):.3f}")
    reference = fitness["in process"]
    print("same results on every back-end:", all(f == reference for f in fitness.values()))


if __name__ == "__main__":
    main()
