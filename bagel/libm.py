"""The C library's math functions on arrays, and c_bagel's median, for exact agreement.

c_bagel calls the C library (``sin``, ``tanh``, ``exp``, ...) on every value. Python's
:mod:`math` calls the same functions, so the single-instance code agrees with c_bagel bit for
bit. numpy brings its own implementations of some of them (``np.tanh`` differs from the C
library's in the last bit for about a quarter of all inputs on x86-64 Linux, and on CPUs with
AVX-512 other functions may too), and in a chaotic loop one ulp grows. So the reference
interpreter and the runs of many steps compute sin, cos, tan, asin, acos, tanh, atan2 and exp
through :mod:`math`, element by element (:func:`elementwise`, about ten times numpy's cost).
The batched step, where that cost would show, uses numpy's function where it gave the C
library's result on 4096 probe values of its domain and the C library's otherwise
(:func:`batch_function`: here tanh only); a numpy function that differs more rarely than the
probe can see would make the batched step differ in the last bit there.
``numpy.float_power`` runs the C library's ``pow``; ``+ - * /``, ``sqrt``, ``fabs`` and
``fmod`` are exact in any correct implementation.

The MEDIAN merge follows c_bagel's selection algorithm (N. Wirth's ``kth_smallest``), which
decides which of several equal values, -0.0 or +0.0, is the median: the median of (-0.0,
+0.0) is -0.0 in c_bagel, and a DIVIDE after it gives -inf. Only NaN differs on purpose:
c_bagel's selection gives an arbitrary value when an input is NaN (``median(0, nan) = 0``);
bagel gives NaN.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

__all__ = ["guard", "exp_c", "elementwise", "VECTOR", "c_median", "median_columns", "into",
           "batch_function"]

_ERRORS = (ValueError, ZeroDivisionError, OverflowError)


def guard(f: Callable[..., float]) -> Callable[..., float]:
    """``f`` returning NaN where :mod:`math` raises ValueError (outside the domain), as C does."""

    def g(*args):
        try:
            return f(*args)
        except ValueError:
            return math.nan

    return g


def exp_c(x: float) -> float:
    """C's ``exp``: inf on overflow (where :func:`math.exp` raises)."""
    try:
        return math.exp(x)
    except OverflowError:
        return math.inf


def elementwise(fast: Callable[..., float], safe: Callable[..., float]):
    """``f(*arrays)``: ``fast`` (a :mod:`math` function) on every element; where it raises,
    ``safe`` (the C result) on every element instead. Floats in, float out."""

    def apply(*args):
        if not any(isinstance(a, np.ndarray) for a in args):
            return safe(*(float(a) for a in args))
        arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in args))
        flat = [a.ravel().tolist() for a in arrays]
        try:
            values = list(map(fast, *flat))
        except _ERRORS:
            values = list(map(safe, *flat))
        return np.array(values, dtype=float).reshape(arrays[0].shape)

    return apply


#: The C library's functions on arrays (or floats), by name.
VECTOR: dict[str, Callable] = {
    "SIN": elementwise(math.sin, guard(math.sin)),
    "COS": elementwise(math.cos, guard(math.cos)),
    "TAN": elementwise(math.tan, guard(math.tan)),
    "ASIN": elementwise(math.asin, guard(math.asin)),
    "ACOS": elementwise(math.acos, guard(math.acos)),
    "TANH": elementwise(math.tanh, math.tanh),
    "ATAN2": elementwise(math.atan2, math.atan2),
    "EXP": elementwise(math.exp, exp_c),
}


def into(f: Callable):
    """``g(*args, out)``: ``out[...] = f(*args)`` (the calling convention of a numpy ufunc
    with ``out``, for the batched code)."""

    def g(*args):
        *xs, out = args
        out[...] = f(*xs)
        return out

    return g


_NUMPY = {"SIN": np.sin, "COS": np.cos, "TAN": np.tan, "ASIN": np.arcsin, "ACOS": np.arccos,
          "TANH": np.tanh, "ATAN2": np.arctan2, "EXP": np.exp}
_DOMAIN = {"ASIN": 1.0, "ACOS": 1.0, "TANH": 5.0, "EXP": 30.0, "ATAN2": 5.0}
_AGREES: dict[str, bool] = {}


def _numpy_agrees(name: str) -> bool:
    """Whether numpy's ``name`` gave the C library's result on all of 4096 probe values."""
    if name not in _AGREES:
        rng = np.random.default_rng(20260)  # fixed: the same probe in every process
        bound = _DOMAIN.get(name, 10.0)
        args = [rng.uniform(-bound, bound, 4096) for _ in range(2 if name == "ATAN2" else 1)]
        with np.errstate(all="ignore"):
            ours = _NUMPY[name](*args)
        theirs = VECTOR[name](*args)
        _AGREES[name] = bool((ours.view(np.int64) == theirs.view(np.int64)).all())
    return _AGREES[name]


def batch_function(name: str) -> Callable:
    """For the batched step: ``f(*args, out)`` computing function ``name`` (SIN, ..., EXP)
    with numpy's ufunc if it agrees with the C library (:func:`_numpy_agrees`), else with
    the C library element by element."""
    return _NUMPY[name] if _numpy_agrees(name) else into(VECTOR[name])


def _select(a: list[float], k: int) -> float:
    """The ``k``-th smallest of ``a`` by Wirth's selection (reorders ``a`` in place)."""
    lo, hi = 0, len(a) - 1
    while lo < hi:
        x = a[k]
        i, j = lo, hi
        while True:
            while a[i] < x:
                i += 1
            while x < a[j]:
                j -= 1
            if i <= j:
                a[i], a[j] = a[j], a[i]
                i += 1
                j -= 1
            if i > j:
                break
        if j < k:
            lo = i
        if k < i:
            hi = j
    return a[k]


def c_median(values: Sequence[float]) -> float:
    """Median of the MEDIAN merge: c_bagel's result for any values without NaN, NaN else.

    For an even count it is the mean of the two middle values, selected one after the other
    on the same (reordered) array, as c_bagel does.
    """
    a = [float(v) for v in values]
    if any(v != v for v in a):
        return math.nan
    n = len(a)
    x = _select(a, n // 2)
    if n % 2 == 0:
        x = (x + _select(a, n // 2 - 1)) / 2.0
    return x


def median_columns(stacked: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """:func:`c_median` of every column of ``stacked`` (shape (n, m)), shape (m,).

    numpy's median gives the same number wherever it is not zero (and NaN where a column
    holds one); only a zero result needs c_bagel's selection to get its sign.
    """
    with np.errstate(all="ignore"):
        result = np.median(stacked, axis=0, out=out)
    zero = np.flatnonzero(result == 0.0)
    for c in zero.tolist():
        result.flat[c] = c_median(stacked.reshape(stacked.shape[0], -1)[:, c].tolist())
    return result
