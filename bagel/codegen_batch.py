"""Compiled batched back-end: generated numpy code stepping ``batch`` instances at once.

Every value slot of the :class:`bagel.plan.Plan` is a row of one preallocated array of
shape (n_slots, batch); a step is straight-line code calling one numpy ufunc per arithmetic
operation with a preallocated ``out`` buffer, so no array is allocated inside a step
(transcendental functions and the median follow :mod:`bagel.libm`, the C library and
c_bagel, so each instance computes what the single-instance code computes).
Operations whose value cannot change between steps (:mod:`bagel.dataflow`) are computed by
the same ufuncs when the step function is built (after each parameter change).
Delays need no copies: a slot read before its writer runs still holds the previous step's
row. Parameters are closure variables holding either a float (shared by all instances) or
an array of shape (batch,) (one value per instance), so the same code serves both.
The generated code contains only generated names and numbers the generator chose.
"""

from __future__ import annotations

import numpy as np

from .dataflow import analyse
from .libm import batch_function, median_columns
from .nodetypes import EPSILON, SIGMOID_SLOPE
from .plan import OpPlan, Plan, PortPlan

__all__ = ["BatchCode", "BatchProgram", "factory_source", "generate_batch_source"]

_UFUNCS = {
    "_mul": np.multiply, "_add": np.add, "_div": np.divide, "_less": np.less,
    "_greater": np.greater, "_not": np.logical_not, "_fabs": np.fabs, "_sqrt": np.sqrt,
    "_copy": np.copyto, "_median": median_columns, "_where": np.where, "_fmod": np.fmod,
    "_pow": np.float_power,  # the C library's pow (numpy's power has its own SIMD code)
}


def _stack(table: list, indices: list[int], batch: int) -> np.ndarray:
    """Parameters ``indices`` of ``table`` (numbers or arrays of shape (batch,)) as rows of
    shape (n, batch): whole rows, since numpy's loops are up to twice as fast on operands of one
    shape as on a broadcast column."""
    values = [table[i] for i in indices]
    out = np.empty((len(values), batch))
    for r, v in enumerate(values):
        out[r] = v
    return out


# helpers of the grouped code (bagel.codegen_grouped): rows of the value array
_ROWS = {"_empty": np.empty, "_stack": _stack, "_take": np.take, "_bool": np.bool_,
         "_index": lambda rows: np.array(rows, dtype=np.intp),
         "_rows": lambda arrays: np.array(arrays, dtype=float)}
# the C library's results, as the single-instance back-end and c_bagel (bagel.libm)
_LIBM = {"_exp": "EXP", "_sin": "SIN", "_cos": "COS", "_tan": "TAN", "_asin": "ASIN",
         "_acos": "ACOS", "_tanh": "TANH", "_atan2": "ATAN2"}
_UNARY = {"SIN": "_sin", "COS": "_cos", "TAN": "_tan", "ASIN": "_asin", "ACOS": "_acos",
          "TANH": "_tanh", "SQRT": "_sqrt", "ABS": "_fabs"}
_BINARY = {"ATAN2": "_atan2", "POW": "_pow", "MOD": "_fmod"}
_EPS = repr(float(EPSILON))
_NEG_SLOPE = repr(-float(SIGMOID_SLOPE))
_PASS = ("PIPE", "INPUT", "OUTPUT")


