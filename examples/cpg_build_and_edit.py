"""Build a CPG controller, tune it through its parameter view, grow a kernel, plot Figure 5.

Writes ``cpg_example.yml`` and ``cpg_example.png`` into the folder given as the first
argument (default: a temporary folder), and prints what it did.

Run::

    python examples/cpg_build_and_edit.py [OUT_DIR]
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

import bagel
from bagel.cpg import add_kernel, kernels_of, new_controller, reference, spec_from_graph
from bagel.cpg.plot import plot_cpg


def main(out_dir: str | None = None) -> Path:
    out = Path(out_dir or tempfile.mkdtemp(prefix="cpg_example_"))
    out.mkdir(parents=True, exist_ok=True)
    # a hexapod: 6 legs (tripod offsets), 3 joints per leg, 2 kernels per joint
    graph = new_controller(6, 3, 2, leg_names=["fl", "fr", "ml", "mr", "rl", "rr"],
                           joint_names=["coxa", "femur", "tibia"], frequency=1.0, duty=0.6)
    view = bagel.ParameterView(graph, declared_only=True)
    print(f"{len(view)} declared parameters, e.g. {view.names[:3]}")

    # tune: slower gait, longer stance on every leg (values are checked against the bounds)
    values = view.get()
    values[view.index("phase.frequency.bias")] = 0.8
    for leg in ("fl", "fr", "ml", "mr", "rl", "rr"):
        values[view.index(f"{leg}_pulse.duty.bias")] = 0.65
    view.set(values)

    # structure: a third kernel that lifts the front-left tibia late in the swing
    name = add_kernel(graph, "fl_tibia", amplitude=0.3, center=0.85, width_left=0.05,
                      width_right=0.1)
    print(f"added {name}; fl_tibia kernels: {kernels_of(graph, 'fl_tibia')}")

    # the graph computes exactly the documented formulas
    y = graph.compile().run(np.zeros((300, 0)))
    ref = reference.simulate(spec_from_graph(graph), 300)["joints"]
    print(f"graph vs formulas: max difference {np.abs(y - ref).max():.1e} rad")

    bagel.save_graph(graph, out / "cpg_example.yml")
    plot_cpg(graph, out / "cpg_example.png", leg="fl", joint="tibia")
    print(f"wrote {out / 'cpg_example.yml'} and {out / 'cpg_example.png'}")
    return out


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None)
