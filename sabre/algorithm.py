"""The SABRE evolution loop: an ask/tell core, a run loop, checkpoints and resume.

One generation: :meth:`Sabre.ask` breeds the individuals to evaluate (the first
call builds the initial population), an :class:`~bolero_core.evaluation.Evaluator`
maps them to fitness records, :meth:`Sabre.tell` assigns the fitness, speciates,
updates the statistics, logbook and hall of fame, calls the per-generation
hooks (records, checkpoints, progress: :mod:`sabre.hooks`). :meth:`Sabre.run` is
the one generation loop; an application joins it through hooks instead of driving
``ask``/``tell`` itself. :meth:`Sabre.stop` says why a run is over, as a dict of
criteria (pycma style). Fitness is minimised.

All randomness of the variation comes from one ``numpy.random.Generator``; each
evaluation's seed is derived from the run seed, the generation and the position
of the individual (:func:`evaluation_seed`), so results do not depend on the
evaluation back-end or its number of workers.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from deap import base, tools

from bolero_core.parallel.common import LazyBatch

from .checkpoint import read_checkpoint, write_checkpoint
from .config import SabreConfig, config_from_dict, load_config
from .errors import SabreError
from .genome import Genome, edge_names, genome_graph, same_individual
from .hooks import CallbackHook, CheckpointWriter, GenerationReport, RunHook
from .innovation import InnovationRegistry
from .niches import NicheSearch
from .seeds import evaluation_seed, generation_seed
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

__all__ = ["Sabre", "GenerationReport", "evaluation_seed", "generation_seed", "make_toolbox", "make_statistics"]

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
    hooks : sequence of RunHook, optional
        Told about every generation and asked before each one whether to stop
        (:mod:`sabre.hooks`), in order, before ``callback``.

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
    hooks : list of RunHook
    last_report : GenerationReport or None
        The report of the last generation of this session.
    stop_reasons : dict
        What ended the last :meth:`run` (see :meth:`stop`).
    checkpoint_extra : dict
        The application data of the checkpoint this run was restored from.
    """

    def __init__(self, config: SabreConfig | dict | str | Path, initial_graph: Any = None, *,
                 evaluator: Any = None, callback: Callable[[GenerationReport], None] | None = None,
                 candidate: Callable[[Genome], Any] | None = None,
                 hooks: Sequence[RunHook] = ()) -> None:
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
        # search: cma_niches replaces reproduction and speciation (sabre.niches)
        self.niches = NicheSearch() if config.search == "cma_niches" else None
        self.checkpoint_extra: dict[str, Any] = {}
        self._attach(evaluator, callback, candidate, hooks)

    def _attach(self, evaluator: Any, callback: Any, candidate: Any,
                hooks: Sequence[RunHook] = ()) -> None:
        self.evaluator = evaluator
        self.callback = callback
        self.candidate = candidate or genome_graph
        self.hooks = list(hooks)
        self.registry.mark_initial(edge_names(self.template.graph))
        self.toolbox = make_toolbox(self.config, self.registry)
        self.statistics = make_statistics()
        self.last_report: GenerationReport | None = None
        self.stop_reasons: dict[str, Any] = {}
        self._run_hooks: list[RunHook] = []
        self._session_start: float | None = None
        self._session_evaluations = 0
        self._asked_at = math.nan

    def _active_hooks(self) -> list[RunHook]:
        """Hooks in calling order: the object's, the running :meth:`run`'s, then the
        configured checkpoint and the callback."""
        active = [*self.hooks, *self._run_hooks]
        path = self.config.checkpoint.path
        if path is not None:
            active.append(CheckpointWriter(path, self.config.checkpoint.every))
        if self.callback is not None:
            active.append(CallbackHook(self.callback))
        return active

    # --- ask / tell ------------------------------------------------------------------------

    def ask(self) -> list[Genome]:
        """Individuals of the next generation that need an evaluation.

        Calling ``ask`` again before :meth:`tell` returns the same individuals.
        """
        if self.pending is None:
            now = time.monotonic()
            if self._session_start is None:
                self._session_start = now
            self._asked_at = now
            if self.niches is not None:
                self.pending = self.niches.ask(self)
            elif self.generation == 0:
                self.pending = self._initial_population()
            else:
                self.pending = self._reproduce()
        return [g for g in self.pending if not g.fitness.valid]

    def pending_seeds(self) -> list[int]:
        """Evaluation seeds of the individuals :meth:`ask` returned, in the same order."""
        if self.pending is None:
            raise SabreError("call ask() before pending_seeds()")
        if self.niches is not None:  # common random numbers, and the validation draws
            return [s for g, s in zip(self.pending, self.niches.seeds(self), strict=True)
                    if not g.fitness.valid]
        if self.config.evaluation.noisy:  # common random numbers
            shared = generation_seed(self.config.seed, self.generation)
            return [shared for g in self.pending if not g.fitness.valid]
        return [evaluation_seed(self.config.seed, self.generation, i)
                for i, g in enumerate(self.pending) if not g.fitness.valid]

    def tell(self, results: Sequence[Any]) -> None:
        """Report the evaluation results of the individuals :meth:`ask` returned.

        Ends the generation: speciation, statistics, logbook, hall of fame, then the
        hooks and the callback get the :class:`GenerationReport`.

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
        self._session_evaluations += len(todo)
        self.population, self.pending = self.pending, None
        self._end_generation(todo, list(results))

    def stop(self) -> dict[str, Any]:
        """Why the run is over: criterion -> value, empty while it continues (pycma style).

        SABRE's own criteria come first (``target_fitness``, ``max_evaluations``,
        ``max_generations``, ``max_stagnant_generations``), then the reasons of the
        hooks (:meth:`RunHook.should_stop`). Empty in the middle of a generation
        (between :meth:`ask` and :meth:`tell`). :func:`sabre.hooks.stop_message`
        words them.
        """
        if self.pending is not None:
            return {}
        cfg = self.config
        reasons: dict[str, Any] = {}
        if cfg.target_fitness is not None and self.best is not None \
                and self.best.fitness.values[0] <= cfg.target_fitness:
            reasons["target_fitness"] = cfg.target_fitness
        if cfg.max_evaluations is not None and self.evaluations >= cfg.max_evaluations:
            reasons["max_evaluations"] = cfg.max_evaluations
        if cfg.max_generations is not None and self.generation >= cfg.max_generations:
            reasons["max_generations"] = cfg.max_generations
        limit = getattr(cfg, "max_stagnant_generations", None)
        if limit is not None and self.stagnant_generations() >= limit:
            reasons["max_stagnant_generations"] = limit
        for hook in self._active_hooks():
            reasons.update(hook.should_stop(self))
        return reasons

    def stagnant_generations(self) -> int:
        """Completed generations since the best fitness last became lower (0 before any)."""
        best, last = math.inf, 0
        for i, record in enumerate(self.logbook):
            if record["min"] < best:
                best, last = record["min"], i
        return len(self.logbook) - 1 - last if len(self.logbook) else 0

    @property
    def best(self) -> Genome | None:
        """The best individual found so far (a copy kept in the hall of fame)."""
        return self.hall_of_fame[0] if len(self.hall_of_fame) else None

    # --- run loop --------------------------------------------------------------------------

    def run(self, evaluator: Any = None, resume: str | Path | None = None, *,
            hooks: Sequence[RunHook] = ()) -> Genome:
        """Evolve until :meth:`stop` gives a reason; return the best genome.

        This is SABRE's one generation loop: ``ask``, evaluate, ``tell`` (which calls
        the hooks), until a criterion of SABRE's or of a hook holds. The reasons are
        kept in :attr:`stop_reasons`.

        Parameters
        ----------
        evaluator : Evaluator, optional
            Back-end (default: the one given to the constructor).
        resume : str or Path, optional
            Checkpoint to continue from (its state replaces this object's).
        hooks : sequence of RunHook, optional
            Active during this call only, after the object's own hooks.
        """
        if resume is not None:
            self.load_state_dict(self._read(resume))
        evaluator = evaluator or self.evaluator
        if evaluator is None:
            raise SabreError("run() needs an evaluator")
        self._run_hooks = list(hooks)
        self._session_start, self._session_evaluations = time.monotonic(), 0
        try:
            while not (reasons := self.stop()):
                todo = self.ask()
                seeds = self.pending_seeds()
                # made as the evaluator needs them (a pool sends the first chunks sooner)
                results = evaluator.map(LazyBatch(todo, self.candidate), seeds)
                self.tell(results)
            self.stop_reasons = reasons
        finally:
            self._run_hooks = []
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

    def _end_generation(self, evaluated: list[Genome], results: list[Any]) -> None:
        cfg = self.config
        gen = self.generation
        if self.niches is not None:
            # the best is the incumbent niche mean, scored on the validation draws
            incumbent = self.niches.tell(self, self.population)
            self.hall_of_fame.clear()
            self.hall_of_fame.update([incumbent])
        else:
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
        self.logbook.record(gen=gen, nevals=len(evaluated), evals=self.evaluations,
                            species=len(self.species), threshold=self.threshold, **record)
        self.generation += 1
        self.last_report = report = self._report(gen, float(record["median"]), evaluated,
                                                 results)
        for hook in self._active_hooks():
            hook.on_generation(self, report)

    def _report(self, gen: int, median: float, evaluated: list[Genome],
                results: list[Any]) -> GenerationReport:
        cfg = self.config
        best = self.best
        now = time.monotonic()
        generation_time = now - self._asked_at
        elapsed = now - self._session_start if self._session_start is not None else math.nan
        rate = self._session_evaluations / elapsed if elapsed > 0 else math.nan
        left = []
        if cfg.max_evaluations is not None and rate > 0:
            left.append(max(0, cfg.max_evaluations - self.evaluations) / rate)
        if cfg.max_generations is not None and math.isfinite(generation_time):
            left.append(max(0, cfg.max_generations - self.generation) * generation_time)
        return GenerationReport(
            generation=gen, evaluations=self.evaluations,
            best_fitness=best.fitness.values[0], median_fitness=median,
            best_metrics=dict(best.metrics), n_species=len(self.species),
            threshold=self.threshold, max_evaluations=cfg.max_evaluations,
            max_generations=cfg.max_generations, evaluated=evaluated, results=results,
            generation_time=generation_time, elapsed=elapsed,
            session_evaluations=self._session_evaluations,
            time_left=min(left) if left else None)

    # --- checkpoints -----------------------------------------------------------------------

    _STATE_KEYS = ("config", "registry", "template", "population", "pending", "species",
                   "threshold", "next_species_key", "generation", "evaluations", "next_uid",
                   "evaluations_to_target", "logbook", "hall_of_fame", "niches")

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
        self._attach(self.evaluator, self.callback, self.candidate, self.hooks)

    def save_checkpoint(self, path: str | Path, extra: Mapping[str, Any] | None = None) -> Path:
        """Write the run state to ``path`` atomically (JSON and BAGEL YAML in a ZIP archive).

        Parameters
        ----------
        path : str or Path
            The checkpoint file (see :mod:`sabre.checkpoint`).
        extra : mapping, optional
            JSON data of the application, given back as :attr:`checkpoint_extra` by
            :meth:`from_checkpoint`.
        """
        from .state import encode_state

        data, texts = encode_state(self.state_dict(), extra)
        return write_checkpoint(path, data, texts)

    def _read(self, path: str | Path) -> dict[str, Any]:
        from .state import decode_state

        data, texts = read_checkpoint(path)
        state, self.checkpoint_extra = decode_state(data, texts, str(path))
        return state

    @classmethod
    def from_checkpoint(cls, path: str | Path, *, evaluator: Any = None,
                        callback: Callable[[GenerationReport], None] | None = None,
                        candidate: Callable[[Genome], Any] | None = None,
                        hooks: Sequence[RunHook] = ()) -> Sabre:
        """Restore a run from a checkpoint; :meth:`run` then continues it.

        Loading never executes code. A damaged file or one whose content does not fit
        raises :class:`~sabre.errors.CheckpointError` naming the file and the key.
        """
        self = cls.__new__(cls)
        self.evaluator, self.callback, self.candidate = evaluator, callback, candidate
        self.hooks = list(hooks)
        self.load_state_dict(self._read(path))
        return self
