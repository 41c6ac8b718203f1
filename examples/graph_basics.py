"""Load a BAGEL graph, run it, read and change its parameters.

Uses the example graphs in ``examples/graphs/`` (docs/graph-format.md explains the file
format). Runs in well under a second::

    python examples/graph_basics.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

import bagel

GRAPHS = Path(__file__).resolve().parent / "graphs"


def main() -> None:
    # A running sum: the self-loop of its PIPE node is a unit delay.
    acc = bagel.load_graph(GRAPHS / "accumulator.yml")
    print(acc)
    print("delay edges:", bagel.delay_edges(acc))
    ev = acc.compile()
    print("running sum of 1, 2, 3, 4:", [float(ev.step({"x": x})[0]) for x in (1, 2, 3, 4)])

    # Two sub-graph instances of a sine oscillator, driven in anti-phase.
    legs = bagel.load_graph(GRAPHS / "two_legs.yml")
    ev = legs.compile()
    amplitude = np.full((100, 1), 0.5)  # 100 steps of 10 ms, one input
    out = ev.run(amplitude)  # shape (100, 2): outputs in legs.output_names order
    print(f"{legs.output_names} at steps 1, 12, 25:", out[[0, 11, 24]].round(4).tolist())

    # The declared (bounded) parameters: what an optimizer would tune.
    view = bagel.ParameterView(legs, declared_only=True)
    for name, value, lo, hi in zip(view.names, view.get(), view.lower, view.upper, strict=True):
        print(f"  {name} = {value:.4g} in [{lo:g}, {hi:g}]")
    values = view.get()
    values[view.index("left_osc/clock.out1->phase.in1.weight")] *= 2.0  # left leg at 2 Hz
    view.set(values)  # edits the graph in place; compile again to use it
    out = legs.compile().run(amplitude)
    print("left leg at 2 Hz, steps 1, 12, 25:", out[[0, 11, 24], 0].round(4).tolist())

    # A batch of 8 instances with different amplitudes, one numpy step for all.
    batch = legs.compile(batch=8)
    y = batch.step(np.linspace(0.0, 1.0, 8)[:, None])  # inputs shape (8, 1)
    print("batched first step, shape", y.shape, "left:", y[:, 0].round(4).tolist())


if __name__ == "__main__":
    main()
