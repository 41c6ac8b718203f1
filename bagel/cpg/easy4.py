"""The shipped default controller of the EASY4-like robot (``graphs/easy4_cpg.yml``).

A trot: the diagonal pairs fl+rr and fr+rl are half a cycle apart, at 5/7 Hz (a 1.4 s
cycle, 140 control steps). The pulse of a leg (on for 48.9 % of the cycle, local phase 0 to
0.5) is its stance: the hip pitch moves the leg back, from +0.70 to +0.17 rad on the front
legs and from +0.29 to -0.12 rad on the rear ones. In swing (local phase 0.5 to 1) the hip
swings forward and a knee kernel moves the lower leg (front: knee flexion up to 0.99 rad,
centred at 0.686; rear: from its offset of -0.32 rad, the knee bent the other way, towards
-0.01 rad around 0.62). The front and rear legs have their own pattern; the two legs of a pair
(fl and fr, rl and rr) share it. The hip roll holds every leg 0.064 rad inward; hip yaw and
roll carry kernels of amplitude 0 that an optimizer can grow.

Sign conventions (robots/README.md): positive hip pitch moves the foot forward (+x), positive
knee moves the lower leg backward, positive hip roll moves the leg outward on both sides.

The values came from ``benchmarks/locomotion/tune_start_gait.py``: CMA-ES on the paper's
fitness of 10 s episodes plus a penalty below 0.28 m/s mean forward speed, over 31 tied
parameters (frequency, duty, hip roll offset, front and rear hip pitch and knee offsets and
kernels with equal widths), started from the previous default (0.5 Hz, duty 0.55) at 0.6 Hz,
about 4200 episodes. The frequency was then set to 5/7 Hz (from 0.706) so that a cycle is a
whole number of control steps, the values rounded to 3 decimals, and the amplitudes of any
joint whose pattern asks for more than 1.04 rad/s scaled down (the servo's no-load speed is
1.047 rad/s). Measured figures are in docs/cpg.md.
"""

from __future__ import annotations

from .spec import EASY4_LEGS, CPGSpec, JointSpec, KernelSpec, LegSpec, trot_offsets

__all__ = ["EASY4_FREQUENCY", "EASY4_DUTY", "easy4_spec", "write_easy4_default"]

EASY4_FREQUENCY = 5.0 / 7.0  # Hz: a 1.4 s cycle, a whole number (140) of 10 ms steps
EASY4_DUTY = 0.489

# (offset, [(amplitude, centre, width)]) of the hip pitch and knee; kernels are symmetric
_PATTERNS = {
    "front": {"hip_pitch": (0.437, [(0.264, 0.0, 0.12), (-0.268, 0.522, 0.13)]),
              "knee": (0.74, [(0.248, 0.686, 0.129), (-0.118, 0.335, 0.085)])},
    "rear": {"hip_pitch": (0.053, [(0.233, 0.006, 0.101), (-0.171, 0.512, 0.121)]),
             "knee": (-0.323, [(0.31, 0.619, 0.127), (0.032, 0.378, 0.11)])},
}
_HIP_ROLL = -0.064  # rad: every leg slightly inward


def _idle() -> list[KernelSpec]:
    return [KernelSpec(0.0, 0.25, 0.1, 0.1), KernelSpec(0.0, 0.75, 0.1, 0.1)]


def _joint(name: str, offset: float, kernels: list[tuple[float, float, float]]) -> JointSpec:
    return JointSpec(name, offset, [KernelSpec(a, mu, w, w) for a, mu, w in kernels])


def easy4_spec() -> CPGSpec:
    """The parameters of ``graphs/easy4_cpg.yml`` (16 joints, 2 kernels each, dt 0.01 s).

    Returns
    -------
    spec : CPGSpec
    """
    legs = []
    for leg, offset in zip(EASY4_LEGS, trot_offsets(4), strict=True):
        pattern = _PATTERNS["front" if leg.startswith("f") else "rear"]
        joints = [
            JointSpec(f"{leg}_hip_yaw", 0.0, _idle()),
            JointSpec(f"{leg}_hip_roll", _HIP_ROLL, _idle()),
            _joint(f"{leg}_hip_pitch", *pattern["hip_pitch"]),
            _joint(f"{leg}_knee", *pattern["knee"]),
        ]
        legs.append(LegSpec(leg, offset, EASY4_DUTY, joints))
    return CPGSpec(EASY4_FREQUENCY, 0.01, legs).check()


def write_easy4_default(path) -> None:
    """Write the default controller (how ``graphs/easy4_cpg.yml`` is made).

    Parameters
    ----------
    path : str or Path
        Output file; the modules are found through the default search path.
    """
    from ..io import save_graph
    from .generator import controller_graph

    save_graph(controller_graph(easy4_spec()), path)
