"""SABRE's mutation operators: plain functions of a genome and ``rng`` (DEAP style).

Each ``mut_*`` function edits the genome in place, returns True if it changed
it (False when it found nothing to do, e.g. no kernel site), and leaves a valid
graph. Structural operators act on the top-level graph only (a SUBGRAPH node is
one gene) and never touch a gene that a declared parameter refers to; with
``structure.protect_initial`` the removing and retyping operators only touch genes
that SABRE added.
"""

from __future__ import annotations

import math

import networkx as nx
import numpy as np

from bagel.model import Edge, Node

from .config import ATOMIC_ARITY, SabreConfig
from .genome import Genome, edge_names
from .innovation import InnovationRegistry
from .sensor_genes import (
    add_sensor_gene,
    is_sensor_node,
    remove_sensor_gene,
    sensor_genes,
    target_ports,
)

__all__ = [
    "reflect_into_bounds",
    "mut_perturb",
    "mut_add_edge",
    "mut_remove_edge",
    "mut_add_node",
    "mut_remove_node",
    "mut_node_type",
    "mut_merge_type",
    "mut_add_kernel",
    "mut_remove_kernel",
    "mut_add_sensor",
    "mut_remove_sensor",
]

_ADD_EDGE_TRIES = 20


def reflect_into_bounds(x: np.ndarray, lower: np.ndarray, upper: np.ndarray,
                        mode: str = "reflect") -> np.ndarray:
    """Map values into ``[lower, upper]`` by reflection at the bounds (or clipping).

    Parameters
    ----------
    x, lower, upper : array, shape (n,)
        Values and bounds (bounds may be infinite).
    mode : {"reflect", "clip"}

    Returns
    -------
    y : array, shape (n,)
        Within the bounds.
    """
    x = np.asarray(x, dtype=float)
    if mode == "reflect":
        both = np.isfinite(lower) & np.isfinite(upper) & (upper > lower)
        span = np.where(both, upper - lower, 1.0)
        with np.errstate(invalid="ignore"):  # infinite bounds: masked out below
            t = np.mod(x - lower, 2.0 * span)
        folded = lower + np.where(t <= span, t, 2.0 * span - t)
        x = np.where(both, folded, x)
        x = np.where(~both & np.isfinite(lower) & (x < lower), 2.0 * lower - x, x)
        x = np.where(~both & np.isfinite(upper) & (x > upper), 2.0 * upper - x, x)
    return np.clip(x, lower, upper)


def mut_perturb(genome: Genome, rng: np.random.Generator, config: SabreConfig,
                indpb: float | None = None) -> bool:
    """Self-adaptive Gaussian perturbation of the parameters, within their bounds.

    Each selected parameter's relative step size is first multiplied by
    ``exp(tau_global * N(0, 1) + tau_local * N_i(0, 1))`` (log-normal
    self-adaptation of evolution strategies, clipped to ``[sigma_min, sigma_max]``),
    then the value moves by ``N(0, 1) * sigma_i * range_i`` and is reflected into
    its bounds.

    Parameters
    ----------
    genome : Genome
    rng : numpy.random.Generator
    config : SabreConfig
    indpb : float, optional
        Probability that each parameter is perturbed (default: the configured
        ``perturbation.indpb``); at least one parameter always is.
    """
    names = genome.parameter_names()
    n = len(names)
    if n == 0:
        return False
    pc = config.perturbation
    x = genome.get_parameters()
    lower, upper = genome.parameter_bounds()
    span = genome.parameter_ranges()
    sigma = genome.step_sizes()
    p = pc.indpb if indpb is None else indpb
    mask = rng.random(n) < p
    if not mask.any():
        mask[rng.integers(n)] = True
    tau_g = pc.tau_global if pc.tau_global is not None else 1.0 / math.sqrt(2.0 * n)
    tau_l = pc.tau_local if pc.tau_local is not None else 1.0 / math.sqrt(2.0 * math.sqrt(n))
    common = rng.standard_normal()
    own = rng.standard_normal(n)
    steps = rng.standard_normal(n)
    new_sigma = np.clip(sigma * np.exp(tau_g * common + tau_l * own), pc.sigma_min, pc.sigma_max)
    sigma = np.where(mask, new_sigma, sigma)
    x = np.where(mask, x + steps * sigma * span, x)
    genome.set_parameters(reflect_into_bounds(x, lower, upper, pc.boundary))
    genome.sigma = dict(zip(names, sigma.tolist(), strict=True))
    return True


def _clip(value: float, bounds: tuple[float, float]) -> float:
    return float(min(max(value, bounds[0]), bounds[1]))