class _Gen:
    def __init__(self, plan: Plan, ops: list[OpPlan]) -> None:
        self.plan = plan
        self.ops = ops
        self.flow = analyse(ops)
        self.current = -1  # the operation being generated
        self.lines: list[str] = []
        self.folded: list[str] = []  # factory lines: the constant operations
        self.consts: list[str] = []  # factory lines: values of ports without edges
        self.params_used: set[int] = set()
        self.max_edges = max((len(p.edges) + (p.external is not None)
                              for op in ops for p in op.ports), default=0)

    def p(self, index: int) -> str:
        self.params_used.add(index)
        return f"p{index}"

    def edge_values(self, port: PortPlan) -> list[tuple[str, str | None]]:
        out: list[tuple[str, str | None]] = []
        if port.external is not None:
            out.append((f"u{port.external}", None))
        out += [(self.value(s), self.p(w)) for s, w in port.edges]
        return out

    def value(self, slot: int) -> str:
        """The row holding ``slot``'s value for the current operation (``q<slot>``: the
        value of a constant operation, computed in the factory)."""
        constant = self.flow.constant[self.flow.writer[slot]]
        if constant and slot not in self.flow.delayed[self.current]:
            return f"q{slot}"
        return f"v{slot}"

    def term(self, value: str, weight: str | None, into: str) -> str:
        """Emit ``into = value * weight``; return the name holding the product."""
        if weight is None:
            return value  # an external input arrives with weight 1 (x * 1.0 == x)
        self.lines.append(f"_mul({value}, {weight}, {into})")
        return into

    def constant(self, port: PortPlan) -> str | None:
        """For a port without edges: name of its value, computed once in the factory.

        The expressions are those of :func:`bagel.ops.merge` without edges.
        """
        if port.edges or port.external is not None:
            return None
        b, d = self.p(port.bias), self.p(port.default)
        expr = {
            "SUM": f"_add({b}, {d})",
            "PRODUCT": f"_mul({b}, {d})",
            "MIN": f"_where(_less({d}, {b}), {d}, {b})",
            "MAX": f"_where(_greater({d}, {b}), {d}, {b})",
            "MEDIAN": f"_add({d}, {b})",
            "NORM": f"_sqrt(_add(_mul({b}, {b}), _mul({d}, {d})))",
        }.get(port.merge, f"_add(_div(_add(0.0, {d}), 1.0), {b})")  # MEAN, WEIGHTED_SUM
        name = f"c{len(self.consts)}"
        self.consts.append(f"{name} = {expr}")
        return name

    def merge(self, port: PortPlan, m: str) -> None:
        """Emit code leaving the merged value of ``port`` in buffer ``m``."""
        emit_merge(self.lines, port.merge, self.p(port.bias), self.p(port.default),
                   self.edge_values(port), m)

    def op(self, k: int, op: OpPlan, out: str | None = None) -> None:
        """Emit operation ``k``, its output into row ``out`` (default ``v<slot>``)."""
        L = self.lines
        self.current = k
        if op.kind in _PASS:
            out = out or f"v{op.outs[0]}"
            const = self.constant(op.ports[0])
            if const is not None:
                L.append(f"_copy({out}, {const})")
                return
            aliased = op.outs[0] in op.reads()
            self.merge(op.ports[0], "m0" if aliased else out)
            if aliased:
                L.append(f"_copy({out}, m0)")
            return
        args = []
        for i, port in enumerate(op.ports):
            const = None if op.kind == "EXTERN" else self.constant(port)
            if const is None:
                self.merge(port, f"m{i}")
            args.append(const or f"m{i}")
        if op.kind == "EXTERN":
            call = f"x{k}.step([{', '.join(f'{a}.copy()' for a in args)}])"
            if op.outs:
                L.append(f"r = {call}")
                for j, s in enumerate(op.outs):
                    L.append(f"_copy(v{s}, r[{j}])")
            else:
                L.append(call)
            return
        out = out or f"v{op.outs[0]}"
        a = args
        if op.kind == "ZERO":  # an output of a node that is never evaluated
            L.append(f"_copy({out}, 0.0)")
        elif op.kind == "DIVIDE":
            L.append(f"_div(1.0, {a[0]}, {out})")
        elif op.kind == "FSIGMOID":
            # 1 / (1 + exp(-(slope * x))); (-slope) * x == -(slope * x) exactly
            L.append(f"_mul({a[0]}, {_NEG_SLOPE}, {out})")
            L.append(f"_exp({out}, {out})")
            L.append(f"_add({out}, 1.0, {out})")
            L.append(f"_div(1.0, {out}, {out})")
        elif op.kind in _UNARY:
            L.append(f"{_UNARY[op.kind]}({a[0]}, {out})")
        elif op.kind in _BINARY:
            L.append(f"{_BINARY[op.kind]}({a[0]}, {a[1]}, {out})")
        elif op.kind == ">0":
            L.append(f"_greater({a[0]}, 0.0, k0)")
            L.append(f"_copy({out}, {a[2]})")
            L.append(f"_copy({out}, {a[1]}, where=k0)")
        elif op.kind == "==0":
            L.append(f"_fabs({a[0]}, t0)")
            L.append(f"_less(t0, {_EPS}, k0)")
            L.append(f"_copy({out}, {a[2]})")
            L.append(f"_copy({out}, {a[1]}, where=k0)")
        else:
            raise ValueError(f"unknown node type {op.kind!r}")

    def body(self) -> list[str]:
        for k, op in enumerate(self.ops):
            if not self.flow.constant[k]:
                self.op(k, op)
                continue
            # once per parameter change; the row itself is written only where it is read
            # with a delay (it must hold 0 until the first step) or is a graph output
            slot = op.outs[0]
            step_lines, self.lines = self.lines, self.folded
            self.lines.append(f"q{slot} = V[{slot}].copy()")
            self.op(k, op, f"q{slot}")
            self.lines = step_lines
            if slot in self.flow.state or op.top_output:
                self.lines.append(f"_copy(v{slot}, q{slot})")
        return self.lines



