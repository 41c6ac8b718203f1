"""Any BAGEL graph as a bolero_core :class:`~bolero_core.representation.BlackBoxBehavior`.

The one adapter between bagel and BOLeRo's interfaces; it lives above bagel, which stays
standalone. The behaviour's parameter vector is the graph's parameter view (the declared,
bounded parameters by default, or every weight, bias and default); its inputs and outputs
are the graph's INPUT and OUTPUT nodes in file order. With ``ignore_inputs=True`` an
open-loop graph (no INPUT nodes, such as the EASY4 CPG) runs in an environment that offers
observations anyway, so that BOLeRo's optimizers can tune the graph that SABRE evolves::

    BehaviorSearch:
      type: black_box_search
      behavior:
        type: graph_behavior
        graph: easy4_cpg.yml
        ignore_inputs: true
        clip: true
      optimizer:
        type: cmaes_optimizer

(``type: open_loop_graph_behavior`` is the same with ``ignore_inputs`` and ``clip`` on,
see :mod:`bolero_core.representation.open_loop_graph`.)
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from bagel.errors import BagelError, did_you_mean
from bagel.io import load_graph
from bagel.model import Graph
from bagel.parameters import ParameterView
from bolero_data import find_graph

from .base import BlackBoxBehavior

__all__ = ["GraphBehavior", "PARAMETER_SETS"]

#: Choices of the ``parameters`` argument.
PARAMETER_SETS = ("declared", "all")


class GraphBehavior(BlackBoxBehavior):
    """A BAGEL graph as a black-box behaviour for BOLeRo's optimizers.

    Every argument has a default, so that the behaviour is default-constructible as
    BOLeRo's conformance checks expect (construct, ``init(0, 0)``, step).

    Parameters
    ----------
    graph : Graph or str or Path, optional
        The graph, or a graph file to load: looked up next to the configuration file
        (``config_dir``), then as given, then among the shipped graphs
        (``bolero_data.find_graph``). A Graph is copied. Default: an empty graph (no
        inputs, outputs or parameters), which does nothing; give a graph for real use.
    parameters : {"declared", "all"}
        Which parameters form the vector: the ones in the graph's ``parameters:`` section
        (with their bounds), or every weight, bias and default (unbounded where undeclared).
    clip : bool
        If true, :meth:`set_params` clips values into the bounds instead of raising.
    backend : {"compiled", "interpreter"}
        Evaluator back-end.
    search_path : list of str, optional
        Extra folders for sub-graph files when ``graph`` is a path.
    ignore_inputs : bool
        If true, the environment's observations are ignored: :meth:`init` accepts any
        number of them and :meth:`set_inputs` does nothing. Only for a graph without INPUT
        nodes (an open-loop controller); a graph that reads inputs is refused.
    config_dir : str, optional
        Folder of the configuration file (the config runner sets it).

    Attributes
    ----------
    graph : Graph
        The behaviour's own graph; :meth:`set_params` writes into it.
    parameter_names : list of str
        Names of the parameter vector's entries.
    lower, upper : array, shape (n_params,)
        Bounds of the parameters.
    input_names, output_names : list of str
        Graph inputs and outputs, in the order of :meth:`set_inputs` / :meth:`get_outputs`.
    """

    ignore_inputs = False  # the value of instances pickled before the option existed
    source_names: list[str] | None = None  # set by set_input_names (instances pickled before)
    _pick: list[int] | None = None

    def __init__(self, graph: Graph | str | os.PathLike | None = None,
                 parameters: str = "declared", clip: bool = False, backend: str = "compiled",
                 search_path: list[str] | None = None, ignore_inputs: bool = False,
                 config_dir: str | None = None) -> None:
        if parameters not in PARAMETER_SETS:
            raise BagelError(f"parameters must be one of {PARAMETER_SETS}, got {parameters!r}"
                             f"{did_you_mean(parameters, PARAMETER_SETS)}")
        if graph is None:
            graph = Graph()
        elif isinstance(graph, str | os.PathLike | Path):
            graph = load_graph(_find(Path(graph), config_dir), search_path=search_path)
        elif isinstance(graph, Graph):
            graph = graph.copy()
        else:
            raise BagelError(f"expected a Graph or a graph file, got {type(graph).__name__}")
        if ignore_inputs and graph.input_names:
            raise BagelError(f"ignore_inputs=True needs a graph without inputs, but this one "
                             f"reads {', '.join(graph.input_names)}; use ignore_inputs=False "
                             "and give it the environment's observations")
        self.graph = graph
        self.parameters = parameters
        self.clip = bool(clip)
        self.backend = backend
        self.ignore_inputs = bool(ignore_inputs)
        self._build()

    def _build(self) -> None:
        view = ParameterView(self.graph, declared_only=self.parameters == "declared")
        if self.parameters == "declared" and len(view) == 0 and len(ParameterView(self.graph)):
            raise BagelError("the graph declares no parameters (no 'parameters:' section); "
                             "use parameters='all' to tune every weight, bias and default")
        self._view = view
        self.parameter_names = list(view.names)
        self.lower, self.upper = view.lower.copy(), view.upper.copy()
        self.input_names = self.graph.input_names
        self.output_names = self.graph.output_names
        self._ev = self.graph.compile(backend=self.backend, parameters=view)
        self._inputs = np.zeros(len(self.input_names))
        self._outputs = np.zeros(len(self.output_names))

    # ---------------------------------------------------------------- pickling
    def __getstate__(self) -> dict:
        # The evaluator may hold generated code; rebuild it from the graph instead.
        state = self.__dict__.copy()
        for key in ("_ev", "_view"):
            state.pop(key, None)
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        inputs, outputs = self._inputs, self._outputs
        self._build()
        self._inputs, self._outputs = inputs, outputs

    # --------------------------------------------------------------- Behavior
    def set_input_names(self, names: Sequence[str]) -> None:
        """Read the graph's inputs by name from an environment that names its outputs.

        The controller calls this when the environment has ``observation_names`` (the
        locomotion environment's 43 observations): then :meth:`init` expects
        ``len(names)`` inputs and :meth:`set_inputs` takes the whole observation vector and
        gives each INPUT node the entry of its name, so a graph that reads ``yaw_rate`` and
        ``roll`` runs in it. Without it the inputs are matched by position.

        Raises
        ------
        BagelError
            If a graph input is not among ``names``.
        """
        names = [str(n) for n in names]
        index = {n: i for i, n in enumerate(names)}
        missing = [n for n in self.input_names if n not in index]
        if missing:
            raise BagelError(f"graph input {missing[0]!r} is not among the environment's "
                             f"outputs{did_you_mean(missing[0], names)}")
        self.source_names = names
        self._pick = [index[n] for n in self.input_names]

    def init(self, n_inputs: int, n_outputs: int) -> None:
        """Check that the environment's sizes match the graph's inputs and outputs.

        With ``ignore_inputs`` only the outputs are checked; after
        :meth:`set_input_names`, ``n_inputs`` must be the number of names.

        Raises
        ------
        BagelError
            If ``n_outputs`` (or, without ``ignore_inputs``, ``n_inputs``) differs from
            the graph's.
        """
        if self.ignore_inputs:
            if n_outputs != len(self.output_names):
                raise BagelError(f"the environment takes {n_outputs} actions, the graph has "
                                 f"{len(self.output_names)} outputs")
            return
        if self.source_names is not None:
            if n_inputs != len(self.source_names) or n_outputs != len(self.output_names):
                raise BagelError(f"the environment has {n_inputs} outputs and {n_outputs} "
                                 f"inputs, but names {len(self.source_names)} outputs and the "
                                 f"graph has {len(self.output_names)} outputs")
            return
        if n_inputs != len(self.input_names) or n_outputs != len(self.output_names):
            raise BagelError(f"the environment has {n_inputs} outputs and {n_outputs} inputs, "
                             f"the graph {len(self.input_names)} inputs "
                             f"({', '.join(self.input_names) or 'none'}) and "
                             f"{len(self.output_names)} outputs")

    def set_meta_parameters(self, keys: Sequence[str], meta_parameters: Sequence) -> None:
        """Set graph parameters by name (any name of the full parameter view).

        Setting a parameter that is not part of the parameter vector (say a constant such as
        ``phase.dt.bias``) rebuilds the evaluator, which resets the graph's state.

        Parameters
        ----------
        keys : sequence of str
            Parameter names, e.g. ``"phase.frequency.bias"``.
        meta_parameters : sequence of float
            Their values, checked against the declared bounds.
        """
        full = ParameterView(self.graph)
        values = full.get()
        for key, value in zip(keys, meta_parameters, strict=True):
            values[full.index(key)] = float(value)
        full.set(values)
        if all(key in self._view.names for key in keys):
            self._ev.set_parameters(self._view.get())
        else:  # a value outside the vector: rebuild the evaluator (its state is reset)
            self._build()

    def set_inputs(self, inputs: np.ndarray) -> None:
        """Give the graph its next input values, shape (n_inputs,), in graph order.

        With ``ignore_inputs`` the values (any number) are ignored; after
        :meth:`set_input_names`, the environment's whole output vector, picked by name.
        """
        if self.ignore_inputs:
            return
        x = np.asarray(inputs, dtype=float).reshape(-1)
        if self._pick is not None:
            if x.shape != (len(self.source_names),):
                raise BagelError(f"expected inputs of shape ({len(self.source_names)},), "
                                 f"got {x.shape}")
            self._inputs[:] = x[self._pick]
            return
        if x.shape != self._inputs.shape:
            raise BagelError(f"expected inputs of shape {self._inputs.shape}, got {x.shape}")
        self._inputs[:] = x

    def step(self) -> None:
        """Run one graph step on the last inputs."""
        self._outputs = np.asarray(self._ev.step(self._inputs), dtype=float)

    def get_outputs(self, outputs: np.ndarray) -> None:
        """Write the last step's outputs, shape (n_outputs,), into ``outputs``."""
        outputs[:] = self._outputs

    # ------------------------------------------------------- BlackBoxBehavior
    def get_n_params(self) -> int:
        """Number of parameters."""
        return len(self.parameter_names)

    def get_params(self) -> np.ndarray:
        """Current parameters, shape (n_params,)."""
        return self._view.get()

    def set_params(self, params: np.ndarray) -> None:
        """Replace the parameters, shape (n_params,) (clipped if ``clip``, else checked).

        Raises
        ------
        BagelError
            Wrong shape, NaN, or (without ``clip``) a value outside its bounds.
        """
        p = np.asarray(params, dtype=float)
        if p.shape != (self.get_n_params(),):
            raise BagelError(f"expected parameters of shape ({self.get_n_params()},), "
                             f"got {p.shape}")
        if self.clip:
            p = np.clip(p, self.lower, self.upper)
        self._view.set(p)
        self._ev.set_parameters(p)

    def reset(self) -> None:
        """Reset the graph's state (edge values 0, extern nodes reset) before an episode."""
        self._ev.reset()
        self._inputs[:] = 0.0
        self._outputs = np.zeros(len(self.output_names))


def _find(path: Path, config_dir: str | None) -> Path:
    """A graph file next to the configuration file, else as given, else a shipped one."""
    if not path.is_absolute() and config_dir is not None and (Path(config_dir) / path).is_file():
        return Path(config_dir) / path
    found = find_graph(path)
    if found is None:
        raise BagelError(f"{path}: no such graph file or shipped graph")
    return found
