"""Noise-aware SABRE search: CMA-ES inside niches of one structure each (``search: cma_niches``).

The elitist genetic search (``search: ga``) keeps the luckiest individual of a chaotic,
noisy fitness. This search instead adapts the parameters of each structure with CMA-ES
(pycma's :class:`cma.CMAEvolutionStrategy`, separable by default), which is
ranking-based and non-elitist: its mean moves by a weighted average of the better half
of its samples, which filters the noise.

- **Niches.** A niche is one structure (a genome) and a CMA-ES on its parameters, each
  scaled to [0, 1] by its bounds (an infinite bound: a box of ``unbounded_range``
  around the start value). The first niche starts at the initial graph with step
  ``perturbation.sigma_init``.
- **Budget.** Every niche draws ``niches.popsize`` samples per generation (default
  ``population_size // max_niches``; one niche of ``population_size`` in fixed-structure
  mode). With ``niches.trial_popsize`` set, a niche on trial (a new structure) draws that
  many and the best niche the rest of ``population_size``; a trial niche that wins its
  competition is *promoted*: refounded from its mean with its adapted steps and its
  validation record, at the best niche's sample count. Every sample of a generation gets
  the generation's seed (common random numbers: the same K episodes for all of them).
- **Validation, and the best.** Each generation also evaluates every niche's distribution
  mean on the run's *validation* seed (:func:`validation_seed`), the same draws throughout
  the run. A niche's score is the mean validation fitness of its last
  ``trial_generations`` means. The run's best (the hall of fame's only entry) is the
  current mean of the niche with the best score, with that score as its fitness: never the
  luckiest sample, and not the luckiest of many validated means either (with a chaotic
  fitness the minimum over generations on fixed draws is biased as much as a single
  lucky sample).
- **Structure.** While there are fewer than ``max_niches`` niches, a new niche is
  founded from the mean of the best niche by one structural mutation (an operator
  drawn in proportion to its rate in ``operators``). It inherits the parent's adapted
  step size and per-parameter deviations (new parameters take the step size).
- **Competition.** Once a niche has run ``trial_generations`` generations, it is
  compared with the best such niche on the mean validation fitness over the
  generations both ran (of the last ``trial_generations``); the worse is dropped, and
  its budget goes to the next new niche.

Determinism and checkpoints: each niche samples from its own generator, seeded from the
run seed and its key, through pycma's ``randn`` option (numpy's global state is never
used), so a niche's strategy is a function of its start and the fitness values it was
told. The checkpoint stores exactly that (JSON); :meth:`Niche.strategy` rebuilds the
pycma object by replaying the told values, so a resumed run continues bit for bit.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .genome import Genome
from .seeds import generation_seed, niche_seed, validation_seed
from .speciation import Species
from .variation import SENSOR_OPERATORS, STRUCTURAL_OPERATORS

__all__ = ["Niche", "NicheSearch", "validation_seed", "niche_seed", "found_structure"]

#: Tries of structural operators before a new niche is given up for this generation.
_MAX_TRIES = 20


class _Randn:
    """pycma's ``randn(*shape)`` from a niche's own generator."""

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def __call__(self, *shape: int) -> np.ndarray:
        return self.rng.standard_normal(shape)


def _scaling(genome: Genome) -> tuple[np.ndarray, np.ndarray]:
    """Lower bounds and spans that map the genome's parameters to [0, 1]."""
    lower, upper = genome.parameter_bounds()
    span = genome.parameter_ranges()
    finite = np.isfinite(lower) & np.isfinite(upper)
    start = genome.get_parameters()
    return np.where(finite, lower, start - span / 2), span


