"""Binding a controller to a robot: graph ports to actuators and observations, by name.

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

Actuators that a controller does not drive hold the target 0. Binding checks every name
once (a graph output that names no actuator is an error, with the close matches); a bound
controller steps closed loop with :meth:`BoundController.act`. The open-loop targets of
bound controllers, computed ahead, come from :mod:`locomotion_env.batching`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

import bagel
from bagel.compile_cache import compiled_for
from bagel.errors import did_you_mean

from .errors import ControllerError
from .robot import RobotModel

__all__ = ["OpenLoop", "open_loop_inputs", "BoundController", "GraphBinding", "OpenLoopBinding", "bind_controller",
           "is_graph", "load_graph", "targets_from"]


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
    """Load a BAGEL graph file (``bagel.load_graph``)."""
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

    Returns
    -------
    targets : array, shape (n_act,) or (n, n_act)
        Joint targets (rad for the EASY4-like robot).
    """
    shape = (robot.n_act,) if n is None else (n, robot.n_act)
    if isinstance(value, Mapping):
        out = np.zeros(shape)
        index = {name: i for i, name in enumerate(robot.actuator_names)}
        for name, v in value.items():
            if name not in index:
                raise ControllerError(f"{what}: output {name!r} names no actuator"
                                      f"{did_you_mean(str(name), robot.actuator_names)}")
            out[..., index[name]] = v
        return out
    arr = np.asarray(value, dtype=float)
    if arr.shape != shape:
        raise ControllerError(f"{what}: expected targets of shape {shape}, got {arr.shape}")
    return arr


def open_loop_inputs(input_names) -> bool:
    """True when a graph with these INPUT names is open loop (it reads at most ``time``)."""
    return set(input_names) <= {"time"}


class BoundController:
    """A controller bound to one robot.

    Subclasses implement :meth:`act` (closed loop). An open-loop controller sets
    ``open_loop``; its targets, computed ahead, come from
    :func:`locomotion_env.batching.control_sources` (a subclass of your own may give a
    ``source(dt, horizon)`` method returning a :class:`~locomotion_env.batching.ControlSource`).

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


class GraphBinding(BoundController):
    """A BAGEL graph bound to a robot: which observation feeds which input, which output
    drives which actuator.

    Attributes
    ----------
    graph : bagel.Graph or graph-like
        The controller.
    in_idx, out_idx : array of int
        Observation index of each graph input; actuator index of each graph output.
    uses_time : bool
        True when the graph reads the ``time`` observation.
    key : object or None
        ``bagel.structure_key`` of a ``bagel.Graph`` (None for another graph type): graphs
        with equal keys can be computed as one batch.
    """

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
                raise ControllerError(f"{self._where(name)}: input {name!r} matches no observation"
                                      f"{did_you_mean(name, obs_index)}")
        seen = set()
        for name in outputs:
            if name not in act_index:
                raise ControllerError(f"{self._where(name)}: output {name!r} names no actuator"
                                      f"{did_you_mean(name, act_index)}")
            if name in seen:
                raise ControllerError(f"{self._where(name)}: output {name!r} appears twice")
            seen.add(name)
        self.in_idx = np.array([obs_index[n] for n in inputs], dtype=np.intp)
        self.out_idx = np.array([act_index[n] for n in outputs], dtype=np.intp)
        self.open_loop = open_loop_inputs(inputs)
        self.uses_time = "time" in inputs
        self._ev = None
        self.key = None
        if isinstance(graph, bagel.Graph):
            self.key = bagel.structure_key(graph)
            compiled_for(graph, self.key)  # a bad graph is an error here; code comes later
            bagel.parameter_table(graph)
        else:
            self._ev = graph.compile()

    def _where(self, node_name: str) -> str:
        """``file:line`` of the graph node ``node_name`` where known, else the graph's name."""
        try:
            location = self.graph.node_by_name(node_name).location
        except Exception:  # another graph type, or a name shared by several nodes
            location = None
        return f"{location}: node {node_name!r}" if location is not None else self.name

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


class OpenLoopBinding(BoundController):
    """An :class:`OpenLoop` function bound to a robot (targets by actuator name or order)."""

    open_loop = True

    def __init__(self, ol: OpenLoop, robot: RobotModel) -> None:
        self.ol = ol
        self.robot = robot
        self.name = f"open-loop {getattr(ol.fn, '__name__', type(ol.fn).__name__)}"

    def act(self, time: float, obs: np.ndarray) -> np.ndarray:
        return targets_from(self.ol.fn(np.array([time])), self.robot, self.name, n=1)[0]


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
        return GraphBinding(load_graph(controller), robot, str(controller))
    if is_graph(controller):
        # the file a loaded graph came from, so that errors name it
        source = (getattr(controller, "source", None) or getattr(controller, "path", None)
                  or getattr(controller, "name", None) or "(in memory)")
        return GraphBinding(controller, robot, str(source))
    if isinstance(controller, OpenLoop):
        return OpenLoopBinding(controller, robot)
    if all(hasattr(controller, a) for a in ("set_inputs", "step", "get_outputs")):
        return _BehaviorController(controller, robot)
    if callable(controller):
        return _CallableController(controller, robot)
    raise ControllerError(f"cannot use a {type(controller).__name__} as a controller: expected a "
                          "BAGEL graph or its path, a Behavior, OpenLoop(fn) or f(t, obs)")