def emit_merge(L: list[str], kind: str, b: str, d: str, edges: list[tuple[str, str | None]],
               m: str, t: tuple[str, str, str] = ("t0", "t1", "t2"), k0: str = "k0",
               median_rows: str = "E", median_call: str | None = None) -> None:
    """Append to ``L`` the code that leaves a port's merged value in ``m``.

    The one merge emitter of the batched step, per node (names of the per-node factory,
    the defaults) and per group of like nodes (:mod:`bagel.codegen_grouped` passes its
    row buffers). ``b``/``d`` name the bias and default, ``edges`` the (value, weight)
    names of the incoming terms (weight None: an external input, weight 1); ``t`` are
    scratch buffers, ``k0`` a bool buffer, ``median_rows`` the stack MEDIAN fills and
    ``median_call`` its median call (default: over the first rows of ``median_rows``).
    """
    t0, t1, t2 = t

    def term(value: str, weight: str | None) -> str:
        if weight is None:
            return value  # an external input arrives with weight 1 (x * 1.0 == x)
        L.append(f"_mul({value}, {weight}, {t0})")
        return t0

    if kind in ("SUM", "MEAN"):
        start = b if kind == "SUM" else "0.0"
        if not edges:
            L.append(f"_add({start}, {d}, {m})")
        for i, (v, w) in enumerate(edges):
            L.append(f"_add({start if i == 0 else m}, {term(v, w)}, {m})")
        if kind == "MEAN":
            L.append(f"_div({m}, {float(max(len(edges), 1))!r}, {m})")
            L.append(f"_add({m}, {b}, {m})")
    elif kind == "PRODUCT":
        if not edges:
            L.append(f"_mul({b}, {d}, {m})")
        for i, (v, w) in enumerate(edges):
            L.append(f"_mul({b if i == 0 else m}, {term(v, w)}, {m})")
    elif kind in ("MIN", "MAX"):
        cmp = "_less" if kind == "MIN" else "_greater"
        L.append(f"_copy({m}, {b})")
        for v, w in edges or [(d, None)]:
            e = term(v, w)
            # c_bagel: `if (e < value) value = e;` (a NaN never replaces)
            L.append(f"{cmp}({e}, {m}, {k0})")
            L.append(f"_copy({m}, {e}, where={k0})")
    elif kind == "WEIGHTED_SUM":
        if not edges:
            L.append(f"_add(0.0, {d}, {m})")
            L.append(f"_add({m}, {b}, {m})")
            return
        for i, (v, w) in enumerate(edges):
            L.append(f"_add({'0.0' if i == 0 else m}, {term(v, w)}, {m})")
            L.append(f"_fabs({w if w is not None else '1.0'}, {t1})")
            L.append(f"_add({'0.0' if i == 0 else t2}, {t1}, {t2})")
        L.append(f"_div({m}, {t2}, {m})")
        L.append(f"_add({m}, {b}, {m})")
        L.append(f"_greater({t2}, {_EPS}, {k0})")
        L.append(f"_not({k0}, {k0})")
        L.append(f"_copy({m}, {b}, where={k0})")
    elif kind == "MEDIAN":
        if not edges:
            L.append(f"_add({d}, {b}, {m})")
            return
        for i, (v, w) in enumerate(edges):
            if w is None:
                L.append(f"_copy({median_rows}[{i}], {v})")
            else:
                L.append(f"_mul({v}, {w}, {median_rows}[{i}])")
        L.append(median_call or f"_median({median_rows}[:{len(edges)}], {m})")
        L.append(f"_add({m}, {b}, {m})")
    elif kind == "NORM":
        L.append(f"_mul({b}, {b}, {m})")
        for v, w in edges or [(d, None)]:
            if w is None:
                L.append(f"_mul({v}, {v}, {t0})")
            else:
                L.append(f"_mul({v}, {w}, {t0})")
                L.append(f"_mul({t0}, {t0}, {t0})")
            L.append(f"_add({m}, {t0}, {m})")
        L.append(f"_sqrt({m}, {m})")
    else:
        raise ValueError(f"unknown merge {kind!r}")

