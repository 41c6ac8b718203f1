"""SABRE's operators: each one's effect, and that every offspring is a valid graph."""

from __future__ import annotations

import numpy as np
import pytest
from sabre_helpers import START_KERNELS, small_network, start_pattern

import bagel
from sabre import Genome, InnovationRegistry, config_from_dict
from sabre.genome import edge_names
from sabre.operators import (
    mut_add_edge,
    mut_add_kernel,
    mut_add_node,
    mut_merge_type,
    mut_node_type,
    mut_perturb,
    mut_remove_edge,
    mut_remove_kernel,
    mut_remove_node,
    reflect_into_bounds,
)
from sabre.tasks import pattern_graph
from sabre.variation import STRUCTURAL_OPERATORS, cx_innovation, mutate

CONFIG = config_from_dict({"max_evaluations": 10})


def genome_of(graph, registry=None, config=CONFIG) -> Genome:
    return Genome.from_graph(graph, InnovationRegistry() if registry is None else registry,
                             config)


def outputs(graph, inputs) -> np.ndarray:
    ev = graph.compile()
    return np.array([ev.step(x) for x in inputs])


def check_consistent(genome: Genome) -> None:
    """The genome's side tables match its graph and its parameters lie within bounds."""
    g = genome.graph
    bagel.validate(g)
    assert set(genome.node_innovation) == {n.name for n in g.nodes}
    assert set(genome.edge_innovation) == set(edge_names(g))
    assert genome.added_nodes <= set(genome.node_innovation)
    assert genome.added_edges <= set(genome.edge_innovation)
    ids = list(genome.node_innovation.values()) + list(genome.edge_innovation.values())
    assert len(ids) == len(set(ids))
    x = genome.get_parameters()
    lower, upper = genome.parameter_bounds()
    assert np.all(np.isfinite(x)) and np.all(lower <= x) and np.all(x <= upper)
    bagel.ParameterView(g, declared_only=True)  # declarations still name existing parameters


def test_reflect_into_bounds_folds_back_and_handles_infinite_bounds():
    lower = np.array([0.0, 0.0, -np.inf, 0.0])
    upper = np.array([1.0, 1.0, 1.0, np.inf])
    y = reflect_into_bounds(np.array([1.25, -2.5, 3.0, -0.5]), lower, upper)
    np.testing.assert_allclose(y, [0.75, 0.5, -1.0, 0.5])
    clipped = reflect_into_bounds(np.array([1.25, -2.5, 3.0, -0.5]), lower, upper, "clip")
    np.testing.assert_allclose(clipped, [1.0, 0.0, 1.0, 0.0])


def test_innovation_ids_are_shared_by_genes_of_the_same_identity():
    registry = InnovationRegistry()
    a = genome_of(small_network(), registry)
    b = genome_of(small_network(), registry)
    assert a.node_innovation == b.node_innovation
    assert a.edge_innovation == b.edge_innovation
    # the same split in two genomes is the same gene
    rng_a, rng_b = np.random.default_rng(3), np.random.default_rng(3)
    assert mut_add_node(a, rng_a, registry, CONFIG)
    assert mut_add_node(b, rng_b, registry, CONFIG)
    assert a.gene_ids() == b.gene_ids()
    # a different gene gets a new id
    assert mut_add_edge(a, np.random.default_rng(5), registry, CONFIG)
    assert len(a.gene_ids() - b.gene_ids()) == 1


def test_perturbation_stays_within_bounds_and_adapts_step_sizes():
    genome = genome_of(start_pattern(2))
    lower, upper = genome.parameter_bounds()
    rng = np.random.default_rng(0)
    before = genome.get_parameters()
    for _ in range(200):
        assert mut_perturb(genome, rng, CONFIG)
        x = genome.get_parameters()
        assert np.all(lower <= x) and np.all(x <= upper)
    assert not np.allclose(before, genome.get_parameters())
    sigma = genome.step_sizes()
    assert not np.allclose(sigma, CONFIG.perturbation.sigma_init)
    assert np.all(sigma >= CONFIG.perturbation.sigma_min)
    assert np.all(sigma <= CONFIG.perturbation.sigma_max)