def _editable(genome: Genome, node: Node, config: SabreConfig) -> bool:
    """A function node that structural operators may remove or retype."""
    return (node.type in ATOMIC_ARITY and node.name not in genome.declared_nodes()
            and (node.name in genome.added_nodes or not config.structure.protect_initial))


def _pick(rng: np.random.Generator, items: list):
    return items[int(rng.integers(len(items)))]


def _creates_cycle(genome: Genome, src: int, dst: int) -> bool:
    if src == dst:
        return True
    g = nx.DiGraph()
    g.add_nodes_from(n.id for n in genome.graph.nodes)
    g.add_edges_from((e.from_id, e.to_id) for e in genome.graph.edges if not e.is_self_loop)
    return nx.has_path(g, dst, src)


def mut_add_edge(genome: Genome, rng: np.random.Generator, registry: InnovationRegistry,
                 config: SabreConfig) -> bool:
    """Connect an output port to an input port that it does not feed yet.

    Sources are the output ports of all nodes but OUTPUT nodes, sinks the input
    ports of all nodes but INPUT nodes; without ``structure.allow_recurrent`` an
    edge that would close a cycle is refused. The weight is drawn from
    ``N(0, new_weight_std)``, clipped to ``weight_bounds``.
    """
    g = genome.graph
    # a sensor gene's own nodes stay a self-contained chain (remove_sensor takes it whole)
    sources = [(n.id, j) for n in g.nodes if n.type != "OUTPUT" and not is_sensor_node(n.name)
               for j in range(len(n.outputs))]
    sinks = [(n.id, i) for n in g.nodes if n.type != "INPUT" and not is_sensor_node(n.name)
             for i in range(len(n.inputs))]
    if not sources or not sinks:
        return False
    existing = {(e.from_id, e.from_output, e.to_id, e.to_input) for e in g.edges}
    sc = config.structure
    for _ in range(_ADD_EDGE_TRIES):
        src, j = _pick(rng, sources)
        dst, i = _pick(rng, sinks)
        if (src, j, dst, i) in existing:
            continue
        if not sc.allow_recurrent and _creates_cycle(genome, src, dst):
            continue
        weight = _clip(rng.normal(0.0, sc.new_weight_std), sc.weight_bounds)
        g.add_edge(src, j, dst, i, weight)
        genome.added_edges.add(edge_names(g)[-1])
        genome.sync(registry)
        return True
    return False


def mut_remove_edge(genome: Genome, rng: np.random.Generator, registry: InnovationRegistry,
                    config: SabreConfig) -> bool:
    """Remove an edge (one SABRE added, unless ``protect_initial`` is off)."""
    declared = set(genome.declared_view().names)
    protect = config.structure.protect_initial
    names = edge_names(genome.graph)
    inside = _sensor_edges(genome)
    candidates = [k for k, name in enumerate(names) if name not in declared and k not in inside
                  and (name in genome.added_edges or not protect)]
    if not candidates:
        return False
    genome.graph.remove_edge(_pick(rng, candidates))
    genome.sync(registry)
    return True


def mut_add_node(genome: Genome, rng: np.random.Generator, registry: InnovationRegistry,
                 config: SabreConfig) -> bool:
    """Split an edge ``a -> b`` (weight w) into ``a -> n`` (1) and ``n -> b`` (w).

    The new node's type is drawn from ``structure.node_types``; a PIPE keeps the
    graph's function unchanged (NEAT's add-node). Further input ports of a
    multi-input type get default 1 (so POW, MOD and ATAN2 start near identity).
    The innovation id depends on the split edge only, so the same split in two
    genomes is the same gene.
    """
    sc = config.structure
    if len(genome.added_nodes) >= sc.max_added_nodes:
        return False
    g = genome.graph
    declared = set(genome.declared_view().names)
    names = edge_names(g)
    inside = _sensor_edges(genome)
    candidates = [k for k, name in enumerate(names) if name not in declared and k not in inside]
    if not candidates:
        return False
    k = _pick(rng, candidates)
    node_type = _pick(rng, sc.node_types)
    used = {n.name for n in g.nodes}
    m = 0
    while (name := f"sabre_{registry.get(('split', names[k], m))}") in used:
        m += 1
    old = g.edges[k]
    node = g.add_node(node_type, name)
    for port in node.inputs:
        port.bias = _clip(0.0, sc.bias_bounds)
    for port in node.inputs[1:]:
        port.default = 1.0
    g.edges[k:k + 1] = [
        Edge(old.from_id, old.from_output, node.id, 0, _clip(1.0, sc.weight_bounds)),
        Edge(node.id, 0, old.to_id, old.to_input, _clip(old.weight, sc.weight_bounds),
             old.ignore_for_sort),
    ]
    new_names = edge_names(g)
    genome.added_nodes.add(name)
    genome.added_edges.update((new_names[k], new_names[k + 1]))
    genome.sync(registry)
    return True