def generate_batch_source(plan: Plan) -> tuple[str, list[int]]:
    """Source of the factory ``_make(T, V, U, M, E, K, X)`` and the extern op indices."""
    return factory_source(plan, _Gen)


def factory_source(plan: Plan, generator: type, head: tuple[str, ...] = ()) -> tuple[str, list[int]]:
    """The factory's source around the step that ``generator`` writes (the per-node one
    here, the grouped one in :mod:`bagel.codegen_grouped`), and the extern op indices.

    ``head`` lines open the factory; a generator's ``defs`` (its group buffers and
    factories) follow the folded constants.
    """
    ops = plan.live_ops()
    g = generator(plan, ops)
    lines = g.body()
    slots = sorted({s for op in ops for s in op.outs} | {s for op in ops for s in op.reads()})
    src = ["def _make(T, V, U, M, E, K, X):"] + [f"    {line}" for line in head]
    src += [f"    p{i} = T[{i}]" for i in sorted(g.params_used)]
    src += [f"    v{s} = V[{s}]" for s in slots]
    src += [f"    {line}" for line in g.consts]
    src += [f"    u{i} = U[{i}]" for i in range(plan.n_inputs)]
    src += [f"    m{i} = M[{i}]" for i in range(3)]
    src += [f"    t{i} = M[{3 + i}]" for i in range(3)]
    src += ["    k0 = K[0]"]
    externs = [k for k, op in enumerate(ops) if op.kind == "EXTERN"]
    src += [f"    x{k} = X[{k}]" for k in externs]
    src += [f"    {line}" for line in g.folded]
    src += [f"    {line}" for line in getattr(g, "defs", ())]
    src.append("    def step():")
    src.extend(f"        {line}" for line in lines or ["pass"])
    src.append("    return step")
    return "\n".join(src) + "\n", externs


class BatchCode:
    """The compiled factory of a plan, shared by every batched engine of its structure.

    Attributes
    ----------
    source : str
        Generated code.
    extern_ops : list of int
        Indices (into the live operations) of extern nodes.
    make : callable
        The factory ``_make(T, V, U, M, E, K, X)``.
    """

    generate = staticmethod(generate_batch_source)
    filename = "<bagel compiled batch graph>"

    def __init__(self, plan: Plan) -> None:
        self.source, self.extern_ops = self.generate(plan)
        namespace = dict(_UFUNCS)
        namespace.update(_ROWS)
        namespace.update({k: batch_function(name) for k, name in _LIBM.items()})
        namespace["__builtins__"] = {}
        exec(compile(self.source, self.filename, "exec"), namespace)  # noqa: S102
        self.make = namespace["_make"]


