"""Record the inner signals of a CPG controller (global phase, pulses, local phases).

The signals are read from the graph's own evaluation, not from the formulas: a copy of the
graph gets extra OUTPUT nodes fed by the ``phase`` node and the legs' pulse and slope nodes,
so evolved glue or changed modules show up as they really run.
"""

from __future__ import annotations

import numpy as np

from ..errors import BagelError, did_you_mean
from .generator import FREQUENCY_INPUT, PHASE_NODE, pulse_node, slope_node

__all__ = ["controller_legs", "leg_joints", "probe_signals", "gait_frequency"]

_PREFIX = "__probe_"


def controller_legs(graph) -> list[str]:
    """Leg names of a controller: every ``{leg}`` with nodes ``{leg}_pulse`` and ``{leg}_slope``."""
    names = {n.name for n in graph.nodes}
    return [n.name.removesuffix("_pulse") for n in graph.nodes
            if n.name.endswith("_pulse") and slope_node(n.name.removesuffix("_pulse")) in names]


def leg_joints(graph, leg: str) -> list[str]:
    """OUTPUT nodes whose value depends on the local phase of ``leg``, in output order."""
    slope = graph.node_by_name(slope_node(leg))
    # forward reachability from the slope node at the top level
    seen, todo = {slope.id}, [slope.id]
    while todo:
        nid = todo.pop()
        for e in graph.edges_from(nid):
            if e.to_id not in seen:
                seen.add(e.to_id)
                todo.append(e.to_id)
    return [n.name for n in graph.output_nodes if n.id in seen]


def gait_frequency(graph) -> float:
    """The frequency the phase generator runs at with zero inputs (Hz): its port's bias."""
    node = graph.node_by_name(PHASE_NODE)
    return float(node.inputs[node.input_index("frequency")].bias)


def probe_signals(graph, n_steps: int, legs: list[str] | None = None,
                  frequency: float | None = None) -> dict:
    """Step a controller and record the phase, each leg's pulse and local phase and the joints.

    Parameters
    ----------
    graph : bagel.Graph
        A controller with a ``phase`` node and ``{leg}_pulse`` / ``{leg}_slope`` nodes.
    n_steps : int
        Number of steps from a reset.
    legs : list of str, optional
        Legs to record (default :func:`controller_legs`).
    frequency : float, optional
        Value of the graph input ``frequency`` if the graph has one (default 0: the tuned
        frequency). Other inputs are held at 0.

    Returns
    -------
    signals : dict
        ``phase`` (n_steps,), ``pulse`` and ``local_phase`` (n_steps, n_legs), ``legs``,
        ``joints`` (n_steps, n_outputs) and ``joint_names``.
    """
    if legs is None:
        legs = controller_legs(graph)
    known = controller_legs(graph)
    for leg in legs:
        if leg not in known:
            raise BagelError(f"no leg {leg!r} in the controller{did_you_mean(leg, known)}")
    g = graph.copy()
    phase = g.node_by_name(PHASE_NODE)
    probes = [(phase, "phase")]
    for leg in legs:
        probes.append((g.node_by_name(pulse_node(leg)), "pulse"))
        probes.append((g.node_by_name(slope_node(leg)), "local_phase"))
    n_out = len(g.output_names)
    for k, (node, port) in enumerate(probes):
        out = g.add_node("OUTPUT", f"{_PREFIX}{k}")
        g.add_edge(node.id, port, out.id, 0)
    ev = g.compile()
    inputs = np.zeros(len(g.input_names))
    if frequency is not None and FREQUENCY_INPUT in g.input_names:
        inputs[g.input_names.index(FREQUENCY_INPUT)] = frequency
    y = ev.run(np.tile(inputs, (n_steps, 1)))
    extra = y[:, n_out:]
    return {
        "phase": extra[:, 0],
        "pulse": extra[:, 1::2],
        "local_phase": extra[:, 2::2],
        "legs": list(legs),
        "joints": y[:, :n_out],
        "joint_names": list(graph.output_names),
    }
