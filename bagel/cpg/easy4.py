"""The shipped default controller of the EASY4-like robot (``graphs/easy4_cpg.yml``).

A trot: the diagonal pairs fl+rr and fr+rl are half a cycle apart. The pulse of a leg (on
for 55 % of the cycle, local phase 0 to 0.5) is its stance: the hip pitch moves from forward
(+0.67 rad) to back (+0.13 rad), the knee stays near its offset. In swing (local phase 0.5
to 1) the hip swings forward and a knee kernel centred at 0.6 lifts the foot. Hip yaw and
roll carry kernels of amplitude 0 that an optimizer can grow.

Sign conventions (robots/README.md): positive hip pitch moves the foot forward (+x), positive
knee moves the lower leg backward, positive hip roll moves the leg outward on both sides.

The values came from a short random local search by hand (about 150 episodes of 10 s for
speed, then about 200 evaluations of the paper's fitness with ``locomotion_env.evaluate``)
under the constraint that every joint speed the pattern asks for stays below 1.0 rad/s (the
servo's no-load speed is 1.047 rad/s); they are rounded. Measured figures are in docs/cpg.md.
"""

from __future__ import annotations

from .spec import EASY4_LEGS, CPGSpec, JointSpec, KernelSpec, LegSpec, trot_offsets

__all__ = ["EASY4_FREQUENCY", "EASY4_DUTY", "easy4_spec", "write_easy4_default"]

EASY4_FREQUENCY = 0.5  # Hz: a 2 s cycle, as in the paper's Figure 6
EASY4_DUTY = 0.55


def _idle() -> list[KernelSpec]:
    return [KernelSpec(0.0, 0.25, 0.1, 0.1), KernelSpec(0.0, 0.75, 0.1, 0.1)]


def easy4_spec() -> CPGSpec:
    """The parameters of ``graphs/easy4_cpg.yml`` (16 joints, 2 kernels each, dt 0.01 s).

    Returns
    -------
    spec : CPGSpec
    """
    legs = []
    for leg, offset in zip(EASY4_LEGS, trot_offsets(4), strict=True):
        joints = [
            JointSpec(f"{leg}_hip_yaw", 0.0, _idle()),
            JointSpec(f"{leg}_hip_roll", 0.0, _idle()),
            JointSpec(f"{leg}_hip_pitch", 0.40, [KernelSpec(0.27, 0.0, 0.14, 0.14),
                                                 KernelSpec(-0.27, 0.5, 0.14, 0.14)]),
            JointSpec(f"{leg}_knee", 0.45, [KernelSpec(0.28, 0.60, 0.11, 0.11),
                                            KernelSpec(0.0, 0.25, 0.1, 0.1)]),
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
