"""Controllers the environment accepts, bound to a robot's actuators and observations.

Accepted controllers:

- a BAGEL graph (``bagel.Graph``, or the path of a graph file): outputs are matched to
  actuators by name, inputs to observation names (``robot.observation_names``); a graph
  with no inputs, or only ``time``, is open-loop and can take the rollout path;
- a bolero_core ``Behavior`` (``set_inputs`` / ``step`` / ``get_outputs``): it reads
  the observation vector and writes the targets in actuator order (closed loop);
- :class:`OpenLoop` ``(fn)``: ``fn(times)`` with times of shape (n,) returns targets of
  shape (n, n_act) or a dict of actuator name to shape (n,) (open loop, vectorised);
- a plain callable ``f(t, obs) -> targets`` (closed loop), targets an array in
  actuator order or a dict of actuator name to value.

Actuators that a controller does not drive hold the target 0.

An open-loop BAGEL graph's targets are computed ahead, many control steps at once
(``bagel.Evaluator.run``), for several graphs of one structure together
(:func:`graph_sources`); the numbers are exactly those of stepping each graph alone, so a
controller's fitness never depends on the path or on the graphs it is evaluated with.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from .errors import ControllerError, close_matches
from .robot import RobotModel

__all__ = ["OpenLoop", "BoundController", "bind_controller", "is_graph", "load_graph",
           "targets_from", "ControlSource", "ArraySource", "population_sources", "graph_sources",
           "GROWTH"]

#: Each computation of an open-loop graph's targets covers this many times the steps
#: computed before (the first covers what the simulation asks for, 1 s): a few calls per
#: episode, and little computed in vain when an episode ends early.
GROWTH = 4


class OpenLoop:
    """A time-indexed open-loop controller.

    Parameters
    ----------
    fn : callable
        ``fn(times) -> targets`` with ``times`` of shape (n,) in seconds and targets of
        shape (n, n_act) in actuator order, or a dict of actuator name to shape (n,).
    """

    def __init__(self, fn: Callable[[np.ndarray], Any]) -> None:
        if not callable(fn):
            raise ControllerError(f"OpenLoop needs a callable, got {type(fn).__name__}")
        self.fn = fn

    def __repr__(self) -> str:
        return f"OpenLoop({getattr(self.fn, '__name__', self.fn)!r})"


def is_graph(obj: Any) -> bool:
    """True for a BAGEL graph (duck-typed: ``output_names``, ``input_names`` and ``compile``)."""
    return all(hasattr(obj, a) for a in ("output_names", "input_names", "compile"))


def load_graph(path: str | Path) -> Any:
    """Load a BAGEL graph file with ``bagel.load_graph`` (imported here, not at module level)."""
    try:
        import bagel
    except ImportError as exc:  # pragma: no cover - bagel ships with pybolero
        raise ControllerError(f"cannot load graph {path}: the bagel package is not importable "
                              f"({exc}); reinstall with: pip install pybolero") from None
    return bagel.load_graph(str(path))


def targets_from(value: Any, robot: RobotModel, what: str, n: int | None = None) -> np.ndarray:
    """Turn controller output into targets in actuator order.

    Parameters
    ----------
    value : array or mapping
        Shape (n_act,) (or (n, n_act) when ``n`` is given), or actuator name to value(s).
    robot : RobotModel
        Gives the actuator names.
    what : str
        Names the controller in error messages.
    n : int, optional
        Number of time steps for vectorised output.
    """
    shape = (robot.n_act,) if n is None else (n, robot.n_act)
    if isinstance(value, Mapping):
        out = np.zeros(shape)
        index = {name: i for i, name in enumerate(robot.actuator_names)}
        for name, v in value.items():
            if name not in index:
                raise ControllerError(f"{what}: output {name!r} names no actuator"
                                      f"{close_matches(str(name), robot.actuator_names)}")
            out[..., index[name]] = v
        return out
    arr = np.asarray(value, dtype=float)
    if arr.shape != shape:
        raise ControllerError(f"{what}: expected targets of shape {shape}, got {arr.shape}")
    return arr


class ControlSource:
    """Open-loop targets produced chunk by chunk (so an aborted episode stops computing them).

    Subclasses implement :meth:`take`.
    """

    def take(self, n: int) -> tuple[np.ndarray, int, str]:
        """The next ``n`` control steps.

        Returns
        -------
        controls : array, shape (n, n_act)
        valid : int
            Number of leading rows that are valid (``n`` unless the controller failed).
        reason : str
            Why fewer than ``n`` rows are valid; empty otherwise.
        """
        raise NotImplementedError


class ArraySource(ControlSource):
    """A precomputed control sequence, shape (n_steps, n_act)."""

    def __init__(self, controls: np.ndarray, name: str = "sequence", dt: float = 0.01) -> None:
        self.controls = np.asarray(controls, dtype=float)
        self.name = name
        self.dt = dt
        self.k = 0

    def take(self, n: int) -> tuple[np.ndarray, int, str]:
        rows = self.controls[self.k:self.k + n]
        out = np.zeros((n, self.controls.shape[1]))
        out[: rows.shape[0]] = rows
        valid = min(_first_invalid(rows), rows.shape[0])
        reason = ""
        if valid < n:
            reason = f"invalid action (non-finite) at t = {(self.k + valid) * self.dt:.3f} s"
        self.k += n
        return out, valid, reason


class _GraphSource(ControlSource):
    """Steps a graph one control step at a time, so a fault is located to its step."""

    def __init__(self, ctrl: _GraphController, dt: float) -> None:
        self.ctrl = ctrl
        self.dt = dt
        self.k = 0
        self.failed = ""
        ctrl.ev.reset()
        self._x = np.zeros(len(ctrl.in_idx))

    def take(self, n: int) -> tuple[np.ndarray, int, str]:
        ctrl = self.ctrl
        out = np.zeros((n, ctrl.robot.n_act))
        if self.failed:
            return out, 0, self.failed
        x, step, cols = self._x, ctrl.ev.step, ctrl.out_idx
        for j in range(n):
            if ctrl.uses_time:
                x[:] = (self.k + j) * self.dt
            try:
                out[j, cols] = step(x)
            except Exception as exc:  # noqa: BLE001 - a controller fault fails the evaluation
                self.failed = (f"{ctrl.name} raised {type(exc).__name__}: {exc} "
                               f"at t = {(self.k + j) * self.dt:.3f} s")
                self.k += n
                return out, j, self.failed
        valid = _first_invalid(out)
        reason = ""
        if valid < n:
            reason = f"invalid action (non-finite) at t = {(self.k + valid) * self.dt:.3f} s"
            self.failed = reason
        self.k += n
        return out, valid, reason


class _FunctionSource(ControlSource):
    def __init__(self, ctrl: _OpenLoopController, dt: float) -> None:
        self.ctrl = ctrl
        self.dt = dt
        self.k = 0

    def take(self, n: int) -> tuple[np.ndarray, int, str]:
        times = (self.k + np.arange(n)) * self.dt
        try:
            out = np.array(targets_from(self.ctrl.ol.fn(times), self.ctrl.robot, self.ctrl.name, n=n),
                           dtype=float)
        except Exception as exc:  # noqa: BLE001
            self.k += n
            return (np.zeros((n, self.ctrl.robot.n_act)), 0,
                    f"{self.ctrl.name} raised {type(exc).__name__}: {exc} at t = {times[0]:.3f} s")
        valid = _first_invalid(out)
        reason = f"invalid action (non-finite) at t = {(self.k + valid) * self.dt:.3f} s" if valid < n else ""
        self.k += n
        return out, valid, reason


class _SequenceBlock:
    """The targets of one or more open-loop graphs of one structure, computed together.

    ``ev`` is a batched evaluator with one instance per graph (``ev.run`` of inputs of
    shape (n_steps, size, n_in) gives outputs of shape (n_steps, size, n_out)). Steps are
    computed in growing pieces (see :data:`GROWTH`), at most ``horizon`` in all, and kept
    as ``run`` returns them.
    """

    def __init__(self, ev: Any, size: int, ctrl: _GraphController, dt: float,
                 horizon: int | None) -> None:
        self.ev = ev
        self.size = size
        self.out_idx = ctrl.out_idx
        self.n_in = len(ctrl.in_idx)
        self.uses_time = ctrl.uses_time
        self.n_act = ctrl.robot.n_act
        self.dt = dt
        self.horizon = horizon
        self.done = 0
        self.pieces: list[tuple[int, np.ndarray]] = []  # (first step, outputs (n, size, n_out))
        self.error = ""  # why the steps from ``self.done`` on are not valid
        ev.reset()

    def ensure(self, end: int) -> None:
        """Compute the targets of all steps before ``end`` (if the evaluation allows)."""
        if self.error or self.done >= end:
            return
        n = max(end - self.done, GROWTH * self.done)
        if self.horizon is not None:
            n = max(end - self.done, min(n, self.horizon - self.done))
        x = np.zeros((n, self.size, self.n_in))
        if self.uses_time:
            x[:] = ((self.done + np.arange(n)) * self.dt)[:, None, None]
        try:
            y = np.asarray(self.ev.run(x), dtype=float).reshape(n, self.size, len(self.out_idx))
        except Exception as exc:  # noqa: BLE001 - a controller fault fails the evaluation
            self.error = f"raised {type(exc).__name__}: {exc} at t = {self.done * self.dt:.3f} s"
            return
        self.pieces.append((self.done, y))
        self.done += n

    def rows(self, index: int, k: int, n: int) -> tuple[np.ndarray, int]:
        """Targets of graph ``index`` for steps ``k`` to ``k + n``, shape (n, n_act), and
        how many of them were computed."""
        self.ensure(k + n)
        out = np.zeros((n, self.n_act))
        for start, y in self.pieces:
            lo, hi = max(k, start), min(k + n, start + y.shape[0])
            if lo < hi:
                out[lo - k:hi - k, self.out_idx] = y[lo - start:hi - start, index]
        return out, max(0, min(k + n, self.done) - k)

    def source(self, index: int, name: str) -> ControlSource:
        """The control source of graph ``index``."""
        return _BlockSource(self, index, name)


class _BlockSource(ControlSource):
    """One graph's rows of a :class:`_SequenceBlock`."""

    def __init__(self, block: _SequenceBlock, index: int, name: str) -> None:
        self.block = block
        self.index = index
        self.name = name
        self.k = 0

    def take(self, n: int) -> tuple[np.ndarray, int, str]:
        b = self.block
        out, computed = b.rows(self.index, self.k, n)
        valid = min(_first_invalid(out[:computed]), computed)
        if valid < n and valid == computed:
            reason = f"{self.name} {b.error}"
        elif valid < n:
            reason = f"invalid action (non-finite) at t = {(self.k + valid) * b.dt:.3f} s"
        else:
            reason = ""
        self.k += n
        return out, valid, reason


