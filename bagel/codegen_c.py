"""C back-end: the step of a plan as generated C, built with the system compiler.

The Python back-ends pay the interpreter (single instance) or numpy's per-call overhead and
its slow ``pow`` on small arrays (batches) for every operation; c_bagel pays neither. This
back-end writes one C function for a plan, compiles it with the C compiler found as ``$CC``
or ``cc`` (optional: without one, asking for it is an error that says so) and calls it through
:mod:`ctypes`. One function serves one instance, a batch, and a run of many steps: for every
instance it steps through the operations, in the plan's order, on that instance's row of
value slots (a slot read before its writer in a step still holds the previous step's value,
which is how delays work in every back-end).

The numbers are those of the compiled single-instance step (:mod:`bagel.codegen_scalar`) bit
for bit: every merge is written by the same :class:`bagel.codegen_scalar._MergeCode` as there,
so the operations come in the same order; the functions are the C library's (which
:mod:`math` and ``numpy.float_power`` call too); the compiler gets ``-ffp-contract=off`` (no
fused multiply-add) and ``-fno-builtin`` (no compile-time replacement of ``pow(x, 2)``
and the like), and x86-64 and AArch64 compute in IEEE double, without excess precision.
Where Python's :mod:`math` raises, the compiled step falls back to helpers that return the C
result, so C's results are the reference there anyway.

``fast=True`` (the ``"c_fast"`` back-end) gives up bit-identity for speed in one place:
``POW`` with an exponent of 2 or -2 is a product (``x * x``, ``1 / (x * x)``) and ``POW`` with
the base e (``2.718281828459045``) is ``exp``. In a CPG these are most of the time (the
Gaussian kernels' ``x^2``, ``sigma^-2`` and ``e^y``). Each such value is within one or two
units in the last place of ``pow``'s (relative 1e-15), so a graph's outputs stay within
1e-12 of the compiled step's (tested on the CPG), but not bit for bit, and not c_bagel's
numbers bit for bit either.

The source holds only numbers and names the generator chose, never text from a graph file.
The shared object lives in a private temporary folder of this process and is deleted at exit;
nothing is loaded from a place another program could write to.
"""

from __future__ import annotations

import atexit
import ctypes
import hashlib
import os
import shutil
import subprocess
import tempfile
import threading
from pathlib import Path

import numpy as np

from .codegen_scalar import _MergeCode
from .errors import BagelError
from .nodetypes import EPSILON, SIGMOID_SLOPE
from .plan import OpPlan, Plan, PortPlan

__all__ = ["CCode", "CProgram", "generate_c_source", "c_compiler", "C_FLAGS", "FAST_E"]

#: Flags that keep the compiled numbers IEEE-exact and equal to the Python back-ends'.
C_FLAGS = ("-O2", "-fPIC", "-shared", "-std=c99", "-ffp-contract=off", "-fno-fast-math",
           "-fno-builtin")

_EPS = repr(float(EPSILON))
_SLOPE = repr(float(SIGMOID_SLOPE))
_UNARY = {"SIN": "sin", "COS": "cos", "TAN": "tan", "ASIN": "asin", "ACOS": "acos",
          "TANH": "tanh", "SQRT": "_sqrt"}
_BINARY = {"ATAN2": "atan2", "POW": "pow", "MOD": "fmod"}

#: The base that ``fast=True`` computes ``POW`` of with ``exp`` (the double nearest e).
FAST_E = 2.718281828459045

