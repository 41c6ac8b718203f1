"""Helpers for the back-end tests: expected results and fault timing."""

from __future__ import annotations

import threading
import time
from pathlib import Path

from bolero_core.parallel.testing import expected_fitness


def wait_for(condition, timeout: float = 30.0, what: str = "a condition"):
    """Poll ``condition()`` until it returns something truthy, and return that."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = condition()
        if value:
            return value
        time.sleep(0.01)
    raise AssertionError(f"timed out after {timeout} s waiting for {what}")


def started_pids(directory: Path, candidate: float) -> list[int]:
    """Pids of the processes that started evaluating ``candidate`` (ProbeTask markers)."""
    return [int(p.name.rsplit("-", 1)[1]) for p in directory.glob(f"started-{candidate:g}-*")]


class Background:
    """Runs ``evaluator.map`` in a thread, so a test can break things meanwhile."""

    def __init__(self, evaluator, candidates, seeds) -> None:
        self.results = None
        self.error: BaseException | None = None
        self._thread = threading.Thread(target=self._run, args=(evaluator, candidates, seeds))
        self._thread.start()

    def _run(self, evaluator, candidates, seeds) -> None:
        try:
            self.results = evaluator.map(candidates, seeds)
        except BaseException as exc:  # handed to the test thread
            self.error = exc

    def join(self, timeout: float = 60.0):
        self._thread.join(timeout)
        assert not self._thread.is_alive(), "the batch did not finish"
        if self.error is not None:
            raise self.error
        return self.results


def fitnesses(results) -> list[float]:
    return [r.fitness for r in results]


def expected(candidates, seeds) -> list[float]:
    return [expected_fitness(c, s) for c, s in zip(candidates, seeds, strict=True)]
