"""Run a BAGEL graph as a robot controller: observations in, joint targets out, by name.

This is the integration path for a robot (in Python; the same YAML file also runs in
c_bagel): it needs only bagel. See ``examples/run_graph_in_mujoco.py`` for a MuJoCo loop.
"""

from __future__ import annotations

import os
import time
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from .errors import BagelError
from .io import load_graph
from .model import Graph

__all__ = ["GraphController"]


class GraphController:
    """Step a graph with named observations and get named actuator commands.

    Real-time cost, measured for the shipped ``graphs/easy4_cpg.yml`` (16 outputs, 238
    function nodes, no inputs) on the project's shared 2-core machine, best of 5 x 1000 steps:
    about 0.10 ms per :meth:`step` with the compiled back-end (0.10 ms for :meth:`step_array`),
    i.e. about 1 % of EASY4's 10 ms control period; the interpreter back-end takes about
    17 ms, too slow for real time (docs/cpg.md, "Real-time cost"). :attr:`step_seconds_`
    gives the mean of the running controller, so an integrator can check the budget on the
    target machine.

    Parameters
    ----------
    graph : Graph or str or Path
        The controller, or a graph file to load. A Graph is copied.
    backend : {"compiled", "interpreter", "c", "c_fast"}
        Evaluator back-end (``"c"``: about ten times faster per step, needs a C compiler;
        ``"c_fast"``: within 1e-12 instead of bit for bit, see :mod:`bagel.codegen_c`).
    search_path : list of str, optional
        Extra folders for sub-graph files when ``graph`` is a path.
    strict : bool
        If true, :meth:`step` rejects observation names that are not graph inputs (catches
        misspelt sensor names); by default extra observations are ignored, so a robot can pass
        all its sensors.

    Attributes
    ----------
    input_names : list of str
        Observations the graph reads (its INPUT nodes, in file order).
    actuator_names : list of str
        Commands it writes (its OUTPUT nodes, in file order).
    n_steps_ : int
        Steps since construction.
    step_seconds_ : float
        Mean wall-clock time of one :meth:`step` so far (s), NaN before the first step.
    """

    def __init__(self, graph: Graph | str | os.PathLike, backend: str = "compiled",
                 search_path: list[str] | None = None, strict: bool = False) -> None:
        if isinstance(graph, str | os.PathLike | Path):
            graph = load_graph(graph, search_path=search_path)
        elif isinstance(graph, Graph):
            graph = graph.copy()
        else:
            raise BagelError(f"expected a Graph or a graph file, got {type(graph).__name__}")
        self.graph = graph
        self.strict = bool(strict)
        self._ev = graph.compile(backend=backend)
        self.input_names = list(graph.input_names)
        self.actuator_names = list(graph.output_names)
        self._inputs = np.zeros(len(self.input_names))
        self.n_steps_ = 0
        self._seconds = 0.0

    @property
    def step_seconds_(self) -> float:
        """Mean wall-clock time of one step (s)."""
        return self._seconds / self.n_steps_ if self.n_steps_ else float("nan")

    def reset(self) -> None:
        """Reset the graph's state (as at the start of an episode); keep the timing."""
        self._ev.reset()

    def _read(self, observations: Mapping[str, float] | None) -> np.ndarray:
        obs = {} if observations is None else observations
        if self.strict:
            unknown = [k for k in obs if k not in self.input_names]
            if unknown:
                from .errors import did_you_mean

                raise BagelError(f"observation {unknown[0]!r} is not a graph input"
                                 f"{did_you_mean(unknown[0], self.input_names)}")
        for i, name in enumerate(self.input_names):
            try:
                self._inputs[i] = obs[name]
            except KeyError:
                raise BagelError(f"missing observation {name!r} (the graph reads "
                                 f"{', '.join(self.input_names)})") from None
        return self._inputs

    def step_array(self, observations: Mapping[str, float] | None = None) -> np.ndarray:
        """Like :meth:`step` but return the commands as an array in :attr:`actuator_names` order.

        Returns
        -------
        commands : array, shape (n_actuators,)
            Joint targets (rad for the EASY4 CPG).
        """
        t0 = time.perf_counter()
        y = self._ev.step(self._read(observations))
        self._seconds += time.perf_counter() - t0
        self.n_steps_ += 1
        return y

    def step(self, observations: Mapping[str, float] | None = None) -> dict[str, float]:
        """Run one control step.

        Parameters
        ----------
        observations : dict of str to float, optional
            A value for every graph input (extra keys are ignored unless ``strict``); an
            open-loop graph needs none.

        Returns
        -------
        commands : dict of str to float
            Actuator name -> command (joint target in rad for the EASY4 CPG).

        Raises
        ------
        BagelError
            If an input has no observation (or, with ``strict``, a name is unknown).
        """
        y = self.step_array(observations)
        return dict(zip(self.actuator_names, y.tolist(), strict=True))