def test_split_with_pipe_keeps_the_function_and_remove_node_undoes_it():
    cfg = config_from_dict({"max_evaluations": 10, "structure": {"node_types": ["PIPE"]}})
    registry = InnovationRegistry()
    genome = genome_of(small_network(), registry, cfg)
    inputs = np.random.default_rng(1).normal(size=(20, 2))
    reference = outputs(genome.graph, inputs)
    assert mut_add_node(genome, np.random.default_rng(0), registry, cfg)
    assert genome.n_nodes == 7 and genome.n_edges == 7 and len(genome.added_nodes) == 1
    np.testing.assert_allclose(outputs(genome.graph, inputs), reference, atol=1e-12)
    check_consistent(genome)
    assert mut_remove_node(genome, np.random.default_rng(0), registry, cfg)
    assert genome.n_nodes == 6 and genome.n_edges == 6
    np.testing.assert_allclose(outputs(genome.graph, inputs), reference, atol=1e-12)
    check_consistent(genome)


def test_protected_initial_genes_are_not_removed_or_retyped():
    registry = InnovationRegistry()
    genome = genome_of(small_network(), registry)
    rng = np.random.default_rng(0)
    for op in (mut_remove_edge, mut_remove_node, mut_node_type, mut_merge_type):
        assert not op(genome, rng, registry, CONFIG)
    free = config_from_dict({"max_evaluations": 10, "structure": {"protect_initial": False}})
    assert mut_remove_edge(genome, rng, registry, free)
    assert mut_node_type(genome, rng, registry, free)
    check_consistent(genome)
    # the node named by a declaration ('mix') is never removed
    for _ in range(20):
        mut_remove_node(genome, rng, registry, free)
    assert "mix" in genome.node_innovation


def test_an_initial_edge_split_and_bridged_back_stays_protected():
    """add_node splits an initial edge, remove_node bridges it back: the edge is the initial
    graph's gene again, so remove_edge (protect_initial) cannot take it."""
    registry = InnovationRegistry()
    genome = genome_of(small_network(), registry)
    initial = edge_names(genome.graph)
    registry.mark_initial(initial)
    assert mut_add_node(genome, np.random.default_rng(0), registry, CONFIG)
    assert mut_remove_node(genome, np.random.default_rng(0), registry, CONFIG)
    assert sorted(edge_names(genome.graph)) == sorted(initial)
    assert not genome.added_edges and not genome.added_nodes
    assert not mut_remove_edge(genome, np.random.default_rng(0), registry, CONFIG)


def test_add_edge_without_recurrence_keeps_the_graph_acyclic():
    cfg = config_from_dict({"max_evaluations": 10, "structure": {"allow_recurrent": False}})
    registry = InnovationRegistry()
    genome = genome_of(start_pattern(2), registry, cfg)
    rng = np.random.default_rng(2)
    added = sum(mut_add_edge(genome, rng, registry, cfg) for _ in range(30))
    assert added > 0
    assert not bagel.delay_edges(genome.graph)
    check_consistent(genome)


def test_kernel_operators_add_and_remove_declared_kernels():
    registry = InnovationRegistry()
    genome = genome_of(start_pattern(1), registry)
    rng = np.random.default_rng(0)
    n_params = len(genome.parameter_names())
    assert not mut_remove_kernel(genome, rng, registry, CONFIG)  # the last kernel stays
    assert mut_add_kernel(genome, rng, registry, CONFIG)
    kernels = bagel.cpg.kernels_of(genome.graph, "q")
    assert len(kernels) == 2 and kernels[0] == "q_k1"
    assert len(genome.parameter_names()) == n_params + 4
    check_consistent(genome)
    assert mut_remove_kernel(genome, rng, registry, CONFIG)
    assert len(bagel.cpg.kernels_of(genome.graph, "q")) == 1
    assert len(genome.parameter_names()) == n_params
    check_consistent(genome)


