"""How an :class:`~.evolve.EvolutionRun` joins SABRE's generation loop: hooks, not a loop.

After each generation, in this order: :class:`RecordsHook` writes the logs, the best
graphs and the running summary; :class:`sabre.CheckpointWriter` writes
``checkpoints/gen_NNNN.zip`` (so a checkpoint always has its logs); :class:`ProgressHook`
shows the report. Before each generation :class:`LimitsHook` stops the run when the
:class:`~.signals.StopFlag` is set (Ctrl-C, SIGTERM) or the next generation would not
fit into the time limit. SABRE's own criteria (evaluations, generations, target
fitness, stagnation) come first.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from sabre.hooks import RunHook

if TYPE_CHECKING:
    from sabre import GenerationReport, Sabre

    from .evolve import EvolutionRun
    from .signals import StopFlag

__all__ = ["RecordsHook", "LimitsHook", "ProgressHook", "STOP_FORMATS"]

#: How ``sabre.stop_message`` words the stop reasons of :class:`LimitsHook`.
STOP_FORMATS = {"time_limit": "time limit of {:g} min reached"}


class RecordsHook(RunHook):
    """Writes each generation into the results folder (see :meth:`EvolutionRun.record`).

    Parameters
    ----------
    run : EvolutionRun
    started : float
        ``time.monotonic()`` when this session started.
    """

    def __init__(self, run: EvolutionRun, started: float) -> None:
        self.run = run
        self.started = started

    def on_generation(self, sabre: Sabre, report: GenerationReport) -> None:
        self.run.record(report, time.monotonic() - self.started)


class LimitsHook(RunHook):
    """Stop reasons of a run besides SABRE's: the stop flag and the wall-time limit.

    Parameters
    ----------
    stop : StopFlag, optional
        Set by Ctrl-C or SIGTERM (its ``reason`` becomes the stop reason).
    time_limit : float, optional
        Minutes of wall time for this session; the run stops before a generation
        that would end past it (judged by the last generation's duration).
    started : float
        ``time.monotonic()`` when this session started.
    """

    def __init__(self, stop: StopFlag | None, time_limit: float | None, started: float) -> None:
        self.stop = stop
        self.time_limit = time_limit
        self.started = started
        self.generation_time = 0.0

    def on_generation(self, sabre: Sabre, report: GenerationReport) -> None:
        self.generation_time = report.generation_time

    def should_stop(self, sabre: Sabre) -> dict[str, Any]:
        if self.stop:
            return {"stop_requested": self.stop.reason or "stop requested"}
        if self.time_limit is not None:
            elapsed = time.monotonic() - self.started
            if elapsed + self.generation_time > self.time_limit * 60.0:
                return {"time_limit": self.time_limit}
        return {}


class ProgressHook(RunHook):
    """Hands each report to a display, its ``time_left`` lowered to the time limit's.

    Parameters
    ----------
    progress : callable
        ``progress(report)``, e.g. :class:`~.progress.LiveProgress`.
    time_limit : float, optional
        Minutes of wall time for this session.
    started : float
        ``time.monotonic()`` when this session started.
    """

    def __init__(self, progress: Callable[[GenerationReport], None], time_limit: float | None,
                 started: float) -> None:
        self.progress = progress
        self.time_limit = time_limit
        self.started = started

    def on_generation(self, sabre: Sabre, report: GenerationReport) -> None:
        if self.time_limit is not None:
            left = max(0.0, self.time_limit * 60.0 - (time.monotonic() - self.started))
            if report.time_left is not None:
                left = min(left, report.time_left)
            report = dataclasses.replace(report, time_left=left)
        self.progress(report)
