"""Batched closed-loop episodes: a population of sensor-fed graphs of one structure, stepped together.

Per control step, one batched graph step (``bagel.GraphEvaluator.step`` of a batched
evaluator: per-instance parameters, the grouped code) computes every individual's
targets from its observations; then one threaded ``mujoco.rollout`` call simulates one
control period for every individual still running (one MjData per thread, the start state
of each individual's call the final state of its previous call). No Python loop runs per
individual and physics step.

Everything the step path (:class:`~locomotion_env.simulation.StepSimulator`) does per
control step is done here for the whole batch with the same numbers: the same start states
and first sensor values (``mj_forward``), a rollout from each full-physics state for
``n_substeps`` steps with the control held, the observation read from the state at the
start of the control step and the sensors of its last physics step, the same recorder
(:class:`~locomotion_env.simulation._Recorder`) scanning for collisions and divergence and
deriving the signals. So each individual's :class:`~locomotion_env.simulation.Outcome` is
bit for bit the step path's (tested), whatever the batch, its companions or ``nthread``.

Raw rows are collected per individual for up to :data:`BLOCK_STEPS` control steps and
handed to the recorder in one piece (the recorder's signals are row-wise, so blocking
changes no bit). A non-finite target hands an individual's rows over at once; a cheap
vectorised check every :data:`CHECK_STEPS` control steps (a non-foot contact, a simulated
time that went wrong) does the same, so an episode that ends stops costing physics soon
after. The recorder decides where an episode ended, from the rows themselves, so the
checks change no result: they only save physics.

Lateral pushes (:mod:`locomotion_env.pushes`) are an extra block of columns of each
call's control (``control_spec`` with ``mjSTATE_XFRC_APPLIED``), as on the step path.
"""

from __future__ import annotations

import math
import os
from typing import Any

import mujoco
import numpy as np
from mujoco import rollout as mj_rollout

import bagel
from bagel.codegen_c import c_compiler

from .batching import _stack_item
from .binding import BoundController, GraphBinding
from .graph_split import GraphSplit, split_graph
from .pushes import PUSH_CONTROL_SPEC, applied_pushes, push_controls, pushes_enabled
from .robot import RobotModel
from .simulation import Outcome, _Recorder

__all__ = ["ClosedLoopRunner", "BLOCK_STEPS", "GraphFault", "PackedMember", "closed_loop_groups",
           "population_controller"]

#: Control steps of raw rows collected before they are handed to the recorders (1 s).
BLOCK_STEPS = 100

#: Compute ahead the part of a graph that no sensor reaches (:mod:`locomotion_env.graph_split`);
#: False steps every graph whole (the benchmark's comparison).
SPLIT = True

#: Back-end of a split's step graph ("c": bagel's C back-end where a C compiler is found;
#: "compiled": numpy).
STEP_BACKEND = "c"

#: Control steps between the checks for an episode that has ended (collision, divergence):
#: the physics of an ended episode runs at most this many control steps in vain.
CHECK_STEPS = 10

_FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS


class PackedMember:
    """A closed-loop graph given as its structure's binding and its own numbers.

    What a packed candidate (:class:`bolero_core.parallel.packing.PackedGraph`) becomes on
    the closed-loop path: its numbers join the batch as one parameter row, so the graph is
    not rebuilt (a copy of a 240-node graph costs about 20 ms, the physics of a 10 s
    episode about 170 ms). Only a member that must be stepped alone is unpacked.

    Parameters
    ----------
    binding : GraphBinding
        The structure's graph (shared, its numbers are not this member's) bound to the robot.
    table : array, shape (n_params,)
        This graph's numbers, ``bagel.parameter_table`` order.
    unpack : callable
        ``unpack()`` rebuilds the graph itself.
    """

    __slots__ = ("binding", "table", "unpack")
    open_loop = False

    def __init__(self, binding: GraphBinding, table: np.ndarray, unpack: Any) -> None:
        self.binding, self.table, self.unpack = binding, table, unpack


class GraphFault(Exception):
    """The batched graph step raised: no result is attributed to one individual (the
    caller re-runs the batch one individual at a time)."""


