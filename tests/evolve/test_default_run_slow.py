"""The real default ``bolero evolve`` (about 5 minutes on 2 cores): run with ``pytest -m slow``."""

from __future__ import annotations

import json
import subprocess
import sys
import time

import pytest


@pytest.fixture(scope="module")
def default_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("default") / "run"
    start = time.monotonic()
    done = subprocess.run([sys.executable, "-m", "bolero_app.cli", "evolve", "--out", str(out)],
                          capture_output=True, text=True, timeout=900, check=False)
    assert done.returncode == 0, done.stderr
    return out, time.monotonic() - start, done


@pytest.mark.slow
def test_default_run_finishes_in_about_five_minutes_and_improves(default_run):
    out, wall, done = default_run
    assert done.stdout.strip() == str(out)
    summary = json.loads((out / "summary.json").read_text())
    assert wall < 6.5 * 60
    assert summary["status"] == "finished" and summary["evaluations"] >= 100
    best = summary["best_metrics"]
    assert not best["collided"] and best["mean_speed"] > 0.15
    with (out / "logbook.csv").open() as f:
        first = f.readlines()[1].split(",")
    assert summary["best_fitness"] < float(first[5])  # better than the first generation


@pytest.mark.slow
def test_default_run_walks_at_a_quarter_metre_per_second(default_run):
    out, _, _ = default_run
    best = json.loads((out / "summary.json").read_text())["best_metrics"]
    assert not best["collided"] and best["mean_speed"] >= 0.25


@pytest.mark.slow
def test_default_run_rescores_at_least_15_percent_below_its_start(default_run):
    """Issue 16, item 5: on held-out episodes, never used in selection (measured: 15.5 %,
    0.274 m/s; docs/evolve.md, "A measured default run")."""
    out, _, _ = default_run
    rescored = json.loads((out / "summary.json").read_text())["rescored"]
    assert rescored["improvement"] >= 0.15
    assert not rescored["best"]["collided"] and rescored["best"]["mean_speed"] >= 0.25
