"""Generate CPG controller graphs (DESIGN.md section 4; structure in docs/cpg.md).

The top level of a generated controller consists of SUBGRAPH nodes that refer to the modules
of ``graphs/lib/`` plus the OUTPUT nodes, named predictably:

=====================  ===================  ==================================================
node                   module               tunable port biases
=====================  ===================  ==================================================
``phase``              phase_generator.yml  ``frequency`` (Hz); ``dt`` is a fixed constant
``{leg}_pulse``        pulse.yml            ``offset`` (cycles), ``duty`` (fraction)
``{leg}_slope``        slope.yml            none (fed by the pulse)
``{joint}_k{n}``       gaussian_kernel.yml  ``amplitude`` (rad), ``center``, ``width_left``,
                                            ``width_right`` (cycles)
``{joint}``            OUTPUT               the port's bias is the joint offset (rad)
=====================  ===================  ==================================================

Every tunable value is the bias of a top-level input port without edges, declared with its
bounds (:data:`bagel.cpg.spec.BOUNDS`) in the graph's ``parameters:`` section, so a parameter
view with ``declared_only=True`` is exactly the controller's parameter vector. Sub-graph files
are named without folder (``pulse.yml``); the loader finds them next to the controller file,
then in the shipped ``graphs/lib/``.
"""

from __future__ import annotations

from typing import Any

import yaml

from ..errors import BagelError
from . import modules
from ._builder import GraphBuilder, Port
from .spec import BOUNDS, CPGSpec, JointSpec, KernelSpec, LegSpec, default_spec

__all__ = [
    "KERNEL_PORTS",
    "PHASE_NODE",
    "FREQUENCY_INPUT",
    "parameter_name",
    "pulse_node",
    "slope_node",
    "kernel_node",
    "controller_dict",
    "controller_graph",
    "new_controller",
    "spec_from_graph",
    "declare_port",
    "is_kernel_node",
    "kernel_sources",
]

#: Tunable ports of a kernel node, in the order of :class:`KernelSpec` fields.
KERNEL_PORTS = ("amplitude", "center", "width_left", "width_right")
PHASE_NODE = "phase"
FREQUENCY_INPUT = "frequency"


def parameter_name(node: str, port: str) -> str:
    """Name of the parameter view entry for the bias of input port ``port`` of ``node``."""
    return f"{node}.{port}.bias"


def pulse_node(leg: str) -> str:
    """Name of the pulse node of ``leg``."""
    return f"{leg}_pulse"


def slope_node(leg: str) -> str:
    """Name of the slope-generator node of ``leg``."""
    return f"{leg}_slope"


def kernel_node(joint: str, n: int) -> str:
    """Name of kernel ``n`` (1-based) of ``joint``."""
    return f"{joint}_k{int(n)}"


def _declaration(kind: str, what: str) -> dict[str, Any]:
    b = BOUNDS[kind]
    return {"lower": b.lower, "upper": b.upper,
            "description": f"{what}: {b.description} ({b.unit})"}


def _check_value(kind: str, value: float, where: str) -> float:
    b = BOUNDS[kind]
    value = float(value)
    if not b.lower <= value <= b.upper:
        raise BagelError(f"{where}: {kind} {value} outside its bounds [{b.lower}, {b.upper}]")
    return value


def controller_dict(spec: CPGSpec) -> dict[str, Any]:
    """The controller of ``spec`` as a YAML-ready dictionary (every key explicit).

    Parameters
    ----------
    spec : CPGSpec
        The controller; every value must lie within :data:`BOUNDS`.

    Returns
    -------
    data : dict
        ``nodes``, ``edges``, ``parameters`` and ``descriptions`` sections.
    """
    spec.check()
    b = GraphBuilder()
    params: dict[str, Any] = {}

    def tunable(node: str, port: str, kind: str, value: float, what: str) -> None:
        b.port(node, port).bias = _check_value(kind, value, what)
        params[parameter_name(node, port)] = _declaration(kind, what)

    if spec.frequency_input:
        b.node("INPUT", FREQUENCY_INPUT)
    b.node("SUBGRAPH", PHASE_NODE, [Port("frequency"), Port("dt", bias=float(spec.dt))],
           ["phase"], subgraph_name=modules.PHASE_FILE)
    tunable(PHASE_NODE, "frequency", "frequency", spec.frequency, "global phase")
    if spec.frequency_input:
        b.edge(FREQUENCY_INPUT, PHASE_NODE, "frequency")
    for leg in spec.legs:
        pulse, slope = pulse_node(leg.name), slope_node(leg.name)
        b.node("SUBGRAPH", pulse, [Port("phase"), Port("offset"), Port("duty")],
               ["pulse", "leg_phase", "clipped_duty"], subgraph_name=modules.PULSE_FILE)
        tunable(pulse, "offset", "offset", leg.offset, f"leg {leg.name}")
        tunable(pulse, "duty", "duty", leg.duty, f"leg {leg.name}")
        b.node("SUBGRAPH", slope, [Port("leg_phase"), Port("pulse"), Port("duty")],
               ["local_phase"], subgraph_name=modules.SLOPE_FILE)
        b.edge(PHASE_NODE, pulse, "phase", "phase")
        b.edge(pulse, slope, "leg_phase", "leg_phase")
        b.edge(pulse, slope, "pulse", "pulse")
        b.edge(pulse, slope, "duty", "clipped_duty")
    for leg in spec.legs:
        for joint in leg.joints:
            for n, k in enumerate(joint.kernels, start=1):
                name = kernel_node(joint.name, n)
                b.node("SUBGRAPH", name, [Port("phase")] + [Port(p) for p in KERNEL_PORTS],
                       ["value"], subgraph_name=modules.KERNEL_FILE)
                b.edge(slope_node(leg.name), name, "phase", "local_phase")
                for port in KERNEL_PORTS:
                    tunable(name, port, port, getattr(k, port), f"kernel {n} of {joint.name}")
    for joint in spec.joints:
        b.node("OUTPUT", joint.name)
        tunable(joint.name, "in1", "joint_offset", joint.offset, f"joint {joint.name}")
    for leg in spec.legs:
        for joint in leg.joints:
            for n in range(1, len(joint.kernels) + 1):
                b.edge(kernel_node(joint.name, n), joint.name, "in1", "value")
    return b.to_dict(parameters=params, descriptions={
        "controller": "CPG of DESIGN.md section 4 (docs/cpg.md)",
        "legs": {leg.name: [j.name for j in leg.joints] for leg in spec.legs},
    })


