"""An evolved graph reused as a controller: bagel.GraphController gives the simulated targets."""

from __future__ import annotations

import numpy as np
from evolve_helpers import tiny_run

import bagel
from locomotion_env import EnvConfig, bind_controller, load_robot
from locomotion_env.batching import control_sequence


def test_graph_controller_commands_what_the_environment_simulated():
    run = tiny_run()
    controller = bagel.GraphController(run / "best.yml")
    robot = load_robot(EnvConfig(max_time_ms=1000.0, countdown_ms=500.0))
    assert controller.actuator_names == list(robot.actuator_names)
    controller.reset()
    steps = [controller.step({}) for _ in range(60)]
    assert set(steps[0]) == set(robot.actuator_names)
    commanded = np.array([[s[name] for name in robot.actuator_names] for s in steps])
    simulated, valid, _ = control_sequence(bind_controller(bagel.load_graph(run / "best.yml"), robot),
                                           60, robot.config.control_period)
    assert valid == 60
    np.testing.assert_array_equal(commanded, simulated)
    flat = bagel.GraphController(run / "best_flat.yml")  # the c_bagel file drives the same
    flat.reset()
    np.testing.assert_array_equal([flat.step_array() for _ in range(60)], commanded)
    assert controller.step_seconds_ > 0
