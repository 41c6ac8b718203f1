"""The SABRE evolution loop: an ask/tell core, a run loop, checkpoints and resume.

One generation: :meth:`Sabre.ask` breeds the individuals to evaluate (the first
call builds the initial population), an :class:`~bolero_core.evaluation.Evaluator`
maps them to fitness records, :meth:`Sabre.tell` assigns the fitness, speciates,
updates the statistics, logbook and hall of fame, calls the per-generation
callback and writes the checkpoint. Fitness is minimised.

All randomness of the variation comes from one ``numpy.random.Generator``; each
evaluation's seed is derived from the run seed, the generation and the position
of the individual (:func:`evaluation_seed`), so results do not depend on the
evaluation back-end or its number of workers.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from deap import base, tools

from .checkpoint import read_checkpoint, write_checkpoint
from .config import SabreConfig, config_from_dict, load_config
from .errors import SabreError
from .genome import Genome, genome_graph, same_individual
from .innovation import InnovationRegistry
from .selection import sel_tournament, sort_by_fitness
from .speciation import (
    adapt_threshold,
    allocate_offspring,
    remove_stagnant,
    shared_scores,
    speciate,
    update_stagnation,
)
from .variation import cx_innovation, init_individual, mutate

__all__ = ["Sabre", "GenerationReport", "evaluation_seed", "make_toolbox", "make_statistics"]

_SEED_DOMAIN_EVALUATION = 1


def evaluation_seed(seed: int, generation: int, index: int) -> int:
    """Seed of one evaluation: a function of run seed, generation and individual only.

    Parameters
    ----------
    seed : int
        The run seed.
    generation : int
        Generation of the individual (0 is the initial population).
    index : int
        Position of the individual in its generation.

    Returns
    -------
    seed : int
        In [0, 2**32).
    """
    ss = np.random.SeedSequence(entropy=seed,
                                spawn_key=(_SEED_DOMAIN_EVALUATION, generation, index))
    return int(ss.generate_state(1, dtype=np.uint32)[0])


@dataclass
class GenerationReport:
    """What the per-generation callback receives.

    Attributes
    ----------
    generation : int
        Index of the generation just evaluated (0 is the initial population).
    evaluations : int
        Evaluations so far, in total.
    best_fitness : float
        Lowest fitness found so far (hall of fame).
    median_fitness : float
        Median fitness of this generation.
    best_metrics : dict of str to float
        Metrics of the best individual so far.
    n_species : int
        Species after this generation's speciation.
    threshold : float
        Compatibility threshold for the next generation.
    """

    generation: int
    evaluations: int
    best_fitness: float
    median_fitness: float
    best_metrics: dict[str, float] = field(default_factory=dict)
    n_species: int = 0
    threshold: float = 0.0


def _fitness_value(ind: Genome) -> float:
    return ind.fitness.values[0]


def make_statistics() -> tools.Statistics:
    """DEAP statistics of a generation's fitness values."""
    stats = tools.Statistics(key=_fitness_value)
    stats.register("min", np.min)
    stats.register("median", np.median)
    stats.register("mean", np.mean)
    stats.register("max", np.max)
    return stats


def make_toolbox(config: SabreConfig, registry: InnovationRegistry) -> base.Toolbox:
    """A per-run DEAP toolbox with SABRE's operators bound to this run's config.

    Registered: ``init_individual(template, rng, first)``, ``mutate(genome, rng,
    force)``, ``mate(a, b, rng)``, ``select(individuals, k, rng)`` and ``clone``.
    Nothing is written into DEAP's global ``creator``.
    """
    tb = base.Toolbox()
    tb.register("clone", Genome.copy)
    tb.register("init_individual", init_individual, config=config)
    tb.register("mutate", mutate, registry=registry, config=config)
    tb.register("mate", cx_innovation, recombination=config.recombination)
    tb.register("select", sel_tournament, tournsize=config.selection.tournament_size)
    return tb