def mut_remove_node(genome: Genome, rng: np.random.Generator, registry: InnovationRegistry,
                    config: SabreConfig) -> bool:
    """Remove a hidden function node with its edges (the inverse of a split).

    If the node had exactly one incoming edge, its source is bridged to each
    former sink with the product of the two weights (clipped).
    """
    g = genome.graph
    candidates = [n for n in g.nodes if _editable(genome, n, config)]
    if not candidates:
        return False
    node = _pick(rng, candidates)
    ins = [e for e in g.edges_into(node.id) if not e.is_self_loop]
    outs = [e for e in g.edges_from(node.id) if not e.is_self_loop]
    position = min((g.edges.index(e) for e in outs), default=len(g.edges))
    position -= sum(1 for e in g.edges[:position] if node.id in (e.from_id, e.to_id))
    g.remove_node(node.id)
    bridges = []
    if len(ins) == 1:
        src = ins[0]
        existing = {(e.from_id, e.from_output, e.to_id, e.to_input) for e in g.edges}
        for out in outs:
            key = (src.from_id, src.from_output, out.to_id, out.to_input)
            if key not in existing:
                existing.add(key)
                weight = _clip(src.weight * out.weight, config.structure.weight_bounds)
                bridges.append(Edge(*key, weight, out.ignore_for_sort))
    g.edges[position:position] = bridges
    if bridges:
        names = edge_names(g)
        # a bridge that recreates an edge of the initial graph (the one this node split) is
        # that gene again, protected as before the split
        genome.added_edges.update(name for name in names[position:position + len(bridges)]
                                  if name not in registry.initial_edges)
    genome.sync(registry)
    return True


def mut_node_type(genome: Genome, rng: np.random.Generator, registry: InnovationRegistry,
                  config: SabreConfig) -> bool:
    """Change a hidden function node's type to another allowed type of the same arity."""
    allowed = config.structure.node_types
    candidates = []
    for n in genome.graph.nodes:
        if _editable(genome, n, config):
            alternatives = [t for t in allowed
                            if t != n.type and ATOMIC_ARITY[t] == ATOMIC_ARITY[n.type]]
            if alternatives:
                candidates.append((n, alternatives))
    if not candidates:
        return False
    node, alternatives = _pick(rng, candidates)
    node.type = _pick(rng, alternatives)
    genome.touch(structure=True)
    return True


def mut_merge_type(genome: Genome, rng: np.random.Generator, registry: InnovationRegistry,
                   config: SabreConfig) -> bool:
    """Change the merge type of an input port (not one whose bias or default is declared)."""
    declared = set(genome.declared_view().names)
    protect = config.structure.protect_initial
    allowed = config.structure.merge_types
    candidates = []
    for n in genome.graph.nodes:
        if n.type == "INPUT" or (protect and n.name not in genome.added_nodes) \
                or is_sensor_node(n.name):
            continue
        for port in n.inputs:
            base_name = f"{n.name}.{port.name}"
            if f"{base_name}.bias" in declared or f"{base_name}.default" in declared:
                continue
            alternatives = [m for m in allowed if m != port.merge]
            if alternatives:
                candidates.append((port, alternatives))
    if not candidates:
        return False
    port, alternatives = _pick(rng, candidates)
    port.merge = _pick(rng, alternatives)
    genome.touch(structure=True)
    return True


def mut_add_kernel(genome: Genome, rng: np.random.Generator, registry: InnovationRegistry,
                   config: SabreConfig) -> bool:
    """Add a Gaussian kernel to a joint pattern (a no-op without kernel sites).

    The joint is drawn among those with fewer than ``structure.max_kernels``
    kernels; amplitude and widths are drawn from ``structure.kernel_amplitude``
    and ``structure.kernel_width``, the centre uniformly on the cycle, all clipped
    to the kernel's declared bounds.
    """
    from bagel.cpg import BOUNDS, add_kernel, kernel_sites, kernels_of

    g = genome.graph
    sc = config.structure
    sites = [j for j in kernel_sites(g) if len(kernels_of(g, j)) < sc.max_kernels]
    if not sites:
        return False
    joint = _pick(rng, sites)

    def draw(kind: str, lo: float, hi: float) -> float:
        b = BOUNDS[kind]
        return _clip(rng.uniform(lo, hi), (b.lower, b.upper))

    amplitude = draw("amplitude", *sc.kernel_amplitude)
    center = draw("center", 0.0, 1.0)
    width_left = draw("width_left", *sc.kernel_width)
    width_right = draw("width_right", *sc.kernel_width)
    name = add_kernel(g, joint, amplitude, center, width_left, width_right)
    _rename_kernel(g, name, joint, registry)
    genome.sync(registry)
    return True


