"""Speciation: compatibility distance, species assignment, threshold, stagnation, sharing.

Free functions over genomes that provide ``gene_ids()``, ``node_traits()`` and
``normalized_parameters()`` (see :class:`sabre.genome.Genome`). Fitness is minimised.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.stats import rankdata

from .config import SpeciationConfig

__all__ = [
    "Species",
    "compatibility_distance",
    "speciate",
    "adapt_threshold",
    "update_stagnation",
    "remove_stagnant",
    "shared_scores",
    "allocate_offspring",
]


@dataclass
class Species:
    """A group of similar genomes.

    Attributes
    ----------
    key : int
        Id of the species, in order of creation.
    representative : Genome
        Member of an earlier generation that newcomers are compared with.
    members : list of Genome
        Members of the current generation.
    created : int
        Generation the species appeared in.
    best_fitness : float
        Lowest fitness any member ever had.
    last_improved : int
        Generation in which ``best_fitness`` last decreased.
    """

    key: int
    representative: Any
    members: list = field(default_factory=list)
    created: int = 0
    best_fitness: float = math.inf
    last_improved: int = 0

    def current_best(self) -> float:
        """Lowest fitness among the current members (``inf`` when empty)."""
        return min((m.fitness.values[0] for m in self.members), default=math.inf)


def compatibility_distance(a: Any, b: Any, cfg: SpeciationConfig) -> float:
    """Distance of two genomes over structure, node/merge types and parameters.

    Parameters
    ----------
    a, b : Genome
    cfg : SpeciationConfig
        Coefficients of the three terms.

    Returns
    -------
    distance : float
        ``c_s * n_unmatched / n_genes + c_t * n_retyped / n_matched_nodes
        + c_p * mean(|p_a - p_b|)`` with parameters normalised by their ranges,
        over the parameters both genomes have.
    """
    genes_a, genes_b = a.gene_ids(), b.gene_ids()
    n_genes = max(len(genes_a), len(genes_b), 1)
    structure = len(genes_a ^ genes_b) / n_genes
    traits_a, traits_b = a.node_traits(), b.node_traits()
    common_nodes = traits_a.keys() & traits_b.keys()
    retyped = sum(traits_a[k] != traits_b[k] for k in common_nodes)
    types_term = retyped / max(len(common_nodes), 1)
    (names_a, pa), (names_b, pb) = a.normalized_parameters(), b.normalized_parameters()
    if names_a == names_b:
        param = float(np.abs(pa - pb).mean()) if len(pa) else 0.0
    else:
        index_b = {n: i for i, n in enumerate(names_b)}
        pairs = [(i, index_b[n]) for i, n in enumerate(names_a) if n in index_b]
        if pairs:
            ia, ib = np.array(pairs).T
            param = float(np.abs(pa[ia] - pb[ib]).mean())
        else:
            param = 0.0
    return (cfg.structure_coefficient * structure + cfg.type_coefficient * types_term
            + cfg.parameter_coefficient * param)


def speciate(population: Sequence[Any], species: list[Species], threshold: float,
             cfg: SpeciationConfig, generation: int, next_key: int) -> tuple[list[Species], int]:
    """Assign a generation to species (deterministic, no randomness).

    Each existing species first takes as representative the individual closest to
    its old representative (as NEAT-python does, so a species lives until it
    stagnates); every other individual joins the species with the closest
    representative if that distance is below ``threshold``, else founds a new
    species.

    Parameters
    ----------
    population : sequence of Genome
        The evaluated generation.
    species : list of Species
        Species of the previous generation (their members are replaced).
    threshold : float
        Compatibility threshold.
    cfg : SpeciationConfig
    generation : int
        Current generation (recorded in new species).
    next_key : int
        Key of the next new species.

    Returns
    -------
    species : list of Species
        Non-empty species, ordered by key.
    next_key : int
        Updated key counter.
    """
    unassigned = list(range(len(population)))
    survivors: list[Species] = []
    for sp in species:
        if not unassigned:
            break
        dists = [compatibility_distance(sp.representative, population[i], cfg)
                 for i in unassigned]
        j = int(np.argmin(dists))
        chosen = unassigned.pop(j)
        sp.representative = population[chosen]
        sp.members = [population[chosen]]
        survivors.append(sp)
    for i in unassigned:
        ind = population[i]
        best, best_d = None, math.inf
        for sp in survivors:
            d = compatibility_distance(sp.representative, ind, cfg)
            if d < best_d:
                best, best_d = sp, d
        if best is not None and best_d < threshold:
            best.members.append(ind)
        else:
            survivors.append(Species(key=next_key, representative=ind, members=[ind],
                                     created=generation, last_improved=generation))
            next_key += 1
    survivors.sort(key=lambda s: s.key)
    return survivors, next_key


def adapt_threshold(threshold: float, n_species: int, cfg: SpeciationConfig) -> float:
    """Move the threshold one step towards ``cfg.target_species`` species."""
    if n_species < cfg.target_species:
        threshold -= cfg.threshold_step
    elif n_species > cfg.target_species:
        threshold += cfg.threshold_step
    return max(threshold, cfg.threshold_min)


def update_stagnation(species: Sequence[Species], generation: int) -> None:
    """Record each species' best fitness and when it last improved."""
    for sp in species:
        best = sp.current_best()
        if best < sp.best_fitness:
            sp.best_fitness = best
            sp.last_improved = generation