def _stack_item(ctrl: _GraphController) -> tuple[Any, Any] | None:
    """A bagel Graph or single-instance Evaluator that ``bagel.Evaluator.stack`` accepts
    for this controller, and its structure key; None when the graph is to be stepped."""
    import bagel

    if ctrl.key is not None:
        return ctrl.graph, ctrl.key
    if _is_bagel_graph(ctrl.graph):
        return None  # extern nodes
    try:
        item = ctrl.graph.compile()  # a wrapper holding a compiled evaluator
    except Exception:  # noqa: BLE001 - not ours to judge: step it as before
        return None
    if not (isinstance(item, bagel.Evaluator) and item.batch is None):
        return None
    key = bagel.structure_key(item.graph)
    return None if key is None else (item, key)


def graph_sources(controllers: list[BoundController], dt: float,
                  horizon: int | None = None) -> list[ControlSource]:
    """Control sources of open-loop graph controllers, computed together per structure.

    Graphs of one structure (``bagel.structure_key``) share one batched evaluator
    (``bagel.Evaluator.stack``); each graph's targets are exactly those of stepping it alone.
    Other open-loop controllers get their own :meth:`BoundController.source`.

    Parameters
    ----------
    controllers : list of BoundController
        Open-loop controllers bound to one robot.
    dt : float
        Control period (s).
    horizon : int, optional
        Control steps of an episode (nothing beyond it is computed).
    """
    import bagel

    sources: list[ControlSource | None] = [None] * len(controllers)
    groups: dict[Any, list[tuple[int, Any]]] = {}
    for i, ctrl in enumerate(controllers):
        found = _stack_item(ctrl) if isinstance(ctrl, _GraphController) and ctrl.open_loop else None
        if found is None:
            sources[i] = ctrl.source(dt, horizon)
            continue
        groups.setdefault(found[1], []).append((i, found[0]))
    for key, members in groups.items():
        try:
            ev = bagel.Evaluator.stack([item for _, item in members], keys=[key] * len(members))
        except Exception:  # noqa: BLE001 - a bad graph must not fail its companions
            for i, _ in members:
                sources[i] = _GraphSource(controllers[i], dt)  # type: ignore[arg-type]
            continue
        first = controllers[members[0][0]]
        block = _SequenceBlock(ev, len(members), first, dt, horizon)  # type: ignore[arg-type]
        for j, (i, _) in enumerate(members):
            sources[i] = block.source(j, controllers[i].name)
    return sources  # type: ignore[return-value]


