"""LocomotionTask's thread count and failure fitness as the parallel back-ends see them."""

from __future__ import annotations

import pickle


def test_task_reports_the_environment_failure_fitness():
    from bolero_core.parallel.common import failure_fitness_of
    from locomotion_env import FAILURE_FITNESS, LocomotionTask

    task = LocomotionTask()
    assert failure_fitness_of(task) == FAILURE_FITNESS
    assert failure_fitness_of(pickle.loads(pickle.dumps(task))) == FAILURE_FITNESS


def test_task_uses_one_thread_in_a_worker(monkeypatch):
    from bolero_core.parallel.common import THREADS_VARIABLE
    from locomotion_env import LocomotionTask

    monkeypatch.setenv(THREADS_VARIABLE, "1")
    task = LocomotionTask()
    try:
        assert task._batch_runner().nthread == 1
    finally:
        task.close()
    task = LocomotionTask(nthread=2)  # an explicit count wins
    try:
        assert task._batch_runner().nthread == 2
    finally:
        task.close()
