"""CPG building blocks of the paper's Figure 5 and the controller generator (docs/cpg.md).

- :mod:`bagel.cpg.reference`: the exact formulas in numpy (used by the tests and plots);
- :mod:`bagel.cpg.modules`: the ``graphs/lib/`` modules built from atomic nodes;
- :mod:`bagel.cpg.spec` and :mod:`bagel.cpg.generator`: controllers for L legs, J joints
  and K kernels, with declared, bounded parameters;
- :mod:`bagel.cpg.kernels`: add or remove Gaussian kernels (SABRE's structure operator).
"""

from __future__ import annotations

from .generator import (
    controller_dict,
    controller_graph,
    kernel_node,
    new_controller,
    parameter_name,
    pulse_node,
    slope_node,
    spec_from_graph,
)
from .kernels import add_kernel, kernel_sites, kernels_of, remove_kernel
from .spec import BOUNDS, CPGSpec, JointSpec, KernelSpec, LegSpec, default_spec

__all__ = [
    "BOUNDS",
    "CPGSpec",
    "JointSpec",
    "KernelSpec",
    "LegSpec",
    "default_spec",
    "controller_dict",
    "controller_graph",
    "new_controller",
    "spec_from_graph",
    "parameter_name",
    "pulse_node",
    "slope_node",
    "kernel_node",
    "kernel_sites",
    "kernels_of",
    "add_kernel",
    "remove_kernel",
]
