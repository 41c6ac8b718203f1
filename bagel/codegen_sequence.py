"""Compiled runs: the outputs of many steps at once, for one instance or a batch.

When the inputs of every step are known in advance (``Evaluator.run``), most of a graph needs
no loop over time: an operation outside a recurrent block (:mod:`bagel.dataflow`) is a pure
function of the whole sequences it reads, so it is computed for all steps and instances in one
numpy expression on arrays of shape (n_instances, n_steps) (a delayed read is the sequence
shifted by one step, starting from the stored value). Only the recurrent blocks, a phase
accumulator in a CPG say, are stepped, per instance, by a generated loop on Python floats.
Constant operations are computed once per instance.

The numbers are those of the compiled single-instance back-end (:mod:`bagel.codegen_scalar`),
bit for bit: every operation is computed in the same order, with IEEE-exact numpy operations
(``+``, ``*``, ``/``, ``sqrt``, ``fmod``, comparisons) or the C library's functions
(``numpy.float_power``; :mod:`math` applied element by element for sin, cos, tan, asin,
acos, tanh, atan2 and exp, whose numpy versions may differ by an ulp). So a run gives each
instance exactly what stepping it alone gives, whatever the batch it is part of.

The generated code contains only generated names and numbers the generator chose. Extern
nodes (Python objects with side effects) are not supported here; the evaluator steps graphs
that have them.
"""

from __future__ import annotations

import ast

import numpy as np

from .codegen_scalar import _EPS, _RISKY, _SLOPE, _Gen, _MergeCode
from .codegen_scalar import _FUNCS as _SCALAR_FUNCS
from .dataflow import Dataflow, analyse
from .libm import VECTOR, c_median, median_columns
from .plan import OpPlan, Plan, PortPlan

__all__ = ["SequenceProgram", "generate_sequence_source", "PIECE_ELEMENTS"]

#: Values per sequence in one piece of a long run (small enough for the CPU cache).
PIECE_ELEMENTS = 8192


def _vmin(first, *values):
    # c_bagel: `if (e < value) value = e;` (a NaN never replaces)
    out = first
    for e in values:
        out = np.where(np.less(e, out), e, out)
    return out


def _vmax(first, *values):
    out = first
    for e in values:
        out = np.where(np.greater(e, out), e, out)
    return out


def _vmedian(values):
    arrays = [np.asarray(v, dtype=float) for v in values]
    return median_columns(np.stack(np.broadcast_arrays(*arrays)))


def _col(x):
    """A parameter as a column, shape (n, 1), if it has one value per instance."""
    return x.reshape(-1, 1) if isinstance(x, np.ndarray) else x


def _at(x, i: int) -> float:
    """Instance ``i``'s value of a parameter or constant (float, shape (n,) or (n, 1))."""
    if isinstance(x, np.ndarray):
        return float(x.reshape(-1)[i if x.size > 1 else 0])
    return float(x)


def _rows(x, shape: tuple[int, int]) -> list[list[float]]:
    """A sequence (or constant) broadcast to ``shape``, one list per instance."""
    return np.broadcast_to(x, shape).tolist()


def _shift(x, first, shape: tuple[int, int]) -> np.ndarray:
    """The sequence delayed by one step: ``first`` (shape (n,)), then ``x[:, :-1]``."""
    out = np.empty(shape)
    out[:, 0] = first
    out[:, 1:] = np.broadcast_to(x, shape)[:, :-1]
    return out


def _last(x, shape: tuple[int, int]) -> np.ndarray:
    return np.array(np.broadcast_to(x, shape)[:, -1])


def _full(x, shape: tuple[int, int]) -> np.ndarray:
    return np.broadcast_to(x, shape)


