"""The CPG building blocks as BAGEL graphs of atomic nodes (the files in ``graphs/lib/``).

Each function returns the YAML dictionary of one module; :func:`library` returns them all by
file name, and ``tests/cpg/test_library.py`` checks that the shipped files are exactly these
graphs. Only atomic node types are used (exp is ``POW`` with base e, the periodic wrap is two
``MOD`` nodes, the phase is a ``MOD`` node with a self-loop), so the modules run unchanged in
c_bagel. The formulas are those of :mod:`bagel.cpg.reference`.
"""

from __future__ import annotations

import math
from typing import Any

from ._builder import GraphBuilder, Port
from .reference import DUTY_MAX, DUTY_MIN

__all__ = [
    "PHASE_FILE",
    "PULSE_FILE",
    "SLOPE_FILE",
    "KERNEL_FILE",
    "pattern_file",
    "phase_generator",
    "pulse",
    "slope",
    "gaussian_kernel",
    "gaussian_pattern",
    "library",
    "SHIPPED_PATTERN_SIZES",
    "module_text",
    "write_library",
]

PHASE_FILE = "phase_generator.yml"
PULSE_FILE = "pulse.yml"
SLOPE_FILE = "slope.yml"
KERNEL_FILE = "gaussian_kernel.yml"
#: Kernel counts of the shipped ``gaussian_pattern_k{K}.yml`` modules.
SHIPPED_PATTERN_SIZES = (1, 2, 3)


def pattern_file(n_kernels: int) -> str:
    """File name of the Gaussian pattern module with ``n_kernels`` kernels."""
    return f"gaussian_pattern_k{int(n_kernels)}.yml"


def phase_generator() -> dict[str, Any]:
    """Global phase generator: ``phase_{k+1} = (phase_k + frequency * dt) mod 1``.

    Inputs ``frequency`` (Hz) and ``dt`` (s); output ``phase`` (cycles, in [0, 1) for a
    non-negative frequency). The accumulator is a ``MOD`` node with a self-loop, which carries
    the previous step's value (0 after a reset).
    """
    b = GraphBuilder()
    b.node("INPUT", "frequency")
    b.node("INPUT", "dt")
    b.node("PIPE", "increment", [Port("in1", "PRODUCT", bias=1.0)])
    b.node("MOD", "accumulator", {})
    b.port("accumulator", "in2").bias = 1.0
    b.node("OUTPUT", "phase")
    b.edge("frequency", "increment")
    b.edge("dt", "increment")
    b.edge("accumulator", "accumulator", "in1")  # self-loop: previous phase
    b.edge("increment", "accumulator", "in1")
    b.edge("accumulator", "phase")
    return b.to_dict(descriptions={
        "module": "global phase generator (DESIGN.md section 4)",
        "formula": "phase_{k+1} = fmod(phase_k + frequency * dt, 1); first step gives frequency*dt",
    })


def pulse() -> dict[str, Any]:
    """Pulse module of a leg.

    Inputs ``phase`` (global phase), ``offset`` (cycles) and ``duty`` (fraction). Outputs
    ``pulse`` (1 while the leg phase is below the duty, else 0), ``leg_phase``
    (``(phase - offset) mod 1`` in [0, 1) for any offset) and ``duty`` (the duty clipped into
    [DUTY_MIN, DUTY_MAX], which the slope generator uses).
    """
    b = GraphBuilder()
    for name in ("phase", "offset", "duty"):
        b.node("INPUT", name)
    b.node("PIPE", "duty_low", [Port("in1", "MAX", bias=DUTY_MIN)])
    b.node("PIPE", "duty_clipped", [Port("in1", "MIN", bias=DUTY_MAX)])
    b.node("MOD", "shift", {})  # fmod(phase - offset, 1) in (-1, 1)
    b.port("shift", "in2").bias = 1.0
    b.node("MOD", "wrapped", {})  # fmod(shift + 1, 1) in [0, 1)
    b.port("wrapped", "in1").bias = 1.0
    b.port("wrapped", "in2").bias = 1.0
    b.node(">0", "gate", {})  # duty - leg_phase > 0 ? 1 : 0
    b.port("gate", "in2").bias = 1.0
    for name in ("pulse", "leg_phase", "clipped_duty"):
        b.node("OUTPUT", name)
    b.edge("duty", "duty_low")
    b.edge("duty_low", "duty_clipped")
    b.edge("phase", "shift", "in1")
    b.edge("offset", "shift", "in1", weight=-1.0)
    b.edge("shift", "wrapped", "in1")
    b.edge("duty_clipped", "gate", "in1")
    b.edge("wrapped", "gate", "in1", weight=-1.0)
    b.edge("gate", "pulse")
    b.edge("wrapped", "leg_phase")
    b.edge("duty_clipped", "clipped_duty")
    return b.to_dict(descriptions={
        "module": "pulse of one leg (DESIGN.md section 4)",
        "formula": ("leg_phase = fmod(fmod(phase - offset, 1) + 1, 1); "
                    f"d = min({DUTY_MAX}, max({DUTY_MIN}, duty)); pulse = 1 if leg_phase < d else 0"),
    })


