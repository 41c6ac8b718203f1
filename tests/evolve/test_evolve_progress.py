"""The progress displays show SABRE's one generation record (sabre.GenerationReport)."""

from __future__ import annotations

import io
import time

from rich.console import Console

from bolero_app.evolution.progress import LineProgress, progress_table
from sabre import GenerationReport


def _report(**extra) -> GenerationReport:
    values = {"generation": 4, "evaluations": 50, "best_fitness": 15.77, "median_fitness": 28.8,
              "best_metrics": {"mean_speed": 0.2794, "collided": 0.0}, "n_species": 2,
              "max_evaluations": 80, "elapsed": 20.0, "session_evaluations": 50,
              "time_left": 12.0, **extra}
    return GenerationReport(**values)


def test_one_line_per_generation_from_the_report():
    out = io.StringIO()
    LineProgress(Console(file=out, width=300))(_report())
    line = out.getvalue().strip()
    assert line == ("gen 4: evals 50 / 80, best 15.77, median 28.8, speed 0.279 m/s, species 2, "
                    "2.50 evals/s, elapsed 0:20, left 0:12")
    out = io.StringIO()
    LineProgress(Console(file=out, width=300))(_report(best_metrics={"collided": 1.0}))
    assert "speed -" in out.getvalue()


def test_the_live_table_from_the_report():
    out = io.StringIO()
    Console(file=out, width=120).print(progress_table(
        _report(best_metrics={"mean_speed": 0.3, "collided": 1.0}), "run", time.monotonic()))
    text = out.getvalue()
    for part in ("5", "50 / 80", "15.77", "0.300 m/s (collided)", "2.50"):
        assert part in text, part