_VECTOR_FUNCS = {
    "_vsin": VECTOR["SIN"],
    "_vcos": VECTOR["COS"],
    "_vtan": VECTOR["TAN"],
    "_vasin": VECTOR["ASIN"],
    "_vacos": VECTOR["ACOS"],
    "_vtanh": VECTOR["TANH"],
    "_vatan2": VECTOR["ATAN2"],
    "_vexp": VECTOR["EXP"],
    "_vpow": np.float_power,  # the C library's pow, element by element
    "_vfmod": np.fmod,  # exact in any correct implementation
    "_vsqrt": np.sqrt,
    "_vfabs": np.fabs,
    "_vdiv": np.divide,
    "_vwhere": np.where,
    "_vmin": _vmin,
    "_vmax": _vmax,
    "_vmedian": _vmedian,
}
_VEC_UNARY = {"SIN": "_vsin", "COS": "_vcos", "TAN": "_vtan", "ASIN": "_vasin", "ACOS": "_vacos",
              "TANH": "_vtanh", "SQRT": "_vsqrt", "ABS": "_vfabs"}
_VEC_BINARY = {"ATAN2": "_vatan2", "POW": "_vpow", "MOD": "_vfmod"}


class _VectorGen(_MergeCode):
    """Expressions on whole sequences (or constants) for the operations outside blocks.

    A ``>0`` or ``==0`` node choosing between two constants gives a *select*: a mask
    sequence and two constants. An operation that reads only constants and selects on the
    same mask is computed on the two constants (``f(where(m, a, b)) == where(m, f(a), f(b))``
    exactly, element by element), so a CPG's ``1 / width ** 2`` costs one ``where`` per step
    instead of one ``pow``. A select becomes a sequence when something else reads it.
    """

    prefix = "_v"
    abs_name = "_vfabs"

    def __init__(self, ops: list[OpPlan], flow: Dataflow) -> None:
        self.ops = ops
        self.flow = flow
        self.lines: list[str] = []  # per piece of a run
        self.consts: list[str] = []  # once per run: constants (parameters only)
        self.const_names: list[str] = []  # constants the per-piece lines may read
        self.into = self.lines  # where emitted lines go
        self.names: dict[int, str] = {}  # slot -> its sequence (or constant)
        self.delayed: dict[int, str] = {}  # slot -> its shifted sequence
        self.select: dict[int, tuple[str, str, str]] = {}  # slot -> (mask, if true, if false)
        self.override: dict[int, str] = {}  # slot -> name while computing a select's branch
        self.params_used: set[int] = set()
        self.tmp = 0
        self.state_index = {s: j for j, s in enumerate(flow.state)}

    def p(self, index: int) -> str:
        self.params_used.add(index)
        return f"P[{index}]"  # most parameters are read once: no local name for them

    def constant(self, name: str, expr: str) -> str:
        """Compute ``name = expr`` once per run; return ``name``."""
        self.consts.append(f"{name} = {expr}")
        self.const_names.append(name)
        return name

    def sequence(self, slot: int) -> str:
        """Name of the value of ``slot`` (a select is turned into a sequence here)."""
        if slot not in self.names:
            mask, a, b = self.select[slot]
            self.into.append(f"v{slot} = _vwhere({mask}, {a}, {b})")
            self.names[slot] = f"v{slot}"
        return self.names[slot]

    def read(self, k: int, slot: int) -> str:
        if slot in self.override:
            return self.override[slot]
        if slot not in self.flow.delayed[k]:
            return self.sequence(slot)
        if slot not in self.delayed:
            name = self.delayed[slot] = f"d{slot}"
            self.into.append(f"{name} = _shift({self.sequence(slot)}, "
                              f"S[{self.state_index[slot]}], shape)")
        return self.delayed[slot]

    def is_constant(self, slot: int) -> bool:
        return self.flow.constant[self.flow.writer[slot]]

    def port_constant(self, k: int, port: PortPlan) -> bool:
        return port.external is None and all(
            s not in self.flow.delayed[k] and self.is_constant(s) for s, _ in port.edges)

    def terms(self, k: int, port: PortPlan) -> list[str]:
        out = [f"u{port.external}"] if port.external is not None else []
        out += [f"{self.read(k, s)} * {self.p(w)}" for s, w in port.edges]
        return out

    def merge(self, k: int, port: PortPlan) -> str:
        """Expression of one port's merged value (the order of operations of codegen_scalar)."""
        return self.merge_terms(port, self.terms(k, port))

    def emit(self, line: str) -> None:
        self.into.append(line)

    def weighted_value(self, total: str, sum_w: str, b: str) -> str:
        return f"_vwhere({sum_w} > {_EPS}, _vdiv({total}, {sum_w}) + {b}, {b})"

    def mask(self, kind: str, a: str) -> str:
        return f"{a} > 0.0" if kind == ">0" else f"_vfabs({a}) < {_EPS}"

    def function(self, kind: str, a: list[str]) -> str:
        if kind in ("PIPE", "INPUT", "OUTPUT"):
            return a[0]
        if kind == "ZERO":
            return "0.0"
        if kind == "DIVIDE":
            return f"_vdiv(1.0, {a[0]})"
        if kind == "FSIGMOID":
            return f"_vdiv(1.0, 1.0 + _vexp(-({_SLOPE} * {a[0]})))"
        if kind in _VEC_UNARY:
            return f"{_VEC_UNARY[kind]}({a[0]})"
        if kind in _VEC_BINARY:
            return f"{_VEC_BINARY[kind]}({a[0]}, {a[1]})"
        if kind in (">0", "==0"):
            return f"_vwhere({self.mask(kind, a[0])}, {a[1]}, {a[2]})"
        raise ValueError(f"unknown node type {kind!r}")

    def args(self, k: int, ports: list[PortPlan], constant: bool = False) -> list[str]:
        """Names of the merged values of ``ports``; those that depend on parameters only
        (every one with ``constant``) are computed once per run."""
        out = []
        for port in ports:
            hoist = constant or self.port_constant(k, port)
            saved, self.into = self.into, self.consts if hoist else self.into
            expr = self.merge(k, port)
            self.into = saved
            if not expr.isidentifier():
                t = self.new_tmp()
                if hoist:
                    expr = self.constant(t, expr)
                else:
                    self.into.append(f"{t} = {expr}")
                expr = t
            out.append(expr)
        return out

    def op(self, k: int) -> None:
        op = self.ops[k]
        slot = op.outs[0]
        name = f"v{slot}"
        if self.flow.constant[k]:
            a = self.args(k, op.ports, constant=True)
            self.constant(name, self.function(op.kind, a))
        elif self._as_select(k, op, name):
            return
        elif len(op.ports) == 1 and not self.port_constant(k, op.ports[0]):
            self.into.append(f"{name} = {self.function(op.kind, [f'({self.merge(k, op.ports[0])})'])}")
        else:
            a = self.args(k, op.ports)
            self.into.append(f"{name} = {self.function(op.kind, a)}")
        self.names[slot] = name

    def _as_select(self, k: int, op: OpPlan, name: str) -> bool:
        """Compute operation ``k`` as a select if it can be one (see the class docstring)."""
        slot = op.outs[0]
        if op.kind in (">0", "==0") and all(self.port_constant(k, p) for p in op.ports[1:]):
            mask = f"m{slot}"
            (a0,) = self.args(k, op.ports[:1])
            self.into.append(f"{mask} = {self.mask(op.kind, a0)}")
            a1, a2 = self.args(k, op.ports[1:], constant=True)
            self.select[slot] = (mask, a1, a2)
            return True
        reads = op.reads()
        chosen = [s for s in reads if s in self.select and s not in self.names]
        masks = {self.select[s][0] for s in chosen}
        if (len(masks) != 1 or any(p.external is not None for p in op.ports)
                or any(s in self.flow.delayed[k] for s in reads)
                or not all(s in chosen or self.is_constant(s) for s in reads)):
            return False
        branches = []
        for which in (1, 2):
            self.override = {s: self.select[s][which] for s in chosen}
            a = self.args(k, op.ports, constant=True)
            branches.append(self.constant(f"{name}_{which}", self.function(op.kind, a)))
        self.override = {}
        self.select[slot] = (masks.pop(), *branches)
        return True


