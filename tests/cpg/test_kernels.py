"""Adding and removing Gaussian kernels (the helpers SABRE's kernel operator calls)."""

from __future__ import annotations

import numpy as np
import pytest

import bagel
from bagel.cpg import (
    BOUNDS,
    add_kernel,
    kernel_sites,
    kernels_of,
    new_controller,
    reference,
    remove_kernel,
    spec_from_graph,
)

N = 120


def _run(g):
    return g.compile().run(np.zeros((N, 0)))


def test_sites_and_kernels_of_a_generated_controller():
    g = new_controller(2, 2, 3)
    assert kernel_sites(g) == g.output_names
    assert kernels_of(g, "leg1_joint2") == ["leg1_joint2_k1", "leg1_joint2_k2", "leg1_joint2_k3"]
    with pytest.raises(bagel.BagelError, match="did you mean 'leg1_joint2'"):
        kernels_of(g, "leg1_joint3")


def test_add_kernel_adds_exactly_the_kernel_and_declares_it():
    g = new_controller(2, 2, 1)
    before = _run(g)
    name = add_kernel(g, "leg2_joint1", 0.3, 0.2, 0.05, 0.12)
    assert name == "leg2_joint1_k2"
    bagel.validate(g)
    assert kernels_of(g, "leg2_joint1") == ["leg2_joint1_k1", "leg2_joint1_k2"]
    view = bagel.ParameterView(g, declared_only=True)
    for port in ("amplitude", "center", "width_left", "width_right"):
        i = view.index(f"{name}.{port}.bias")
        assert (view.lower[i], view.upper[i]) == (BOUNDS[port].lower, BOUNDS[port].upper)
    after = _run(g)
    col = g.output_names.index("leg2_joint1")
    psi = reference.simulate(spec_from_graph(g), N)["local_phase"][:, 1]
    np.testing.assert_allclose(after[:, col] - before[:, col],
                               reference.kernel(psi, 0.3, 0.2, 0.05, 0.12), atol=1e-12)
    others = [i for i in range(before.shape[1]) if i != col]
    np.testing.assert_array_equal(after[:, others], before[:, others])


def test_remove_kernel_restores_the_graph_and_keeps_one():
    g = new_controller(1, 2, 1)
    before, names_before = _run(g), bagel.ParameterView(g, declared_only=True).names
    name = add_kernel(g, "leg1_joint2", -0.2, 0.7, 0.1, 0.1)
    remove_kernel(g, "leg1_joint2", name)
    bagel.validate(g)
    np.testing.assert_array_equal(_run(g), before)
    assert bagel.ParameterView(g, declared_only=True).names == names_before
    with pytest.raises(bagel.BagelError, match="last kernel"):
        remove_kernel(g, "leg1_joint2", "leg1_joint2_k1")
    with pytest.raises(bagel.BagelError, match="not a kernel of 'leg1_joint2'"):
        remove_kernel(g, "leg1_joint2", "leg1_joint1_k1")


def test_names_never_collide_after_removals():
    g = new_controller(1, 1, 3)
    remove_kernel(g, "leg1_joint1", "leg1_joint1_k2")
    assert add_kernel(g, "leg1_joint1", 0.1, 0.5, 0.1, 0.1) == "leg1_joint1_k4"
    remove_kernel(g, "leg1_joint1", "leg1_joint1_k4")
    remove_kernel(g, "leg1_joint1", "leg1_joint1_k3")
    assert add_kernel(g, "leg1_joint1", 0.1, 0.5, 0.1, 0.1) == "leg1_joint1_k2"
    bagel.validate(g)


def test_random_edits_always_leave_a_valid_graph(default_graph):
    g = default_graph.copy()
    rng = np.random.default_rng(11)
    for _ in range(12):
        joint = kernel_sites(g)[rng.integers(len(kernel_sites(g)))]
        ks = kernels_of(g, joint)
        if len(ks) > 1 and rng.random() < 0.5:
            remove_kernel(g, joint, ks[rng.integers(len(ks))])
        else:
            add_kernel(g, joint, rng.uniform(-1, 1), rng.uniform(0, 1), rng.uniform(0.02, 0.25),
                       rng.uniform(0.02, 0.25))
        bagel.validate(g)
    assert kernel_sites(g) == default_graph.output_names
    view = bagel.ParameterView(g, declared_only=True)
    view.set(view.get())  # every declared value is inside its bounds
    y = g.compile().run(np.zeros((N, 0)))
    np.testing.assert_allclose(y, reference.simulate(spec_from_graph(g), N)["joints"],
                               atol=1e-12)