class _Observations:
    """The graph inputs of a batch, read as the step path's observer reads them.

    ``fill(k, state, sens, x)`` writes, for control step ``k``, the observations named by
    the graph's inputs (observation indices ``in_idx``) of every row of ``state`` (n,
    n_state) and ``sens`` (n, nsensordata) into ``x`` (n, n_in). The values are those of
    ``StepSimulator.observe``: copies of state entries, the attitude through :mod:`math`
    (element by element, the same functions on the same floats), contacts as 1.0 or 0.0 and
    ``time`` the nominal control step time.
    """

    def __init__(self, robot: RobotModel, in_idx: np.ndarray) -> None:
        nq = robot.model.nq
        # the observation vector's layout (see simulation._observer)
        joint_idx = np.concatenate([[0], 1 + robot.qpos_adr, 1 + nq + robot.dof_adr])
        n_j = joint_idx.shape[0]
        gyro = np.arange(3) + 1 + nq + robot.root_dof_adr + 3
        self.quat = 1 + robot.root_qpos_adr + 3
        self.period = robot.config.control_period
        foot_z = robot.config.foot_pos_z
        self.threshold = foot_z
        feet = robot.layout.foot_contact if foot_z is None else robot.layout.foot_pos[:, 2]
        self.time_cols: list[int] = []
        state_cols, state_src = [], []
        sens_cols, sens_src = [], []
        self.angles: list[tuple[int, int]] = []  # (column, 0 roll / 1 pitch / 2 yaw)
        for col, o in enumerate(np.asarray(in_idx, dtype=int).tolist()):
            if o == 0:
                self.time_cols.append(col)
            elif o < n_j:
                state_cols.append(col)
                state_src.append(joint_idx[o])
            elif o < n_j + 3:
                self.angles.append((col, o - n_j))
            elif o < n_j + 6:
                state_cols.append(col)
                state_src.append(gyro[o - n_j - 3])
            else:
                sens_cols.append(col)
                sens_src.append(feet[o - n_j - 6])
        self.state_cols = np.array(state_cols, dtype=np.intp)
        self.state_src = np.array(state_src, dtype=np.intp)
        self.sens_cols = np.array(sens_cols, dtype=np.intp)
        self.sens_src = np.array(sens_src, dtype=np.intp)

    def fill(self, k: int, state: np.ndarray, sens: np.ndarray, x: np.ndarray) -> None:
        if self.time_cols:
            x[:, self.time_cols] = k * self.period
        if self.state_cols.size:
            x[:, self.state_cols] = state[:, self.state_src]
        if self.sens_cols.size:
            if self.threshold is None:
                x[:, self.sens_cols] = sens[:, self.sens_src] > 0
            else:
                x[:, self.sens_cols] = sens[:, self.sens_src] < self.threshold
        if self.angles:
            # the step path's scalar expressions on the same floats (math: the C library)
            quats = state[:, self.quat:self.quat + 4].tolist()
            for col, which in self.angles:
                if which == 0:
                    x[:, col] = [math.atan2(2.0 * (w * i + j * k), 1.0 - 2.0 * (i * i + j * j))
                                 for w, i, j, k in quats]
                elif which == 1:
                    x[:, col] = [math.asin(max(-1.0, min(1.0, 2.0 * (w * j - k * i))))
                                 for w, i, j, k in quats]
                else:
                    x[:, col] = [math.atan2(2.0 * (w * k + i * j), 1.0 - 2.0 * (j * j + k * k))
                                 for w, i, j, k in quats]


class _WholeGraph:
    """Targets of a batched evaluator of the whole graph, one step per control step."""

    def __init__(self, robot: RobotModel, ev: Any, in_idx: np.ndarray, out_idx: np.ndarray) -> None:
        self.ev = ev
        self.n = int(ev.batch)
        self.out_idx = np.asarray(out_idx, dtype=np.intp)
        self.observations = _Observations(robot, in_idx)
        self.x = np.zeros((self.n, len(in_idx)))

    def reset(self) -> None:
        self.ev.reset()

    def targets(self, k: int, states: np.ndarray, sens: np.ndarray, out: np.ndarray) -> None:
        self.observations.fill(k, states, sens, self.x)
        try:
            y = self.ev.step(self.x)
        except Exception as exc:  # noqa: BLE001 - the caller steps them one by one
            raise GraphFault(f"{type(exc).__name__}: {exc}") from exc
        out[:, self.out_idx] = np.asarray(y, dtype=float).reshape(self.n, len(self.out_idx))