class _BlockGen(_Gen):
    """One step of a recurrent block on floats (the scalar generator with other names).

    Slots written inside the block are locals ``v<slot>`` (``s<slot>``: the previous step's
    value); a slot computed outside it is read from the list ``X<slot>`` (``Y<slot>``: shifted
    by one step) at index ``t``, or is the float ``k<slot>`` when constant; parameters are
    ``q<index>``. Blocks never hold INPUT operations (those read no slot), so no external
    input appears here.
    """

    def __init__(self, plan: Plan, ops: list[OpPlan], flow: Dataflow, safe: bool,
                 block: list[int], outside: set[tuple[str, int]]) -> None:
        super().__init__(plan, ops, flow, safe, const_prefix="e")
        self.block = block
        self.inside = {s for k in block for s in ops[k].outs}
        self.outside = outside
        self.current = -1

    def value(self, slot: int) -> str:
        if slot in self.inside:
            return self.names.get(slot, f"s{slot}")
        if slot in self.flow.delayed[self.current]:
            kind = "Y"
        elif self.flow.constant[self.flow.writer[slot]]:
            kind = "k"
        else:
            kind = "X"
        self.outside.add((kind, slot))
        return f"k{slot}" if kind == "k" else f"{kind}{slot}[t]"

    def p(self, index: int) -> str:
        self.params_used.add(index)
        return f"q{index}"

    def new_tmp(self) -> str:
        self.tmp += 1
        return f"w{self.tmp}"  # not t: the vector code's temporaries stay alive

    def step_lines(self) -> list[str]:
        for k in self.block:
            self.current = k
            op = self.ops[k]
            self.op(k, op, f"v{op.outs[0]}")
            self.names[op.outs[0]] = f"v{op.outs[0]}"
        return self.lines


