"""Helpers shared by the locomotion tests (imported by name: the test folders are not packages)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import locomotion_env as le

ROOT = Path(__file__).resolve().parents[2]
ROBOTS = ROOT / "robots"  # one folder per robot
EASY4 = ROBOTS / "easy4"  # easy4.xml, ground.xml, scene.xml
TEST_DATA = ROOT / "tests" / "data"  # quad8.xml, a test robot
GRAPHS = ROOT / "graphs"


def constant(robot: le.RobotModel, **targets: float) -> le.OpenLoop:
    """Open-loop controller holding ``{joint suffix: angle}`` on every leg."""
    row = np.zeros(robot.n_act)
    for i, name in enumerate(robot.actuator_names):
        for suffix, value in targets.items():
            if name.endswith(suffix):
                row[i] = value

    def hold(t: np.ndarray) -> np.ndarray:
        return np.tile(row, (len(t), 1))

    return le.OpenLoop(hold)