def population_sources(graph: Any, robot: RobotModel, params: np.ndarray, dt: float,
                       horizon: int | None = None) -> list[ControlSource]:
    """Sources for a population of same-structure open-loop graphs (``params`` rows)."""
    probe = bind_controller(graph, robot)
    if not isinstance(probe, _GraphController) or not probe.open_loop:
        raise ControllerError("population_sources needs an open-loop BAGEL graph")
    params = np.atleast_2d(np.asarray(params, dtype=float))
    ev = graph.compile(batch=params.shape[0])
    ev.set_parameters(params)
    block = _SequenceBlock(ev, params.shape[0], probe, dt, horizon)
    return [block.source(i, probe.name) for i in range(params.shape[0])]


class BoundController:
    """A controller bound to one robot.

    Attributes
    ----------
    open_loop : bool
        True when the targets depend on time only (the rollout path may be used).
    name : str
        What the controller is, for messages.
    """

    open_loop = False
    name = "controller"

    def reset(self) -> None:
        """Clear internal state before an episode."""

    def act(self, time: float, obs: np.ndarray) -> np.ndarray:
        """Targets, shape (n_act,), for the observation ``obs`` at ``time`` (s)."""
        raise NotImplementedError

    def source(self, dt: float, horizon: int | None = None) -> ControlSource:
        """A fresh open-loop control source with control period ``dt`` (s).

        ``horizon`` (control steps of the episode, if known) bounds what is computed ahead.

        Raises
        ------
        ControllerError
            For a closed-loop controller.
        """
        raise ControllerError(f"{self.name} is closed-loop; it has no open-loop sequence")

    def sequence(self, n_steps: int, dt: float) -> tuple[np.ndarray, int, str]:
        """Open-loop targets for ``n_steps`` control steps of ``dt`` seconds.

        Returns
        -------
        controls : array, shape (n_steps, n_act)
        end : int
            First control step whose targets are invalid (``n_steps`` if none is).
        reason : str
            Why the sequence ends early; empty otherwise.
        """
        controls, valid, reason = self.source(dt, n_steps).take(n_steps)
        return controls, valid, reason


