"""The shipped gaits walk as their file headers say (30 s episodes, the paper's fitness).

Each file states its fitness and speed; a change of the robot, the physics settings or
the graph engine that breaks a shipped gait should fail here, not on a user's machine.
"""

from __future__ import annotations

import re

import pytest

import bagel
import locomotion_env as le
from bolero_data import graphs_dir

SHIPPED = ["easy4_evolved.yml", "easy4_fast.yml"]


def _stated(path) -> tuple[float, float]:
    """Fitness and speed written in the file's header comment."""
    head = path.read_text(encoding="utf-8").split("\nnodes:", 1)[0]
    fitness = re.search(r"30 s episode: paper fitness ([0-9.]+)", head)
    speed = re.search(r"mean forward speed ([0-9.]+) m/s", head)
    assert fitness and speed, f"{path.name}: header must state fitness and speed"
    return float(fitness.group(1)), float(speed.group(1))


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_gait_walks_as_stated(name):
    path = graphs_dir() / name
    fitness, speed = _stated(path)
    got, metrics = le.evaluate(bagel.load_graph(path), {"MaxTime": 30000}, seed=0)
    m = metrics.as_dict()
    assert not m["collided"] and not m["failed"]
    assert m["mean_speed"] >= 0.25
    assert got == pytest.approx(fitness, abs=5e-3)
    assert m["mean_speed"] == pytest.approx(speed, abs=5e-4)