def _rename_kernel(graph, name: str, joint: str, registry: InnovationRegistry) -> None:
    """Give a new kernel a run-wide unique name ``{joint}_k{id}``.

    The helper numbers kernels per graph, so two genomes adding a kernel to the
    same joint would both call it ``{joint}_k3``; being different genes (their
    parameters are drawn at random), they must not align in crossover.
    """
    used = {n.name for n in graph.nodes}
    while (new := f"{joint}_k{registry.fresh('kernel')}") in used:
        pass
    graph.node_by_name(name).name = new
    prefix = f"{name}."
    graph.parameters = {(new + "." + k[len(prefix):] if k.startswith(prefix) else k): v
                        for k, v in graph.parameters.items()}


def mut_remove_kernel(genome: Genome, rng: np.random.Generator, registry: InnovationRegistry,
                      config: SabreConfig) -> bool:
    """Remove a kernel from a joint that keeps at least ``max(min_kernels, 1)`` kernels."""
    from bagel.cpg import kernel_sites, kernels_of, remove_kernel

    g = genome.graph
    keep = max(config.structure.min_kernels, 1)
    fed = {gene.target_node for gene in sensor_genes(g)}  # a kernel a sensor feeds stays
    sites = [(j, ks, [k for k in ks if k not in fed]) for j in kernel_sites(g)
             if len(ks := kernels_of(g, j)) > keep]
    sites = [(j, free) for j, _, free in sites if free]
    if not sites:
        return False
    joint, kernels = _pick(rng, sites)
    remove_kernel(g, joint, _pick(rng, kernels))
    genome.sync(registry)
    return True


def _links(graph) -> list[tuple[str, str]]:
    return [(gene.observation, gene.target) for gene in sensor_genes(graph)]


def _sensor_edges(genome: Genome) -> set[int]:
    """Indices of the edges that touch a sensor gene's own nodes (other operators skip them)."""
    g = genome.graph
    own = {n.id for n in g.nodes if is_sensor_node(n.name)}
    return {k for k, e in enumerate(g.edges) if e.from_id in own or e.to_id in own}


def mut_add_sensor(genome: Genome, rng: np.random.Generator, registry: InnovationRegistry,
                   config: SabreConfig) -> bool:
    """Feed an allowed observation into an allowed port through a gain (a sensor gene).

    The pair is drawn uniformly among the ``(observation, port)`` pairs of the
    ``sensors`` section that the genome does not link yet (ports from
    :func:`sabre.sensor_genes.target_ports`); a genome keeps at most
    ``sensors.max_sensors`` genes. The observation's INPUT node is created if missing;
    the gene's parameters are declared, so the perturbation tunes them. The node names,
    and so the innovation ids, depend on the observation and the port only.
    """
    sc = config.sensors
    g = genome.graph
    if len(sensor_genes(g)) >= sc.max_sensors:
        return False
    linked = set(_links(g))
    kinds = {n.name: n.type for n in g.nodes}
    pairs = [(obs, port) for obs in sc.observations if kinds.get(obs, "INPUT") == "INPUT"
             for port in target_ports(g, sc, obs) if (obs, port) not in linked]
    if not pairs:
        return False
    observation, port = _pick(rng, pairs)
    m = 0
    link = registry.get(("sensor", observation, port, m))
    while f"sensor_{link}_gain" in kinds or f"sensor_{link}_tanh" in kinds:  # names taken
        m += 1
        link = registry.get(("sensor", observation, port, m))
    add_sensor_gene(g, observation, port, link, config, rng)
    genome.sync(registry)
    return True


def mut_remove_sensor(genome: Genome, rng: np.random.Generator, registry: InnovationRegistry,
                      config: SabreConfig) -> bool:
    """Remove a sensor gene (and its INPUT node if no other edge uses it).

    With ``structure.protect_initial`` only a gene that add_sensor made in this run (its
    link id is the registry's for its observation and port), not one of the initial graph.
    """
    genes = sensor_genes(genome.graph)
    if config.structure.protect_initial:
        genes = [gene for gene in genes if _added_in_run(gene, registry)]
    if not genes:
        return False
    remove_sensor_gene(genome.graph, _pick(rng, genes))
    genome.sync(registry)
    return True


def _added_in_run(gene, registry: InnovationRegistry) -> bool:
    m = 0
    while (link := registry.lookup(("sensor", gene.observation, gene.target, m))) is not None:
        if link == gene.link:
            return True
        m += 1
    return False
