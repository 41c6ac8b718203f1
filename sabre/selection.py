"""Parent selection within a species (fitness minimised, randomness through ``rng``)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = ["sel_tournament", "sort_by_fitness"]


def sort_by_fitness(individuals: Sequence[Any]) -> list[Any]:
    """Best (lowest fitness) first; ties keep birth order (``uid``) for determinism."""
    return sorted(individuals, key=lambda ind: (ind.fitness.values[0], ind.uid))


def sel_tournament(individuals: Sequence[Any], k: int, tournsize: int,
                   rng: np.random.Generator) -> list[Any]:
    """Select ``k`` individuals, each the best of ``tournsize`` drawn with replacement.

    DEAP's ``selTournament`` draws from the global ``random`` module; this one takes
    the run's generator so a run is reproducible from its seed.

    Parameters
    ----------
    individuals : sequence of Genome
        Candidates, each with a valid ``fitness``.
    k : int
        Number of winners.
    tournsize : int
        Contestants per tournament.
    rng : numpy.random.Generator

    Returns
    -------
    winners : list of Genome
        References into ``individuals`` (not copies).
    """
    if not individuals:
        raise ValueError("cannot select from an empty group")
    winners = []
    for _ in range(k):
        picks = rng.integers(0, len(individuals), size=tournsize)
        winners.append(min((individuals[int(i)] for i in picks),
                           key=lambda ind: (ind.fitness.values[0], ind.uid)))
    return winners
