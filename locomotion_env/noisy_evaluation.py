"""Noise-aware evaluation: one fitness from K seeded episodes with start perturbations.

The fitness of one episode is chaotic (DESIGN.md section 7), so a search may score each
controller on K episodes and select on their mean or median. :class:`MultiEpisodeTask`
does that on top of :class:`~locomotion_env.LocomotionTask` (and, for friction and
torso-mass spread, :class:`~locomotion_env.robustness.PerturbedTask`): the N controllers
of a batch become N x K episodes of one batch on the threaded ``mujoco.rollout`` path
(one batch per drawn robot model when friction or mass vary, since one rollout batch
simulates one model).

Common random numbers: the K draws of an evaluation are a function of the seed it is
given only (:func:`episode_draws`). SABRE gives every individual of a generation the
same seed when its evaluation is noisy (:func:`sabre.algorithm.generation_seed`), so
every individual sees the same K start poses and robots, and the next generation new
ones; the draws never depend on an individual's position or on the worker count.

The result's ``metrics`` hold every term aggregated like the fitness (``collided`` and
``failed``: 1 if any episode's is) under the single episode's names, so reports keep
working, plus every term of every episode as ``ep<k>_<term>`` (``ep0_fitness``,
``ep0_p_x``, ...), which ``bolero evolve`` writes as columns of ``fitness_log.csv``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from bolero_core.evaluation import EvaluationResult

from .config import EnvConfig
from .errors import LocomotionError
from .evaluation import LocomotionTask, as_config
from .fitness import FAILURE_FITNESS

__all__ = ["EpisodeNoise", "EpisodeDraw", "episode_draws", "aggregate_results",
           "MultiEpisodeTask", "AGGREGATES", "evaluation_task"]

#: Aggregates of the episodes' fitness (and terms) by name.
AGGREGATES = {"mean": np.mean, "median": np.median}
_ANY_KEYS = ("collided", "failed")  # 1 if any episode's is
_SEED_DOMAIN_EPISODE = 2


@dataclass(frozen=True)
class EpisodeNoise:
    """What is drawn anew for each episode.

    Attributes
    ----------
    start_pose_noise : float or None
        Standard deviation of the start joint angles (rad); None keeps the
        environment's ``StartPoseNoise``.
    friction_spread : float
        The ground's sliding friction is the nominal times ``1 + u``, u uniform in
        [-spread, spread] (0: nominal friction).
    torso_mass_spread : float
        Likewise for the torso's mass and inertia.
    """

    start_pose_noise: float | None = None
    friction_spread: float = 0.0
    torso_mass_spread: float = 0.0

    def __post_init__(self) -> None:
        if self.start_pose_noise is not None and not self.start_pose_noise >= 0:
            raise LocomotionError(f"start_pose_noise must be >= 0, got {self.start_pose_noise!r}")
        for name in ("friction_spread", "torso_mass_spread"):
            value = getattr(self, name)
            if not 0 <= value < 1:
                raise LocomotionError(f"{name} must be in [0, 1), got {value!r}")

    @property
    def physical(self) -> bool:
        """True when episodes may differ in their robot model (friction or mass)."""
        return self.friction_spread > 0 or self.torso_mass_spread > 0

    @classmethod
    def from_mapping(cls, data: Mapping[str, Any] | None) -> EpisodeNoise:
        """Build from a mapping of the field names (unknown keys are an error)."""
        data = dict(data or {})
        unknown = sorted(set(data) - {"start_pose_noise", "friction_spread", "torso_mass_spread"})
        if unknown:
            raise LocomotionError(f"unknown perturbation key {unknown[0]!r}")
        return cls(**data)


@dataclass(frozen=True)
class EpisodeDraw:
    """One episode's perturbation: its start-pose seed and its robot's changes.

    Attributes
    ----------
    seed : int
        Seed of the start-pose noise, in [0, 2**32).
    friction_scale : float
        Factor on the ground's nominal sliding friction.
    torso_mass_scale : float
        Factor on the torso's mass and inertia.
    """

    seed: int
    friction_scale: float = 1.0
    torso_mass_scale: float = 1.0


def episode_draws(seed: int, episodes: int, noise: EpisodeNoise = EpisodeNoise()
                  ) -> list[EpisodeDraw]:
    """The K episode perturbations of an evaluation, a function of ``seed`` only.

    Parameters
    ----------
    seed : int
        The evaluation's seed (with common random numbers, the generation's).
    episodes : int
        K, at least 1.
    noise : EpisodeNoise
        The spreads of friction and mass (the start-pose noise is drawn by the robot
        from each draw's ``seed``).

    Returns
    -------
    draws : list of EpisodeDraw, length K
        With one episode and no physical spread, the one draw's seed is ``seed``
        itself, so K = 1 scores exactly as a single episode.
    """
    if episodes < 1:
        raise LocomotionError(f"episodes must be >= 1, got {episodes}")
    if episodes == 1 and not noise.physical:
        return [EpisodeDraw(int(seed))]
    draws = []
    for k in range(episodes):
        ss = np.random.SeedSequence(entropy=int(seed), spawn_key=(_SEED_DOMAIN_EPISODE, k))
        rng = np.random.default_rng(ss)
        start_seed = int(rng.integers(0, 2**32, dtype=np.uint64))
        u = rng.uniform(-1.0, 1.0, 2)
        draws.append(EpisodeDraw(start_seed, 1.0 + noise.friction_spread * float(u[0]),
                                 1.0 + noise.torso_mass_spread * float(u[1])))
    return draws


def aggregate_results(results: Sequence[EvaluationResult], aggregate: str = "mean"
                      ) -> EvaluationResult:
    """One evaluation result from the results of its episodes.

    Parameters
    ----------
    results : sequence of EvaluationResult
        One per episode, in episode order.
    aggregate : {"mean", "median"}
        How the fitness and every term are combined.

    Returns
    -------
    EvaluationResult
        Fitness and terms aggregated, per-episode terms as ``ep<k>_<term>``; failed if
        any episode failed (its error is the first failure's).
    """
    if aggregate not in AGGREGATES:
        raise LocomotionError(f"aggregate must be 'mean' or 'median', got {aggregate!r}")
    if len(results) == 1:
        return results[0]
    combine = AGGREGATES[aggregate]
    fitness = float(combine([r.fitness for r in results]))
    keys = list(dict.fromkeys(k for r in results for k in r.metrics))
    metrics: dict[str, float] = {}
    for key in keys:
        values = np.array([r.metrics.get(key, np.nan) for r in results], dtype=float)
        if key in _ANY_KEYS:
            metrics[key] = float(np.nanmax(values)) if np.isfinite(values).any() else np.nan
        elif np.isnan(values).all():
            metrics[key] = np.nan
        else:
            metrics[key] = float(combine(values))
    metrics["fitness"] = fitness
    for k, r in enumerate(results):
        metrics[f"ep{k}_fitness"] = float(r.fitness)
        for key, value in r.metrics.items():
            if key != "fitness":
                metrics[f"ep{k}_{key}"] = float(value)
    failed = [r for r in results if r.failed]
    return EvaluationResult(fitness=fitness, metrics=metrics, failed=bool(failed),
                            error=failed[0].error if failed else "")


class MultiEpisodeTask:
    """Scores a controller on K perturbed episodes and aggregates them (picklable).

    ``task(candidate, seed)``, :meth:`evaluate_batch` and :meth:`evaluate_parameters`
    behave like :class:`~locomotion_env.LocomotionTask`'s; each evaluation's K
    episodes come from :func:`episode_draws` of its seed.

    Parameters
    ----------
    config : EnvConfig, mapping, YAML path or None
        The nominal environment.
    episodes : int
        K, the episodes of one evaluation.
    aggregate : {"mean", "median"}
        How the episodes' fitness is combined.
    noise : EpisodeNoise or mapping, optional
        What each episode draws (default: the environment's start-pose noise only).
    nthread : int, optional
        Rollout threads, as for :class:`~locomotion_env.LocomotionTask`.
    """

    failure_fitness = FAILURE_FITNESS

    def __init__(self, config: EnvConfig | Mapping | str | Path | None = None,
                 episodes: int = 1, aggregate: str = "mean",
                 noise: EpisodeNoise | Mapping[str, Any] | None = None,
                 nthread: int | None = None) -> None:
        if aggregate not in AGGREGATES:
            raise LocomotionError(f"aggregate must be 'mean' or 'median', got {aggregate!r}")
        if int(episodes) < 1:
            raise LocomotionError(f"episodes must be >= 1, got {episodes}")
        self.noise = noise if isinstance(noise, EpisodeNoise) else EpisodeNoise.from_mapping(noise)
        cfg = as_config(config)
        if self.noise.start_pose_noise is not None:
            cfg = cfg.replace(StartPoseNoise=self.noise.start_pose_noise)
        self.config = cfg
        self.episodes = int(episodes)
        self.aggregate = aggregate
        self.nthread = nthread
        self._tasks: dict[tuple[float, float], LocomotionTask] = {}

    def __getstate__(self) -> dict:
        return {"config": self.config, "episodes": self.episodes, "aggregate": self.aggregate,
                "noise": self.noise, "nthread": self.nthread}

    def __setstate__(self, state: dict) -> None:
        self.__init__(state["config"], state["episodes"], state["aggregate"], state["noise"],
                      state["nthread"])

    def _task(self, draw: EpisodeDraw) -> LocomotionTask:
        key = (draw.friction_scale, draw.torso_mass_scale)
        task = self._tasks.get(key)
        if task is None:
            if key == (1.0, 1.0):
                task = LocomotionTask(self.config, self.nthread)
            else:
                from .robustness import Perturbation, PerturbedTask

                nominal = LocomotionTask(self.config).robot
                friction = float(nominal.model.geom_friction[
                    np.flatnonzero(nominal.model.geom_bodyid == 0)[0], 0])
                p = Perturbation("episode", friction=friction * draw.friction_scale,
                                 torso_mass_scale=draw.torso_mass_scale,
                                 start_pose_noise=self.config.start_pose_noise)
                task = PerturbedTask(p, self.config, self.nthread)
            if len(self._tasks) >= 64:  # draws change every generation: keep few models
                old = self._tasks.pop(next(iter(self._tasks)))
                old.close()
            self._tasks[key] = task
        return task

    def close(self) -> None:
        """Stop the rollout threads of every model."""
        for task in self._tasks.values():
            task.close()
        self._tasks.clear()

    def __call__(self, candidate: Any, seed: int) -> EvaluationResult:
        """Score one controller on the calling thread (K episodes)."""
        return self.evaluate_batch([candidate], [seed], serial=True)[0]

    def _expand(self, seeds: Sequence[int]):
        """Per model: the (evaluation, episode) slots and their start seeds."""
        groups: dict[tuple[float, float], list[tuple[int, int, int]]] = {}
        draws_of: dict[int, list[EpisodeDraw]] = {}
        for i, seed in enumerate(seeds):
            draws = draws_of.get(int(seed))
            if draws is None:
                draws = draws_of[int(seed)] = episode_draws(int(seed), self.episodes, self.noise)
            for k, d in enumerate(draws):
                groups.setdefault((d.friction_scale, d.torso_mass_scale), []).append(
                    (i, k, d.seed))
        return groups, draws_of

    def _collect(self, n: int, groups, run) -> list[EvaluationResult]:
        per: list[list[EvaluationResult | None]] = [[None] * self.episodes for _ in range(n)]
        for key, slots in groups.items():
            draw = EpisodeDraw(0, *key)
            results = run(self._task(draw), slots)
            for (i, k, _), result in zip(slots, results, strict=True):
                per[i][k] = result
        return [aggregate_results(r, self.aggregate) for r in per]  # type: ignore[arg-type]

    def evaluate_batch(self, candidates: Sequence[Any], seeds: Sequence[int],
                       serial: bool = False) -> list[EvaluationResult]:
        """Score controllers (K episodes each, as one batch per robot model), in input order."""
        if len(candidates) != len(seeds):
            raise ValueError(f"got {len(candidates)} candidates but {len(seeds)} seeds")
        groups, _ = self._expand(seeds)

        def run(task, slots):
            return task.evaluate_batch([candidates[i] for i, _, _ in slots],
                                       [s for _, _, s in slots], serial=serial)

        return self._collect(len(candidates), groups, run)

    def evaluate_parameters(self, graph: Any, params: np.ndarray,
                            seeds: Sequence[int]) -> list[EvaluationResult]:
        """Score same-structure graphs given by parameter rows (K episodes each).

        See :meth:`locomotion_env.LocomotionTask.evaluate_parameters`.
        """
        params = np.atleast_2d(np.asarray(params, dtype=float))
        if len(seeds) != params.shape[0]:
            raise ValueError(f"got {params.shape[0]} parameter rows but {len(seeds)} seeds")
        groups, _ = self._expand(seeds)

        def run(task, slots):
            rows = params[[i for i, _, _ in slots]]
            return task.evaluate_parameters(graph, rows, [s for _, _, s in slots])

        return self._collect(params.shape[0], groups, run)


def evaluation_task(config: EnvConfig | Mapping | str | Path | None = None, episodes: int = 1,
                    aggregate: str = "mean",
                    perturbations: EpisodeNoise | Mapping[str, Any] | None = None,
                    nthread: int | None = None) -> LocomotionTask | MultiEpisodeTask:
    """The task of an evaluation section: a plain :class:`LocomotionTask` for one
    unperturbed episode (today's numbers exactly), a :class:`MultiEpisodeTask` otherwise.

    Parameters
    ----------
    config : EnvConfig, mapping, YAML path or None
        The environment.
    episodes, aggregate, perturbations
        SABRE's ``evaluation`` section (``perturbations`` as :class:`EpisodeNoise` fields).
    nthread : int, optional
        Rollout threads.
    """
    noise = (perturbations if isinstance(perturbations, EpisodeNoise)
             else EpisodeNoise.from_mapping(perturbations))
    if episodes == 1 and noise == EpisodeNoise():
        return LocomotionTask(config, nthread)
    return MultiEpisodeTask(config, episodes, aggregate, noise, nthread)