# min and max as Python's builtins choose (first of equals, NaN as the comparisons make it),
# c_bagel's median (Wirth's selection, as bagel.libm.c_median), sqrt and fabs as instructions
_PRELUDE = r"""#include <math.h>
#include <stddef.h>
#define _sqrt(x) __builtin_sqrt(x)
#define _fabs(x) __builtin_fabs(x)
#define _LIST(...) ((const double[]){__VA_ARGS__})
#define _COUNT(...) (sizeof((const double[]){__VA_ARGS__}) / sizeof(double))
#define _min(...) b_min(_LIST(__VA_ARGS__), _COUNT(__VA_ARGS__))
#define _max(...) b_max(_LIST(__VA_ARGS__), _COUNT(__VA_ARGS__))
#define _median(t) b_median_of t
#define b_median_of(...) b_median(_LIST(__VA_ARGS__), _COUNT(__VA_ARGS__))

static double b_min(const double *a, size_t n) {
    double m = a[0];
    for (size_t i = 1; i < n; i++) if (a[i] < m) m = a[i];
    return m;
}
static double b_max(const double *a, size_t n) {
    double m = a[0];
    for (size_t i = 1; i < n; i++) if (a[i] > m) m = a[i];
    return m;
}
static double b_select(double *a, size_t n, size_t k) {
    ptrdiff_t lo = 0, hi = (ptrdiff_t)n - 1, kk = (ptrdiff_t)k;
    while (lo < hi) {
        double x = a[kk];
        ptrdiff_t i = lo, j = hi;
        for (;;) {
            while (a[i] < x) i++;
            while (x < a[j]) j--;
            if (i <= j) { double t = a[i]; a[i] = a[j]; a[j] = t; i++; j--; }
            if (i > j) break;
        }
        if (j < kk) lo = i;
        if (kk < i) hi = j;
    }
    return a[kk];
}
static double b_median(const double *values, size_t n) {
    double a[64];
    double x;
    for (size_t i = 0; i < n; i++) { if (values[i] != values[i]) return NAN; a[i] = values[i]; }
    x = b_select(a, n, n / 2);
    if (n % 2 == 0) x = (x + b_select(a, n, n / 2 - 1)) / 2.0;
    return x;
}
static inline double b_fpow(double x, double y) {
    if (y == 2.0) return x * x;
    if (y == -2.0) return 1.0 / (x * x);
    if (x == FAST_E) return exp(y);
    return pow(x, y);
}
""".replace("FAST_E", repr(FAST_E))


class _Gen(_MergeCode):
    """Statements of one step of one instance: ``T`` its parameters, ``v`` its value slots,
    ``u`` its inputs (C names, see :data:`_SIGNATURE`)."""

    abs_name = "_fabs"

    def __init__(self, ops: list[OpPlan], fast: bool = False) -> None:
        self.ops = ops
        self.binary = {**_BINARY, "POW": "b_fpow"} if fast else _BINARY
        self.lines: list[str] = []
        self.tmp = 0

    def emit(self, line: str) -> None:
        name, expr = line.split(" = ", 1)
        self.lines.append(f"double {name} = {expr};")

    def p(self, index: int) -> str:
        return f"T[{index}]"

    def weighted_value(self, total: str, sum_w: str, b: str) -> str:
        return f"(({sum_w} > {_EPS}) ? ({total} / {sum_w} + {b}) : {b})"

    def port_value(self, port: PortPlan) -> str:
        terms = [f"u[{port.external}]"] if port.external is not None else []
        terms += [f"v[{s}] * T[{w}]" for s, w in port.edges]
        if port.merge == "MEDIAN" and len(terms) > 64:
            raise BagelError("the C back-end merges at most 64 values in a MEDIAN port")
        return self.merge_terms(port, terms)

    def function(self, kind: str, a: list[str]) -> str:
        if kind in ("PIPE", "INPUT", "OUTPUT"):
            return a[0]
        if kind == "ZERO":
            return "0.0"
        if kind == "DIVIDE":
            return f"1.0 / {a[0]}"
        if kind == "FSIGMOID":
            return f"1.0 / (1.0 + exp(-({_SLOPE} * {a[0]})))"
        if kind == "ABS":
            return f"_fabs({a[0]})"
        if kind in _UNARY:
            return f"{_UNARY[kind]}({a[0]})"
        if kind in self.binary:
            return f"{self.binary[kind]}({a[0]}, {a[1]})"
        if kind == ">0":
            return f"(({a[0]} > 0.0) ? {a[1]} : {a[2]})"
        if kind == "==0":
            return f"((_fabs({a[0]}) < {_EPS}) ? {a[1]} : {a[2]})"
        raise BagelError(f"the C back-end has no node type {kind!r}")

    def body(self) -> list[str]:
        for op in self.ops:
            if op.kind == "EXTERN":
                raise BagelError("the C back-end does not run extern nodes (Python objects)")
            args = []
            for port in op.ports:
                self.tmp += 1
                name = f"a{self.tmp}"
                self.lines.append(f"double {name} = {self.port_value(port)};")
                args.append(name)
            self.lines.append(f"v[{op.outs[0]}] = {self.function(op.kind, args)};")
        return self.lines