def _first_invalid(controls: np.ndarray) -> int:
    bad = ~np.isfinite(controls).all(axis=1)
    return int(np.argmax(bad)) if bad.any() else controls.shape[0]


class _GraphController(BoundController):
    def __init__(self, graph: Any, robot: RobotModel, source: str) -> None:
        self.graph = graph
        self.robot = robot
        self.name = f"graph {source}"
        obs_index = {name: i for i, name in enumerate(robot.observation_names)}
        act_index = {name: i for i, name in enumerate(robot.actuator_names)}
        inputs = list(graph.input_names)
        outputs = list(graph.output_names)
        for name in inputs:
            if name not in obs_index:
                raise ControllerError(f"{self.name}: input {name!r} matches no observation"
                                      f"{close_matches(name, obs_index)}")
        seen = set()
        for name in outputs:
            if name not in act_index:
                raise ControllerError(f"{self.name}: output {name!r} names no actuator"
                                      f"{close_matches(name, act_index)}")
            if name in seen:
                raise ControllerError(f"{self.name}: output {name!r} appears twice")
            seen.add(name)
        self.in_idx = np.array([obs_index[n] for n in inputs], dtype=np.intp)
        self.out_idx = np.array([act_index[n] for n in outputs], dtype=np.intp)
        self.open_loop = set(inputs) <= {"time"}
        self.uses_time = "time" in inputs
        self._ev = None
        self.key = None  # bagel.structure_key of a BAGEL graph (None: not shareable)
        if _is_bagel_graph(graph):
            from bagel.compile_cache import compiled_for
            from bagel.structure import parameter_table, structure_key

            self.key = structure_key(graph)
            compiled_for(graph, self.key)  # a bad graph is an error here; code comes later
            parameter_table(graph)
        else:
            self._ev = graph.compile()
        self._targets = np.zeros(robot.n_act)

    @property
    def ev(self) -> Any:
        """The graph's single-instance evaluator (compiled on first use)."""
        if self._ev is None:
            self._ev = self.graph.compile()
        return self._ev

    def reset(self) -> None:
        self.ev.reset()

    def act(self, time: float, obs: np.ndarray) -> np.ndarray:
        y = np.asarray(self.ev.step(obs[self.in_idx]), dtype=float)
        targets = np.zeros(self.robot.n_act)
        targets[self.out_idx] = y
        return targets

    def source(self, dt: float, horizon: int | None = None) -> ControlSource:
        if self.open_loop and _stack_item(self) is not None:
            return graph_sources([self], dt, horizon)[0]
        return _GraphSource(self, dt)


