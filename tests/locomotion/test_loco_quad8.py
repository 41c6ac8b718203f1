"""The same environment code on other robots: an 8-joint quadruped and a slip test rig."""

from __future__ import annotations

import numpy as np
import pytest
from loco_helpers import TEST_DATA

import locomotion_env as le

QUAD8 = {"RobotScene": str(TEST_DATA / "quad8.xml"), "FeetNodeNames": ["FL_toe", "FR_toe", "HL_toe", "HR_toe"],
         "EvaluationNodeName": "base", "MaxTime": 3000}


def quad_trot(t):
    out = {}
    for leg, offset in (("FL", 0.0), ("HR", 0.0), ("FR", 0.5), ("HL", 0.5)):
        phase = 2 * np.pi * (1.0 * t + offset)
        out[f"{leg}_hip"] = 0.3 * np.sin(phase)
        out[f"{leg}_knee"] = -0.4 * np.maximum(0.0, np.cos(phase))
    return out


def test_quad8_runs_through_the_same_code():
    robot = le.load_robot(le.EnvConfig.from_mapping(QUAD8))
    assert robot.n_act == 8 and robot.actuator_names[0] == "FL_hip"
    assert robot.observation_names[-4:] == ("FL_toe_contact", "FR_toe_contact", "HL_toe_contact",
                                            "HR_toe_contact")
    # the sensors the robot file lacks were added under the environment's names
    for name in ("FL_hip_torque", "FL_knee_reaction", "base_quat", "FL_toe_contact", "ground_contacts"):
        assert robot.model.sensor(name) is not None
    fr, mr = le.evaluate(le.OpenLoop(quad_trot), QUAD8, path="rollout")
    fs, ms = le.evaluate(le.OpenLoop(quad_trot), QUAD8, path="step")
    assert fr == fs and mr == ms
    assert not mr.collided and mr.theta > 0 and mr.rho > 0
    # a dive on this robot is detected as a collision as well
    fc, mc = le.evaluate(lambda t, o: {"FL_hip": -2.0, "FR_hip": -2.0, "HL_hip": -2.0,
                                       "HR_hip": -2.0}, QUAD8)
    assert mc.collided and fc == 100_000_000 - mc.collision_time_ms


RIG = """
<mujoco model="slip rig">
  <compiler angle="radian"/>
  <option timestep="0.002"/>
  <worldbody>
    <body name="base" pos="0 0 0.1">
      <freejoint/>
      <geom type="box" size="0.2 0.2 0.02" mass="20" contype="0" conaffinity="0"/>
      <geom name="s1" type="sphere" size="0.02" pos="0.15 0.15 -0.08" mass="0.1"/>
      <geom name="s2" type="sphere" size="0.02" pos="0.15 -0.15 -0.08" mass="0.1"/>
      <geom name="s3" type="sphere" size="0.02" pos="-0.15 0 -0.08" mass="0.1"/>
      <body name="slider" pos="0 0 -0.05">
        <joint name="lift" type="slide" axis="0 0 1" range="-0.02 0.05"/>
        <joint name="drag" type="slide" axis="1 0 0" range="-0.2 0.2"/>
        <geom name="pad" type="sphere" size="0.02" pos="0 0 -0.03" mass="0.5"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="lift" joint="lift" kp="2000" kv="20"/>
    <position name="drag" joint="drag" kp="500" kv="5"/>
  </actuator>
</mujoco>
"""


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    path = tmp_path_factory.mktemp("rig") / "rig.xml"
    path.write_text(RIG)
    return {"RobotScene": str(path), "FeetNodeNames": ["s1", "s2", "s3", "pad"],
            "EvaluationNodeName": "base", "MaxTime": 3000}


@pytest.mark.parametrize("lift, low, high", [(-0.005, 95.0, 100.0), (0.03, 0.0, 2.0)])
def test_slip_of_a_dragged_foot_versus_a_lifted_one(rig, lift, low, high):
    # lift < 0 presses the pad onto the ground (it slides); lift > 0 holds it 3 cm up
    def move(t):
        return {"lift": np.full_like(t, lift), "drag": 0.1 * np.sin(np.pi * t)}

    fitness, m = le.evaluate(le.OpenLoop(move), rig)
    assert not m.collided and not m.failed
    assert low <= m.slip_percent <= high