class _SplitGraph:
    """Targets of a split graph (:mod:`locomotion_env.graph_split`): the part no sensor
    reaches computed :data:`BLOCK_STEPS` control steps at a time (``run``), the rest stepped."""

    def __init__(self, robot: RobotModel, split: GraphSplit, rows: np.ndarray) -> None:
        rows = np.atleast_2d(rows)
        self.n = n = rows.shape[0]
        ahead_rows, step_rows = split.tables(rows)
        self.ahead = split.ahead.compile(batch=n)
        self.ahead.set_parameters(ahead_rows)
        self.step_ev = _step_evaluator(split.step, n)
        self.step_ev.set_parameters(step_rows)
        act = {name: i for i, name in enumerate(robot.actuator_names)}
        obs = {name: i for i, name in enumerate(robot.observation_names)}
        names = split.ahead.output_names
        self.n_orig = split.n_ahead_outputs
        self.ahead_cols = np.array([act[m] for m in names[:self.n_orig]], dtype=np.intp)
        self.step_cols = np.array([act[m] for m in split.step.output_names], dtype=np.intp)
        n_feeds = len(split.delayed)
        self.n_sensors = len(split.step.input_names) - n_feeds
        sensors = [obs[m] for m in split.step.input_names[:self.n_sensors]]
        self.observations = _Observations(robot, np.array(sensors, dtype=np.intp))
        self.delayed = np.array(split.delayed, dtype=bool)
        self.uses_time = bool(split.ahead.input_names)
        self.period = robot.config.control_period
        self.x = np.zeros((n, self.n_sensors + n_feeds))
        self.reset()

    def reset(self) -> None:
        self.ahead.reset()
        self.step_ev.reset()
        self.first = 0  # control step of the first row of ``block``
        self.block = np.zeros((0, self.n, len(self.ahead.output_names)))
        self.last_feeds = np.zeros((self.n, len(self.delayed)))  # a delay edge holds 0 at first

    def _row(self, k: int) -> np.ndarray:
        if k - self.first >= self.block.shape[0]:
            if self.block.shape[0]:
                self.last_feeds = self.block[-1, :, self.n_orig:]
            self.first = k
            x = np.zeros((BLOCK_STEPS, self.n, len(self.ahead.input_names)))
            if self.uses_time:
                x[:] = ((k + np.arange(BLOCK_STEPS)) * self.period)[:, None, None]
            try:
                self.block = np.asarray(self.ahead.run(x), dtype=float)
            except Exception as exc:  # noqa: BLE001 - the caller steps them one by one
                raise GraphFault(f"{type(exc).__name__}: {exc}") from exc
        return self.block[k - self.first]

    def targets(self, k: int, states: np.ndarray, sens: np.ndarray, out: np.ndarray) -> None:
        row = self._row(k)
        x = self.x
        self.observations.fill(k, states, sens, x)
        feeds = row[:, self.n_orig:]
        if self.delayed.any():
            j = k - self.first
            prev = self.block[j - 1, :, self.n_orig:] if j else self.last_feeds
            x[:, self.n_sensors:] = np.where(self.delayed[None, :], prev, feeds)
        else:
            x[:, self.n_sensors:] = feeds
        try:
            y = self.step_ev.step(x)
        except Exception as exc:  # noqa: BLE001 - the caller steps them one by one
            raise GraphFault(f"{type(exc).__name__}: {exc}") from exc
        out[:, self.ahead_cols] = row[:, :self.n_orig]
        out[:, self.step_cols] = np.asarray(y, dtype=float).reshape(self.n, len(self.step_cols))


def _step_evaluator(graph: Any, n: int) -> Any:
    """A batched evaluator of a split's step graph: bagel's C back-end when a C compiler is
    there (the step graph is small, so it compiles in well under a second, once per
    structure and process, and then steps about ten times faster than numpy's per-operation
    calls; the same numbers bit for bit), else the compiled numpy code."""
    if STEP_BACKEND == "c" and c_compiler() is not None:
        try:
            return graph.compile(batch=n, backend="c")
        except bagel.BagelError:  # a node type the C back-end lacks, a failed build
            pass
    return graph.compile(batch=n)


