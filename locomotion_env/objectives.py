"""The objectives an episode can be scored with (the ``Fitness`` key of the environment).

Every objective is a **cost** (minimised) built on the paper's equations 1 to 3
(:mod:`locomotion_env.fitness`), and keeps their collision and failure branches: a
failed evaluation scores ``FAILURE_FITNESS`` and a collision at ``t_ms`` scores
``100,000,000 - t_ms`` under every objective. For an episode without either:

``paper`` (the default)
    The paper's fitness exactly: ``f = f_s + 0.5 (f_t1 + f_t2)``.

``walk``
    For learning to walk, from an untuned (standing) CPG for instance. The paper's
    fitness pays for distance only up to 3 m (``f_t1``) and weakly, so a gait that
    shuffles in place with little slip scores about as well as a walk (17.5 against
    16.9 over 30 s). ``walk`` scales the distance cap to the episode, adds a speed
    shortfall that costs as much as slippage does, and charges the heading change::

        f = f_s + 0.5 (f_t1' + f_t2) + f_speed + f_heading
        f_t1'     = (theta + rho) / (min(p_x, v* T) + 0.1)   (eq. 2, cap v* T instead of 3 m)
        f_speed   = 100 * max(0, 1 - v / v*)
        f_heading = W_h |heading|

    with ``v* = WALK_TARGET_SPEED`` (0.3 m/s), ``T`` the scored window (s), ``v`` the
    mean forward speed over it (m/s; ``f_speed = 100`` when it is undefined) and
    ``W_h = STRAIGHT_HEADING_WEIGHT`` (10 per rad). Standing still costs 100 points of
    ``f_speed``, as it costs 100 % of slip; at or above ``v*`` the term is 0. The
    heading term is there because the speed is measured along the world x axis: open-loop
    gaits selected on 10 s without it turned 1.7 to 2.4 rad in 30 s and so lost their
    forward speed over the longer episode (docs/results.md, "From an untuned CPG").

``straight``
    The paper's fitness plus the heading change and the sideways drift (issue 17)::

        f = f_paper + W_h |heading| + W_y |lateral_deviation|

    with ``W_h = STRAIGHT_HEADING_WEIGHT`` (10 per rad) and
    ``W_y = STRAIGHT_LATERAL_WEIGHT`` (10 per m), both over the whole episode. A gait
    at the issue's limits (0.1 rad, 0.3 m in 30 s) pays 1 + 3 points.

Every term is reported per evaluation (:meth:`Objective.terms`): ``paper_fitness``
and the objective's own terms (``f_t1_walk``, ``f_speed``; ``f_heading``,
``f_lateral``), next to ``fitness``, the objective's value. ``paper`` adds none, so
its results are number for number those of before the key existed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from .fitness import FAILURE_FITNESS, fitness_t1, paper_fitness

if TYPE_CHECKING:
    from .fitness import EpisodeMetrics

__all__ = ["OBJECTIVES", "Objective", "PAPER", "TERM_UNITS", "WALK_TARGET_SPEED", "WALK_SPEED_WEIGHT",
           "STRAIGHT_HEADING_WEIGHT", "STRAIGHT_LATERAL_WEIGHT"]

#: Names of the objectives, the values of the ``Fitness`` key.
OBJECTIVES = ("paper", "walk", "straight")
#: ``walk``: the target mean forward speed v* (m/s).
WALK_TARGET_SPEED = 0.3
#: ``walk``: cost of a full speed shortfall (standing still), in fitness points.
WALK_SPEED_WEIGHT = 100.0
#: ``straight``: cost per rad of heading change.
STRAIGHT_HEADING_WEIGHT = 10.0
#: ``straight``: cost per m of lateral deviation.
STRAIGHT_LATERAL_WEIGHT = 10.0

#: Unit and meaning of each objective's own terms (as :data:`locomotion_env.report.TERM_UNITS`).
TERM_UNITS = {
    "paper_fitness": ("", "paper fitness, eq. 1"),
    "f_t1_walk": ("Nm/m", "effort per distance, distance capped at v* T (walk)"),
    "f_speed": ("", "speed shortfall, 100 (1 - v / v*) (walk)"),
    "f_heading": ("", "heading term, 10 per rad (walk, straight)"),
    "f_lateral": ("", "lateral term, 10 per m (straight)"),
}


@dataclass(frozen=True)
class Objective:
    """How an episode's metrics become its fitness (cost).

    Attributes
    ----------
    name : {"paper", "walk", "straight"}
        The objective (see the module docstring).
    scored_s : float
        Length of the scored window, ``MaxTime - EvaluationCountdown`` (s); ``walk``
        caps the distance of ``f_t1`` at ``WALK_TARGET_SPEED * scored_s``.
    """

    name: str = "paper"
    scored_s: float = 29.0

    def __post_init__(self) -> None:
        if self.name not in OBJECTIVES:
            raise ValueError(f"objective {self.name!r} is not one of {', '.join(OBJECTIVES)}")

    @classmethod
    def of(cls, config) -> Objective:
        """The objective of an :class:`~locomotion_env.EnvConfig` (its ``Fitness`` key)."""
        return cls(config.fitness, (config.max_time_ms - config.countdown_ms) / 1000.0)

    @property
    def distance_cap(self) -> float:
        """``walk``'s cap of the forward distance in ``f_t1`` (m)."""
        return WALK_TARGET_SPEED * self.scored_s

    def terms(self, m: EpisodeMetrics) -> dict[str, float]:
        """The objective's own terms of ``m`` (empty for ``paper``).

        Returns
        -------
        dict of str to float
            ``paper_fitness`` and, for ``walk``, ``f_t1_walk`` (Nm/m), ``f_speed`` and
            ``f_heading`` (points); for ``straight``, ``f_heading`` and ``f_lateral``
            (points). With a collision or failure the objective's own terms are NaN.
        """
        if self.name == "paper":
            return {}
        out = {"paper_fitness": paper_fitness(m)}
        ended = m.failed or m.collided
        if self.name == "walk":
            if ended:
                out.update(f_t1_walk=math.nan, f_speed=math.nan, f_heading=math.nan)
            else:
                out.update(f_t1_walk=self._f_t1_walk(m), f_speed=self._f_speed(m),
                           f_heading=STRAIGHT_HEADING_WEIGHT * abs(m.heading))
        else:
            if ended:
                out.update(f_heading=math.nan, f_lateral=math.nan)
            else:
                out.update(f_heading=STRAIGHT_HEADING_WEIGHT * abs(m.heading),
                           f_lateral=STRAIGHT_LATERAL_WEIGHT * abs(m.lateral_deviation))
        return out

    def fitness(self, m: EpisodeMetrics) -> float:
        """The objective's fitness (cost) of ``m``; the paper's branches for a failure
        (``FAILURE_FITNESS``) and a collision (``100,000,000 - t_ms``)."""
        if self.name == "paper" or m.failed or m.collided:
            return paper_fitness(m)
        if self.name == "walk":
            value = (m.slip_percent + 0.5 * (self._f_t1_walk(m) + m.f_t2) + self._f_speed(m)
                     + STRAIGHT_HEADING_WEIGHT * abs(m.heading))
        else:
            value = (m.slip_percent + 0.5 * (m.f_t1 + m.f_t2)
                     + STRAIGHT_HEADING_WEIGHT * abs(m.heading)
                     + STRAIGHT_LATERAL_WEIGHT * abs(m.lateral_deviation))
        if not math.isfinite(value):
            return FAILURE_FITNESS
        return float(value)

    def _f_t1_walk(self, m: EpisodeMetrics) -> float:
        return fitness_t1(m.theta, m.rho, m.p_x, cap=self.distance_cap)

    @staticmethod
    def _f_speed(m: EpisodeMetrics) -> float:
        v = m.mean_speed
        if not math.isfinite(v):
            return WALK_SPEED_WEIGHT
        return WALK_SPEED_WEIGHT * max(0.0, 1.0 - v / WALK_TARGET_SPEED)


#: The paper's fitness (the default objective) for a 30 s episode with a 1 s countdown.
PAPER = Objective()