class Sabre:
    """SABRE: evolves the structure and the parameters of a BAGEL graph.

    Parameters
    ----------
    config : SabreConfig, dict or path
        Settings; a dict is checked as ``sabre.yml`` would be, a path is loaded.
    initial_graph : bagel.Graph, optional
        Graph to start from; defaults to ``config.initial_graph``.
    evaluator : Evaluator, optional
        Default back-end for :meth:`run`.
    callback : callable, optional
        ``callback(report: GenerationReport)`` after every generation.
    candidate : callable, optional
        Turns a genome into what the evaluator's task receives; default: its
        ``bagel.Graph`` (a plain, picklable graph).

    Attributes
    ----------
    population : list of Genome
        The last evaluated generation.
    species : list of Species
    hall_of_fame : deap.tools.HallOfFame
    logbook : deap.tools.Logbook
        One record per generation: gen, nevals, evals, species, threshold, min,
        median, mean, max, nodes, edges.
    generation : int
        Number of completed generations.
    evaluations : int
        Number of evaluations so far.
    evaluations_to_target : int or None
        Evaluations spent until ``config.target_fitness`` was first reached.
    """

    def __init__(self, config: SabreConfig | dict | str | Path, initial_graph: Any = None, *,
                 evaluator: Any = None, callback: Callable[[GenerationReport], None] | None = None,
                 candidate: Callable[[Genome], Any] | None = None) -> None:
        if isinstance(config, str | Path):
            config = load_config(config)
        elif isinstance(config, dict):
            config = config_from_dict(config)
        self.config = config
        if initial_graph is None:
            from .graphs import load_initial_graph

            initial_graph = load_initial_graph(config)
        self.registry = InnovationRegistry()
        self.template = Genome.from_graph(initial_graph, self.registry, config)
        self.rng = np.random.default_rng(np.random.SeedSequence(config.seed))
        self.population: list[Genome] = []
        self.pending: list[Genome] | None = None
        self.species: list = []
        self.threshold = config.speciation.threshold
        self.next_species_key = 0
        self.generation = 0
        self.evaluations = 0
        self.next_uid = 0
        self.evaluations_to_target: int | None = None
        self.logbook = tools.Logbook()
        self.logbook.header = ["gen", "nevals", "evals", "species", "threshold", "min",
                               "median", "mean", "max", "nodes", "edges"]
        self.hall_of_fame = tools.HallOfFame(config.hall_of_fame_size, similar=same_individual)
        self._attach(evaluator, callback, candidate)

    def _attach(self, evaluator: Any, callback: Any, candidate: Any) -> None:
        self.evaluator = evaluator
        self.callback = callback
        self.candidate = candidate or genome_graph
        self.toolbox = make_toolbox(self.config, self.registry)
        self.statistics = make_statistics()

    # --- ask / tell ------------------------------------------------------------------------

    def ask(self) -> list[Genome]:
        """Individuals of the next generation that need an evaluation.

        Calling ``ask`` again before :meth:`tell` returns the same individuals.
        """
        if self.pending is None:
            if self.generation == 0:
                self.pending = self._initial_population()
            else:
                self.pending = self._reproduce()
        return [g for g in self.pending if not g.fitness.valid]

    def pending_seeds(self) -> list[int]:
        """Evaluation seeds of the individuals :meth:`ask` returned, in the same order."""
        if self.pending is None:
            raise SabreError("call ask() before pending_seeds()")
        return [evaluation_seed(self.config.seed, self.generation, i)
                for i, g in enumerate(self.pending) if not g.fitness.valid]

    def tell(self, results: Sequence[Any]) -> None:
        """Report the evaluation results of the individuals :meth:`ask` returned.

        Parameters
        ----------
        results : sequence of EvaluationResult
            One per individual, in order (fitness minimised, metrics, failed, error).
        """
        if self.pending is None:
            raise SabreError("tell() without a preceding ask()")
        todo = [g for g in self.pending if not g.fitness.valid]
        if len(results) != len(todo):
            raise SabreError(f"expected {len(todo)} results, got {len(results)}")
        target = self.config.target_fitness
        for i, (genome, result) in enumerate(zip(todo, results, strict=True)):
            genome.fitness.values = (float(result.fitness),)
            genome.metrics = dict(result.metrics)
            genome.failed = bool(result.failed)
            if (target is not None and self.evaluations_to_target is None
                    and result.fitness <= target):
                self.evaluations_to_target = self.evaluations + i + 1
        self.evaluations += len(todo)
        self.population, self.pending = self.pending, None
        self._end_generation(len(todo))

    def stop(self) -> str | None:
        """Why the run is over, or ``None`` while it continues."""
        cfg = self.config
        if self.pending is not None:
            return None
        if cfg.target_fitness is not None and self.best is not None \
                and self.best.fitness.values[0] <= cfg.target_fitness:
            return f"target fitness {cfg.target_fitness} reached"
        if cfg.max_evaluations is not None and self.evaluations >= cfg.max_evaluations:
            return f"max_evaluations {cfg.max_evaluations} reached"
        if cfg.max_generations is not None and self.generation >= cfg.max_generations:
            return f"max_generations {cfg.max_generations} reached"
        return None

    @property
    def best(self) -> Genome | None:
        """The best individual found so far (a copy kept in the hall of fame)."""
        return self.hall_of_fame[0] if len(self.hall_of_fame) else None

    # --- run loop --------------------------------------------------------------------------

    def run(self, evaluator: Any = None, resume: str | Path | None = None) -> Genome:
        """Evolve until :meth:`stop` gives a reason; return the best genome.

        Parameters
        ----------
        evaluator : Evaluator, optional
            Back-end (default: the one given to the constructor).
        resume : str or Path, optional
            Checkpoint to continue from (its state replaces this object's).
        """
        if resume is not None:
            self.load_state_dict(read_checkpoint(resume))
        evaluator = evaluator or self.evaluator
        if evaluator is None:
            raise SabreError("run() needs an evaluator")
        while self.stop() is None:
            todo = self.ask()
            seeds = self.pending_seeds()
            results = evaluator.map([self.candidate(g) for g in todo], seeds)
            self.tell(results)
        return self.best

    # --- generations -----------------------------------------------------------------------

    def _new_uid(self) -> int:
        self.next_uid += 1
        return self.next_uid - 1

    def _initial_population(self) -> list[Genome]:
        pop = []
        for i in range(self.config.population_size):
            g = self.toolbox.init_individual(self.template, self.rng, first=(i == 0))
            g.uid = self._new_uid()
            pop.append(g)
        return pop

    def _reproduce(self) -> list[Genome]:
        cfg = self.config
        sel = cfg.selection
        counts = allocate_offspring(shared_scores(self.species), cfg.population_size,
                                    sel.min_species_size)
        offspring: list[Genome] = []
        for sp, n in zip(self.species, counts, strict=True):
            members = sort_by_fitness(sp.members)
            # a species with several slots always gets at least one new child
            n_elite = min(sel.elitism, len(members), n - 1 if n > 1 else 0)
            for elite in members[:n_elite]:
                if sel.reevaluate_elites:
                    elite = elite.copy()
                    del elite.fitness.values
                offspring.append(elite)
            pool = members[:max(1, math.ceil(sel.survival_threshold * len(members)),
                                min(2, len(members)))]
            for _ in range(n - n_elite):
                crossed = False
                if len(pool) > 1 and self.rng.random() < cfg.operators.crossover:
                    p1, p2 = self.toolbox.select(pool, 2, rng=self.rng)
                    child = self.toolbox.mate(p1, p2, self.rng)
                    crossed = True
                else:
                    (p1,) = self.toolbox.select(pool, 1, rng=self.rng)
                    child = self.toolbox.clone(p1)
                self.toolbox.mutate(child, self.rng, force=not crossed)
                del child.fitness.values
                child.uid = self._new_uid()
                child.born = self.generation
                offspring.append(child)
        return offspring

    def _end_generation(self, nevals: int) -> None:
        cfg = self.config
        gen = self.generation
        self.species, self.next_species_key = speciate(
            self.population, self.species, self.threshold, cfg.speciation, gen,
            self.next_species_key)
        update_stagnation(self.species, gen)
        self.species = remove_stagnant(self.species, gen, cfg.speciation)
        self.threshold = adapt_threshold(self.threshold, len(self.species), cfg.speciation)
        self.hall_of_fame.update(self.population)
        record = self.statistics.compile(self.population)
        record["nodes"] = float(np.mean([g.n_nodes for g in self.population]))
        record["edges"] = float(np.mean([g.n_edges for g in self.population]))
        self.logbook.record(gen=gen, nevals=nevals, evals=self.evaluations,
                            species=len(self.species), threshold=self.threshold, **record)
        self.generation += 1
        if cfg.checkpoint.path is not None and self.generation % cfg.checkpoint.every == 0:
            self.save_checkpoint(cfg.checkpoint.path)
        if self.callback is not None:
            best = self.best
            self.callback(GenerationReport(
                generation=gen, evaluations=self.evaluations,
                best_fitness=best.fitness.values[0], median_fitness=float(record["median"]),
                best_metrics=dict(best.metrics), n_species=len(self.species),
                threshold=self.threshold))

    # --- checkpoints -----------------------------------------------------------------------

    _STATE_KEYS = ("config", "registry", "template", "population", "pending", "species",
                   "threshold", "next_species_key", "generation", "evaluations", "next_uid",
                   "evaluations_to_target", "logbook", "hall_of_fame")

    def state_dict(self) -> dict[str, Any]:
        """Everything needed to continue the run exactly (RNG state included)."""
        state = {k: getattr(self, k) for k in self._STATE_KEYS}
        state["rng_state"] = self.rng.bit_generator.state
        state["rng_class"] = type(self.rng.bit_generator).__name__
        return state

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Replace this run's state by ``state`` (from :meth:`state_dict`)."""
        for k in self._STATE_KEYS:
            setattr(self, k, state[k])
        bitgen = getattr(np.random, state["rng_class"])()
        bitgen.state = state["rng_state"]
        self.rng = np.random.Generator(bitgen)
        self._attach(self.evaluator, self.callback, self.candidate)

    def save_checkpoint(self, path: str | Path) -> Path:
        """Write the run state to ``path`` atomically (pickle protocol 5)."""
        return write_checkpoint(path, self.state_dict())

    @classmethod
    def from_checkpoint(cls, path: str | Path, *, evaluator: Any = None,
                        callback: Callable[[GenerationReport], None] | None = None,
                        candidate: Callable[[Genome], Any] | None = None) -> Sabre:
        """Restore a run from a checkpoint; :meth:`run` then continues it."""
        state = read_checkpoint(path)
        self = cls.__new__(cls)
        self.evaluator, self.callback, self.candidate = evaluator, callback, candidate
        self.load_state_dict(state)
        self._attach(evaluator, callback, candidate)
        return self
