"""Compiled single-instance back-end: generated straight-line Python on plain floats.

The code is generated from a :class:`bagel.plan.Plan` and contains only generated names and
numbers the generator itself chose (never text from a graph file). Parameters and the
values that carry over between steps (delays) live in closure cells, so a step is one call of
one function without lists or dicts, and :mod:`math` functions are called directly.

Operations whose value cannot change from step to step (see :mod:`bagel.dataflow`) are
computed once, when the closures are built (at compile time and after a parameter change).

IEEE semantics without guarding: Python's ``math`` raises where C returns NaN or inf
(``math.sin(inf)``, ``1.0 / 0.0``, ``math.exp(1000)``). The generated ``fast`` step uses the
raising functions; it writes its state only at the end, so when it raises, the same step is
run again by the ``safe`` variant, whose helpers return the C results. Each safe helper gives
exactly the fast function's result wherever that one does not raise (``_pow`` uses
``numpy.float_power``, which calls the C library's ``pow`` like :func:`math.pow`; numpy's
``power`` does not), so a node's value never depends on whether another node of the same step
raised. Graphs with extern nodes (which have side effects) always use the safe variant.
"""

from __future__ import annotations

import math

import numpy as np

from .dataflow import Dataflow, analyse
from .libm import c_median as _median
from .libm import guard as _guard
from .nodetypes import EPSILON, SIGMOID_SLOPE
from .plan import OpPlan, Plan, PortPlan

__all__ = ["ScalarCode", "ScalarProgram", "generate_scalar_source"]

_NAN = math.nan
_INF = math.inf


def _recip(x: float) -> float:
    if x == 0.0:
        return math.copysign(_INF, x)
    return 1.0 / x


def _fsigmoid(x: float) -> float:
    try:
        return 1.0 / (1.0 + math.exp(-(SIGMOID_SLOPE * x)))
    except OverflowError:
        return 0.0


def _pow(x: float, y: float) -> float:
    # float_power runs the C library's pow (as math.pow does); power has its own SIMD code
    with np.errstate(all="ignore"):
        return float(np.float_power(x, y))


def _fmod(x: float, y: float) -> float:
    with np.errstate(all="ignore"):
        return float(np.fmod(np.float64(x), np.float64(y)))


#: function name in generated code -> (fast implementation, safe implementation)
_FUNCS = {
    "_sin": (math.sin, _guard(math.sin)),
    "_cos": (math.cos, _guard(math.cos)),
    "_tan": (math.tan, _guard(math.tan)),
    "_asin": (math.asin, _guard(math.asin)),
    "_acos": (math.acos, _guard(math.acos)),
    "_tanh": (math.tanh, math.tanh),
    "_sqrt": (math.sqrt, _guard(math.sqrt)),
    "_atan2": (math.atan2, math.atan2),
    "_pow": (math.pow, _pow),
    "_fmod": (math.fmod, _fmod),
    "_exp": (math.exp, math.exp),
    "_recip": (_recip, _recip),
    "_fsig": (_fsigmoid, _fsigmoid),
}
_UNARY = {"SIN": "_sin", "COS": "_cos", "TAN": "_tan", "ASIN": "_asin", "ACOS": "_acos",
          "TANH": "_tanh", "SQRT": "_sqrt"}
_BINARY = {"ATAN2": "_atan2", "POW": "_pow", "MOD": "_fmod"}
_EPS = repr(float(EPSILON))
# node types whose fast code may raise where C returns NaN or inf
_RISKY = {"DIVIDE", "SIN", "COS", "TAN", "ASIN", "ACOS", "SQRT", "POW", "MOD", "FSIGMOID"}
_SLOPE = repr(float(SIGMOID_SLOPE))


