"""The public evaluator: steps one graph instance or a batch of instances.

Back-ends (all compute the same numbers; tests hold them to 1e-12):

``"interpreter"``
    The reference interpreter (:mod:`bagel.interpreter`), slow and simple.
``"compiled"``
    Generated straight-line code: plain Python floats and :mod:`math` for one instance
    (:mod:`bagel.codegen_scalar`), one preallocated numpy operation per step of a node for a
    batch (:mod:`bagel.codegen_batch`).

Parameters of the graph (see :class:`bagel.ParameterView`) can be replaced after compiling
with :meth:`Evaluator.set_parameters`; a batched evaluator accepts one vector per instance, so
a population of graphs with the same structure and different parameters runs as one batch.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .errors import BagelError, did_you_mean
from .model import Graph
from .parameters import ParameterView, iter_slots

__all__ = ["Evaluator", "BACKENDS"]



BACKENDS = ("interpreter", "compiled")


class Evaluator:
    """Steps a graph: one instance, or ``batch`` instances at once.

    Parameters
    ----------
    graph : Graph
        A valid graph; it is copied, so later edits do not affect the evaluator.
    batch : int, optional
        Number of instances stepped together (values are then arrays of shape (batch,)).
    backend : {"compiled", "interpreter"}
        Implementation (see the module docstring).
    parameters : ParameterView, optional
        The parameter vector :meth:`set_parameters` takes (default: every parameter,
        ``ParameterView(graph)``). Matched by name, so a view of the original graph works.

    Attributes
    ----------
    input_names, output_names : list of str
        Names of the graph's INPUT and OUTPUT nodes in file order.
    parameter_names : list of str
        Names of the entries of :meth:`set_parameters`' vector.
    batch : int or None
        As given.
    backend : str
        As given.
    """

    def __init__(self, graph: Graph, batch: int | None = None, backend: str = "compiled",
                 parameters: ParameterView | None = None) -> None:
        from .validate import validate

        if backend not in BACKENDS:
            raise BagelError(f"unknown evaluator backend {backend!r}{did_you_mean(backend, BACKENDS)}"
                             f" (choose from {', '.join(BACKENDS)})")
        if batch is not None and (not isinstance(batch, int | np.integer) or batch < 1):
            raise BagelError(f"batch must be a positive integer or None, got {batch!r}")
        validate(graph)
        self.graph = graph.copy()
        self.batch = None if batch is None else int(batch)
        self.backend = backend
        self.input_names = self.graph.input_names
        self.output_names = self.graph.output_names
        self._n_in = len(self.input_names)
        self._n_out = len(self.output_names)
        self._full = ParameterView(self.graph)
        self._table: list = self._full.get().tolist()
        view = parameters if parameters is not None else self._full
        self._view_lower, self._view_upper = view.lower, view.upper
        self.parameter_names = list(view.names)
        self._view_index = np.array([self._full.index(n) for n in view.names], dtype=int)
        self._engine = self._make_engine()

    def _make_engine(self):
        n = 1 if self.batch is None else self.batch
        if self.backend == "interpreter":
            from .interpreter import Interpreter

            return _ArrayAdapter(Interpreter(self.graph, self.batch, self._table), n,
                                 self.batch is None)
        if self.batch is None:
            from .codegen_scalar import ScalarProgram

            return ScalarProgram(self.graph, self._table)
        from .codegen_batch import BatchProgram

        return BatchProgram(self.graph, self.batch, self._table)

    # ------------------------------------------------------------------ pickling
    def __getstate__(self) -> dict:
        # generated code cannot be pickled: keep what rebuilds it, and the run state
        state = {k: v for k, v in self.__dict__.items() if k != "_engine"}
        if self.backend == "interpreter":
            state["_engine"] = self._engine
        else:
            state["_engine_state"] = self._engine.get_state()
        return state

    def __setstate__(self, state: dict) -> None:
        engine_state = state.pop("_engine_state", None)
        self.__dict__.update(state)
        if "_engine" not in state:
            self._engine = self._make_engine()
            self._engine.set_state(engine_state)

    # --------------------------------------------------------------- properties
    @property
    def n_inputs(self) -> int:
        """Number of graph inputs."""
        return self._n_in

    @property
    def n_outputs(self) -> int:
        """Number of graph outputs."""
        return self._n_out

    @property
    def n_parameters(self) -> int:
        """Length of the vector :meth:`set_parameters` takes."""
        return len(self.parameter_names)

    def __repr__(self) -> str:
        return (f"Evaluator(backend={self.backend!r}, batch={self.batch}, "
                f"inputs={self.input_names}, outputs={self.output_names})")

    # ------------------------------------------------------------------ stepping
    def _coerce_inputs(self, inputs) -> np.ndarray | list:
        n_in = self._n_in
        if isinstance(inputs, Mapping):
            unknown = [k for k in inputs if k not in self.input_names]
            if unknown:
                raise BagelError(f"unknown graph input {unknown[0]!r}"
                                 f"{did_you_mean(unknown[0], self.input_names)}")
            missing = [k for k in self.input_names if k not in inputs]
            if missing:
                raise BagelError(f"missing value for graph input {missing[0]!r} (inputs: "
                                 f"{', '.join(self.input_names)})")
            values = [inputs[k] for k in self.input_names]
            if self.batch is None:
                try:
                    return [float(v) for v in values]
                except (TypeError, ValueError):
                    raise BagelError("graph input values must be numbers") from None
            out = np.empty((n_in, self.batch))
            for i, v in enumerate(values):
                a = np.asarray(v, dtype=float)
                if a.shape not in ((), (self.batch,), (1,)):
                    raise BagelError(f"graph input {self.input_names[i]!r}: expected a number or "
                                     f"shape ({self.batch},), got shape {a.shape}")
                out[i] = a
            return out
        a = np.asarray(inputs, dtype=float)
        if self.batch is None:
            if a.shape != (n_in,):
                raise BagelError(f"expected inputs of shape ({n_in},) in the order "
                                 f"{self.input_names}, got shape {a.shape}")
            return a.tolist()
        if a.shape == (n_in,):
            return np.repeat(a[:, None], self.batch, axis=1)
        if a.shape == (self.batch, n_in):
            return np.ascontiguousarray(a.T)
        raise BagelError(f"expected inputs of shape ({self.batch}, {n_in}) or ({n_in},), "
                         f"got shape {a.shape}")

    def step(self, inputs=()) -> np.ndarray:
        """Run one step.

        Parameters
        ----------
        inputs : dict or array-like
            Either a dict ``input name -> value`` (every input; with a batch each value is a
            number or an array of shape (batch,)), or values in :attr:`input_names` order:
            shape (n_inputs,), or with a batch (batch, n_inputs) or (n_inputs,) (broadcast).

        Returns
        -------
        outputs : array, shape (n_outputs,) or (batch, n_outputs)
            Output values in :attr:`output_names` order.
        """
        return self._engine.step(self._coerce_inputs(inputs))

    def run(self, inputs) -> np.ndarray:
        """Run ``len(inputs)`` steps from the current state.

        Parameters
        ----------
        inputs : array-like, shape (n_steps, n_inputs) or (n_steps, batch, n_inputs)

        Returns
        -------
        outputs : array, shape (n_steps, n_outputs) or (n_steps, batch, n_outputs)
        """
        a = np.asarray(inputs, dtype=float)
        if a.ndim == 1 and self._n_in == 0:
            a = a.reshape(len(a), 0)
        shape = (self._n_out,) if self.batch is None else (self.batch, self._n_out)
        out = np.empty((len(a), *shape))
        for t in range(len(a)):
            out[t] = self.step(a[t])
        return out

    def reset(self) -> None:
        """Set every stored edge value to 0 and reset extern nodes (as after compiling)."""
        self._engine.reset()

    # ---------------------------------------------------------------- parameters
    def get_parameters(self) -> np.ndarray:
        """Current parameter values, shape (n_parameters,) or (batch, n_parameters)."""
        rows = [self._table[i] for i in self._view_index]
        if self.batch is not None and any(isinstance(r, np.ndarray) for r in rows):
            return np.stack([np.broadcast_to(r, (self.batch,)) for r in rows], axis=1)
        return np.array(rows, dtype=float)

    def set_parameters(self, values) -> None:
        """Replace parameter values (the stored edge values are kept).

        Parameters
        ----------
        values : array-like, shape (n_parameters,) or (batch, n_parameters)
            In :attr:`parameter_names` order; one row per instance with a batch.

        Raises
        ------
        BagelError
            Wrong shape, NaN, or a value outside its bounds (naming the parameter).
        """
        v = np.asarray(values, dtype=float)
        n = self.n_parameters
        if v.shape == (n,):
            self._check(v)
            for i, x in zip(self._view_index, v.tolist(), strict=True):
                self._table[i] = x
        elif self.batch is not None and v.shape == (self.batch, n):
            for row in v:
                self._check(row)
            cols = np.ascontiguousarray(v.T)
            for i, col in zip(self._view_index, cols, strict=True):
                self._table[i] = col
        else:
            expected = f"({n},)" if self.batch is None else f"({n},) or ({self.batch}, {n})"
            raise BagelError(f"expected parameter values of shape {expected}, got {v.shape}")
        self._engine.set_table(self._table)

    def _check(self, v: np.ndarray) -> None:
        bad = ~((self._view_lower <= v) & (v <= self._view_upper))
        if bad.any():
            i = int(np.argmax(bad))
            raise BagelError(f"parameter {self.parameter_names[i]!r}: value {v[i]} is outside "
                             f"its bounds [{self._view_lower[i]}, {self._view_upper[i]}]")


class _ArrayAdapter:
    """Gives the interpreter the engine interface (inputs as list or (n_in, n) array)."""

    def __init__(self, interpreter, n: int, single: bool) -> None:
        self.interpreter = interpreter
        self.n = n
        self.single = single

    def step(self, inputs) -> np.ndarray:
        x = np.asarray(inputs, dtype=float).reshape(-1, self.n)
        out = self.interpreter.step(x)
        return out[:, 0].copy() if self.single else np.ascontiguousarray(out.T)

    def reset(self) -> None:
        self.interpreter.reset()

    def set_table(self, table: list) -> None:
        self.interpreter.set_table(table)


def slot_count(graph: Graph) -> int:
    """Number of parameters of ``graph`` (length of the full parameter view)."""
    return sum(1 for _ in iter_slots(graph))