def slope() -> dict[str, Any]:
    """Slope generator of a leg: the local phase.

    Inputs ``leg_phase`` (x), ``pulse`` and ``duty`` (d, already clipped). Output
    ``local_phase``: ``0.5 x / d`` while the pulse is on, ``0.5 + 0.5 (x - d) / (1 - d)`` while
    it is off; it passes 0.5 when the pulse ends.
    """
    b = GraphBuilder()
    for name in ("leg_phase", "pulse", "duty"):
        b.node("INPUT", name)
    b.node("DIVIDE", "inv_on")  # 1 / d
    b.node("PIPE", "ramp_on", [Port("in1", "PRODUCT", bias=0.5)])  # 0.5 x / d
    b.node("DIVIDE", "inv_off", {"bias": 1.0})  # 1 / (1 - d)
    b.node("PIPE", "since_off")  # x - d
    b.node("PIPE", "ramp_off", [Port("in1", "PRODUCT", bias=0.5)])  # 0.5 (x - d) / (1 - d)
    b.node(">0", "select", {})
    b.port("select", "in3").bias = 0.5
    b.node("OUTPUT", "local_phase")
    b.edge("duty", "inv_on")
    b.edge("leg_phase", "ramp_on")
    b.edge("inv_on", "ramp_on")
    b.edge("duty", "inv_off", weight=-1.0)
    b.edge("leg_phase", "since_off")
    b.edge("duty", "since_off", weight=-1.0)
    b.edge("since_off", "ramp_off")
    b.edge("inv_off", "ramp_off")
    b.edge("pulse", "select", "in1")
    b.edge("ramp_on", "select", "in2")
    b.edge("ramp_off", "select", "in3")
    b.edge("select", "local_phase")
    return b.to_dict(descriptions={
        "module": "slope generator of one leg (DESIGN.md section 4)",
        "formula": ("local_phase = 0.5 * leg_phase / duty if pulse > 0 "
                    "else 0.5 + 0.5 * (leg_phase - duty) / (1 - duty)"),
    })


def _add_kernel_nodes(b: GraphBuilder, prefix: str, phase: str, amplitude: str, center: str,
                      width_left: str, width_right: str) -> str:
    """Add the atomic nodes of one kernel (without its amplitude) and return the last node.

    The last node outputs ``G(wrap(phase - center))``; the caller multiplies by the amplitude.
    """
    b.node("MOD", f"{prefix}shift", {})  # fmod(phase - center + 0.5, 1) in (-1, 1)
    b.port(f"{prefix}shift", "in1").bias = 0.5
    b.port(f"{prefix}shift", "in2").bias = 1.0
    b.node("MOD", f"{prefix}wrapped", {})  # fmod(shift + 1, 1) = wrap(phase - center) + 0.5
    b.port(f"{prefix}wrapped", "in1").bias = 1.0
    b.port(f"{prefix}wrapped", "in2").bias = 1.0
    b.node(">0", f"{prefix}width", {})  # x > 0 ? width_right : width_left
    b.port(f"{prefix}width", "in1").bias = -0.5
    b.node("POW", f"{prefix}square", {})  # x^2
    b.port(f"{prefix}square", "in1").bias = -0.5
    b.port(f"{prefix}square", "in2").bias = 2.0
    b.node("POW", f"{prefix}inv_var", {})  # sigma^-2
    b.port(f"{prefix}inv_var", "in2").bias = -2.0
    b.node("POW", f"{prefix}gauss", {})  # e ** (-0.5 x^2 sigma^-2)
    b.port(f"{prefix}gauss", "in1").bias = math.e
    b.port(f"{prefix}gauss", "in2").merge = "PRODUCT"
    b.port(f"{prefix}gauss", "in2").bias = -0.5
    b.edge(phase, f"{prefix}shift", "in1")
    b.edge(center, f"{prefix}shift", "in1", weight=-1.0)
    b.edge(f"{prefix}shift", f"{prefix}wrapped", "in1")
    b.edge(f"{prefix}wrapped", f"{prefix}width", "in1")
    b.edge(width_right, f"{prefix}width", "in2")
    b.edge(width_left, f"{prefix}width", "in3")
    b.edge(f"{prefix}wrapped", f"{prefix}square", "in1")
    b.edge(f"{prefix}width", f"{prefix}inv_var", "in1")
    b.edge(f"{prefix}square", f"{prefix}gauss", "in2")
    b.edge(f"{prefix}inv_var", f"{prefix}gauss", "in2")
    return f"{prefix}gauss"


