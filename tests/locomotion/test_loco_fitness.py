"""The paper's fitness (equations 1 to 3) and the metric functions, on hand-computed values."""

from __future__ import annotations

import math

import numpy as np
import pytest

from locomotion_env.fitness import (
    COLLISION_FITNESS,
    FAILURE_FITNESS,
    EpisodeMetrics,
    compute_metrics,
    fitness_t1,
    paper_fitness,
    slip_percent,
    window_stats,
)
from locomotion_env.signals import Signals, quat_to_rpy


def metrics(**kw) -> EpisodeMetrics:
    base = dict(p_x=1.0, theta=1.0, rho=0.5, sigma_theta=0.1, sigma_rho=0.2, sigma_alpha=0.3,
                sigma_beta=0.4, sigma_vx=0.5, sigma_pz=0.6, slip_percent=10.0)
    base.update(kw)
    return EpisodeMetrics(**base)


@pytest.mark.parametrize("p_x, expected", [
    (5.0, 1.5 / 3.1),       # beyond the 3 m cap
    (3.0, 1.5 / 3.1),       # exactly at the cap
    (2.9, 1.5 / 3.0),       # just below: p_x + 0.1
    (1.0, 1.5 / 1.1),
    (0.0, 1.5 / 0.1),       # the start position
    (-0.09, 1.5 / 0.01),    # lowest p_x of the middle branch (p_x + 0.1 = 0.01)
    (-0.0901, 1.5 / 0.01),  # third branch
    (-2.0, 1.5 / 0.01),
])
def test_f_t1_branches(p_x, expected):
    assert fitness_t1(1.0, 0.5, p_x) == pytest.approx(expected, rel=1e-12)


def test_f_t2_is_the_sum_of_the_six_deviations():
    assert metrics().f_t2 == pytest.approx(0.1 + 0.2 + 0.3 + 0.4 + 0.5 + 0.6)


def test_fitness_without_collision():
    # f_s + 0.5 * (f_t1 + f_t2) = 10 + 0.5 * (1.5 / 1.1 + 2.1)
    assert paper_fitness(metrics()) == pytest.approx(10 + 0.5 * (1.5 / 1.1 + 2.1), rel=1e-12)
    assert paper_fitness(metrics(p_x=4.0, slip_percent=0.0)) == pytest.approx(0.5 * (1.5 / 3.1 + 2.1))
    assert paper_fitness(metrics(p_x=-1.0)) == pytest.approx(10 + 0.5 * (150.0 + 2.1))


def test_collision_branch():
    m = metrics(collided=True, collision_time_ms=1234.0)
    assert paper_fitness(m) == 100_000_000 - 1234
    assert COLLISION_FITNESS == 100_000_000
    # an earlier collision is worse
    assert paper_fitness(metrics(collided=True, collision_time_ms=10.0)) > paper_fitness(m)


def test_failure_is_worse_than_any_collision():
    failed = metrics(failed=True, failures=1, failure="diverged")
    assert paper_fitness(failed) == FAILURE_FITNESS
    assert FAILURE_FITNESS > COLLISION_FITNESS
    assert paper_fitness(metrics(failed=True, collided=True, collision_time_ms=0.0)) == FAILURE_FITNESS


def test_as_dict_reports_every_term():
    d = metrics().as_dict()
    for key in ("p_x", "theta", "rho", "sigma_theta", "sigma_rho", "sigma_alpha", "sigma_beta",
                "sigma_vx", "sigma_pz", "slip_percent", "collided", "collision_time_ms", "distance",
                "mean_speed", "duration_s", "lateral_deviation", "heading", "failures",
                "f_s", "f_t1", "f_t2", "fitness"):
        assert key in d
    assert d["fitness"] == paper_fitness(metrics())


def test_window_stats_known_values():
    mean, std = window_stats(np.array([1.0, 2.0, 3.0, 4.0]))
    assert mean == 2.5
    assert std == pytest.approx(math.sqrt(1.25))  # population standard deviation
    assert all(math.isnan(v) for v in window_stats(np.zeros(0)))


def test_slip_percent():
    assert slip_percent(np.array([1.0, 0.0]), np.array([1.0, 3.0])) == 25.0
    assert slip_percent(np.zeros(5), np.zeros(5)) == 0.0  # feet never move: no slip
    assert slip_percent(np.ones(3), np.ones(3)) == 100.0


def _signals(n: int, **arrays) -> Signals:
    zero = np.zeros(n)
    fields = dict(torque_mean=zero, load_mean=zero, roll=zero, pitch=zero, yaw=zero, x=zero, y=zero,
                  z=zero, vx=zero, slip_num=zero, slip_den=zero, ngc=zero, max_speed=zero,
                  max_torque=zero, contacts=np.zeros((n, 4), dtype=bool))
    fields.update(arrays)
    return Signals(**fields)


def test_metrics_use_only_the_scored_window():
    n, c, dt = 1000, 200, 0.002
    t = np.arange(n) * dt
    wild = np.where(np.arange(n) < c, 1e3, 0.0)  # huge values inside the countdown
    torque = wild + 1.0 + 0.5 * np.sin(2 * np.pi * 5 * t)  # mean 1 over whole periods
    load = wild + np.where(np.arange(n) % 2 == 0, 0.2, 0.4)  # mean 0.3, std 0.1
    roll = wild + np.where(np.arange(n) % 2 == 0, -0.1, 0.1)  # std 0.1
    x = 0.25 * t  # 0.25 m/s
    z = wild + 0.3
    s = _signals(n, torque_mean=torque, load_mean=load, roll=roll, x=x, z=z, vx=np.full(n, 0.25),
                 slip_num=wild + np.full(n, 1.0), slip_den=np.full(n, 4.0), y=0.1 * t)
    m = compute_metrics(s, dt, c)
    assert m.theta == pytest.approx(1.0, abs=1e-9)
    assert m.sigma_theta == pytest.approx(0.5 / math.sqrt(2), rel=1e-6)
    assert m.rho == pytest.approx(0.3)
    assert m.sigma_rho == pytest.approx(0.1)
    assert m.sigma_alpha == pytest.approx(0.1)
    assert m.sigma_beta == 0.0 and m.sigma_vx == 0.0 and m.sigma_pz == pytest.approx(0.0, abs=1e-12)
    assert m.slip_percent == pytest.approx(25.0)
    assert m.p_x == pytest.approx(x[-1] - x[0])  # final position minus start
    assert m.mean_speed == pytest.approx(0.25)
    assert m.lateral_deviation == pytest.approx(0.1 * t[-1])
    assert m.duration_s == pytest.approx(n * dt)
    assert not m.collided and math.isnan(m.collision_time_ms)


def test_collision_step_is_reported_in_ms():
    s = _signals(700)
    m = compute_metrics(s, 0.002, 500, collision_step=700)
    assert m.collided and m.collision_time_ms == 1400.0
    assert paper_fitness(m) == 100_000_000 - 1400


def test_quat_to_rpy_known_rotations():
    half = math.sqrt(0.5)
    c, s = math.cos(0.25), math.sin(0.25)  # rotations by 0.5 rad
    roll, pitch, yaw = quat_to_rpy(np.array([[1, 0, 0, 0], [half, half, 0, 0], [c, 0, s, 0],
                                             [half, 0, 0, half]], dtype=float))
    np.testing.assert_allclose(roll, [0, math.pi / 2, 0, 0], atol=1e-12)
    np.testing.assert_allclose(pitch, [0, 0, 0.5, 0], atol=1e-12)
    np.testing.assert_allclose(yaw, [0, 0, 0, math.pi / 2], atol=1e-12)