_SPLITS: dict[Any, GraphSplit | None] = {}


def _split_for(graph: Any, key: Any) -> GraphSplit | None:
    """The split of a structure (computed once per structure and process)."""
    if key not in _SPLITS:
        if len(_SPLITS) >= 64:  # a bounded table: drop the oldest structure
            _SPLITS.pop(next(iter(_SPLITS)))
        try:
            _SPLITS[key] = split_graph(graph)
        except Exception:  # noqa: BLE001 - then the whole graph is stepped
            _SPLITS[key] = None
    return _SPLITS[key]


def population_controller(robot: RobotModel, binding: GraphBinding, rows: np.ndarray | None = None,
                          ev: Any = None) -> Any:
    """The batched targets of N closed-loop graphs of one structure, for
    :meth:`ClosedLoopRunner.run_controller`.

    Parameters
    ----------
    robot : RobotModel
    binding : GraphBinding
        The structure, bound to the robot.
    rows : array, shape (N, n_params), optional
        Every parameter (``bagel.ParameterView`` order) of each individual. With them and a
        ``bagel.Graph``, the part of the graph no sensor reaches is computed ahead
        (:func:`~locomotion_env.graph_split.split_graph`) where that is exact.
    ev : bagel.GraphEvaluator, optional
        A batched evaluator of the whole graph with the individuals' parameters (used when
        there is no split; built from ``rows`` when not given).
    """
    graph = binding.graph
    if (SPLIT and rows is not None and isinstance(graph, bagel.Graph)
            and binding.key is not None):
        split = _split_for(graph, binding.key)
        if split is not None:
            return _SplitGraph(robot, split, rows)
    if ev is None:
        if rows is None:
            raise ValueError("population_controller needs parameter rows or an evaluator")
        ev = graph.compile(batch=np.atleast_2d(rows).shape[0])
        ev.set_parameters(rows)
    return _WholeGraph(robot, ev, binding.in_idx, binding.out_idx)


