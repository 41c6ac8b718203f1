"""Analytic properties of the building blocks, checked on the graph modules themselves."""

from __future__ import annotations

import math

import numpy as np
import pytest
from cpg_helpers import run_module

from bagel.cpg import reference as R


@pytest.mark.parametrize("f, dt", [(0.5, 0.01), (1.7, 0.01), (3.0, 0.002)])
def test_phase_advances_by_f_dt_and_wraps_at_one(f, dt):
    n = int(2.5 / (f * dt))
    phase = run_module("phase_generator.yml", np.tile([f, dt], (n, 1)))[:, 0]
    assert phase[0] == pytest.approx(f * dt, abs=1e-15)
    assert np.all((phase >= 0) & (phase < 1))
    step = np.diff(phase)
    wraps = step < 0
    np.testing.assert_allclose(step[~wraps], f * dt, atol=1e-12)
    np.testing.assert_allclose(step[wraps] + 1.0, f * dt, atol=1e-12)
    assert wraps.sum() == math.floor(n * f * dt - 1e-9)
    np.testing.assert_array_equal(phase, R.phase_sequence(f, dt, n))


def test_phase_follows_a_changing_frequency():
    f = np.concatenate([np.full(50, 0.5), np.full(50, 2.0)])
    phase = run_module("phase_generator.yml", np.column_stack([f, np.full(100, 0.01)]))[:, 0]
    np.testing.assert_allclose(phase, R.phase_sequence(f, 0.01, 100), atol=1e-12)
    assert phase[99] == pytest.approx((50 * 0.005 + 50 * 0.02) % 1.0)


@pytest.mark.parametrize("offset, duty", [(0.0, 0.5), (0.25, 0.3), (0.9, 0.8), (-0.4, 0.6)])
def test_pulse_is_on_for_the_duty_fraction(offset, duty):
    n = 2000
    phi = (np.arange(n) + 0.5) / n
    out = run_module("pulse.yml", np.column_stack([phi, np.full(n, offset), np.full(n, duty)]))
    p, x, d = out[:, 0], out[:, 1], out[:, 2]
    assert set(np.unique(p)) == {0.0, 1.0}
    assert p.mean() == pytest.approx(duty, abs=1.5 / n)
    assert np.all((x >= 0) & (x < 1))
    np.testing.assert_allclose(x, R.leg_phase(phi, offset), atol=1e-12)
    np.testing.assert_array_equal(p, R.pulse(phi, offset, duty))
    np.testing.assert_array_equal(d, duty)
    # on exactly for the global phases in [offset, offset + duty) modulo 1
    np.testing.assert_array_equal(p, ((phi - offset) % 1.0 < duty).astype(float))


def test_pulse_clips_the_duty():
    out = run_module("pulse.yml", [[0.5, 0.0, -3.0], [0.5, 0.0, 7.0]])
    assert out[0, 2] == R.DUTY_MIN and out[1, 2] == R.DUTY_MAX


@pytest.mark.parametrize("duty", [0.2, 0.5, 0.75])
def test_local_phase_passes_half_when_the_pulse_ends(duty):
    n = 1000
    x = np.arange(n) / n
    p = np.where(duty - x > 0, 1.0, 0.0)  # the pulse as pulse.yml gives it for leg phase x
    psi = run_module("slope.yml", np.column_stack([x, p, np.full(n, duty)]))[:, 0]
    np.testing.assert_allclose(psi, R.local_phase(x, duty), atol=1e-12)
    assert np.all(np.diff(psi) > 0), "local phase rises monotonically over a cycle"
    assert psi[0] == 0.0 and psi[-1] < 1.0
    end = int(np.argmax(p == 0))  # first step with the pulse off
    assert psi[end - 1] < 0.5 <= psi[end]
    assert R.local_phase(duty, duty) == pytest.approx(0.5)
    # rates: 0.5 / duty while on, 0.5 / (1 - duty) while off
    rate = np.diff(psi) * n
    np.testing.assert_allclose(rate[: end - 1], 0.5 / duty, rtol=1e-9)
    np.testing.assert_allclose(rate[end + 1:], 0.5 / (1 - duty), rtol=1e-9)


