"""bagel.GraphController: named observations in, named actuator commands out."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import bagel

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = ROOT / "graphs" / "easy4_cpg.yml"

FEEDBACK = """
nodes:
- {id: 1, type: INPUT, name: fl_knee_pos}
- {id: 2, type: INPUT, name: gain}
- {id: 3, type: PIPE, name: p, inputs: [{name: in1, type: PRODUCT, bias: -1.0, default: 0}]}
- {id: 4, type: OUTPUT, name: fl_knee}
edges:
- {fromNodeId: 1, toNodeId: 3, weight: 1}
- {fromNodeId: 2, toNodeId: 3, weight: 1}
- {fromNodeId: 3, toNodeId: 4, weight: 1}
"""


def test_open_loop_cpg_gives_named_joint_targets():
    ctl = bagel.GraphController(DEFAULT)
    assert ctl.input_names == []
    assert len(ctl.actuator_names) == 16 and ctl.actuator_names[3] == "fl_knee"
    first = ctl.step()
    assert list(first) == ctl.actuator_names
    assert all(math.isfinite(v) for v in first.values())
    for _ in range(20):
        ctl.step()
    ctl.reset()
    assert ctl.step() == first
    ref = bagel.load_graph(DEFAULT).compile().run(np.zeros((3, 0)))
    ctl.reset()
    np.testing.assert_array_equal([ctl.step_array() for _ in range(3)], ref)
    assert ctl.n_steps_ == 25 and 0 < ctl.step_seconds_ < 0.01


def test_observations_by_name():
    ctl = bagel.GraphController(bagel.Graph.from_yaml_string(FEEDBACK))
    assert ctl.step({"fl_knee_pos": 0.5, "gain": 2.0, "imu_roll": 0.1}) == {"fl_knee": -1.0}
    with pytest.raises(bagel.BagelError, match="missing observation 'gain'"):
        ctl.step({"fl_knee_pos": 0.5})
    strict = bagel.GraphController(bagel.Graph.from_yaml_string(FEEDBACK), strict=True)
    with pytest.raises(bagel.BagelError, match="did you mean 'gain'"):
        strict.step({"fl_knee_pos": 0.5, "gain": 1.0, "gian": 1.0})


def test_rejects_other_objects():
    with pytest.raises(bagel.BagelError, match="expected a Graph"):
        bagel.GraphController(42)
