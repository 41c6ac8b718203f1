"""A stopped (SIGSTOP) worker in a real evolution: its evaluations time out, run again on a
fresh worker, and the generation's numbers are those of an undisturbed run."""

from __future__ import annotations

import csv
import os
import signal

import pytest
from evolve_helpers import tiny_run, write_tiny_config

from bolero_app.evolution import EvolutionRun, load_evolve_config
from bolero_core.parallel import ProcessPoolEvaluator
from locomotion_env import LocomotionTask


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.slow  # waits out a timeout generous enough for a loaded machine
def test_a_stopped_worker_does_not_change_the_numbers(tmp_path):
    cfg = load_evolve_config(write_tiny_config(tmp_path)).with_overrides(max_generations=1)
    with ProcessPoolEvaluator(LocomotionTask(cfg.env), n_workers=2, timeout=5.0) as ev:
        victim = ev.worker_pids()[0]
        os.kill(victim, signal.SIGSTOP)  # it gets a chunk and never answers
        EvolutionRun.create(cfg, tmp_path / "run", evaluator=ev).run()
        assert ev.stats.timeouts >= 1 and victim not in ev.worker_pids()
    undisturbed = [r for r in _rows(tiny_run() / "fitness_log.csv") if r["generation"] == "0"]
    assert _rows(tmp_path / "run" / "fitness_log.csv") == undisturbed