class _MergeCode:
    """The expression of a port's merged value, shared by the scalar and the sequence
    generators so that both compute every merge in the same order of operations.

    A subclass names its helper functions (``prefix``: ``_min``, ``_max``, ``_median``,
    ``_sqrt``; ``abs_name``), puts statements where they belong (:meth:`emit`), names
    parameters (``p``) and says how a weighted sum divides (:meth:`weighted_value`).
    """

    prefix = "_"
    abs_name = "abs"
    tmp: int

    def new_tmp(self) -> str:
        self.tmp += 1
        return f"t{self.tmp}"

    def emit(self, line: str) -> None:
        raise NotImplementedError

    def p(self, index: int) -> str:
        raise NotImplementedError

    def weighted_value(self, total: str, sum_w: str, b: str) -> str:
        return f"(({total} / {sum_w} + {b}) if {sum_w} > {_EPS} else {b})"

    def merge_terms(self, port: PortPlan, es: list[str]) -> str:
        """Expression of ``port``'s merged value from its terms ``es`` (edge and input values
        times their weights); statements it needs first go to :meth:`emit`."""
        b, d = self.p(port.bias), self.p(port.default)
        m, fn = port.merge, self.prefix
        if m == "SUM":
            return " + ".join([b, *es]) if es else f"{b} + {d}"
        if m == "PRODUCT":
            return " * ".join([b, *(f"({e})" for e in es)]) if es else f"{b} * {d}"
        if m in ("MIN", "MAX"):
            return f"{fn}{m.lower()}({', '.join([b, *(es or [d])])})"
        if m == "MEAN":
            if not es:
                return f"(0.0 + {d}) / 1.0 + {b}"
            return f"(0.0 + {' + '.join(es)}) / {float(len(es))!r} + {b}"
        if m == "MEDIAN":
            if not es:
                return f"{d} + {b}"
            return f"{fn}median(({', '.join(es)},)) + {b}"
        if m == "NORM":
            if not es:
                return f"{fn}sqrt({b} * {b} + {d} * {d})"
            names = []
            for e in es:
                t = self.new_tmp()
                self.emit(f"{t} = {e}")
                names.append(f"{t} * {t}")
            return f"{fn}sqrt({' + '.join([f'{b} * {b}', *names])})"
        if m == "WEIGHTED_SUM":
            if not es:
                return f"(0.0 + {d}) / 1.0 + {b}"
            total, sum_w = self.new_tmp(), self.new_tmp()
            weights = ["1.0"] if port.external is not None else []
            weights += [self.p(w) for _, w in port.edges]
            self.emit(f"{total} = 0.0 + {' + '.join(es)}")
            self.emit(f"{sum_w} = 0.0 + {' + '.join(f'{self.abs_name}({w})' for w in weights)}")
            return self.weighted_value(total, sum_w, b)
        raise ValueError(f"unknown merge {m!r}")


