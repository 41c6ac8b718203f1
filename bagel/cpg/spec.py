"""Plain description of a CPG controller (what :mod:`bagel.cpg.generator` turns into a graph).

A :class:`CPGSpec` holds every tunable value of the controller of DESIGN.md section 4: the
gait frequency, per leg an offset and a duty, per joint an offset and its Gaussian kernels.
:data:`BOUNDS` gives the documented range of each kind of parameter; these bounds are
declared in the ``parameters:`` section of generated graphs.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

from ..errors import BagelError

__all__ = [
    "Bound",
    "BOUNDS",
    "KernelSpec",
    "JointSpec",
    "LegSpec",
    "CPGSpec",
    "EASY4_LEGS",
    "EASY4_JOINTS",
    "default_leg_names",
    "default_joint_names",
    "trot_offsets",
    "default_spec",
]

#: Leg and joint names of the EASY4-like robot (robots/easy4/easy4.xml), in actuator order.
EASY4_LEGS = ("fl", "fr", "rl", "rr")
EASY4_JOINTS = ("hip_yaw", "hip_roll", "hip_pitch", "knee")


@dataclass(frozen=True)
class Bound:
    """Documented range of one kind of parameter.

    Attributes
    ----------
    lower, upper : float
        Inclusive bounds.
    unit : str
        Unit of the value.
    description : str
        What the parameter does.
    """

    lower: float
    upper: float
    unit: str
    description: str


#: Parameter kind -> bounds. The keys are the port names that carry the parameter.
BOUNDS: dict[str, Bound] = {
    "frequency": Bound(0.2, 3.0, "Hz", "gait frequency"),
    "offset": Bound(0.0, 1.0, "cycles", "phase offset of a leg against the global phase"),
    "duty": Bound(0.05, 0.95, "fraction", "fraction of the cycle the leg's pulse is on"),
    "joint_offset": Bound(-math.pi / 2, math.pi / 2, "rad", "constant term of a joint pattern"),
    "amplitude": Bound(-1.0, 1.0, "rad", "peak value of a Gaussian kernel"),
    "center": Bound(0.0, 1.0, "cycles", "local phase at which a kernel peaks"),
    "width_left": Bound(0.02, 0.25, "cycles", "standard deviation before the kernel's centre"),
    "width_right": Bound(0.02, 0.25, "cycles", "standard deviation after the kernel's centre"),
}


@dataclass
class KernelSpec:
    """One Gaussian kernel ``amplitude * G(wrap(psi - center))``.

    Attributes
    ----------
    amplitude : float
        Peak value (rad).
    center : float
        Centre on the local phase (cycles).
    width_left, width_right : float
        Standard deviations left and right of the centre (cycles).
    """

    amplitude: float = 0.0
    center: float = 0.5
    width_left: float = 0.1
    width_right: float = 0.1


@dataclass
class JointSpec:
    """Pattern of one joint: ``offset + sum of kernels``, driving actuator ``name``."""

    name: str
    offset: float = 0.0
    kernels: list[KernelSpec] = field(default_factory=list)


@dataclass
class LegSpec:
    """A leg: its pulse offset and duty, and its joints."""

    name: str
    offset: float = 0.0
    duty: float = 0.5
    joints: list[JointSpec] = field(default_factory=list)


@dataclass
class CPGSpec:
    """A whole controller: one global phase generator and the legs.

    Attributes
    ----------
    frequency : float
        Gait frequency (Hz).
    dt : float
        Control period (s); a constant of the graph, not a tuned parameter.
    legs : list of LegSpec
        Legs in output order.
    frequency_input : bool
        If true the graph has an input ``frequency`` whose value is added to the tuned frequency
        (Hz), so a caller can change the gait speed online; otherwise the graph has no inputs.
    """

    frequency: float = 0.5
    dt: float = 0.01
    legs: list[LegSpec] = field(default_factory=list)
    frequency_input: bool = False

    @property
    def joints(self) -> list[JointSpec]:
        """All joints, legs in order."""
        return [j for leg in self.legs for j in leg.joints]

    def check(self) -> CPGSpec:
        """Raise :class:`BagelError` for an empty or inconsistent controller; return self."""
        if not self.legs:
            raise BagelError("a CPG controller needs at least one leg")
        if not self.dt > 0:
            raise BagelError(f"the control period dt must be positive, got {self.dt}")
        names = [leg.name for leg in self.legs] + [j.name for j in self.joints]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise BagelError(f"leg and joint names must be unique, repeated: {dup}")
        for leg in self.legs:
            if not leg.joints:
                raise BagelError(f"leg {leg.name!r} has no joints")
            for j in leg.joints:
                if not j.kernels:
                    raise BagelError(f"joint {j.name!r} has no Gaussian kernel")
        return self


def default_leg_names(n_legs: int) -> list[str]:
    """EASY4's ``fl fr rl rr`` for 4 legs, ``fl fr ml mr rl rr`` for 6, else ``leg1..legN``."""
    if n_legs == 4:
        return list(EASY4_LEGS)
    if n_legs == 6:
        return ["fl", "fr", "ml", "mr", "rl", "rr"]
    return [f"leg{i + 1}" for i in range(n_legs)]