class _BehaviorController(BoundController):
    def __init__(self, behavior: Any, robot: RobotModel) -> None:
        self.behavior = behavior
        self.robot = robot
        self.name = f"behavior {type(behavior).__name__}"
        if hasattr(behavior, "init"):
            behavior.init(len(robot.observation_names), robot.n_act)
        self._out = np.zeros(robot.n_act)

    def reset(self) -> None:
        if hasattr(self.behavior, "reset"):
            self.behavior.reset()

    def act(self, time: float, obs: np.ndarray) -> np.ndarray:
        self.behavior.set_inputs(obs)
        self.behavior.step()
        self.behavior.get_outputs(self._out)
        return self._out.copy()


class _CallableController(BoundController):
    def __init__(self, fn: Callable, robot: RobotModel) -> None:
        self.fn = fn
        self.robot = robot
        self.name = f"callable {getattr(fn, '__name__', type(fn).__name__)}"

    def act(self, time: float, obs: np.ndarray) -> np.ndarray:
        return targets_from(self.fn(time, obs), self.robot, self.name)


class _OpenLoopController(BoundController):
    open_loop = True

    def __init__(self, ol: OpenLoop, robot: RobotModel) -> None:
        self.ol = ol
        self.robot = robot
        self.name = f"open-loop {getattr(ol.fn, '__name__', type(ol.fn).__name__)}"

    def act(self, time: float, obs: np.ndarray) -> np.ndarray:
        return targets_from(self.ol.fn(np.array([time])), self.robot, self.name, n=1)[0]

    def source(self, dt: float, horizon: int | None = None) -> ControlSource:
        return _FunctionSource(self, dt)


def _is_bagel_graph(obj: Any) -> bool:
    try:
        import bagel
    except ImportError:  # pragma: no cover - bagel ships with pybolero
        return False
    return isinstance(obj, bagel.Graph)


def bind_controller(controller: Any, robot: RobotModel) -> BoundController:
    """Bind any accepted controller (see the module docstring) to ``robot``.

    Raises
    ------
    ControllerError
        For an output that names no actuator or an input that names no observation
        (with close matches), or a type that is not a controller.
    """
    if isinstance(controller, BoundController):
        return controller
    if isinstance(controller, str | Path):
        return _GraphController(load_graph(controller), robot, str(controller))
    if is_graph(controller):
        source = getattr(controller, "path", None) or getattr(controller, "name", None) or "(in memory)"
        return _GraphController(controller, robot, str(source))
    if isinstance(controller, OpenLoop):
        return _OpenLoopController(controller, robot)
    if all(hasattr(controller, a) for a in ("set_inputs", "step", "get_outputs")):
        return _BehaviorController(controller, robot)
    if callable(controller):
        return _CallableController(controller, robot)
    raise ControllerError(f"cannot use a {type(controller).__name__} as a controller: expected a "
                          "BAGEL graph or its path, a Behavior, OpenLoop(fn) or f(t, obs)")