def _emit_block(plan: Plan, ops: list[OpPlan], flow: Dataflow, block: list[int],
                vec: _VectorGen, number: int) -> dict[int, str]:
    """Append to ``vec.lines`` the code stepping ``block`` for every instance; return the
    expressions of the block's state values after the last step."""
    outside: set[tuple[str, int]] = set()
    fast = _BlockGen(plan, ops, flow, False, block, outside)
    fast_lines = fast.step_lines()
    safe = _BlockGen(plan, ops, flow, True, block, outside)
    safe_lines = safe.step_lines()
    risky = any(ops[k].kind in _RISKY for k in block)
    params = sorted(fast.params_used | safe.params_used)
    written = [ops[k].outs[0] for k in block]
    state = [s for s in written if s in flow.state]
    L = vec.lines
    for kind, s in sorted(outside):
        if kind == "X":
            L.append(f"x{number}_{s} = _rows({vec.sequence(s)}, shape)")
        elif kind == "Y":
            reader = next(k for k in block if s in flow.delayed[k])
            L.append(f"y{number}_{s} = _rows({vec.read(reader, s)}, shape)")
    L += [f"r{number}_{s} = []" for s in written]
    L += [f"z{number}_{s} = []" for s in state]
    L.append("for i in range(N):")
    body = [f"q{i} = _at(T[{i}], i)" for i in params]
    for kind, s in sorted(outside):
        body.append(f"k{s} = _at({vec.names[s]}, i)" if kind == "k"
                    else f"{kind}{s} = {kind.lower()}{number}_{s}[i]")
    body += fast.consts  # ports without edges (the same in both variants)
    body += [f"s{s} = _at(S[{vec.state_index[s]}], i)" for s in state]
    body += [f"o{s} = [0.0] * n" for s in written]
    body.append("for t in range(n):")
    step: list[str] = []
    if risky:
        step.append("try:")
        step += [f"    {line}" for line in fast_lines]
        step.append("except (ValueError, ZeroDivisionError, OverflowError):")
        step += [f"    {line}" for line in safe_lines]
    else:
        step += safe_lines
    step += [f"o{s}[t] = v{s}" for s in written]
    step += [f"s{s} = v{s}" for s in state]
    body += [f"    {line}" for line in step]
    body += [f"r{number}_{s}.append(o{s})" for s in written]
    body += [f"z{number}_{s}.append(s{s})" for s in state]
    L += [f"    {line}" for line in body]
    for s in written:
        L.append(f"v{s} = _array(r{number}_{s})")
        vec.names[s] = f"v{s}"
    return {s: f"_array(z{number}_{s})" for s in state}