class ClosedLoopRunner:
    """Simulates a population of closed-loop graphs of one structure, control step by step.

    Parameters
    ----------
    robot : RobotModel
        The model to simulate.
    nthread : int, optional
        Threads of the rollout pool (default: the number of CPUs; 0 simulates on the
        calling thread).
    """

    def __init__(self, robot: RobotModel, nthread: int | None = None) -> None:
        self.robot = robot
        self.nthread = (os.cpu_count() or 1) if nthread is None else int(nthread)
        # one thread: the calling thread (a pool worker's), without a hand-over per call
        self._rollout = mj_rollout.Rollout(nthread=self.nthread if self.nthread > 1 else 0)
        self._data = [mujoco.MjData(robot.model) for _ in range(max(1, self.nthread))]

    def close(self) -> None:
        """Stop the rollout threads."""
        self._rollout.close()

    def _first_sensors(self, states: np.ndarray) -> np.ndarray:
        """Sensor values after ``mj_forward`` at each start state (as ``StepSimulator.reset``)."""
        m, d = self.robot.model, self._data[0]
        out = np.empty((states.shape[0], m.nsensordata))
        for i, s in enumerate(states):
            mujoco.mj_resetData(m, d)
            mujoco.mj_setState(m, d, s, _FULL)
            mujoco.mj_forward(m, d)
            out[i] = d.sensordata
        return out

    def run(self, ev: Any, in_idx: np.ndarray, out_idx: np.ndarray,
            start_states: np.ndarray, pushes: list | None = None) -> list[Outcome]:
        """Simulate one episode per instance of a batched graph evaluator.

        ``ev`` (a batched ``bagel.GraphEvaluator``, parameters set, reset here) takes inputs
        of shape (batch, n_in), the observations ``in_idx``, and its outputs drive the
        actuators ``out_idx``; see :meth:`run_controller` for the rest.
        """
        return self.run_controller(_WholeGraph(self.robot, ev, in_idx, out_idx), start_states,
                                   pushes)

    def run_controller(self, controller: Any, start_states: np.ndarray,
                       pushes: list | None = None) -> list[Outcome]:
        """Simulate one episode per individual of a batched controller.

        Parameters
        ----------
        controller : object
            From :func:`population_controller` (N individuals; reset here).
        start_states : array, shape (N, n_state)
            Full-physics start states.
        pushes : list of tuple of Push, optional
            Each episode's pushes (:func:`locomotion_env.pushes.push_schedule` of its seed),
            applied as ``xfrc_applied`` in the rollout control when the configuration has
            pushes, as on the step path.

        Returns
        -------
        outcomes : list of Outcome
            One per instance, each equal to the step path's.

        Raises
        ------
        GraphFault
            When the batched graph step raised (no outcome can be attributed).
        """
        robot = self.robot
        cfg = robot.config
        m = robot.model
        states = np.array(start_states, dtype=float, copy=True).reshape(-1, robot.n_state)
        n = states.shape[0]
        if controller.n != n:
            raise ValueError(f"{controller.n} individuals but {n} start states")
        nsub, n_ctrl, dt = cfg.n_substeps, cfg.n_control_steps, cfg.control_period
        sens = self._first_sensors(states)
        recs = [_Recorder(robot, False) for _ in range(n)]
        targets = np.zeros((n, robot.n_act))
        ctrl = np.empty((n, nsub, m.nu))
        # raw rows, control step major: one step's outputs of all individuals are contiguous,
        # so the rollout writes them in place
        n_block = min(BLOCK_STEPS, n_ctrl)
        buf_state = np.empty((n_block, n, nsub, robot.n_state))
        buf_sens = np.empty((n_block, n, nsub, m.nsensordata))
        first = np.zeros(n, dtype=np.intp)  # each individual's first unhanded step of the block
        active = np.arange(n)
        controller.reset()
        sched = [()] * n if pushes is None else list(pushes)
        with_pushes = pushes_enabled(cfg)
        # non-foot ground contacts of a sensor row (a cheap detector: the recorder decides)
        ground = np.zeros(m.nsensordata)
        ground[robot.layout.ground] = 1.0
        ground[robot.layout.foot_contact] -= 1.0
        substep = np.arange(1, nsub + 1)
        tol = 0.5 * m.opt.timestep
        spec = PUSH_CONTROL_SPEC if with_pushes else int(mujoco.mjtState.mjSTATE_CTRL)
        models = [m] * n
        threads = max(1, self.nthread)  # one share of the batch per thread: few hand-overs

        def hand_over(i: int, end: int) -> bool:
            a = first[i]
            done = recs[i].add(buf_state[a:end, i].reshape(-1, robot.n_state),
                               buf_sens[a:end, i].reshape(-1, m.nsensordata), (end - a) * nsub)
            first[i] = end
            return done

        j = 0  # control step within the block
        for k in range(n_ctrl):
            controller.targets(k, states, sens, targets)
            full = active.size == n
            if not np.isfinite(targets[active] if not full else targets).all():
                bad = ~np.isfinite(targets[active]).all(axis=1)
                for i in active[bad].tolist():
                    if not hand_over(i, j):
                        recs[i].fail(f"invalid action (non-finite) at t = {k * dt:.3f} s")
                active = active[~bad]
                full = False
                if not active.size:
                    break
            if full:
                ctrl[:] = targets[:, None, :]
                u, out_state, out_sens = ctrl, buf_state[j], buf_sens[j]
            else:
                u = np.ascontiguousarray(np.broadcast_to(targets[active][:, None, :],
                                                         (active.size, nsub, m.nu)))
                out_state = np.empty((active.size, nsub, robot.n_state))
                out_sens = np.empty((active.size, nsub, m.nsensordata))
            if with_pushes:
                u = push_controls(u, [sched[i] for i in active.tolist()], robot.body_id, m.nbody,
                                  k * nsub)
            self._rollout.rollout(models if full else [m] * active.size, self._data,
                                  states if full else np.ascontiguousarray(states[active]), u,
                                  nstep=nsub, control_spec=spec, state=out_state,
                                  sensordata=out_sens, skip_checks=True,
                                  chunk_size=-(-active.size // threads))
            if full:
                states[:] = out_state[:, -1]
                sens[:] = out_sens[:, -1]
            else:
                buf_state[j, active] = out_state
                buf_sens[j, active] = out_sens
                states[active] = out_state[:, -1]
                sens[active] = out_sens[:, -1]
            j += 1
            if j % CHECK_STEPS == 0 and j < n_block:
                # a possible end (collision, wrong time) in the last steps: hand over at once
                a = j - CHECK_STEPS
                seen_s, seen_t = buf_sens[a:j, active], buf_state[a:j, :, :, 0][:, active]
                expected = ((k + 1 - CHECK_STEPS + np.arange(CHECK_STEPS))[:, None] * nsub
                            + substep[None, :]) * m.opt.timestep
                ended = ((seen_s @ ground) > 0.5).any(axis=(0, 2))
                ended |= ~(np.abs(seen_t - expected[:, None, :]) <= tol).all(axis=(0, 2))
                if ended.any():
                    keep = np.ones(active.size, dtype=bool)
                    for r in np.flatnonzero(ended).tolist():
                        keep[r] = not hand_over(int(active[r]), j)
                    active = active[keep]
            if j == n_block or k == n_ctrl - 1:
                keep = np.array([not hand_over(i, j) for i in active.tolist()], dtype=bool)
                active = active[keep] if active.size else active
                first[:] = 0
                j = 0
            if not active.size:
                break
        outcomes = [r.outcome() for r in recs]
        for out, rec, episode in zip(outcomes, recs, sched, strict=True):
            out.pushes = applied_pushes(episode, rec.steps)
        return outcomes


def closed_loop_groups(robot: RobotModel, controllers: list[BoundController]
                       ) -> tuple[list[tuple[list[int], Any]], list[int]]:
    """Group closed-loop graphs by structure, each group with one batched controller.

    Graphs of one structure (``bagel.structure_key``) are one population
    (:func:`population_controller`, with each graph's numbers); a wrapper whose
    ``compile()`` gives a single-instance ``bagel.GraphEvaluator`` joins with that
    evaluator's parameters (``bagel.GraphEvaluator.stack``), as on the open-loop path
    (:func:`locomotion_env.batching.control_sources`).

    Returns
    -------
    groups : list of (indices, controller)
        Controllers of one structure and their batched controller: two or more, or one
        whose graph splits (computing most of it ahead beats stepping it whole).
    single : list of int
        Controllers to step one by one (another kind, alone in its structure and not split,
        or a graph that cannot be batched). A :class:`PackedMember` among them is to be
        unpacked first.
    """
    found: dict[Any, list[tuple[int, Any]]] = {}
    single: list[int] = []
    for i, ctrl in enumerate(controllers):
        if isinstance(ctrl, PackedMember):
            item = (ctrl, ctrl.binding.key)
        else:
            item = (_stack_item(ctrl) if isinstance(ctrl, GraphBinding) and not ctrl.open_loop
                    else None)
        if item is None:
            single.append(i)
        else:
            found.setdefault(item[1], []).append((i, item[0]))
    groups = []
    for key, members in found.items():
        first = controllers[members[0][0]]
        if isinstance(first, PackedMember):
            first = first.binding
        if len(members) < 2 and not (isinstance(first.graph, bagel.Graph)
                                     and _split_for(first.graph, key) is not None):
            # alone and not split: the single-instance code steps the whole graph faster
            single.append(members[0][0])
            continue
        try:
            if all(isinstance(item, (bagel.Graph, PackedMember)) for _, item in members):
                rows = np.stack([item.table if isinstance(item, PackedMember)
                                 else bagel.parameter_table(item) for _, item in members])
                controller = population_controller(robot, first, rows=rows)
            else:
                ev = bagel.GraphEvaluator.stack([item for _, item in members],
                                                keys=[key] * len(members))
                controller = population_controller(robot, first, ev=ev)
        except Exception:  # noqa: BLE001 - a bad graph must not fail its companions
            single.extend(i for i, _ in members)
            continue
        groups.append(([i for i, _ in members], controller))
    return groups, sorted(single)