def controller_graph(spec: CPGSpec, base_dir: str | None = None,
                     search_path: list[str] | None = None):
    """The controller of ``spec`` as a validated :class:`bagel.Graph`.

    Parameters
    ----------
    spec : CPGSpec
        The controller.
    base_dir : str, optional
        Folder in which the module files are looked up first (the default search path, which
        holds the shipped ``graphs/lib/``, follows).
    search_path : list of str, optional
        Extra folders for the module files.

    Returns
    -------
    graph : bagel.Graph
    """
    from ..model import Graph

    text = yaml.safe_dump(controller_dict(spec), sort_keys=False)
    return Graph.from_yaml_string(text, base_dir=base_dir, source="<generated cpg>",
                                  search_path=search_path)


def new_controller(n_legs: int = 4, joints_per_leg: int = 4, n_kernels: int = 2,
                   **kwargs: Any):
    """A new controller with L legs, J joints per leg and K kernels per joint.

    Parameters
    ----------
    n_legs, joints_per_leg, n_kernels : int
        L, J and K.
    **kwargs
        Passed to :func:`bagel.cpg.spec.default_spec` (names, frequency, duty, ...).

    Returns
    -------
    graph : bagel.Graph
        Validated graph with outputs ``{leg}_{joint}`` and the declared parameters.
    """
    return controller_graph(default_spec(n_legs, joints_per_leg, n_kernels, **kwargs))


def _bias(graph, node: str, port: str) -> float:
    n = graph.node_by_name(node)
    return float(n.inputs[n.input_index(port)].bias)


def is_kernel_node(node) -> bool:
    """True for a kernel node: ports ``phase, amplitude, center, width_left, width_right``."""
    return (node.type in ("SUBGRAPH", "EXTERN")
            and tuple(p.name for p in node.inputs) == ("phase", *KERNEL_PORTS)
            and tuple(p.name for p in node.outputs) == ("value",))


def kernel_sources(graph, joint) -> list:
    """Kernel nodes feeding OUTPUT node ``joint`` (a Node), in edge order, each once."""
    out = []
    for e in graph.edges_into(joint.id):
        src = graph.node(e.from_id)
        if is_kernel_node(src) and src not in out:
            out.append(src)
    return out


def spec_from_graph(graph) -> CPGSpec:
    """Read the :class:`CPGSpec` back from a controller built as :func:`controller_dict` does.

    Kernel counts may differ per joint (after :func:`bagel.cpg.add_kernel`); the legs are
    found from the ``{leg}_pulse`` nodes and each joint's leg from the slope its kernels read.

    Raises
    ------
    BagelError
        If the graph does not have the generated structure.
    """
    graph.node_by_name(PHASE_NODE)  # BagelError if this is not a generated controller
    spec = CPGSpec(frequency=_bias(graph, PHASE_NODE, "frequency"),
                   dt=_bias(graph, PHASE_NODE, "dt"),
                   frequency_input=FREQUENCY_INPUT in graph.input_names)
    legs: dict[int, LegSpec] = {}
    for n in graph.nodes:
        if n.type == "SUBGRAPH" and n.subgraph_name == modules.SLOPE_FILE:
            leg = n.name.removesuffix("_slope")
            pulse = pulse_node(leg)
            legs[n.id] = LegSpec(leg, _bias(graph, pulse, "offset"), _bias(graph, pulse, "duty"))
    spec.legs = list(legs.values())
    for out in graph.output_nodes:
        kernels = kernel_sources(graph, out)
        if not kernels:
            continue
        slope_ids = {e.from_id for k in kernels for e in graph.edges_into(k.id, 0)}
        if len(slope_ids) != 1 or next(iter(slope_ids)) not in legs:
            raise BagelError(f"joint {out.name!r}: its kernels do not read one slope generator")
        joint = JointSpec(out.name, float(out.inputs[0].bias), [
            KernelSpec(*(_bias(graph, k.name, p) for p in KERNEL_PORTS)) for k in kernels])
        legs[next(iter(slope_ids))].joints.append(joint)
    return spec


def declare_port(graph, node: str, port: str, kind: str, what: str) -> str:
    """Declare the bias of ``node.port`` as a parameter with the bounds of ``kind``.

    Returns
    -------
    name : str
        The parameter name.
    """
    from ..model import ParameterSpec

    d = _declaration(kind, what)
    name = parameter_name(node, port)
    graph.parameters[name] = ParameterSpec(d["lower"], d["upper"], d["description"])
    return name