class BatchProgram:
    """Engine for ``batch`` instances (see the module docstring).

    Parameters
    ----------
    plan : Plan
        The plan of a valid graph.
    batch : int
        Number of instances.
    table : list of float or array, shape (batch,)
        Parameter table (full :class:`bagel.ParameterView` order).
    code : BatchCode or callable returning one, optional
        Compiled code of ``plan`` (compiled here, on the first step, if not given).
    sequence : callable, optional
        Returns the :class:`bagel.codegen_sequence.SequenceProgram` of ``plan`` (for
        :meth:`run`; None when the graph has extern nodes).
    """

    def __init__(self, plan: Plan, batch: int, table: list, code=None, sequence=None) -> None:
        self.plan = plan
        self.batch = batch
        ops = plan.live_ops()
        # the step code is compiled (or fetched) on the first step: runs do not need it
        self._code = code if callable(code) else (lambda: code) if code is not None else None
        self.extern_ops = [k for k, op in enumerate(ops) if op.kind == "EXTERN"]
        n = batch
        self.V = np.zeros((plan.n_slots, n))
        self.U = np.zeros((plan.n_inputs, n))
        self.M = np.zeros((6, n))
        max_e = max((len(p.edges) + 1 for op in ops for p in op.ports), default=1)
        self.E = np.zeros((max_e, n))
        self.K = np.zeros((1, n), dtype=bool)
        n_out = len(plan.outputs)
        self._out = self.V[plan.n_slots - n_out:] if n_out else np.zeros((0, n))
        self._extern_params = {k: ops[k].extern[1] for k in self.extern_ops}
        self.externs = {k: ops[k].extern[0]({name: table[i] for name, i in
                                             self._extern_params[k].items()}, batch)
                        for k in self.extern_ops}
        self._sequence = sequence
        self.set_table(table, _init=True)

    @property
    def source(self) -> str:
        """The generated step code."""
        return self._compiled().source

    def _compiled(self) -> BatchCode:
        if self._code is None:
            code = BatchCode(self.plan)
            self._code = lambda: code
        return self._code()

    @property
    def can_run(self) -> bool:
        """Whether :meth:`run` computes whole sequences (no extern nodes)."""
        return self._sequence is not None and not self.extern_ops

    def run(self, inputs: np.ndarray) -> np.ndarray:
        """``inputs`` shape (n_steps, batch, n_inputs) -> outputs (n_steps, batch, n_outputs).

        Each instance gets what a single-instance evaluator stepping it gives, bit for bit
        (:mod:`bagel.codegen_sequence`), as :meth:`step` does.
        """
        program = self._sequence()
        if self._prepared is None:
            self._prepared = program.prepare(self._table)
        seqs = [np.ascontiguousarray(inputs[:, :, i].T) for i in range(inputs.shape[2])]
        slots = program.state_slots
        out, state = program.run(self._table, seqs, [self.V[s] for s in slots],
                                 inputs.shape[0], self.batch, self._prepared)
        for s, v in zip(slots, state, strict=True):
            self.V[s] = v
        if inputs.shape[0] and len(self.plan.outputs):
            self._out[...] = out[:, -1, :].T
        return out.transpose(1, 0, 2)

    def set_table(self, table: list, _init: bool = False) -> None:
        self._table = list(table)
        self._prepared = None  # the run's values computed from the table alone
        if not _init:
            for k, ext in self.externs.items():
                ext.set_parameters({name: self._table[i]
                                    for name, i in self._extern_params[k].items()})
        self._step = None  # built on the next step

    def _build(self) -> None:
        with np.errstate(all="ignore"):
            self._step = self._compiled().make(self._table, self.V, self.U, self.M, self.E,
                                               self.K, self.externs)

    def get_state(self) -> tuple:
        """Stored values and the extern objects (for pickling)."""
        return self.V.copy(), self.externs

    def set_state(self, state: tuple) -> None:
        values, self.externs = state
        np.copyto(self.V, values)
        self.set_table(self._table, _init=True)

    def reset(self) -> None:
        self.V.fill(0.0)
        for ext in self.externs.values():
            ext.reset()

    def step(self, inputs: np.ndarray) -> np.ndarray:
        """``inputs`` shape (n_inputs, batch) -> outputs shape (batch, n_outputs)."""
        np.copyto(self.U, inputs)
        if self._step is None:
            self._build()
        with np.errstate(all="ignore"):
            self._step()
        return self._out.T.copy()