def generate_sequence_source(plan: Plan) -> str:
    """Source of ``_run(P, T, U, S, n, N)``.

    ``T`` is the parameter table (floats, or arrays of shape (N,) for per-instance values),
    ``P`` the same with the arrays as columns of shape (N, 1),
    ``U`` the input sequences (arrays of shape (N, n) or (1, n)), ``S`` the stored values of
    the state slots (arrays of shape (N,), in :attr:`bagel.dataflow.Dataflow.state` order).
    It returns the output sequences (broadcastable to (N, n)) and the new state values.
    """
    ops = plan.live_ops()
    if any(op.kind == "EXTERN" for op in ops):
        raise ValueError("graphs with extern nodes cannot be run as a sequence")
    flow = analyse(ops)
    vec = _VectorGen(ops, flow)
    for k in range(len(ops)):  # constants first, in step order (they read only constants)
        if flow.constant[k]:
            vec.op(k)
    final: dict[int, str] = {}
    for number, (stage, recurrent) in enumerate(zip(flow.stages, flow.recurrent, strict=True)):
        if recurrent:
            final.update(_emit_block(plan, ops, flow, stage, vec, number))
        elif not flow.constant[stage[0]]:
            vec.op(stage[0])
    for s in flow.state:
        if s not in final:
            final[s] = f"_last({vec.sequence(s)}, shape)"
    outs = ", ".join(f"_full({vec.sequence(s)}, shape)" for s in plan.outputs)
    state = ", ".join(final[s] for s in flow.state)
    src = ["def _constants(P):"]
    src += [f"    {line}" for line in vec.consts]
    src.append(f"    return [{', '.join(vec.const_names)}]")
    body = []
    if vec.const_names:
        body.append(f"{', '.join(vec.const_names)}, = K")
    body += [f"u{i} = U[{i}]" for i in range(plan.n_inputs)]
    body += vec.lines
    body.append(f"return [{outs}], [{state}]")
    small = set(vec.const_names)
    src += ["def _run(K, P, T, U, S, n, N):", "    shape = (N, n)"]
    src += [f"    {line}" for line in _free_early(body, keep=small)]
    return "\n".join(src) + "\n"


def _free_early(lines: list[str], keep: set[str]) -> list[str]:
    """``lines`` (a function body) with ``del`` statements after the last use of each name
    but those in ``keep`` (parameters and constants: small).

    Every sequence is an array of a piece's length; without this, all of them would stay
    alive until the function returns, far more memory than the CPU caches hold.
    """
    statements: list[list[str]] = []
    for line in lines:
        if line.startswith(" ") and statements:
            statements[-1].append(line)
        else:
            statements.append([line])
    last: dict[str, int] = {}
    assigned: set[str] = set()
    loops: set[str] = set()
    for i, st in enumerate(statements):
        tree = ast.parse("\n".join(st))
        for node in ast.walk(tree):
            if isinstance(node, ast.Name):
                last[node.id] = i
                if isinstance(node.ctx, ast.Store):
                    assigned.add(node.id)
            elif isinstance(node, ast.For):
                loops.add(node.target.id)  # type: ignore[attr-defined]
    assigned -= loops | keep
    dead: dict[int, list[str]] = {}
    for name in assigned:
        dead.setdefault(last[name], []).append(name)
    out: list[str] = []
    for i, st in enumerate(statements):
        out += st
        if i in dead and not st[0].startswith("return"):
            out.append(f"del {', '.join(sorted(dead[i]))}")
    return out