_SIGNATURE = ("void bagel_run(long n, long steps, const double *params, long n_params, "
              "double *values, long n_slots, const double *inputs, long n_in, "
              "double *outputs, long n_out, const long *out_slots)")


def generate_c_source(plan: Plan, fast: bool = False) -> str:
    """C source of ``bagel_run`` for ``plan`` (``fast``: see the module docstring).

    ``bagel_run(n, steps, params, n_params, values, n_slots, inputs, n_in, outputs, n_out,
    out_slots)`` runs ``steps`` steps of ``n`` instances: instance ``i`` reads its parameters
    from row ``i`` of ``params`` (shape (n, n_params)), keeps its value slots in row ``i`` of
    ``values`` (shape (n, n_slots)), reads step ``t``'s inputs at ``inputs[(t * n + i) *
    n_in]`` and writes its outputs (the slots ``out_slots``) at ``outputs[(t * n + i) *
    n_out]``.
    """
    body = _Gen(plan.live_ops(), fast).body()
    lines = [_PRELUDE, _SIGNATURE + " {",
             "    for (long i = 0; i < n; i++) {",
             "        const double *T = params + i * n_params;",
             "        double *v = values + i * n_slots;",
             "        for (long t = 0; t < steps; t++) {",
             "            const double *u = inputs + (t * n + i) * n_in;",
             "            double *y = outputs + (t * n + i) * n_out;",
             "            (void)u;"]
    lines += [f"            {line}" for line in body]
    lines += ["            for (long k = 0; k < n_out; k++) y[k] = v[out_slots[k]];",
              "        }", "    }", "}", ""]
    return "\n".join(lines)


_BUILD_LOCK = threading.Lock()
_BUILD_DIR: Path | None = None


def c_compiler() -> str | None:
    """Path of the C compiler this back-end uses (``$CC``, else ``cc``), or None."""
    return shutil.which(os.environ.get("CC", "cc"))


def _build_dir() -> Path:
    global _BUILD_DIR
    if _BUILD_DIR is None:
        _BUILD_DIR = Path(tempfile.mkdtemp(prefix="bagel-c-"))
        atexit.register(shutil.rmtree, _BUILD_DIR, True)
    return _BUILD_DIR


def _compile(source: str) -> ctypes.CDLL:
    cc = c_compiler()
    if cc is None:
        raise BagelError("the C back-end needs a C compiler: none found as $CC or cc "
                         "(install gcc, or use backend='compiled')")
    digest = hashlib.sha256(source.encode()).hexdigest()[:20]
    with _BUILD_LOCK:
        folder = _build_dir()
        lib = folder / f"g{digest}.so"
        if not lib.exists():
            src = folder / f"g{digest}.c"
            src.write_text(source, encoding="utf-8")
            tmp = folder / f"g{digest}.{os.getpid()}.tmp.so"
            done = subprocess.run([cc, *C_FLAGS, "-o", str(tmp), str(src), "-lm"],
                                  capture_output=True, text=True, check=False)
            if done.returncode != 0:
                raise BagelError(f"the C compiler failed on a generated graph step: "
                                 f"{done.stderr.strip().splitlines()[:1]}")
            os.replace(tmp, lib)
        return ctypes.CDLL(str(lib))


_P = ctypes.c_void_p
_L = ctypes.c_long