@dataclass(eq=False)  # niches are compared by identity
class Niche:
    """One structure and the CMA-ES adapting its parameters.

    Attributes
    ----------
    key : int
        Id, in order of founding.
    template : Genome
        The structure; its parameters are the strategy's start mean.
    created : int
        Generation of the first samples.
    parent : int or None
        Key of the niche it was founded from.
    seed : int
        Seed of its sampling generator.
    sigma0 : float
        Initial step size, fraction of each parameter's range.
    stds : list of float or None
        Initial per-parameter multipliers of ``sigma0`` (None: all 1).
    popsize : int
        Samples per generation.
    active : bool
        Active CMA-ES (pycma's ``CMA_active``: also a negative update from the worst
        samples).
    tells : list of list of float
        The fitness values told, one list per generation, in sampling order.
    validation : dict
        Generation -> validation fitness of the mean the generation sampled around.
    asked : bool
        True between a generation's sampling and its fitness values.
    """

    key: int
    template: Genome
    created: int
    parent: int | None
    seed: int
    sigma0: float
    stds: list[float] | None
    popsize: int
    active: bool = True
    tells: list[list[float]] = field(default_factory=list)
    validation: dict[int, float] = field(default_factory=dict)
    asked: bool = False
    _es: Any = field(default=None, repr=False, compare=False)
    _asked_x: Any = field(default=None, repr=False, compare=False)

    def strategy(self, diagonal: bool) -> Any:
        """The pycma strategy, rebuilt by replaying :attr:`tells` when needed."""
        if self._es is None:
            import cma

            lower, span = _scaling(self.template)
            x0 = np.clip((self.template.get_parameters() - lower) / span, 0.0, 1.0)
            opts = {"popsize": self.popsize, "randn": _Randn(np.random.default_rng(self.seed)),
                    "seed": np.nan, "verbose": -9, "verb_log": 0, "verb_disp": 0,
                    "bounds": [0.0, 1.0], "CMA_diagonal": bool(diagonal),
                    "CMA_active": bool(self.active),
                    "maxiter": np.inf, "tolconditioncov": np.inf}
            if self.stds is not None:
                opts["CMA_stds"] = list(self.stds)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                es = cma.CMAEvolutionStrategy(x0.tolist(), float(self.sigma0), opts)
                for values in self.tells:
                    es.tell(es.ask(), list(values))
                self._asked_x = es.ask() if self.asked else None
            self._es = es
        return self._es

    def mean_genome(self, diagonal: bool) -> Genome:
        """A copy of the template with the distribution mean as its parameters."""
        return self._genome(np.asarray(self.strategy(diagonal).result.xfavorite, dtype=float))

    def _genome(self, x: np.ndarray) -> Genome:
        lower, span = _scaling(self.template)
        g = self.template.copy()
        lo, hi = g.parameter_bounds()
        g.set_parameters(np.clip(lower + np.clip(x, 0.0, 1.0) * span, lo, hi))
        del g.fitness.values
        g.metrics, g.failed = {}, False
        return g

    def ask(self, diagonal: bool) -> list[Genome]:
        """The generation's samples as genomes (the strategy keeps them for :meth:`tell`)."""
        es = self.strategy(diagonal)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            self._asked_x = es.ask()
        self.asked = True
        return [self._genome(np.asarray(x, dtype=float)) for x in self._asked_x]

    def tell(self, fitness: Sequence[float], diagonal: bool) -> None:
        """Update the strategy with the fitness of the samples :meth:`ask` gave."""
        es = self.strategy(diagonal)
        values = [float(f) for f in fitness]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            es.tell(self._asked_x, values)
        self.tells.append(values)
        self.asked, self._asked_x = False, None

    def step_stds(self, diagonal: bool) -> dict[str, float]:
        """Adapted standard deviation of each parameter, fraction of its range, by name."""
        es = self.strategy(diagonal)
        return dict(zip(self.template.parameter_names(), np.asarray(es.stds, float).tolist(),
                        strict=True))

    def sigma(self, diagonal: bool) -> float:
        """Current overall step size."""
        return float(self.strategy(diagonal).sigma)

    def score(self, generations: Sequence[int]) -> float:
        """Mean validation fitness over ``generations`` (inf if it ran none of them)."""
        values = [self.validation[g] for g in generations if g in self.validation]
        return float(np.mean(values)) if values else math.inf


def found_structure(parent: Genome, rng: np.random.Generator, registry: Any,
                    config: Any) -> tuple[Genome, str] | None:
    """One structural mutation of ``parent`` (a copy): the operator and the genome.

    Operators, the sensor-gene ones included, are tried in an order drawn in
    proportion to their rates in ``config.operators`` (rate 0: never) until one changes
    the genome; None if none did within a few tries.
    """
    ops = [(k, op) for k, op in {**STRUCTURAL_OPERATORS, **SENSOR_OPERATORS}.items()
           if getattr(config.operators, k, 0.0) > 0]
    if not ops:
        return None
    rates = np.array([getattr(config.operators, k) for k, _ in ops], dtype=float)
    for _ in range(_MAX_TRIES):
        k = int(rng.choice(len(ops), p=rates / rates.sum()))
        child = parent.copy()
        if ops[k][1](child, rng, registry, config):
            return child, ops[k][0]
    return None