def test_kernel_operators_are_no_ops_without_kernel_sites():
    registry = InnovationRegistry()
    genome = genome_of(small_network(), registry)
    before = genome.graph.to_yaml_string()
    rng = np.random.default_rng(0)
    assert not mut_add_kernel(genome, rng, registry, CONFIG)
    assert not mut_remove_kernel(genome, rng, registry, CONFIG)
    assert genome.graph.to_yaml_string() == before


def test_crossover_takes_the_fitter_structure_and_mixes_matching_parameters():
    registry = InnovationRegistry()
    a = genome_of(start_pattern(1), registry)
    b = a.copy()
    mut_add_kernel(b, np.random.default_rng(1), registry, CONFIG)
    mut_perturb(a, np.random.default_rng(2), CONFIG)
    a.fitness.values, b.fitness.values = (2.0,), (1.0,)
    child = cx_innovation(a, b, np.random.default_rng(0))
    assert child.gene_ids() == b.gene_ids()  # b is fitter: its disjoint genes
    xa = dict(zip(a.parameter_names(), a.get_parameters(), strict=True))
    xb = dict(zip(b.parameter_names(), b.get_parameters(), strict=True))
    xc = dict(zip(child.parameter_names(), child.get_parameters(), strict=True))
    for name in xc:
        if name in xa:
            assert xc[name] == pytest.approx(0.5 * (xa[name] + xb[name]))
        else:
            assert xc[name] == xb[name]
    check_consistent(child)
    discrete = cx_innovation(a, b, np.random.default_rng(0), recombination="discrete")
    assert all(v in (xa.get(k), xb[k]) for k, v in
               zip(discrete.parameter_names(), discrete.get_parameters(), strict=True))


def test_evolved_graph_saves_as_plain_bagel_yaml(tmp_path):
    registry = InnovationRegistry()
    genome = genome_of(pattern_graph(START_KERNELS, 0.0), registry)
    rng = np.random.default_rng(4)
    for _ in range(30):
        mutate(genome, rng, registry, CONFIG, force=True)
    path = tmp_path / "evolved.yml"
    bagel.save_graph(genome.graph, path)
    text = path.read_text()
    assert "innovation" not in text and "sabre" not in text.split("nodes:")[0]
    loaded = bagel.load_graph(path)
    assert loaded == genome.graph


def _random_mutations(n_steps: int, seed: int) -> int:
    """Apply random operators (and crossover) to small populations; validate every result."""
    cfg = config_from_dict({"max_evaluations": 10, "structure": {
        "node_types": ["PIPE", "SIN", "TANH", "ABS", "POW", "MOD", ">0"],
        "merge_types": list(bagel.MERGE_TYPES), "protect_initial": False,
        "max_added_nodes": 8, "max_kernels": 4}})
    rng = np.random.default_rng(seed)
    operators = list(STRUCTURAL_OPERATORS.values())
    checked = 0
    for graph in (small_network(), start_pattern(2)):
        registry = InnovationRegistry()
        population = [genome_of(graph, registry, cfg) for _ in range(6)]
        for g in population:
            g.fitness.values = (0.0,)
        for step in range(n_steps // 2):
            i = int(rng.integers(len(population)))
            child = population[i].copy()
            choice = int(rng.integers(len(operators) + 2))
            if choice < len(operators):
                operators[choice](child, rng, registry, cfg)
            elif choice == len(operators):
                mut_perturb(child, rng, cfg)
            else:
                other = population[int(rng.integers(len(population)))]
                child = cx_innovation(population[i], other, rng)
            child.fitness.values = (float(rng.random()),)
            check_consistent(child)
            if step % 250 == 0:  # the engine compiles and runs what the operators built
                ev = child.graph.compile()
                ev.step(np.zeros(len(child.graph.input_names)))
            population[i] = child
            checked += 1
    return checked


def test_2000_random_mutations_all_give_valid_graphs():
    assert _random_mutations(2000, seed=11) == 2000


@pytest.mark.slow
def test_10000_random_mutations_all_give_valid_graphs():
    assert _random_mutations(10000, seed=12) == 10000
