"""Fit a joint trajectory with SABRE, starting from one Gaussian kernel (about 10 s).

The target has two kernels. Fixed-structure SABRE (parameters only) cannot do better
than the best single kernel; SABRE adds the missing kernel. Run:
``python examples/sabre_fit_signal.py``.
"""

from __future__ import annotations

import numpy as np

import bagel.cpg
from bolero_core.evaluation import InProcessEvaluator
from sabre import Sabre, stop_message
from sabre.tasks import SignalFitTask, pattern_graph, target_pattern

phase = np.arange(50) / 50  # one gait cycle
target = target_pattern(phase, [(0.5, 0.3, 0.08, 0.12), (-0.3, 0.75, 0.1, 0.05)], 0.1)
task = SignalFitTask(target, phase)  # fitness: RMSE in rad
start = pattern_graph([(0.2, 0.25, 0.1, 0.1)])
settings = {"seed": 0, "population_size": 40, "max_evaluations": 1200}

for name, extra in (("fixed structure", {"fixed_structure": True}), ("SABRE", {})):
    sabre = Sabre({**settings, **extra}, start,
                  callback=lambda r: r.generation % 10 or print(
                      f"  generation {r.generation:3d}: {r.evaluations:5d} evaluations, "
                      f"best RMSE {r.best_fitness:.4f}, {r.n_species} species"))
    print(name)
    best = sabre.run(InProcessEvaluator(task))
    kernels = bagel.cpg.kernels_of(best.graph, "q")
    print(f"  -> best RMSE {best.fitness.values[0]:.4f} rad with {len(kernels)} kernel(s) "
          f"after {sabre.evaluations} evaluations ({stop_message(sabre.stop_reasons)})")
