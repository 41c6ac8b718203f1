"""Binding (controllers to actuators) and batching (open-loop targets computed ahead)."""

from __future__ import annotations

import ast
import warnings
from pathlib import Path

import numpy as np
import pytest
from loco_helpers import constant

import locomotion_env as le
from locomotion_env import batching, binding
from locomotion_env.errors import ControllerError

TWO_S = le.EnvConfig.from_mapping({"MaxTime": 2000})


@pytest.fixture(scope="module")
def robot():
    return le.load_robot(TWO_S)


def test_binding_knows_nothing_of_batching():
    tree = ast.parse(Path(binding.__file__).read_text())
    imported = {node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)}
    assert "batching" not in imported and "locomotion_env.batching" not in imported


def test_a_closed_loop_controller_has_no_sequence(robot):
    bound = le.bind_controller(lambda t, obs: np.zeros(robot.n_act), robot)
    assert not bound.open_loop
    with pytest.raises(ControllerError, match="closed-loop; it has no open-loop sequence"):
        batching.control_sequence(bound, 10, robot.config.control_period)


def test_open_loop_sequences_and_their_ends(robot):
    dt = robot.config.control_period
    controls, end, reason = batching.control_sequence(le.bind_controller(constant(robot, knee=0.3),
                                                                         robot), 50, dt)
    assert controls.shape == (50, robot.n_act) and end == 50 and reason == ""
    bad = np.zeros((20, robot.n_act))
    bad[7, 2] = np.nan
    source = batching.ArraySource(bad, dt=dt)
    rows, valid, reason = source.take(10)
    assert valid == 7 and reason == "invalid action (non-finite) at t = 0.070 s"


def test_a_bound_controller_of_your_own_gives_its_source(robot):
    class Ramp(binding.BoundController):
        open_loop = True
        name = "ramp"

        def source(self, dt, horizon=None):
            return batching.ArraySource(np.linspace(0, 1, 200)[:, None] * np.ones(robot.n_act),
                                        dt=dt)

    sources = batching.control_sources([Ramp()], robot.config.control_period, 200)
    rows, valid, _ = sources[0].take(200)
    assert valid == 200 and rows[-1, 0] == 1.0
    outcome = le.simulate_episode(Ramp(), robot)
    assert outcome.metrics(robot).duration_s > 0


def test_run_episode_is_the_former_name_of_simulate_episode(robot):
    with pytest.warns(DeprecationWarning, match="now called simulate_episode"):
        old = le.run_episode
    assert old is le.simulate_episode
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        from locomotion_env.evaluation import simulate_episode  # no warning
    assert simulate_episode is le.simulate_episode
    assert "run_episode" not in le.__all__


def test_a_binding_error_names_the_graph_file_and_the_nodes_line(cli, tmp_path):
    graph = tmp_path / "bad.yml"
    graph.write_text("nodes:\n- {id: 1, type: INPUT, name: rolll}\n"
                     "- {id: 2, type: OUTPUT, name: fl_knee}\nedges:\n"
                     "- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0,"
                     " weight: 1.0}\n")
    code, out, err = cli("eval", graph)
    assert code == 2
    assert (out + err).strip().splitlines() == [
        f"error: {graph}:2: node 'rolll': input 'rolll' matches no observation "
        "(did you mean 'roll'?)"]
