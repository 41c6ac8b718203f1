"""A fixed open-loop trot for the EASY4-like robot (a baseline, a test fixture, a benchmark load).

The leg joints follow sines; diagonal legs (fl+rr, fr+rl) move together. Hip pitch
swings the leg forward and back; the knee bends while the leg swings forward (its
hip pitch speed is positive), lifting the foot. The amplitudes ramp up over the first
``ramp`` seconds. Sign conventions of the joints: ``robots/easy4/README.md``.
"""

from __future__ import annotations

import numpy as np

from .binding import OpenLoop

__all__ = ["sine_trot", "LEGS", "JOINTS"]

LEGS = ("fl", "fr", "rl", "rr")
JOINTS = ("hip_yaw", "hip_roll", "hip_pitch", "knee")
_PHASE = {"fl": 0.0, "rr": 0.0, "fr": 0.5, "rl": 0.5}


def sine_trot(frequency: float = 0.6, hip_amplitude: float = 0.3, knee_amplitude: float = 0.3,
              knee_offset: float = 0.1, ramp: float = 0.5) -> OpenLoop:
    """Build the trot as an :class:`~locomotion_env.OpenLoop` controller.

    Parameters
    ----------
    frequency : float
        Gait frequency (Hz).
    hip_amplitude : float
        Hip pitch amplitude (rad).
    knee_amplitude : float
        Extra knee bend at the middle of the swing (rad).
    knee_offset : float
        Constant knee bend (rad).
    ramp : float
        Time over which the motion fades in (s).

    Returns
    -------
    controller : OpenLoop
        Targets for the 16 actuators ``{leg}_{joint}``.
    """

    def trot(times: np.ndarray) -> dict[str, np.ndarray]:
        fade = np.clip(times / ramp, 0.0, 1.0) if ramp > 0 else np.ones_like(times)
        out = {}
        for leg in LEGS:
            phase = 2.0 * np.pi * (frequency * times + _PHASE[leg])
            out[f"{leg}_hip_pitch"] = fade * hip_amplitude * np.sin(phase)
            out[f"{leg}_knee"] = fade * (knee_offset + knee_amplitude * np.maximum(0.0, np.cos(phase)))
        return out

    trot.__name__ = "sine_trot"
    return OpenLoop(trot)
