"""Controllers generated for several numbers of legs, joints and kernels."""

from __future__ import annotations

import numpy as np
import pytest

import bagel
from bagel.cpg import (
    CPGSpec,
    KernelSpec,
    controller_graph,
    default_spec,
    new_controller,
    reference,
    spec_from_graph,
)


@pytest.mark.parametrize("n_legs, n_joints, n_kernels", [(1, 1, 1), (2, 3, 1), (4, 4, 3),
                                                         (6, 3, 2), (3, 2, 4)])
def test_generated_controllers_validate_and_run(n_legs, n_joints, n_kernels):
    g = new_controller(n_legs, n_joints, n_kernels, frequency=0.8, duty=0.65)
    bagel.validate(g)
    spec = spec_from_graph(g)
    assert len(spec.legs) == n_legs
    assert all(len(j.kernels) == n_kernels for j in spec.joints)
    assert len(g.output_names) == n_legs * n_joints
    assert g.output_names == [j.name for j in spec.joints]
    view = bagel.ParameterView(g, declared_only=True)
    assert len(view) == 1 + 2 * n_legs + n_legs * n_joints * (4 * n_kernels + 1)
    n = 140
    y = g.compile().run(np.zeros((n, 0)))
    assert y.shape == (n, n_legs * n_joints) and np.all(np.isfinite(y))
    np.testing.assert_allclose(y, reference.simulate(spec, n)["joints"], atol=1e-12)
    assert np.ptp(y, axis=0).min() > 0.01, "every joint moves"


def test_default_names_and_offsets():
    g = new_controller(6, 2, 1)
    assert g.output_names[:4] == ["fl_joint1", "fl_joint2", "fr_joint1", "fr_joint2"]
    spec = spec_from_graph(g)
    # tripod: fl, mr, rl together and fr, ml, rr half a cycle later
    assert [leg.offset for leg in spec.legs] == [0.0, 0.5, 0.5, 0.0, 0.0, 0.5]
    g = new_controller(2, 1, 1, leg_names=["left", "right"], joint_names=["hip"])
    assert g.output_names == ["left_hip", "right_hip"]
    assert {"left_pulse", "left_slope", "right_hip_k1", "phase"} <= {n.name for n in g.nodes}


def test_frequency_input_is_added_to_the_tuned_frequency():
    g = new_controller(2, 1, 2, frequency=0.5, frequency_input=True)
    assert g.input_names == ["frequency"]
    spec = spec_from_graph(g)
    assert spec.frequency_input
    n = 120
    df = np.where(np.arange(n) < 60, 0.0, 0.7)
    y = g.compile().run(df[:, None])
    ref = reference.simulate(spec, n, frequency=spec.frequency + df)
    np.testing.assert_allclose(y, ref["joints"], atol=1e-12)


def test_spec_values_outside_the_bounds_are_rejected():
    with pytest.raises(bagel.BagelError, match="frequency 5.0 outside its bounds"):
        new_controller(frequency=5.0)
    spec = default_spec(1, 1, 1)
    spec.joints[0].kernels[0] = KernelSpec(amplitude=2.0)
    with pytest.raises(bagel.BagelError, match="amplitude 2.0 outside"):
        controller_graph(spec)


@pytest.mark.parametrize("kwargs, match", [
    ({"n_legs": 0}, "number of legs must be a positive integer"),
    ({"n_kernels": 1.5}, "number of kernels"),
    ({"n_legs": 2, "leg_names": ["a"]}, "expected 2 leg names"),
    ({"n_legs": 2, "leg_names": ["a", "a"]}, "unique"),
])
def test_bad_counts_and_names_are_rejected(kwargs, match):
    with pytest.raises(bagel.BagelError, match=match):
        default_spec(**kwargs)


def test_empty_spec_is_rejected():
    with pytest.raises(bagel.BagelError, match="at least one leg"):
        controller_graph(CPGSpec())


def test_generated_file_round_trips_from_another_folder(tmp_path):
    g = new_controller(2, 2, 2)
    path = tmp_path / "my.yml"
    bagel.save_graph(g, path)
    # the modules are named without folder and found in the shipped graphs/lib
    assert bagel.load_graph(path) == g
