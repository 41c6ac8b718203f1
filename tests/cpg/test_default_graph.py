"""The shipped default controller graphs/easy4_cpg.yml."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from cpg_helpers import DEFAULT_GRAPH

import bagel
from bagel.cpg import BOUNDS, reference, spec_from_graph
from bagel.cpg.easy4 import easy4_spec
from bagel.cpg.spec import EASY4_JOINTS, EASY4_LEGS
from bagel.nodetypes import ATOMIC_TYPES

ACTUATORS = [f"{leg}_{j}" for leg in EASY4_LEGS for j in EASY4_JOINTS]
STEPS_PER_CYCLE = 140  # 5/7 Hz at dt = 0.01 s

# keys c_bagel reads (DESIGN.md section 3); pybolero's `parameters` and `descriptions` are
# top-level sections c_bagel skips
C_BAGEL_TOP = {"nodes", "edges", "parameters", "descriptions"}
C_BAGEL_NODE = {"id", "type", "name", "inputs", "outputs", "subgraph_name", "extern_name"}
C_BAGEL_PORT = {"idx", "name", "type", "bias", "default"}
C_BAGEL_EDGE = {"fromNodeId", "fromNodeOutputIdx", "toNodeId", "toNodeInputIdx", "weight",
                "ignore_for_sort"}


def test_default_graph_validates_and_has_the_actuator_outputs(default_graph):
    bagel.validate(default_graph)
    assert default_graph.input_names == []
    assert default_graph.output_names == ACTUATORS


def test_default_graph_is_the_documented_spec(default_graph):
    assert spec_from_graph(default_graph) == easy4_spec()


def test_default_graph_is_a_trot(default_graph):
    spec = spec_from_graph(default_graph)
    off = {leg.name: leg.offset for leg in spec.legs}
    assert off["fl"] == off["rr"] and off["fr"] == off["rl"]
    assert (off["fr"] - off["fl"]) % 1.0 == pytest.approx(0.5)
    half = STEPS_PER_CYCLE // 2
    pulses = reference.simulate(spec, 2 * STEPS_PER_CYCLE)["pulse"]
    np.testing.assert_array_equal(pulses[:, 0], pulses[:, 3])
    np.testing.assert_array_equal(pulses[:, 1], pulses[:, 2])
    # fr is fl half a cycle later (up to a step at the edges, from rounding of the phase)
    assert np.mean(pulses[half:, 1] == pulses[:-half, 0]) > 0.98
    assert np.mean(pulses[:, 0] != pulses[:, 1]) > 0.8, "diagonal pairs mostly alternate"


def test_default_graph_respects_the_servo_speed_limit(default_graph):
    speed = reference.max_joint_speed(spec_from_graph(default_graph))
    assert speed.max() < 1.047


def test_declared_parameters_have_bounds_and_values_inside(default_graph):
    view = bagel.ParameterView(default_graph, declared_only=True)
    assert len(view) == 1 + 2 * 4 + 16 * (2 * 4 + 1)
    assert view.names[0] == "phase.frequency.bias"
    assert (view.lower[0], view.upper[0]) == (0.2, 3.0)
    assert "fl_pulse.duty.bias" in view.names and "rr_knee_k2.width_right.bias" in view.names
    assert "fl_knee.in1.bias" in view.names  # the joint offset
    assert np.all(np.isfinite(view.lower)) and np.all(np.isfinite(view.upper))
    values = view.get()
    assert np.all((view.lower <= values) & (values <= view.upper))
    kinds = {n.split(".")[-2] for n in view.names}
    assert kinds == {"frequency", "offset", "duty", "in1", *BOUNDS} - {"joint_offset"}


def test_default_graph_equals_the_formulas(default_graph):
    n = STEPS_PER_CYCLE + 37
    y = default_graph.compile().run(np.zeros((n, 0)))
    np.testing.assert_allclose(y, reference.simulate(easy4_spec(), n)["joints"], atol=1e-12)


def test_default_pattern_is_periodic(default_graph):
    y = default_graph.compile().run(np.zeros((3 * STEPS_PER_CYCLE, 0)))
    np.testing.assert_allclose(y[STEPS_PER_CYCLE:], y[:-STEPS_PER_CYCLE], atol=1e-9)
    assert np.ptp(y, axis=0).max() > 0.5


def test_batched_evaluation_equals_single_evaluation(default_graph):
    view = bagel.ParameterView(default_graph, declared_only=True)
    rng = np.random.default_rng(7)
    base = view.get()
    rows = np.stack([base] + [rng.uniform(view.lower, view.upper) for _ in range(3)])
    batch = default_graph.compile(batch=len(rows), parameters=view)
    batch.set_parameters(rows)
    yb = batch.run(np.zeros((150, len(rows), 0)))
    for i, row in enumerate(rows):
        single = default_graph.compile(parameters=view)
        single.set_parameters(row)
        # the compiled scalar and batch programs may round differently in the last bit
        np.testing.assert_allclose(yb[:, i], single.run(np.zeros((150, 0))), rtol=0,
                                   atol=1e-12)


def test_default_graph_flattens_to_c_bagel_types_and_keys(default_graph):
    flat = bagel.flatten(default_graph)
    bagel.validate(flat)
    assert {n.type for n in flat.nodes} <= set(ATOMIC_TYPES)
    assert flat.output_names == ACTUATORS
    data = yaml.safe_load(flat.to_yaml_string())
    assert set(data) <= C_BAGEL_TOP
    for node in data["nodes"]:
        assert set(node) <= C_BAGEL_NODE
        for port in node.get("inputs", []) + node.get("outputs", []):
            assert set(port) <= C_BAGEL_PORT
    for edge in data["edges"]:
        assert set(edge) == C_BAGEL_EDGE
    n = 260
    np.testing.assert_allclose(flat.compile().run(np.zeros((n, 0))),
                               default_graph.compile().run(np.zeros((n, 0))), atol=1e-12)


def test_default_graph_file_round_trips(tmp_path, default_graph):
    text = DEFAULT_GRAPH.read_text()
    assert default_graph.to_yaml_string() == text
    out = tmp_path / "copy.yml"
    bagel.save_graph(default_graph, out)  # modules found through the default search path
    assert bagel.load_graph(out) == default_graph
