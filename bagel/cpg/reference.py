"""Exact numpy formulas of the CPG building blocks (DESIGN.md section 4).

These are the definitions the YAML modules in ``graphs/lib/`` implement with atomic BAGEL
nodes; the tests compare the two. Every function is vectorised: array arguments broadcast.

Conventions (all phases are fractions of a cycle, without unit):

- global phase ``phi`` in [0, 1): ``phi_{k+1} = (phi_k + f * dt) mod 1``, ``phi_0 = 0``; the
  graph's first step outputs ``phi_1 = f * dt``;
- leg phase ``x = (phi - o) mod 1`` in [0, 1) (offset ``o``);
- pulse ``p = 1 if x < d else 0`` (duty ``d``, clipped into [DUTY_MIN, DUTY_MAX]);
- local phase ``psi = 0.5 x / d`` while the pulse is on, ``0.5 + 0.5 (x - d) / (1 - d)`` while
  it is off, so ``psi`` passes 0.5 exactly when the pulse ends;
- kernel ``a * G(wrap(psi - mu))``, ``wrap`` into [-0.5, 0.5), with the asymmetric Gaussian
  ``G(x) = exp(-x^2 / (2 sigma_L^2))`` for ``x < 0`` and ``exp(-x^2 / (2 sigma_R^2))`` otherwise;
- joint pattern ``q = c + sum_k a_k G(wrap(psi - mu_k))`` (rad).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

__all__ = [
    "DUTY_MIN",
    "DUTY_MAX",
    "phase_sequence",
    "leg_phase",
    "clip_duty",
    "pulse",
    "local_phase",
    "wrap",
    "asymmetric_gaussian",
    "kernel",
    "pattern",
    "simulate",
    "max_joint_speed",
]

#: The pulse module clips the duty into [DUTY_MIN, DUTY_MAX] so the slope never divides by 0.
DUTY_MIN = 0.01
DUTY_MAX = 0.99


def phase_sequence(frequency: float | np.ndarray, dt: float, n_steps: int) -> np.ndarray:
    """Global phase of the first ``n_steps`` steps, computed as the graph does (recursively).

    Parameters
    ----------
    frequency : float or array, shape (n_steps,)
        Gait frequency in Hz, constant or per step.
    dt : float
        Control period in s.
    n_steps : int
        Number of steps.

    Returns
    -------
    phase : array, shape (n_steps,)
        ``phase[k]`` is the output of step ``k + 1``: ``(phase[k - 1] + f dt) mod 1`` with C
        ``fmod`` semantics, starting from 0 after a reset.
    """
    f = np.broadcast_to(np.asarray(frequency, dtype=float), (n_steps,))
    out = np.empty(n_steps)
    phi = 0.0
    for k in range(n_steps):
        phi = float(np.fmod(phi + f[k] * dt, 1.0))
        out[k] = phi
    return out


def leg_phase(phase: np.ndarray | float, offset: np.ndarray | float) -> np.ndarray:
    """Phase of a leg, ``(phase - offset) mod 1`` in [0, 1) for any real offset.

    Parameters
    ----------
    phase, offset : float or array
        Global phase and leg offset (cycles).

    Returns
    -------
    x : array
        Leg phase (cycles), broadcast shape of the arguments.
    """
    u = np.fmod(np.asarray(phase, dtype=float) - offset, 1.0)
    return np.fmod(u + 1.0, 1.0)


def clip_duty(duty: np.ndarray | float) -> np.ndarray:
    """The duty the pulse module uses: ``min(DUTY_MAX, max(DUTY_MIN, duty))``."""
    return np.minimum(DUTY_MAX, np.maximum(DUTY_MIN, np.asarray(duty, dtype=float)))


def pulse(phase: np.ndarray | float, offset: np.ndarray | float,
          duty: np.ndarray | float) -> np.ndarray:
    """Pulse of a leg: 1 while its leg phase is below the (clipped) duty, else 0.

    Parameters
    ----------
    phase, offset, duty : float or array
        Global phase, leg offset (cycles) and duty (fraction of the cycle the pulse is on).

    Returns
    -------
    p : array
        0.0 or 1.0, broadcast shape of the arguments.
    """
    return np.where(clip_duty(duty) - leg_phase(phase, offset) > 0.0, 1.0, 0.0)


def local_phase(x: np.ndarray | float, duty: np.ndarray | float) -> np.ndarray:
    """Local phase of the slope generator: 0 to 0.5 while the pulse is on, 0.5 to 1 after.

    Parameters
    ----------
    x : float or array
        Leg phase in [0, 1) (cycles).
    duty : float or array
        Duty; clipped as the pulse module clips it.

    Returns
    -------
    psi : array
        Local phase in [0, 1), broadcast shape of the arguments.
    """
    x = np.asarray(x, dtype=float)
    d = clip_duty(duty)
    on = d - x > 0.0
    return np.where(on, 0.5 * x * (1.0 / d), 0.5 * (x - d) * (1.0 / (1.0 - d)) + 0.5)


def wrap(x: np.ndarray | float) -> np.ndarray:
    """Wrap a phase difference into [-0.5, 0.5) (cycles), for any real ``x``."""
    u = np.fmod(np.asarray(x, dtype=float) + 0.5, 1.0)
    return np.fmod(u + 1.0, 1.0) - 0.5


def asymmetric_gaussian(x: np.ndarray | float, width_left: np.ndarray | float,
                        width_right: np.ndarray | float) -> np.ndarray:
    """``exp(-x^2 / (2 sigma^2))`` with ``sigma = width_left`` for ``x <= 0``, else ``width_right``.

    At ``x = 0`` both sides give 1, so which width applies there does not matter.

    Parameters
    ----------
    x : float or array
        Distance from the centre (cycles).
    width_left, width_right : float or array
        Standard deviations left and right of the centre (cycles, > 0).

    Returns
    -------
    g : array
        Values in (0, 1], broadcast shape of the arguments.
    """
    x = np.asarray(x, dtype=float)
    sigma = np.where(x > 0.0, width_right, width_left)
    return np.exp(-0.5 * (x * x) * sigma ** -2.0)


def kernel(psi: np.ndarray | float, amplitude: float, center: float, width_left: float,
           width_right: float) -> np.ndarray:
    """One periodic Gaussian kernel ``a * G(wrap(psi - mu))`` (rad).

    Parameters
    ----------
    psi : float or array
        Local phase (cycles).
    amplitude : float
        Peak value ``a`` (rad).
    center : float
        Centre ``mu`` (cycles).
    width_left, width_right : float
        Widths ``sigma_L``, ``sigma_R`` (cycles).

    Returns
    -------
    value : array
        Shape of ``psi``.
    """
    return amplitude * asymmetric_gaussian(wrap(np.asarray(psi, dtype=float) - center),
                                           width_left, width_right)


def pattern(psi: np.ndarray | float, offset: float,
            kernels: Sequence[Sequence[float]]) -> np.ndarray:
    """Joint pattern ``q = c + sum_k a_k G(wrap(psi - mu_k))`` (rad).

    Parameters
    ----------
    psi : float or array
        Local phase (cycles).
    offset : float
        Joint offset ``c`` (rad).
    kernels : sequence of (amplitude, center, width_left, width_right)
        The kernels, shape (n_kernels, 4).

    Returns
    -------
    q : array
        Joint target (rad), shape of ``psi``.
    """
    psi = np.asarray(psi, dtype=float)
    q = np.full(psi.shape, float(offset))
    for a, mu, sl, sr in kernels:
        q = q + kernel(psi, a, mu, sl, sr)
    return q


def simulate(spec, n_steps: int, frequency: np.ndarray | float | None = None) -> dict:
    """All signals of a controller over ``n_steps`` steps, from the formulas.

    Parameters
    ----------
    spec : bagel.cpg.CPGSpec
        The controller.
    n_steps : int
        Number of control steps.
    frequency : float or array, shape (n_steps,), optional
        Frequency per step (Hz); default the spec's. (For a graph with a ``frequency`` input
        this is the spec's frequency plus the input.)

    Returns
    -------
    signals : dict
        ``time`` (n_steps,) in s (the end of each step), ``phase`` (n_steps,), and per leg in
        spec order ``pulse``, ``leg_phase``, ``local_phase`` (n_steps, n_legs), ``joints``
        (n_steps, n_joints) in rad, and ``joint_names``.
    """
    f = spec.frequency if frequency is None else frequency
    phase = phase_sequence(f, spec.dt, n_steps)
    n_legs = len(spec.legs)
    out = {
        "time": spec.dt * np.arange(1, n_steps + 1),
        "phase": phase,
        "pulse": np.empty((n_steps, n_legs)),
        "leg_phase": np.empty((n_steps, n_legs)),
        "local_phase": np.empty((n_steps, n_legs)),
        "joint_names": [j.name for j in spec.joints],
    }
    joints = []
    for i, leg in enumerate(spec.legs):
        x = leg_phase(phase, leg.offset)
        out["leg_phase"][:, i] = x
        out["pulse"][:, i] = pulse(phase, leg.offset, leg.duty)
        psi = local_phase(x, leg.duty)
        out["local_phase"][:, i] = psi
        for j in leg.joints:
            joints.append(pattern(psi, j.offset, [
                (k.amplitude, k.center, k.width_left, k.width_right) for k in j.kernels]))
    out["joints"] = np.stack(joints, axis=1) if joints else np.empty((n_steps, 0))
    return out


def max_joint_speed(spec, n_samples: int = 4000) -> np.ndarray:
    """Largest joint speed the pattern asks for, per joint (rad/s).

    Computed on a fine grid of the global phase over one cycle, so it does not depend on the
    control period.

    Parameters
    ----------
    spec : bagel.cpg.CPGSpec
        The controller.
    n_samples : int
        Grid points per cycle.

    Returns
    -------
    speed : array, shape (n_joints,)
    """
    phi = np.arange(n_samples + 1) / n_samples
    out = []
    for leg in spec.legs:
        psi = local_phase(leg_phase(phi, leg.offset), leg.duty)
        for j in leg.joints:
            q = pattern(psi, j.offset, [(k.amplitude, k.center, k.width_left, k.width_right)
                                        for k in j.kernels])
            out.append(np.max(np.abs(np.diff(q))) * n_samples * spec.frequency)
    return np.array(out)
