"""Structure edits of the Gaussian patterns of a CPG controller (for SABRE's kernel operator).

A *kernel site* is an OUTPUT node fed by kernel nodes (SUBGRAPH or EXTERN nodes with ports
``phase, amplitude, center, width_left, width_right`` and output ``value``); its kernels are
summed by the OUTPUT node's merge. The helpers edit a graph in place, keep the naming of
:mod:`bagel.cpg.generator` (``{joint}_k{n}``), declare or drop the kernels' parameters, and
leave a valid graph (they validate before returning).
"""

from __future__ import annotations

import re

from ..errors import BagelError, did_you_mean
from .generator import (
    KERNEL_PORTS,
    declare_port,
    is_kernel_node,
    kernel_node,
    kernel_sources,
    parameter_name,
)

__all__ = ["kernel_sites", "kernels_of", "add_kernel", "remove_kernel"]


def kernel_sites(graph) -> list[str]:
    """Names of the OUTPUT nodes (joints) that have a Gaussian pattern, in output order.

    Parameters
    ----------
    graph : bagel.Graph
        A controller (top level, not flattened).

    Returns
    -------
    joints : list of str
    """
    return [n.name for n in graph.output_nodes if kernel_sources(graph, n)]


def _joint(graph, joint: str):
    sites = kernel_sites(graph)
    if joint not in sites:
        raise BagelError(f"{joint!r} is not a joint with a Gaussian pattern"
                         f"{did_you_mean(joint, sites)}")
    return graph.node_by_name(joint)


def kernels_of(graph, joint: str) -> list[str]:
    """Names of the kernel nodes of ``joint``, in the order they are summed.

    Raises
    ------
    BagelError
        If ``joint`` has no Gaussian pattern.
    """
    return [k.name for k in kernel_sources(graph, _joint(graph, joint))]


def _new_name(graph, joint: str) -> str:
    used = {n.name for n in graph.nodes}
    pat = re.compile(re.escape(joint) + r"_k(\d+)$")
    numbers = [int(m.group(1)) for name in used if (m := pat.match(name))]
    n = max(numbers, default=0) + 1
    while kernel_node(joint, n) in used:
        n += 1
    return kernel_node(joint, n)


def add_kernel(graph, joint: str, amplitude: float, center: float, width_left: float,
               width_right: float) -> str:
    """Add a Gaussian kernel to the pattern of ``joint`` (in place).

    The new node copies an existing kernel of the joint (same module or extern type), reads
    the same local phase, is summed into the joint's OUTPUT node, and its four port biases
    are declared as parameters with the bounds of :data:`bagel.cpg.spec.BOUNDS`.

    Parameters
    ----------
    graph : bagel.Graph
        Controller, edited in place.
    joint : str
        Name of a joint with a pattern (see :func:`kernel_sites`).
    amplitude : float
        Peak value (rad).
    center : float
        Local phase of the peak (cycles).
    width_left, width_right : float
        Widths before and after the peak (cycles, > 0).

    Returns
    -------
    name : str
        Name of the new node, ``{joint}_k{n}`` with ``n`` one more than the largest in use.
    """
    out = _joint(graph, joint)
    template = kernel_sources(graph, out)[-1]
    phase_edges = graph.edges_into(template.id, 0)
    name = _new_name(graph, joint)
    new = template.copy()
    new.id, new.name = graph.next_id(), name
    new.extra = {}
    for port, value in zip(KERNEL_PORTS, (amplitude, center, width_left, width_right),
                           strict=True):
        new.inputs[new.input_index(port)].bias = float(value)
    graph.nodes.insert(graph.nodes.index(template) + 1, new)
    for e in phase_edges:
        graph.add_edge(e.from_id, e.from_output, new.id, 0, e.weight)
    weight = graph.edges_from(template.id)[0].weight
    graph.add_edge(new.id, "value", out.id, 0, weight)
    for port in KERNEL_PORTS:
        declare_port(graph, name, port, port, f"kernel of {joint}")
    graph.validate()
    return name


def remove_kernel(graph, joint: str, node_name: str) -> None:
    """Remove kernel ``node_name`` from the pattern of ``joint`` (in place).

    Its edges and declared parameters go with it.

    Raises
    ------
    BagelError
        If ``node_name`` is not a kernel of ``joint``, or is its last kernel (a joint keeps
        at least one, so the site stays a site).
    """
    names = kernels_of(graph, joint)
    if node_name not in names:
        raise BagelError(f"{node_name!r} is not a kernel of {joint!r}"
                         f"{did_you_mean(node_name, names)}")
    if len(names) == 1:
        raise BagelError(f"cannot remove {node_name!r}: it is the last kernel of {joint!r}")
    node = graph.node_by_name(node_name)
    if not is_kernel_node(node):  # pragma: no cover - kernels_of only returns kernels
        raise BagelError(f"{node_name!r} is not a kernel node")
    graph.remove_node(node.id)
    for port in KERNEL_PORTS:
        graph.parameters.pop(parameter_name(node_name, port), None)
    graph.validate()