def gaussian_kernel() -> dict[str, Any]:
    """One periodic asymmetric Gaussian kernel.

    Inputs ``phase`` (cycles), ``amplitude`` (rad), ``center`` (cycles), ``width_left`` and
    ``width_right`` (cycles, > 0). Output ``value = amplitude * G(wrap(phase - center))``; the
    output node multiplies (``PRODUCT`` merge), so kernels of a joint are summed by the node
    they feed.
    """
    b = GraphBuilder()
    for name in ("phase", "amplitude", "center", "width_left", "width_right"):
        b.node("INPUT", name)
    b.node("OUTPUT", "value", [Port("in1", "PRODUCT", bias=1.0)])
    gauss = _add_kernel_nodes(b, "", "phase", "amplitude", "center", "width_left",
                              "width_right")
    b.edge("amplitude", "value")
    b.edge(gauss, "value")
    return b.to_dict(descriptions={
        "module": "periodic asymmetric Gaussian kernel (DESIGN.md section 4)",
        "formula": ("x = fmod(fmod(phase - center + 0.5, 1) + 1, 1) - 0.5; "
                    "sigma = width_right if x > 0 else width_left; "
                    "value = amplitude * e ** (-0.5 * x^2 / sigma^2)"),
    })


def gaussian_pattern(n_kernels: int) -> dict[str, Any]:
    """A joint pattern of ``n_kernels`` kernels in one module, of atomic nodes only.

    Inputs ``phase``, ``offset`` (rad) and per kernel ``n`` (1-based) ``amplitude_n``,
    ``center_n``, ``width_left_n``, ``width_right_n``. Output
    ``value = offset + sum_n amplitude_n G_n(wrap(phase - center_n))``.

    Parameters
    ----------
    n_kernels : int
        Number of kernels, at least 1.
    """
    n_kernels = int(n_kernels)
    if n_kernels < 1:
        from ..errors import BagelError
        raise BagelError(f"a Gaussian pattern needs at least 1 kernel, got {n_kernels}")
    b = GraphBuilder()
    b.node("INPUT", "phase")
    b.node("INPUT", "offset")
    for n in range(1, n_kernels + 1):
        for key in ("amplitude", "center", "width_left", "width_right"):
            b.node("INPUT", f"{key}_{n}")
    b.node("OUTPUT", "value")
    b.edge("offset", "value")
    for n in range(1, n_kernels + 1):
        gauss = _add_kernel_nodes(b, f"k{n}_", "phase", f"amplitude_{n}", f"center_{n}",
                                  f"width_left_{n}", f"width_right_{n}")
        b.node("PIPE", f"k{n}_value", [Port("in1", "PRODUCT", bias=1.0)])
        b.edge(f"amplitude_{n}", f"k{n}_value")
        b.edge(gauss, f"k{n}_value")
        b.edge(f"k{n}_value", "value")
    return b.to_dict(descriptions={
        "module": f"Gaussian joint pattern with {n_kernels} kernels (DESIGN.md section 4)",
        "formula": "value = offset + sum_n amplitude_n * G(wrap(phase - center_n))",
    })


def library() -> dict[str, dict[str, Any]]:
    """Every module of ``graphs/lib/`` by file name."""
    out = {
        PHASE_FILE: phase_generator(),
        PULSE_FILE: pulse(),
        SLOPE_FILE: slope(),
        KERNEL_FILE: gaussian_kernel(),
    }
    for k in SHIPPED_PATTERN_SIZES:
        out[pattern_file(k)] = gaussian_pattern(k)
    return out


def module_text(name: str) -> str:
    """The YAML text of library module ``name`` as the engine saves it."""
    import yaml

    from ..model import Graph

    data = library()[name]
    graph = Graph.from_yaml_string(yaml.safe_dump(data, sort_keys=False), source=name)
    return graph.to_yaml_string()


def write_library(folder) -> list:
    """Write every module of :func:`library` into ``folder`` (how ``graphs/lib/`` is made).

    Parameters
    ----------
    folder : str or Path
        Existing folder.

    Returns
    -------
    paths : list of Path
        The files written.
    """
    from pathlib import Path

    out = []
    for name in library():
        path = Path(folder) / name
        path.write_text(module_text(name), encoding="utf-8")
        out.append(path)
    return out