@pytest.mark.parametrize("a, mu, sl, sr", [(0.7, 0.3, 0.1, 0.1), (-0.4, 0.95, 0.05, 0.2),
                                            (1.0, 0.0, 0.2, 0.03)])
def test_kernel_peaks_at_its_centre_with_its_amplitude(a, mu, sl, sr):
    n = 4000
    psi = np.arange(n) / n
    cols = np.column_stack([psi] + [np.full(n, v) for v in (a, mu, sl, sr)])
    y = run_module("gaussian_kernel.yml", cols)[:, 0]
    np.testing.assert_allclose(y, R.kernel(psi, a, mu, sl, sr), atol=1e-12)
    k = int(np.argmax(np.abs(y)))
    assert psi[k] == pytest.approx(mu % 1.0, abs=1.0 / n)
    peak = run_module("gaussian_kernel.yml", [[mu, a, mu, sl, sr]])[0, 0]
    assert peak == pytest.approx(a, abs=1e-15)
    # one width away the value is a * exp(-1/2) on each side
    left = run_module("gaussian_kernel.yml", [[mu - sl, a, mu, sl, sr]])[0, 0]
    right = run_module("gaussian_kernel.yml", [[mu + sr, a, mu, sl, sr]])[0, 0]
    np.testing.assert_allclose([left, right], a * math.exp(-0.5), rtol=1e-12)


def test_kernel_is_asymmetric_exactly_when_the_widths_differ():
    d = 0.08
    sym = run_module("gaussian_kernel.yml", [[0.5 - d, 1, 0.5, 0.1, 0.1],
                                             [0.5 + d, 1, 0.5, 0.1, 0.1]])[:, 0]
    asym = run_module("gaussian_kernel.yml", [[0.5 - d, 1, 0.5, 0.05, 0.15],
                                              [0.5 + d, 1, 0.5, 0.05, 0.15]])[:, 0]
    assert sym[0] == pytest.approx(sym[1], abs=1e-15)
    assert asym[0] < asym[1]
    assert asym[0] == pytest.approx(math.exp(-0.5 * (d / 0.05) ** 2))


def test_kernel_wraps_around_the_cycle():
    # a kernel centred at 0.95 is as high at 0.05 as at 0.85
    y = run_module("gaussian_kernel.yml", [[0.05, 1, 0.95, 0.1, 0.1],
                                           [0.85, 1, 0.95, 0.1, 0.1]])[:, 0]
    assert y[0] == pytest.approx(y[1], abs=1e-12)
    assert y[0] == pytest.approx(math.exp(-0.5))


def test_pattern_modules_match_the_formula():
    rng = np.random.default_rng(3)
    for k in (1, 2, 3):
        n = 300
        psi = rng.uniform(0, 1, n)
        kernels = [(rng.uniform(-1, 1), rng.uniform(0, 1), rng.uniform(0.02, 0.25),
                    rng.uniform(0.02, 0.25)) for _ in range(k)]
        offset = rng.uniform(-1, 1)
        cols = [psi, np.full(n, offset)] + [np.full(n, v) for kern in kernels for v in kern]
        y = run_module(f"gaussian_pattern_k{k}.yml", np.column_stack(cols))[:, 0]
        np.testing.assert_allclose(y, R.pattern(psi, offset, kernels), atol=1e-12)


def test_reference_wrap_and_leg_phase_ranges():
    x = np.linspace(-3.2, 3.2, 1001)
    w = R.wrap(x)
    assert np.all((w >= -0.5) & (w < 0.5))
    np.testing.assert_allclose(np.cos(2 * np.pi * w), np.cos(2 * np.pi * x), atol=1e-12)
    lp = R.leg_phase(0.1, x)
    assert np.all((lp >= 0) & (lp < 1))