class CCode:
    """The compiled C step of a plan, shared by every engine of its structure.

    Attributes
    ----------
    source : str
        Generated C code.
    run : ctypes function
        ``bagel_run`` (see :func:`generate_c_source`).
    """

    def __init__(self, plan: Plan, fast: bool = False) -> None:
        self.source = generate_c_source(plan, fast)
        self._lib = _compile(self.source)
        self.run = self._lib.bagel_run
        self.run.argtypes = [_L, _L, _P, _L, _P, _L, _P, _L, _P, _L, _P]
        self.run.restype = None


class CProgram:
    """Engine for one instance (``batch=None``) or a batch, on :class:`CCode`.

    The same interface as :class:`bagel.codegen_scalar.ScalarProgram` (single instance:
    inputs a list of floats, outputs shape (n_outputs,)) and
    :class:`bagel.codegen_batch.BatchProgram` (a batch: inputs shape (n_inputs, batch),
    outputs (batch, n_outputs)).

    Parameters
    ----------
    plan : Plan
    batch : int or None
    table : list of float or array, shape (batch,)
        Parameter table (full :class:`bagel.ParameterView` order).
    code : CCode
    """

    can_run = True

    def __init__(self, plan: Plan, batch: int | None, table: list, code: CCode) -> None:
        self.plan = plan
        self.batch = batch
        self.code = code
        self.source = code.source
        n = 1 if batch is None else batch
        self._n = n
        self._n_in, self._n_out = plan.n_inputs, len(plan.outputs)
        self.V = np.zeros((n, plan.n_slots))
        self._out_slots = np.array(plan.outputs, dtype=np.int64)
        self._U = np.zeros((n, max(self._n_in, 1)))
        self._Y = np.zeros((n, max(self._n_out, 1)))
        self.set_table(table)

    def set_table(self, table: list) -> None:
        rows = np.empty((self._n, len(table)))
        for j, x in enumerate(table):
            rows[:, j] = x
        self.T = np.ascontiguousarray(rows)
        self._args = None

    def _call(self, steps: int, U: np.ndarray, Y: np.ndarray) -> None:
        n = self._n
        self.code.run(n, steps, self.T.ctypes.data, self.T.shape[1], self.V.ctypes.data,
                      self.V.shape[1], U.ctypes.data, self._n_in, Y.ctypes.data, self._n_out,
                      self._out_slots.ctypes.data)

    def step(self, inputs) -> np.ndarray:
        if self._n_in:
            if self.batch is None:
                self._U[0, :] = inputs
            else:
                self._U[...] = np.asarray(inputs).T
        if self._args is None:  # the pointers of the fixed buffers, once per table
            self._args = (self._n, 1, self.T.ctypes.data, self.T.shape[1], self.V.ctypes.data,
                          self.V.shape[1], self._U.ctypes.data, self._n_in,
                          self._Y.ctypes.data, self._n_out, self._out_slots.ctypes.data)
        self.code.run(*self._args)
        out = self._Y[:, :self._n_out]
        return out[0].copy() if self.batch is None else out.copy()

    def run(self, inputs: np.ndarray) -> np.ndarray:
        """``inputs`` shape (n_steps, n_inputs) for one instance or (n_steps, batch,
        n_inputs) -> outputs (n_steps, n_outputs) or (n_steps, batch, n_outputs)."""
        steps = inputs.shape[0]
        U = np.ascontiguousarray(inputs, dtype=float).reshape(steps, self._n, self._n_in)
        if self._n_in == 0:
            U = np.zeros((steps, self._n, 1))
        Y = np.empty((steps, self._n, max(self._n_out, 1)))
        if steps:
            self._call(steps, U, Y)
        Y = Y[:, :, :self._n_out]
        return Y[:, 0, :] if self.batch is None else Y

    def reset(self) -> None:
        self.V.fill(0.0)

    def get_state(self) -> tuple:
        """The value slots of every instance (for pickling), and no extern objects."""
        return self.V.copy(), {}

    def set_state(self, state: tuple) -> None:
        values, _ = state
        np.copyto(self.V, values)
