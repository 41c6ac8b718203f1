"""Scoring controllers: one at a time (:func:`evaluate`) or in batches (:class:`LocomotionTask`).

Open-loop controllers (graphs without sensor inputs, :class:`~locomotion_env.OpenLoop`)
are turned into control sequences and simulated with threaded ``mujoco.rollout``;
closed-loop controllers are stepped. Both paths give the same fitness for the same
controller, and so do batches: the graphs of a batch that share a structure have their
control sequences computed together (:func:`~locomotion_env.batching.control_sources`),
with exactly the numbers each gets alone. No exception escapes an evaluation once it has
started: a diverging simulation, an invalid action or a controller that raises gives a
failed result with :data:`~locomotion_env.fitness.FAILURE_FITNESS`. Errors in setting up (a
bad configuration or robot file, a graph output that names no actuator) are raised.

:func:`simulate_episode` simulates one episode of a controller on a robot and returns its
:class:`~locomotion_env.simulation.Outcome` (it was called ``run_episode``, a name that
remains as a deprecated alias; ``bolero_core.controller.run_episode`` is BOLeRo's episode of
a behaviour in an environment, a different thing).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

import bagel
from bolero_core.evaluation import EvaluationResult
from bolero_core.parallel import worker_threads
from bolero_core.parallel.common import even_chunks
from bolero_core.parallel.packing import PackedGraph

from .batching import control_source, control_sources, population_sources
from .binding import (
    BoundController,
    GraphBinding,
    bind_controller,
    is_graph,
    load_graph,
    open_loop_inputs,
)
from .closed_loop import (
    ClosedLoopRunner,
    GraphFault,
    PackedMember,
    closed_loop_groups,
    population_controller,
)
from .config import EnvConfig, load_env_config
from .errors import ControllerError, LocomotionError
from .fitness import FAILURE_FITNESS, EpisodeMetrics
from .pushes import push_schedule
from .robot import RobotModel, load_robot
from .simulation import Outcome, RolloutRunner, StepSimulator

__all__ = ["evaluate", "LocomotionTask", "as_config", "simulate_episode", "failed_metrics"]


def as_config(config: EnvConfig | Mapping[str, Any] | str | Path | None) -> EnvConfig:
    """Accept an EnvConfig, a mapping of CamelCase keys, a YAML file path or None (defaults)."""
    if config is None:
        return EnvConfig()
    if isinstance(config, EnvConfig):
        return config
    if isinstance(config, str | Path):
        return load_env_config(config)
    if isinstance(config, Mapping):
        return EnvConfig.from_mapping(config)
    raise LocomotionError(f"config must be an EnvConfig, a mapping or a YAML path, "
                          f"got {type(config).__name__}")


def failed_metrics(reason: str) -> EpisodeMetrics:
    """Metrics of an evaluation that could not run at all."""
    nan = math.nan
    return EpisodeMetrics(p_x=nan, theta=nan, rho=nan, sigma_theta=nan, sigma_rho=nan,
                          sigma_alpha=nan, sigma_beta=nan, sigma_vx=nan, sigma_pz=nan,
                          slip_percent=nan, failed=True, failures=1, failure=reason)


_RUNNERS: dict[tuple[type, int], Any] = {}


def _serial(kind: type, robot: RobotModel) -> Any:
    """This process's calling-thread runner of ``kind`` for ``robot``."""
    runner = _RUNNERS.get((kind, id(robot)))
    if runner is None or runner.robot is not robot:
        runner = kind(robot, nthread=0)
        _RUNNERS[kind, id(robot)] = runner
    return runner


def _serial_runner(robot: RobotModel) -> RolloutRunner:
    return _serial(RolloutRunner, robot)


def _serial_closed_runner(robot: RobotModel) -> ClosedLoopRunner:
    return _serial(ClosedLoopRunner, robot)


def _step_episode(bound: BoundController, robot: RobotModel, seed: int | None,
                  record_states: bool = False) -> Outcome:
    sim = StepSimulator(robot, record_states=record_states)
    sim.reset(seed)
    try:
        bound.reset()
    except Exception as exc:  # noqa: BLE001
        sim.fail(f"{bound.name} raised {type(exc).__name__} in reset: {exc}")
        return sim.outcome()
    obs = sim.observe()
    while not sim.done:
        try:
            targets = bound.act(sim.time, obs)
        except Exception as exc:  # noqa: BLE001 - the controller's fault fails the evaluation
            sim.fail(f"{bound.name} raised {type(exc).__name__}: {exc}")
            break
        sim.step(targets)
        obs = sim.observe()
    return sim.outcome()


