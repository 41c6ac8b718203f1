"""Speciation: distance, assignment, threshold, stagnation, fitness sharing, allocation."""

from __future__ import annotations

import numpy as np
import pytest
from sabre_helpers import start_pattern

from sabre import Genome, InnovationRegistry, config_from_dict
from sabre.operators import mut_add_kernel, mut_perturb
from sabre.speciation import (
    Species,
    adapt_threshold,
    allocate_offspring,
    compatibility_distance,
    remove_stagnant,
    shared_scores,
    speciate,
    update_stagnation,
)

CONFIG = config_from_dict({"max_evaluations": 10})
SPEC = CONFIG.speciation


@pytest.fixture
def genomes():
    registry = InnovationRegistry()
    base = Genome.from_graph(start_pattern(1), registry, CONFIG)
    near = base.copy()
    mut_perturb(near, np.random.default_rng(0), CONFIG)
    bigger = base.copy()
    mut_add_kernel(bigger, np.random.default_rng(1), registry, CONFIG)
    for i, g in enumerate((base, near, bigger)):
        g.uid = i
    return base, near, bigger


def test_distance_is_zero_to_itself_symmetric_and_counts_structure(genomes):
    base, near, bigger = genomes
    assert compatibility_distance(base, base, SPEC) == 0.0
    d_near = compatibility_distance(base, near, SPEC)
    assert d_near == pytest.approx(compatibility_distance(near, base, SPEC))
    assert d_near > 0.0
    # base: 3 nodes + 2 edges; bigger adds a kernel node and its 2 edges
    structure = compatibility_distance(base, bigger, SPEC)
    assert structure == pytest.approx(SPEC.structure_coefficient * 3 / 8)


def test_speciate_groups_by_threshold_and_keeps_species_keys(genomes):
    base, near, bigger = genomes
    species, next_key = speciate([base, near, bigger], [], 0.2, SPEC, 0, 0)
    assert [len(s.members) for s in species] == [2, 1] and next_key == 2
    assert species[1].members == [bigger]
    # next generation: the old species take the closest individuals first
    again, next_key = speciate([bigger, near], species, 0.2, SPEC, 1, next_key)
    assert [s.key for s in again] == [0, 1] and next_key == 2
    assert again[0].representative is near and again[1].representative is bigger
    one, _ = speciate([base, near, bigger], [], 10.0, SPEC, 0, 0)
    assert len(one) == 1


def test_threshold_moves_towards_the_target_number_of_species():
    assert adapt_threshold(0.5, 1, SPEC) == pytest.approx(0.5 - SPEC.threshold_step)
    assert adapt_threshold(0.5, 9, SPEC) == pytest.approx(0.5 + SPEC.threshold_step)
    assert adapt_threshold(0.5, SPEC.target_species, SPEC) == 0.5
    assert adapt_threshold(SPEC.threshold_min, 1, SPEC) == SPEC.threshold_min


def _species(key, fitness_values, generation=0):
    members = []
    for i, f in enumerate(fitness_values):
        g = Genome(start_pattern(1), CONFIG)
        g.fitness.values = (f,)
        g.uid = key * 100 + i
        members.append(g)
    return Species(key=key, representative=members[0], members=members, created=generation,
                   last_improved=generation)


def test_stagnant_species_are_removed_but_the_best_survives():
    cfg = config_from_dict({"max_evaluations": 10, "speciation": {"max_stagnation": 3}})
    good, stale = _species(0, [1.0, 2.0]), _species(1, [5.0, 6.0])
    update_stagnation([good, stale], 0)
    assert (good.best_fitness, stale.best_fitness) == (1.0, 5.0)
    good.members[0].fitness.values = (0.5,)
    update_stagnation([good, stale], 3)
    assert (good.last_improved, stale.last_improved) == (3, 0)
    kept = remove_stagnant([good, stale], 3, cfg.speciation)
    assert kept == [good]
    # even a stagnant best species is kept (species_elitism)
    assert remove_stagnant([good], 99, cfg.speciation) == [good]


def test_fitness_sharing_favours_better_species_and_allocation_sums_up():
    best, middle, worst = _species(0, [0.1, 0.2]), _species(1, [0.5, 0.6, 0.7]), \
        _species(2, [9.0, 8.0])
    shares = shared_scores([best, middle, worst])
    assert shares[0] == 1.0 and shares[2] == 0.0 and 0.0 < shares[1] < 1.0
    counts = allocate_offspring(shares, 20, 2)
    assert sum(counts) == 20 and counts[2] == 2 and counts[0] > counts[1] > counts[2]
    assert sum(allocate_offspring(np.array([1.0, 1.0, 1.0]), 7, 2)) == 7
    assert allocate_offspring(np.array([0.0, 0.0]), 5, 5) == [3, 2]