def default_joint_names(joints_per_leg: int) -> list[str]:
    """EASY4's ``hip_yaw hip_roll hip_pitch knee`` for 4 joints, else ``joint1..jointN``."""
    if joints_per_leg == 4:
        return list(EASY4_JOINTS)
    return [f"joint{i + 1}" for i in range(joints_per_leg)]


def trot_offsets(n_legs: int) -> list[float]:
    """Leg offsets of a trot (4 legs: diagonal pairs) or tripod (6 legs), legs in order.

    Legs are taken as left/right pairs from front to back; leg ``i`` gets ``0.5`` when its side
    and its pair index have different parity, so neighbours alternate along and across the body.
    """
    return [0.5 * ((i % 2 + i // 2) % 2) for i in range(n_legs)]


def _check_count(name: str, value: int) -> int:
    if int(value) != value or value < 1:
        raise BagelError(f"{name} must be a positive integer, got {value!r}")
    return int(value)


def default_spec(n_legs: int = 4, joints_per_leg: int = 4, n_kernels: int = 2, *,
                 leg_names: Sequence[str] | None = None,
                 joint_names: Sequence[str] | None = None, frequency: float = 0.5,
                 dt: float = 0.01, duty: float = 0.5, amplitude: float = 0.1,
                 width: float = 0.1, frequency_input: bool = False) -> CPGSpec:
    """A generic starting controller: trot-like offsets, kernels evenly spread, small amplitude.

    Parameters
    ----------
    n_legs, joints_per_leg, n_kernels : int
        Counts L, J and K (each at least 1).
    leg_names : sequence of str, length n_legs
        Default :func:`default_leg_names`.
    joint_names : sequence of str, length joints_per_leg
        Joint names within a leg; actuator names are ``{leg}_{joint}``. Default
        :func:`default_joint_names`.
    frequency : float
        Gait frequency (Hz).
    dt : float
        Control period (s).
    duty : float
        Duty of every leg.
    amplitude : float
        Amplitude of kernel ``n`` is ``amplitude * (-1)**n`` (rad), so a joint swings both ways.
    width : float
        Both widths of every kernel (cycles).
    frequency_input : bool
        Add a ``frequency`` graph input (see :class:`CPGSpec`).

    Returns
    -------
    spec : CPGSpec
    """
    n_legs = _check_count("the number of legs", n_legs)
    joints_per_leg = _check_count("the number of joints per leg", joints_per_leg)
    n_kernels = _check_count("the number of kernels", n_kernels)
    legs_ = list(leg_names) if leg_names is not None else default_leg_names(n_legs)
    joints_ = list(joint_names) if joint_names is not None else default_joint_names(
        joints_per_leg)
    if len(legs_) != n_legs:
        raise BagelError(f"expected {n_legs} leg names, got {len(legs_)}")
    if len(joints_) != joints_per_leg:
        raise BagelError(f"expected {joints_per_leg} joint names, got {len(joints_)}")
    legs = []
    for leg, off in zip(legs_, trot_offsets(n_legs), strict=True):
        joints = [JointSpec(f"{leg}_{j}", 0.0, [
            KernelSpec(amplitude * (-1.0) ** n, (n + 0.5) / n_kernels, width, width)
            for n in range(n_kernels)]) for j in joints_]
        legs.append(LegSpec(leg, off, duty, joints))
    return CPGSpec(frequency, dt, legs, frequency_input).check()