def simulate_episode(controller: Any, robot: RobotModel, seed: int | None = None, *,
                     path: str = "auto", record_states: bool = False) -> Outcome:
    """Simulate one episode of ``controller`` and return its :class:`Outcome`.

    Parameters
    ----------
    controller : any accepted controller (see :mod:`locomotion_env.binding`)
    robot : RobotModel
    seed : int, optional
        Seed of the start-pose noise (unused while ``StartPoseNoise`` is 0).
    path : {"auto", "step", "rollout"}
        Simulation path; "auto" takes the rollout path for open-loop controllers.
    record_states : bool
        Keep every physics step's state (for replays).
    """
    if path not in ("auto", "step", "rollout"):
        raise LocomotionError(f"path must be 'auto', 'step' or 'rollout', got {path!r}")
    bound = bind_controller(controller, robot)
    if path == "rollout" and not bound.open_loop:
        raise ControllerError(f"{bound.name} is closed-loop; it cannot take the rollout path")
    if path == "step" or (path == "auto" and not bound.open_loop):
        return _step_episode(bound, robot, seed, record_states)
    start = robot.start_state(seed)[None]
    cfg = robot.config
    return _serial_runner(robot).run([control_source(bound, cfg.control_period, cfg.n_control_steps)],
                                     start, record_states=record_states,
                                     pushes=[push_schedule(cfg, seed)])[0]


def evaluate(behavior_or_graph: Any, config: EnvConfig | Mapping | str | Path | None = None,
             seed: int | None = None, *, path: str = "auto") -> tuple[float, EpisodeMetrics]:
    """Score a controller with the paper's fitness.

    Parameters
    ----------
    behavior_or_graph : graph, graph path, Behavior, OpenLoop or callable
        The controller (see :mod:`locomotion_env.binding`).
    config : EnvConfig, mapping, YAML path or None
        Environment configuration (defaults: the EASY4-like robot, 30 s).
    seed : int, optional
        Start-pose noise seed (unused while ``StartPoseNoise`` is 0).
    path : {"auto", "step", "rollout"}
        Simulation path.

    Returns
    -------
    fitness : float
        The paper's fitness (cost, minimised).
    metrics : EpisodeMetrics
        Every term.

    Raises
    ------
    LocomotionError
        For a bad configuration, robot file or controller binding.
    """
    robot = load_robot(as_config(config))
    bound = bind_controller(behavior_or_graph, robot)
    try:
        metrics = simulate_episode(bound, robot, seed, path=path).metrics(robot)
    except LocomotionError:
        raise
    except Exception as exc:  # noqa: BLE001 - no exception escapes an evaluation
        metrics = failed_metrics(f"evaluation raised {type(exc).__name__}: {exc}")
    return metrics.fitness, metrics


def _with_parameters(graph: Any, params: np.ndarray) -> list:
    """Copies of a BAGEL graph with the rows of ``params`` (every parameter, checked)."""
    out = []
    for row in params:
        g = graph.copy()
        bagel.ParameterView(g).set(row)
        out.append(g)
    return out


def _result(metrics: EpisodeMetrics) -> EvaluationResult:
    return EvaluationResult(fitness=metrics.fitness, metrics=metrics.as_dict(),
                            failed=metrics.failed, error=metrics.failure)


def _reads_sensors(candidate: Any) -> bool:
    """True for a graph (or packed graph) with an input other than ``time``: closed loop."""
    graph = candidate.template if isinstance(candidate, PackedGraph) else candidate
    if not isinstance(graph, bagel.Graph):
        return False
    return not open_loop_inputs(graph.input_names)