def remove_stagnant(species: list[Species], generation: int,
                    cfg: SpeciationConfig) -> list[Species]:
    """Drop species that have not improved for ``cfg.max_stagnation`` generations.

    The ``cfg.species_elitism`` species with the best fitness are kept regardless,
    and at least one species always survives.
    """
    ranked = sorted(species, key=lambda s: (s.best_fitness, s.key))
    protected = {s.key for s in ranked[:max(cfg.species_elitism, 1 if species else 0)]}
    kept = [s for s in species
            if s.key in protected or generation - s.last_improved < cfg.max_stagnation]
    return kept


def shared_scores(species: Sequence[Species]) -> np.ndarray:
    """Fitness sharing: each species' share of the offspring, shape (n_species,).

    Fitness values are replaced by rank scores in (0, 1] over the whole
    population (1 for the best), which is robust to the huge penalty values
    of failed evaluations; sharing divides each member's score by its species'
    size, so the species total is the mean score of its members. As in
    NEAT-python, these means are then rescaled to [0, 1] over the species (the
    worst species gets only ``min_species_size``).
    """
    fitness = np.array([m.fitness.values[0] for sp in species for m in sp.members])
    n = len(fitness)
    ranks = rankdata(fitness, method="average")  # 1 is best (lowest cost)
    scores = (n - ranks + 1) / n
    out, start = [], 0
    for sp in species:
        size = len(sp.members)
        out.append(scores[start:start + size].sum() / size)
        start += size
    out = np.asarray(out, dtype=float)
    if len(out) > 1 and out.max() > out.min():  # as NEAT-python: the worst species gets ~0
        out = (out - out.min()) / (out.max() - out.min())
    return out


def allocate_offspring(shares: np.ndarray, total: int, min_size: int) -> list[int]:
    """Split ``total`` offspring among species in proportion to ``shares``.

    Parameters
    ----------
    shares : array, shape (n_species,)
        Non-negative shared fitness scores.
    total : int
        Population size.
    min_size : int
        Fewest offspring per species (lowered when ``total`` cannot give it to all).

    Returns
    -------
    counts : list of int
        Offspring per species, summing to ``total`` (largest-remainder rounding,
        ties broken by species order).
    """
    n = len(shares)
    if n == 0:
        return []
    min_size = min(min_size, total // n)
    free = total - min_size * n
    shares = np.asarray(shares, dtype=float)
    weights = shares / shares.sum() if shares.sum() > 0 else np.full(n, 1.0 / n)
    exact = weights * free
    counts = np.floor(exact).astype(int)
    remainder = exact - counts
    order = sorted(range(n), key=lambda i: (-remainder[i], i))
    for i in order[: free - int(counts.sum())]:
        counts[i] += 1
    return [int(c) + min_size for c in counts]