class NicheSearch:
    """The ``cma_niches`` search of one SABRE run: its niches and the pending plan.

    :class:`sabre.Sabre` calls :meth:`ask` and :meth:`tell` in place of its genetic
    reproduction and speciation when ``config.search`` is ``cma_niches``.
    """

    def __init__(self, niches: list[Niche] | None = None, next_key: int = 0,
                 roles: list[tuple[int, str]] | None = None) -> None:
        self.niches = list(niches or [])
        self.next_key = next_key
        self.roles = roles

    # --- configuration ----------------------------------------------------------------------

    @staticmethod
    def popsize(config: Any) -> int:
        """Samples per generation of the first (and the best) niche."""
        n = config.niches
        if config.fixed_structure:
            return n.popsize or config.population_size
        if n.trial_popsize is not None:
            return config.population_size - n.trial_popsize * (n.max_niches - 1)
        return n.popsize or max(2, config.population_size // n.max_niches)

    @classmethod
    def trial_popsize(cls, config: Any) -> int:
        """Samples per generation of a niche founded by a structural mutation."""
        return config.niches.trial_popsize or cls.popsize(config)

    @staticmethod
    def max_niches(config: Any) -> int:
        return 1 if config.fixed_structure else config.niches.max_niches

    # --- generations ------------------------------------------------------------------------

    def _found(self, sabre: Any, template: Genome, parent: Niche | None,
               popsize: int | None = None) -> Niche:
        cfg = sabre.config
        stds = None
        sigma0 = cfg.perturbation.sigma_init
        if parent is not None:
            diagonal = cfg.niches.diagonal
            sigma0 = parent.sigma(diagonal)
            inherited = parent.step_stds(diagonal)
            # a parameter the mutation added starts at its own step: a new sensor gain that
            # moved only as far as the tuned parameters do could not find its sign
            fresh = cfg.niches.new_parameter_sigma
            fresh = sigma0 if fresh is None else fresh
            stds = [inherited.get(n, fresh) / sigma0 for n in template.parameter_names()]
        template = template.copy()
        if template.fitness.valid:
            del template.fitness.values
        niche = Niche(self.next_key, template, sabre.generation,
                      None if parent is None else parent.key,
                      niche_seed(cfg.seed, self.next_key), float(sigma0), stds,
                      popsize or (self.popsize(cfg) if parent is None
                                  else self.trial_popsize(cfg)), cfg.niches.active)
        self.next_key += 1
        self.niches.append(niche)
        return niche

    def best_niche(self, window: int) -> Niche:
        """The niche whose means did best on validation over its last ``window`` generations.

        Niches that have run fewer generations are only considered when none has run
        ``window`` (one lucky validation of a young niche does not make it the best).
        """
        def key(n: Niche) -> tuple[float, int]:
            return (n.score(sorted(n.validation)[-window:]), n.key)

        ready = [n for n in self.niches if len(n.validation) >= window]
        return min(ready or self.niches, key=key)

    def ask(self, sabre: Any) -> list[Genome]:
        """Found niches as needed, then every niche's samples and its mean to validate."""
        cfg = sabre.config
        diagonal = cfg.niches.diagonal
        if not self.niches:
            self._found(sabre, sabre.template, None)
        else:
            self._promote(sabre)
            if len(self.niches) < self.max_niches(cfg):
                parent = self.best_niche(cfg.niches.trial_generations)
                made = found_structure(parent.mean_genome(diagonal), sabre.rng, sabre.registry,
                                       cfg)
                if made is not None:
                    self._found(sabre, made[0], parent)
        out: list[Genome] = []
        self.roles = []
        for niche in self.niches:
            for g in niche.ask(diagonal):
                out.append(g)
                self.roles.append((niche.key, "sample"))
        for niche in self.niches:
            out.append(niche.mean_genome(diagonal))
            self.roles.append((niche.key, "mean"))
        for g in out:
            g.uid = sabre._new_uid()
            g.born = sabre.generation
        return out

    def _promote(self, sabre: Any) -> None:
        """With ``trial_popsize``: once no niche has the best niche's sample count (the
        incumbent lost its competition), refound the best niche at that count, from its
        mean with its adapted steps, keeping its validation record."""
        cfg = sabre.config
        full = self.popsize(cfg)
        if cfg.niches.trial_popsize is None or any(n.popsize == full for n in self.niches):
            return
        old = self.best_niche(cfg.niches.trial_generations)
        diagonal = cfg.niches.diagonal
        new = self._found(sabre, old.mean_genome(diagonal), old, popsize=full)
        new.created, new.validation = old.created, dict(old.validation)
        self.niches = [new if n is old else n for n in self.niches if n is not new]

    def seeds(self, sabre: Any) -> list[int]:
        """Evaluation seeds of the pending genomes: the generation's, or the validation one."""
        shared = generation_seed(sabre.config.seed, sabre.generation)
        valid = validation_seed(sabre.config.seed)
        return [valid if role == "mean" else shared for _, role in self.roles]

    def tell(self, sabre: Any, evaluated: list[Genome]) -> Genome:
        """Tell every niche its samples' fitness, record the validation, drop the losers.

        Returns
        -------
        incumbent : Genome
            A copy of the validated mean of the best niche (:meth:`best_niche`), its
            fitness that niche's score.
        """
        cfg = sabre.config
        gen = sabre.generation
        by_key = {n.key: n for n in self.niches}
        samples: dict[int, list[Genome]] = {n.key: [] for n in self.niches}
        means: dict[int, list[Genome]] = {n.key: [] for n in self.niches}
        for genome, (key, role) in zip(evaluated, self.roles, strict=True):
            if role == "sample":
                samples[key].append(genome)
            else:
                by_key[key].validation[gen] = genome.fitness.values[0]
                means[key].append(genome)
        for niche in self.niches:
            niche.tell([g.fitness.values[0] for g in samples[niche.key]], cfg.niches.diagonal)
        self.roles = None
        window = cfg.niches.trial_generations
        self._compete(window)
        sabre.species = [self._species(n, samples[n.key] + means[n.key]) for n in self.niches]
        best = self.best_niche(window)
        incumbent = means[best.key][0].copy()
        incumbent.fitness.values = (best.score(sorted(best.validation)[-window:]),)
        return incumbent

    def _compete(self, window: int) -> None:
        """Drop every niche of a full trial that validates worse than the best one."""
        ready = [n for n in self.niches if len(n.validation) >= window]
        if len(self.niches) < 2 or len(ready) < 2:
            return
        best = min(ready, key=lambda n: (n.score(sorted(n.validation)[-window:]), n.key))
        keep = []
        for n in self.niches:
            if any(n is r for r in ready) and n is not best:
                common = sorted(set(n.validation) & set(best.validation))[-window:]
                if n.score(common) > best.score(common):
                    continue
            keep.append(n)
        self.niches = keep

    @staticmethod
    def _species(niche: Niche, members: list[Genome]) -> Species:
        best_gen = min(niche.validation, key=lambda g: (niche.validation[g], g))
        return Species(key=niche.key, representative=niche.template, members=members,
                       created=niche.created, best_fitness=float(niche.validation[best_gen]),
                       last_improved=int(best_gen))

    # --- checkpoints ------------------------------------------------------------------------

    def to_data(self, genome_index: Callable[[Genome], int]) -> dict[str, Any]:
        """JSON data of the search (genomes as checkpoint numbers)."""
        return {
            "next_key": int(self.next_key),
            "roles": None if self.roles is None else [[int(k), r] for k, r in self.roles],
            "niches": [{
                "key": int(n.key), "template": genome_index(n.template),
                "created": int(n.created), "parent": n.parent, "seed": int(n.seed),
                "sigma0": float(n.sigma0),
                "stds": None if n.stds is None else [float(s) for s in n.stds],
                "popsize": int(n.popsize), "active": bool(n.active), "tells": [[float(f) for f in t] for t in n.tells],
                "validation": [[int(g), float(f)] for g, f in sorted(n.validation.items())],
                "asked": bool(n.asked)} for n in self.niches],
        }

    @classmethod
    def from_data(cls, data: dict[str, Any], genome: Callable[[Any, str], Genome],
                  check: Callable[..., Any]) -> NicheSearch:
        """Rebuild from :meth:`to_data`; ``check(value, key, *kinds)`` validates a value."""
        niches = []
        for i, entry in enumerate(check(data.get("niches"), "search.niches", list)):
            where = f"search.niches[{i}]"
            entry = check(entry, where, dict)

            def get(name: str, *kinds: type, entry: dict = entry, where: str = where) -> Any:
                return check(entry.get(name), f"{where}.{name}", *kinds)

            stds = get("stds", list, type(None))
            niches.append(Niche(
                key=get("key", int), template=genome(get("template", int), f"{where}.template"),
                created=get("created", int), parent=get("parent", int, type(None)),
                seed=get("seed", int), sigma0=float(get("sigma0", float, int)),
                stds=None if stds is None else [float(check(s, f"{where}.stds", float, int))
                                                for s in stds],
                popsize=get("popsize", int),
                active=check(entry.get("active", True), f"{where}.active", bool),
                tells=[[float(check(f, f"{where}.tells", float, int))
                        for f in check(t, f"{where}.tells", list)]
                       for t in get("tells", list)],
                validation={int(check(p, f"{where}.validation", list)[0]): float(p[1])
                            for p in get("validation", list)},
                asked=get("asked", bool)))
        roles = check(data.get("roles"), "search.roles", list, type(None))
        return cls(niches, check(data.get("next_key"), "search.next_key", int),
                   None if roles is None else [(int(k), str(r)) for k, r in roles])