class SequenceProgram:
    """Runs a plan over many steps at once (see the module docstring).

    Parameters
    ----------
    plan : Plan
        The graph's plan (without extern nodes).

    Attributes
    ----------
    state_slots : list of int
        Slots whose values carry from one step to the next, in the order of ``state``.
    source : str
        The generated code.
    """

    def __init__(self, plan: Plan) -> None:
        self.plan = plan
        self.state_slots = analyse(plan.live_ops()).state
        self.source = generate_sequence_source(plan)
        namespace = dict(_VECTOR_FUNCS)
        namespace.update({"_array": np.array, "_col": _col, "_at": _at, "_rows": _rows,
                          "_shift": _shift, "_last": _last, "_full": _full,
                          "_median": c_median, "_min": min, "_max": max})
        for name, (fast, safe) in _SCALAR_FUNCS.items():  # the block loops' helpers
            namespace[name] = fast
            namespace[f"{name}_s"] = safe
        namespace["__builtins__"] = {"abs": abs, "float": float, "range": range,
                                     "ValueError": ValueError,
                                     "ZeroDivisionError": ZeroDivisionError,
                                     "OverflowError": OverflowError}
        exec(compile(self.source, "<bagel compiled run>", "exec"), namespace)  # noqa: S102
        self._run = namespace["_run"]
        self._constants = namespace["_constants"]

    def prepare(self, table: list) -> tuple[list, list]:
        """What a run computes from the parameters alone (pass it to :meth:`run` while the
        table stays the same)."""
        columns = [_col(x) for x in table]
        with np.errstate(all="ignore"):
            return columns, self._constants(columns)

    def run(self, table: list, inputs: list[np.ndarray], state: list[np.ndarray], n_steps: int,
            n: int, prepared: tuple[list, list] | None = None) -> tuple[np.ndarray, list[np.ndarray]]:
        """Outputs of ``n_steps`` steps of ``n`` instances.

        Long runs are computed in pieces of about :data:`PIECE_ELEMENTS` values per
        sequence (the state carries from piece to piece), so the arrays stay in the cache.

        Parameters
        ----------
        table : list of float or array, shape (n,)
            Parameter table.
        inputs : list of array, shape (n, n_steps) or (1, n_steps)
            One sequence per graph input.
        state : list of array, shape (n,)
            Stored values of :attr:`state_slots`.
        n_steps, n : int
            Steps and instances.
        prepared : optional
            :meth:`prepare` of ``table``.

        Returns
        -------
        outputs : array, shape (n, n_steps, n_outputs)
        state : list of array, shape (n,)
            Values of :attr:`state_slots` after the last step.
        """
        out = np.empty((n, n_steps, len(self.plan.outputs)))
        state = [np.array(np.broadcast_to(s, (n,)), dtype=float) for s in state]
        if n_steps == 0:
            return out, state
        columns, constants = self.prepare(table) if prepared is None else prepared
        piece = max(1, min(n_steps, PIECE_ELEMENTS // n))
        with np.errstate(all="ignore"):
            for t0 in range(0, n_steps, piece):
                t1 = min(n_steps, t0 + piece)
                seqs, state = self._run(constants, columns, table,
                                        [u[:, t0:t1] for u in inputs], state, t1 - t0, n)
                for j, y in enumerate(seqs):
                    out[:, t0:t1, j] = y
        return out, state