class _Gen(_MergeCode):
    """Generates the body of one step function (or, with ``constant=True``, the factory lines
    of the constant operations, always with the safe helpers)."""

    def __init__(self, plan: Plan, ops: list[OpPlan], flow: Dataflow, safe: bool,
                 const_prefix: str = "c") -> None:
        self.plan = plan
        self.ops = ops
        self.flow = flow
        self.safe = safe
        self.lines: list[str] = []
        self.tmp = 0
        self.state = flow.state
        # slot -> name of its value once written in this step (v: computed, k: constant)
        self.names: dict[int, str] = {}
        self.params_used: set[int] = set()
        self.consts: list[str] = []  # factory lines: values of ports without edges
        self.const_prefix = const_prefix

    def value(self, slot: int) -> str:
        return self.names.get(slot, f"s{slot}")

    def p(self, index: int) -> str:
        self.params_used.add(index)
        return f"p{index}"

    def terms(self, port: PortPlan) -> list[str]:
        out = [f"u{port.external}"] if port.external is not None else []
        out += [f"{self.value(s)} * {self.p(w)}" for s, w in port.edges]
        return out

    def merge(self, port: PortPlan) -> str:
        """Emit statements for one port's merge; return the expression of its value.

        A port without edges has a value that only depends on parameters: it is computed
        once in the factory.
        """
        if not port.edges and port.external is None:
            name = f"{self.const_prefix}{len(self.consts)}"
            self.consts.append(f"{name} = {self.merge_expr(port)}")
            return name
        return self.merge_expr(port)

    def merge_expr(self, port: PortPlan) -> str:
        return self.merge_terms(port, self.terms(port))

    def emit(self, line: str) -> None:
        self.lines.append(line)

    def f(self, name: str) -> str:
        """Name of helper ``name`` in this variant (safe helpers carry a ``_s`` suffix)."""
        return f"{name}_s" if self.safe else name

    def function(self, kind: str, args: list[str]) -> str:
        if kind in ("PIPE", "INPUT", "OUTPUT"):
            return args[0]
        if kind == "ZERO":
            return "0.0"
        if kind == "DIVIDE":
            return f"_recip({args[0]})" if self.safe else f"1.0 / {args[0]}"
        if kind == "FSIGMOID":
            if self.safe:
                return f"_fsig({args[0]})"
            return f"1.0 / (1.0 + _exp(-({_SLOPE} * {args[0]})))"
        if kind == "ABS":
            return f"abs({args[0]})"
        if kind in _UNARY:
            return f"{self.f(_UNARY[kind])}({args[0]})"
        if kind in _BINARY:
            return f"{self.f(_BINARY[kind])}({args[0]}, {args[1]})"
        if kind == ">0":
            return f"({args[1]} if {args[0]} > 0.0 else {args[2]})"
        if kind == "==0":
            return f"({args[1]} if abs({args[0]}) < {_EPS} else {args[2]})"
        raise ValueError(f"unknown node type {kind!r}")

    def op(self, k: int, op: OpPlan, name: str) -> None:
        """Emit the statements of operation ``k``; its single output is called ``name``."""
        args = []
        for port in op.ports:
            expr = self.merge(port)
            if len(op.ports) == 1 and op.kind != "EXTERN":
                args.append(f"({expr})")
            elif expr.isidentifier():
                args.append(expr)
            else:
                t = self.new_tmp()
                self.lines.append(f"{t} = {expr}")
                args.append(t)
        if op.kind == "EXTERN":
            outs = ", ".join(f"v{s}" for s in op.outs)
            call = f"x{k}.step([{', '.join(args)}])"
            if op.outs:
                self.lines.append(f"{outs}, = {call}" if len(op.outs) == 1 else f"{outs} = {call}")
                for s in op.outs:
                    self.lines.append(f"v{s} = float(v{s})")
            else:
                self.lines.append(call)
        else:
            self.lines.append(f"{name} = {self.function(op.kind, args)}")

    def constants(self) -> list[str]:
        """Factory lines computing the constant operations (in step order)."""
        for k, op in enumerate(self.ops):
            if self.flow.constant[k]:
                self.op(k, op, f"k{op.outs[0]}")
                self.names[op.outs[0]] = f"k{op.outs[0]}"
        return self.lines

    def body(self) -> list[str]:
        n_in = self.plan.n_inputs
        if n_in:
            self.lines.append(", ".join(f"u{i}" for i in range(n_in)) + (" = u" if n_in > 1 else ", = u"))
        for k, op in enumerate(self.ops):
            if self.flow.constant[k]:
                self.names[op.outs[0]] = f"k{op.outs[0]}"
                continue
            self.op(k, op, f"v{op.outs[0]}" if op.outs else "")
            self.names.update((s, f"v{s}") for s in op.outs)
        for s in self.state:
            self.lines.append(f"s{s} = {self.names[s]}")
        outs = ", ".join(self.names[s] for s in self.plan.outputs)
        self.lines.append(f"return _array(({outs}{',' if len(self.plan.outputs) == 1 else ''}))")
        return self.lines


def generate_scalar_source(plan: Plan, has_extern: bool) -> tuple[str, list[int], list[int]]:
    """Source text of the factory ``_make(T, S, X)``; also the state slots and extern op indices.

    ``T`` is the parameter table, ``S`` the initial values of the state slots, ``X`` maps
    operation index to extern object. The factory returns ``(step, get_state)``.
    """
    ops = plan.live_ops()
    flow = analyse(ops)
    risky = any(op.kind in _RISKY for k, op in enumerate(ops) if not flow.constant[k])
    if has_extern or not risky:
        variants = [("_safe", True)]
    else:
        variants = [("_fast", False), ("_safe", True)]
    const_gen = _Gen(plan, ops, flow, safe=True, const_prefix="d")
    const_lines = const_gen.constants()
    bodies = []
    gens = []
    for name, safe in variants:
        g = _Gen(plan, ops, flow, safe)
        bodies.append((name, g.body()))
        gens.append(g)
    state = flow.state
    params = sorted(set().union(const_gen.params_used, *(g.params_used for g in gens)))
    externs = [k for k, op in enumerate(ops) if op.kind == "EXTERN"]
    src = ["def _make(T, S, X):"]
    for i in params:
        src.append(f"    p{i} = T[{i}]")
    for j, s in enumerate(state):
        src.append(f"    s{s} = S[{j}]")
    for k in externs:
        src.append(f"    x{k} = X[{k}]")
    # ports without edges (the same in every variant), then the constant operations
    src.extend(f"    {line}" for line in gens[0].consts + const_gen.consts + const_lines)
    nonlocal_line = f"        nonlocal {', '.join(f's{s}' for s in state)}" if state else None
    for name, lines in bodies:
        src.append(f"    def {name}(u):")
        if nonlocal_line:
            src.append(nonlocal_line)
        src.extend(f"        {line}" for line in lines)
    if len(variants) == 1:
        src.append("    step = _safe")
    else:
        src.append("    def step(u):")
        src.append("        try:")
        src.append("            return _fast(u)")
        src.append("        except (ValueError, ZeroDivisionError, OverflowError):")
        src.append("            return _safe(u)")
    src.append("    def get_state():")
    src.append(f"        return [{', '.join(f's{s}' for s in state)}]")
    src.append("    return step, get_state")
    return "\n".join(src) + "\n", state, externs