class LocomotionTask:
    """A picklable evaluation task for bolero_core's batch :class:`~bolero_core.evaluation.Evaluator`.

    ``task(candidate, seed)`` scores one controller; :meth:`evaluate_batch` scores many,
    the open-loop ones together on threaded ``mujoco.rollout``. The MuJoCo model is
    loaded lazily, once per process, and is not pickled.

    Parameters
    ----------
    config : EnvConfig, mapping, YAML path or None
        Environment configuration.
    nthread : int, optional
        Rollout threads for batches (default
        :func:`bolero_core.parallel.worker_threads`: 1 inside a pool or Dask worker,
        all available cores in the main process).

    Attributes
    ----------
    failure_fitness : float
        Fitness of an evaluation that failed (:data:`FAILURE_FITNESS`); the parallel
        back-ends record it for a candidate whose evaluation raised.
    """

    failure_fitness = FAILURE_FITNESS

    def __init__(self, config: EnvConfig | Mapping | str | Path | None = None,
                 nthread: int | None = None) -> None:
        self.config = as_config(config)
        self.nthread = nthread
        self._robot: RobotModel | None = None
        self._runner: RolloutRunner | None = None
        self._closed: ClosedLoopRunner | None = None
        self._packed: dict[str, GraphBinding | None] = {}  # structure digest -> its binding
        self._batched: dict[tuple[str, int], Any] = {}  # (digest, size) -> batched evaluator

    def __getstate__(self) -> dict:
        return {"config": self.config, "nthread": self.nthread}

    def __setstate__(self, state: dict) -> None:
        self.__init__(state["config"], state["nthread"])

    @property
    def robot(self) -> RobotModel:
        """The model of this process (loaded on first use)."""
        if self._robot is None:
            self._robot = load_robot(self.config)
        return self._robot

    def _threads(self) -> int:
        # a pool worker already runs one process per core: one thread there
        return worker_threads() if self.nthread is None else self.nthread

    def _batch_runner(self) -> RolloutRunner:
        if self._runner is None:
            self._runner = RolloutRunner(self.robot, self._threads())
        return self._runner

    def _closed_runner(self, serial: bool = False) -> ClosedLoopRunner:
        if serial:
            return _serial_closed_runner(self.robot)
        if self._closed is None:
            self._closed = ClosedLoopRunner(self.robot, self._threads())
        return self._closed

    def close(self) -> None:
        """Stop the rollout threads."""
        if self._runner is not None:
            self._runner.close()
            self._runner = None
        if self._closed is not None:
            self._closed.close()
            self._closed = None

    def __call__(self, candidate: Any, seed: int) -> EvaluationResult:
        """Score one controller on the calling thread (one core, as a process-pool worker
        should); never raises for a bad candidate (a failed result instead)."""
        return self.evaluate_batch([candidate], [seed], serial=True)[0]

    def chunk_sizes(self, candidates: Sequence[Any], workers: int) -> list[int] | None:
        """How a parallel back-end best cuts a batch
        (:func:`bolero_core.parallel.common.chunk_plan`).

        Closed-loop graphs of one structure run as one batched evaluation per chunk, and
        each control step's fixed cost (the batched graph step, one rollout call) is shared
        by the chunk's graphs, so they go one chunk per worker
        (:func:`~bolero_core.parallel.common.even_chunks`). For open-loop candidates None:
        the back-end's guided chunks. The candidates made so far decide (the first is made
        here; a batch of :class:`~bolero_core.parallel.common.LazyBatch` makes the others
        later).
        """
        if not len(candidates):
            return None
        peek = getattr(candidates, "peek", candidates.__getitem__)
        made = [candidates[0]] + [peek(i) for i in range(1, len(candidates))]
        if any(_reads_sensors(c) for c in made if c is not None):
            return even_chunks(len(candidates), workers)
        return None

    def evaluate_batch(self, candidates: Sequence[Any], seeds: Sequence[int],
                       serial: bool = False) -> list[EvaluationResult]:
        """Score controllers, results in input order.

        Open-loop candidates are simulated together with threaded ``mujoco.rollout``
        (on the calling thread with ``serial=True``), the control sequences of graphs of
        one structure computed as one batch. Closed-loop graphs of one structure are
        simulated together, one batched graph step and one threaded rollout per control
        step (:class:`~locomotion_env.closed_loop.ClosedLoopRunner`); other closed-loop
        controllers are stepped one after another. A candidate's result does not depend
        on the others.
        """
        if len(candidates) != len(seeds):
            raise ValueError(f"got {len(candidates)} candidates but {len(seeds)} seeds")
        robot = self.robot
        cfg = robot.config
        results: list[EvaluationResult | None] = [None] * len(candidates)
        open_loop: list[tuple[int, BoundController, np.ndarray]] = []
        closed: list[tuple[int, BoundController, int]] = []
        packed: dict[str, list[int]] = {}  # open-loop packed graphs, by structure
        for i, (candidate, seed) in enumerate(zip(candidates, seeds, strict=True)):
            try:
                if isinstance(candidate, PackedGraph):
                    structure = self._packed_binding(candidate)
                    if structure is not None and structure.open_loop:
                        packed.setdefault(candidate.digest, []).append(i)
                        continue
                    if structure is not None:  # closed loop: a parameter row of its structure
                        closed.append((i, PackedMember(structure, candidate.table,
                                                       candidate.graph), int(seed)))
                        continue
                    candidate = candidate.graph()
                bound = bind_controller(candidate, robot)
                if bound.open_loop:
                    open_loop.append((i, bound, robot.start_state(int(seed)), int(seed)))
                else:
                    closed.append((i, bound, int(seed)))
            except Exception as exc:  # noqa: BLE001 - no exception escapes an evaluation
                results[i] = _result(failed_metrics(f"{type(exc).__name__}: {exc}"))
        if closed:
            self._run_closed_loop(closed, results, serial)
        batch = []
        try:
            sources = control_sources([o[1] for o in open_loop], cfg.control_period,
                                      cfg.n_control_steps)
        except Exception:  # noqa: BLE001 - then one by one, so that a fault stays with its own
            sources = []
            for i, bound, *_ in open_loop:
                try:
                    sources.append(control_source(bound, cfg.control_period, cfg.n_control_steps))
                except Exception as exc:  # noqa: BLE001
                    sources.append(None)
                    results[i] = _result(failed_metrics(f"{type(exc).__name__}: {exc}"))
        for (i, _, start, seed), source in zip(open_loop, sources, strict=True):
            if source is not None:
                batch.append((i, source, start, seed))
        for members in packed.values():
            batch.extend(self._packed_batch([candidates[i] for i in members], members,
                                            [int(seeds[i]) for i in members], results))
        if batch:
            self._run_open_loop(batch, results, serial)
        return results  # type: ignore[return-value]

    def _packed_binding(self, packed: PackedGraph) -> GraphBinding | None:
        """The binding of a packed graph's structure (cached per structure), or None when
        the graph takes the ordinary path (its binding fails: then the rebuilt graph gives
        the error)."""
        if packed.digest not in self._packed:
            try:
                bound = bind_controller(packed.template, self.robot)
            except Exception:  # noqa: BLE001 - reported by the ordinary path
                bound = None
            ok = isinstance(bound, GraphBinding) and (bound.open_loop or bound.key is not None)
            if len(self._packed) >= 64:  # a bounded table: drop the oldest structure
                self._packed.pop(next(iter(self._packed)))
            self._packed[packed.digest] = bound if ok else None
        bound = self._packed[packed.digest]
        return bound if bound is not None and packed.source == bound.graph.source else None

    def _packed_batch(self, packed: list[PackedGraph], index: list[int], seeds: list[int],
                      results) -> list[tuple]:
        """Rollout entries of open-loop packed graphs of one structure: one batched
        evaluator with each graph's numbers (what stacking the graphs computes)."""
        robot = self.robot
        cfg = robot.config
        bound = self._packed[packed[0].digest]
        key = (packed[0].digest, len(packed))
        try:
            ev = self._batched.pop(key, None) or bound.graph.compile(batch=len(packed))
            self._batched[key] = ev  # reused: reset and given the numbers each time
            if len(self._batched) > 16:
                self._batched.pop(next(iter(self._batched)))
            sources = population_sources(bound.graph, robot, np.stack([p.table for p in packed]),
                                         cfg.control_period, cfg.n_control_steps, binding=bound,
                                         evaluator=ev)
        except Exception:  # noqa: BLE001 - e.g. a number out of its bounds: each graph alone
            sources = []
            for i, p in zip(index, packed, strict=True):
                try:
                    sources.append(control_source(bind_controller(p.graph(), robot),
                                                  cfg.control_period, cfg.n_control_steps))
                except Exception as exc:  # noqa: BLE001
                    sources.append(None)
                    results[i] = _result(failed_metrics(f"{type(exc).__name__}: {exc}"))
        return [(i, src, robot.start_state(seed), seed)
                for i, src, seed in zip(index, sources, seeds, strict=True) if src is not None]

    def _run_open_loop(self, batch, results, serial: bool = False) -> None:
        robot = self.robot
        runner = _serial_runner(robot) if serial else self._batch_runner()
        try:
            outcomes = runner.run([b[1] for b in batch], np.stack([b[2] for b in batch]),
                                  pushes=[push_schedule(robot.config, b[3]) for b in batch])
        except Exception as exc:  # noqa: BLE001
            for b in batch:
                results[b[0]] = _result(failed_metrics(f"rollout raised {type(exc).__name__}: {exc}"))
            return
        for b, outcome in zip(batch, outcomes, strict=True):
            results[b[0]] = _result(outcome.metrics(robot))

    def _step_one(self, i: int, bound: BoundController, seed: int, results) -> None:
        try:
            results[i] = _result(_step_episode(bound, self.robot, seed).metrics(self.robot))
        except Exception as exc:  # noqa: BLE001 - no exception escapes an evaluation
            results[i] = _result(failed_metrics(f"{type(exc).__name__}: {exc}"))

    def _run_closed_loop(self, closed, results, serial: bool = False) -> None:
        """Closed-loop candidates: graphs of one structure batched, the rest stepped."""
        robot = self.robot
        try:
            groups, single = closed_loop_groups(robot, [b for _, b, _ in closed])
        except Exception:  # noqa: BLE001 - then each alone
            groups, single = [], list(range(len(closed)))
        for members, controller in groups:
            starts = np.stack([robot.start_state(closed[j][2]) for j in members])
            try:
                outcomes = self._closed_runner(serial).run_controller(
                    controller, starts, [push_schedule(robot.config, closed[j][2]) for j in members])
            except GraphFault:  # the graph step raised: find whose fault it is, one by one
                single.extend(members)
                continue
            except Exception as exc:  # noqa: BLE001
                for j in members:
                    results[closed[j][0]] = _result(failed_metrics(
                        f"rollout raised {type(exc).__name__}: {exc}"))
                continue
            for j, outcome in zip(members, outcomes, strict=True):
                results[closed[j][0]] = _result(outcome.metrics(robot))
        for j in sorted(single):
            i, bound, seed = closed[j]
            if isinstance(bound, PackedMember):
                try:
                    bound = bind_controller(bound.unpack(), robot)
                except Exception as exc:  # noqa: BLE001 - no exception escapes an evaluation
                    results[i] = _result(failed_metrics(f"{type(exc).__name__}: {exc}"))
                    continue
            self._step_one(i, bound, seed, results)

    def evaluate_parameters(self, graph: Any, params: np.ndarray,
                            seeds: Sequence[int]) -> list[EvaluationResult]:
        """Score a population of same-structure graphs given by one graph and parameter rows.

        The graph is compiled once, ``graph.compile(batch=N)`` with
        ``ev.set_parameters(params)``. An open-loop graph's control sequences are computed
        for the whole population at once; a closed-loop graph takes one batched step per
        control step for the whole population
        (:class:`~locomotion_env.closed_loop.ClosedLoopRunner`). Either way the results
        equal :meth:`evaluate_batch` of the individual graphs.

        Parameters
        ----------
        graph : bagel.Graph or path
            The common structure.
        params : array, shape (N, n_params)
            One parameter vector per individual.
        seeds : sequence of int, length N
        """
        if isinstance(graph, str | Path):
            graph = load_graph(graph)
        if not is_graph(graph):
            raise ControllerError(f"evaluate_parameters needs a BAGEL graph, got {type(graph).__name__}")
        params = np.atleast_2d(np.asarray(params, dtype=float))
        n = params.shape[0]
        if len(seeds) != n:
            raise ValueError(f"got {n} parameter rows but {len(seeds)} seeds")
        robot = self.robot
        cfg = robot.config
        probe = bind_controller(graph, robot)  # checks the names once
        if probe.open_loop:
            sources = population_sources(graph, robot, params, cfg.control_period,
                                         cfg.n_control_steps)
            batch = [(i, sources[i], robot.start_state(int(seeds[i])), int(seeds[i]))
                     for i in range(n)]
            results: list[EvaluationResult | None] = [None] * n
            self._run_open_loop(batch, results)
            return results  # type: ignore[return-value]
        if isinstance(graph, bagel.Graph):  # as ev.set_parameters checks them
            view = bagel.ParameterView(graph)
            for row in params:
                view.check(row)
        controller = population_controller(robot, probe, rows=params)  # type: ignore[arg-type]
        starts = np.stack([robot.start_state(int(s)) for s in seeds])
        try:
            outcomes = self._closed_runner().run_controller(
                controller, starts, [push_schedule(robot.config, int(s)) for s in seeds])
        except GraphFault as exc:
            if isinstance(graph, bagel.Graph):  # whose fault it is, one by one
                return self.evaluate_batch(_with_parameters(graph, params), seeds, serial=True)
            return [_result(failed_metrics(f"graph raised {exc}")) for _ in range(n)]
        except Exception as exc:  # noqa: BLE001 - no exception escapes an evaluation
            return [_result(failed_metrics(f"rollout raised {type(exc).__name__}: {exc}"))
                    for _ in range(n)]
        return [_result(o.metrics(robot)) for o in outcomes]


def __getattr__(name: str) -> Any:
    # the former name of simulate_episode, for existing code
    if name == "run_episode":
        warnings.warn("locomotion_env.run_episode is now called simulate_episode",
                      DeprecationWarning, stacklevel=2)
        return simulate_episode
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
