"""The graph evaluator (:class:`GraphEvaluator`): steps one graph instance or a batch of instances.

Back-ends (all compute the same numbers, bit for bit, as c_bagel does: the C library's
functions through :mod:`bagel.libm` everywhere):

``"interpreter"``
    The reference interpreter (:mod:`bagel.interpreter`), slow and simple.
``"compiled"``
    Generated straight-line code: plain Python floats and :mod:`math` for one instance
    (:mod:`bagel.codegen_scalar`), one preallocated numpy operation per step of a node for a
    batch (:mod:`bagel.codegen_batch`). :meth:`GraphEvaluator.run` computes all steps of a known
    input sequence at once (:mod:`bagel.codegen_sequence`), with exactly the numbers of the
    single-instance code, for every instance of a batch. Code is shared between evaluators
    of graphs with the same structure (:mod:`bagel.compile_cache`).

``"c"``
    Generated C built with the system C compiler (:mod:`bagel.codegen_c`), one instance or
    a batch, the compiled single-instance numbers bit for bit; optional (needs ``cc``).

``"c_fast"``
    The same C with ``POW`` of the exponents 2 and -2 as products and of the base e as
    ``exp``: outputs within 1e-12 of the compiled step's, not bit for bit (a CPG's batched
    step about 1.5 times as fast as ``"c"``; a single instance slower than ``"c"``).

Parameters of the graph (see :class:`bagel.ParameterView`) can be replaced after compiling
with :meth:`GraphEvaluator.set_parameters`; a batched evaluator accepts one vector per instance, so
a population of graphs with the same structure and different parameters runs as one batch
(:meth:`GraphEvaluator.stack` builds one from the graphs themselves).

``Evaluator`` is the former name of :class:`GraphEvaluator`, kept as an alias so that
existing code keeps working; the batch-of-candidates interface of the evolution is
``bolero_core.evaluation.Evaluator``, a different thing.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from .errors import BagelError, did_you_mean
from .model import Graph
from .parameters import ParameterView, iter_slots
from .structure import parameter_table, structure_key

__all__ = ["GraphEvaluator", "Evaluator", "BACKENDS"]



BACKENDS = ("interpreter", "compiled", "c", "c_fast")


class GraphEvaluator:
    """Steps a graph: one instance, or ``batch`` instances at once.

    Parameters
    ----------
    graph : Graph
        A valid graph; it is copied, so later edits do not affect the evaluator.
    batch : int, optional
        Number of instances stepped together (values are then arrays of shape (batch,)).
    backend : {"compiled", "interpreter", "c", "c_fast"}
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
        self._setup(graph, batch, backend, parameters)

    def _setup(self, graph: Graph, batch: int | None, backend: str,
               parameters: ParameterView | None, key=None) -> None:
        from .compile_cache import compiled_for

        if backend not in BACKENDS:
            raise BagelError(f"unknown evaluator backend {backend!r}{did_you_mean(backend, BACKENDS)}"
                             f" (choose from {', '.join(BACKENDS)})")
        if batch is not None and (not isinstance(batch, int | np.integer) or batch < 1):
            raise BagelError(f"batch must be a positive integer or None, got {batch!r}")
        # checks the graph (once per structure)
        shared = compiled_for(graph) if key is None else compiled_for(graph, key)
        self.graph = graph.copy()
        self.batch = None if batch is None else int(batch)
        self.backend = backend
        self.input_names = self.graph.input_names
        self.output_names = self.graph.output_names
        self._n_in = len(self.input_names)
        self._n_out = len(self.output_names)
        self._shared = shared
        self._table: list = parameter_table(self.graph).tolist()
        if parameters is None:
            names, self._view_lower, self._view_upper = shared.names, shared.lower, shared.upper
        else:
            names = parameters.names
            self._view_lower, self._view_upper = parameters.lower, parameters.upper
        self.parameter_names = list(names)
        self._view_index = np.array([self._full_index(n) for n in names], dtype=int)
        self._engine = self._make_engine()

    def _full_index(self, name: str) -> int:
        try:
            return self._shared.index[name]
        except KeyError:
            raise BagelError(f"unknown parameter {name!r}"
                             f"{did_you_mean(name, self._shared.names)}") from None

    def _make_engine(self):
        n = 1 if self.batch is None else self.batch
        if self.backend == "interpreter":
            from .interpreter import Interpreter

            return _ArrayAdapter(Interpreter(self.graph, self.batch, self._table), n,
                                 self.batch is None)
        shared = self._shared
        if self.backend in ("c", "c_fast"):
            from .codegen_c import CProgram

            code = shared.c() if self.backend == "c" else shared.c_fast()
            return CProgram(shared.plan, self.batch, self._table, code)
        sequence = None if shared.has_extern else shared.sequence
        if self.batch is None:
            from .codegen_scalar import ScalarProgram

            return ScalarProgram(shared.plan, self._table, shared.scalar(), sequence)
        from .codegen_batch import BatchProgram

        return BatchProgram(shared.plan, self.batch, self._table, shared.batch, sequence)

    @classmethod
    def stack(cls, items: Sequence[Graph | GraphEvaluator], backend: str = "compiled",
              keys: Sequence | None = None) -> GraphEvaluator:
        """One batched evaluator for graphs of the same structure, each with its own numbers.

        Instance ``i`` computes what ``items[i]`` computes alone: a graph's own weights,
        biases and defaults (read as ``graph.compile()`` reads them, not checked against the
        declared bounds), or a single-instance evaluator's current parameters.

        Parameters
        ----------
        items : sequence of Graph or GraphEvaluator
            At least one; all with the same :func:`bagel.structure.structure_key` and no
            extern nodes.
        backend : {"compiled", "interpreter"}
        keys : sequence, optional
            Their :func:`bagel.structure.structure_key`, if the caller has them.

        Returns
        -------
        GraphEvaluator
            With ``batch = len(items)``, reset; its parameter vector is every parameter.

        Raises
        ------
        BagelError
            For an empty sequence, extern nodes, or structures that differ.
        """
        graphs = [it.graph if isinstance(it, GraphEvaluator) else it for it in items]
        if not graphs:
            raise BagelError("stack needs at least one graph")
        keys = [structure_key(g) for g in graphs] if keys is None else list(keys)
        if keys[0] is None:
            raise BagelError("stack needs graphs without extern nodes (and with valid values)")
        for i, key in enumerate(keys):
            if key != keys[0]:
                raise BagelError(f"stack: graph {i} does not have the structure of graph 0")
        ev = cls.__new__(cls)
        ev._setup(graphs[0], len(graphs), backend, None, keys[0])
        rows = np.stack([it.all_parameters() if isinstance(it, GraphEvaluator) else parameter_table(it)
                         for it in items])
        ev._table = _columns(rows)
        ev._engine.set_table(ev._table)
        return ev

    # ------------------------------------------------------------------ pickling
    def __getstate__(self) -> dict:
        # generated code cannot be pickled: keep what rebuilds it, and the run state
        state = {k: v for k, v in self.__dict__.items() if k not in ("_engine", "_shared")}
        if self.backend == "interpreter":
            state["_engine"] = self._engine
        else:
            state["_engine_state"] = self._engine.get_state()
        return state

    def __setstate__(self, state: dict) -> None:
        from .compile_cache import compiled_for

        engine_state = state.pop("_engine_state", None)
        self.__dict__.update(state)
        self._shared = compiled_for(self.graph)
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
        return (f"GraphEvaluator(backend={self.backend!r}, batch={self.batch}, "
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

        The compiled back-end computes all steps at once (:mod:`bagel.codegen_sequence`;
        graphs with extern nodes are stepped), giving every instance exactly the numbers of
        a single-instance evaluator's steps, whatever its batch.

        Parameters
        ----------
        inputs : array-like, shape (n_steps, n_inputs) or (n_steps, batch, n_inputs)
            With a batch, rows of shape (n_inputs,) go to every instance.

        Returns
        -------
        outputs : array, shape (n_steps, n_outputs) or (n_steps, batch, n_outputs)
        """
        a = np.asarray(inputs, dtype=float)
        if a.ndim == 1 and self._n_in == 0:
            a = a.reshape(len(a), 0)
        if self.backend in ("compiled", "c", "c_fast") and self._engine.can_run:
            n_in = self._n_in
            if self.batch is None:
                if a.ndim != 2 or a.shape[1] != n_in:
                    raise BagelError(f"expected inputs of shape (n_steps, {n_in}) in the order "
                                     f"{self.input_names}, got shape {a.shape}")
                return self._engine.run(a)
            if a.ndim == 2 and a.shape[1] == n_in:
                a = np.broadcast_to(a[:, None, :], (a.shape[0], self.batch, n_in))
            if a.ndim != 3 or a.shape[1:] != (self.batch, n_in):
                raise BagelError(f"expected inputs of shape (n_steps, {self.batch}, {n_in}) or "
                                 f"(n_steps, {n_in}), got shape {a.shape}")
            return self._engine.run(a)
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

    def all_parameters(self) -> np.ndarray:
        """Every parameter's current value (full :class:`bagel.ParameterView` order, whatever
        the vector of :meth:`set_parameters`), shape (n,) or (batch, n)."""
        if self.batch is None:
            return np.array(self._table, dtype=float)
        if not self._table:
            return np.zeros((self.batch, 0))
        return np.stack([np.broadcast_to(np.asarray(r, dtype=float), (self.batch,))
                         for r in self._table], axis=1)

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
            for i, col in zip(self._view_index, _columns(v), strict=True):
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


def _columns(rows: np.ndarray) -> list:
    """Columns of ``rows`` (shape (batch, n)): a float where every instance has the same bits
    (so the generated code computes with a number, not an array), else shape (batch,)."""
    cols = np.ascontiguousarray(rows.T)
    same = (cols.view(np.int64) == cols.view(np.int64)[:, :1]).all(axis=1)
    return [float(c[0]) if eq else c for c, eq in zip(cols, same.tolist(), strict=True)]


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

    can_run = False

    def reset(self) -> None:
        self.interpreter.reset()

    def set_table(self, table: list) -> None:
        self.interpreter.set_table(table)


def slot_count(graph: Graph) -> int:
    """Number of parameters of ``graph`` (length of the full parameter view)."""
    return sum(1 for _ in iter_slots(graph))


#: Former name of :class:`GraphEvaluator` (kept for existing code).
Evaluator = GraphEvaluator