class ScalarCode:
    """The compiled factory of a plan, shared by every engine of graphs with its structure.

    Attributes
    ----------
    source : str
        Generated code.
    state_slots : list of int
        Slots carried between steps (the order of ``get_state``).
    extern_ops : list of int
        Indices (into the live operations) of extern nodes.
    make : callable
        The factory ``_make(T, S, X)``.
    """

    def __init__(self, plan: Plan) -> None:
        ops = plan.live_ops()
        has_extern = any(op.kind == "EXTERN" for op in ops)
        self.source, self.state_slots, self.extern_ops = generate_scalar_source(plan, has_extern)
        namespace = {"_array": np.array, "_min": min, "_max": max, "_median": _median,
                     "__builtins__": {"abs": abs, "float": float, "ValueError": ValueError,
                                      "ZeroDivisionError": ZeroDivisionError,
                                      "OverflowError": OverflowError}}
        for name, (fast, safe) in _FUNCS.items():
            namespace[name] = fast
            namespace[f"{name}_s"] = safe
        code = compile(self.source, "<bagel compiled graph>", "exec")
        exec(code, namespace)  # noqa: S102 - source generated above from numbers only
        self.make = namespace["_make"]


class ScalarProgram:
    """Engine for one instance (see the module docstring).

    Parameters
    ----------
    plan : Plan
        The plan of a valid graph.
    table : list of float
        Parameter table (full :class:`bagel.ParameterView` order).
    code : ScalarCode, optional
        Compiled code of ``plan`` (compiled here if not given).
    sequence : callable, optional
        Returns the :class:`bagel.codegen_sequence.SequenceProgram` of ``plan`` (for
        :meth:`run`; None when the graph has extern nodes).
    """

    def __init__(self, plan: Plan, table: list, code: ScalarCode | None = None,
                 sequence=None) -> None:
        self.plan = plan
        ops = plan.live_ops()
        code = ScalarCode(plan) if code is None else code
        self.code = code
        self.source, self.state_slots, self.extern_ops = code.source, code.state_slots, code.extern_ops
        self.externs = {k: ops[k].extern[0]({n: float(table[i]) for n, i in ops[k].extern[1].items()},
                                            None)
                        for k in self.extern_ops}
        self._extern_params = {k: ops[k].extern[1] for k in self.extern_ops}
        self._make = code.make
        self._sequence = sequence
        self._prepared = None  # the run's values computed from the table alone
        self._table = [float(x) for x in table]
        self._build([0.0] * len(self.state_slots))

    def _build(self, state: list[float]) -> None:
        self._step, self._get_state = self._make(self._table, state, self.externs)

    def step(self, inputs: list[float]) -> np.ndarray:
        return self._step(inputs)

    @property
    def can_run(self) -> bool:
        """Whether :meth:`run` computes whole sequences (no extern nodes)."""
        return self._sequence is not None and not self.extern_ops

    def run(self, inputs: np.ndarray) -> np.ndarray:
        """``inputs`` shape (n_steps, n_inputs) -> outputs shape (n_steps, n_outputs), as
        ``n_steps`` calls of :meth:`step` would give them (see :mod:`bagel.codegen_sequence`)."""
        program = self._sequence()
        if self._prepared is None:
            self._prepared = program.prepare(self._table)
        seqs = [inputs[None, :, i] for i in range(inputs.shape[1])]
        state = [np.array([v]) for v in self._get_state()]
        out, state = program.run(self._table, seqs, state, inputs.shape[0], 1, self._prepared)
        self._build([float(v[0]) for v in state])
        return out[0]

    def reset(self) -> None:
        self._build([0.0] * len(self.state_slots))
        for ext in self.externs.values():
            ext.reset()

    def get_state(self) -> tuple:
        """Values carried to the next step and the extern objects (for pickling)."""
        return list(self._get_state()), self.externs

    def set_state(self, state: tuple) -> None:
        values, self.externs = state
        self._build(list(values))

    def set_table(self, table: list) -> None:
        self._table = [float(x) for x in table]
        self._prepared = None
        for k, ext in self.externs.items():
            ext.set_parameters({n: self._table[i] for n, i in self._extern_params[k].items()})
        self._build(self._get_state())
